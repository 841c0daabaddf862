"""``baton db derive`` as a user runs it: subprocesses, real scene files, exit codes."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from baton.scenes.loader import scenes_dir
from baton.service.database import read_yaml

ROOT = Path(__file__).resolve().parents[2]


def _baton(*args: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def _scene_copy(tmp_path: Path, old: str, new: str) -> Path:
    folder = tmp_path / "scene"
    shutil.copytree(scenes_dir() / "vito", folder)
    xml = folder / "scene.xml"
    text = xml.read_text()
    assert old in text
    xml.write_text(text.replace(old, new))
    return folder


CYLINDER_GEOM = '<geom name="cylinder" type="cylinder" size="0.035 0.10"'


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--scene", "atlantis"], "known scenes: twin6, vito"),
        (["--scene", "vito", "--objects", "mug"], "no object 'mug'; objects: cylinder"),
        (["--scene", "vito", "--side-heights", "0"], "--side-heights"),
        (["--scene", "vito", "--threshold", "1.5"], "--threshold must be in (0, 1]"),
    ],
)
def test_bad_input_fails_clearly_and_writes_nothing(
    tmp_path: Path, args: list[str], message: str
) -> None:
    out = tmp_path / "db.yaml"
    result = _baton("db", "derive", *args, "-o", str(out))
    assert result.returncode == 2, result.stderr
    assert message in result.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            CYLINDER_GEOM,
            '<geom name="cylinder" type="capsule" size="0.035 0.10"',
            "has a capsule geom; derivation supports box, cylinder, sphere",
        ),
        (
            CYLINDER_GEOM,
            '<geom name="cylinder" type="cylinder" size="0.08 0.10"',
            "no hand can grasp it",
        ),
        (  # outside trial: a mug bound to its body alone was refused after the IK stages
            CYLINDER_GEOM,
            '<geom name="handle" type="box" size="0.01 0.006 0.03" pos="0.045 0 0"/>'
            + CYLINDER_GEOM,
            "object 'cylinder': its geom 'cylinder' makes it a cylinder (symmetry cylinder), "
            "but its body's other colliding geoms (handle) give it symmetry none; derivation "
            "takes objects of one geom",
        ),
    ],
)
def test_unsupported_objects_fail_before_any_ik(
    tmp_path: Path, old: str, new: str, message: str
) -> None:
    scene = _scene_copy(tmp_path, old, new)
    out = tmp_path / "db.yaml"
    result = _baton("db", "derive", "--scene", str(scene), "-o", str(out))
    assert result.returncode == 2, result.stderr
    assert message in result.stderr
    assert "workspaces:" not in result.stderr  # no stage with IK started
    assert not out.exists()


def test_stages_chain_through_yaml(tmp_path: Path) -> None:
    grasps, placements = tmp_path / "1.yaml", tmp_path / "2.yaml"
    result = _baton("db", "derive", "grasps", "--scene", "vito", "-o", str(grasps))
    assert result.returncode == 0, result.stderr
    assert "grasps: kept 10, dropped 0" in result.stdout
    result = _baton("db", "derive", "placements", str(grasps), "-o", str(placements), "--json")
    assert result.returncode == 0, result.stderr
    assert '"placements": {' in result.stdout
    db = read_yaml(placements)
    assert db.derived is not None and db.derived.scene == "vito"
    assert db.derived.stages == ["start", "grasps", "placements"]
    assert sorted(g.id for g in db.grasps if g.end_effector == "table") == [
        "table_lying",
        "table_upright",
    ]
    # the stage output is a database the other tools accept
    assert _baton("db", "check", str(placements)).returncode == 0
    # a stage before its inputs exist says which stage to run
    result = _baton("db", "derive", "transitions", str(placements), "-o", str(tmp_path / "3.yaml"))
    assert result.returncode == 2 and "run the reachability stage first" in result.stderr


def test_options_before_a_stages_name_are_kept_and_every_stage_takes_a_name(
    tmp_path: Path,
) -> None:
    """``baton db derive --scene X --name N grasps``: the stage's own defaults replaced the
    options given before its name (the scene read 'no derived header naming its scene',
    --name was ignored), and only the grasps stage took --name (outside tester)."""
    grasps, placements = tmp_path / "1.yaml", tmp_path / "2.yaml"
    result = _baton(
        "db", "derive", "--scene", "vito", "--name", "first", "--side-heights", "1",
        "-o", str(grasps), "grasps",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    db = read_yaml(grasps)
    assert db.name == "first"
    assert "grasps: kept 6, dropped 0" in result.stdout  # 3 side heights: 10
    result = _baton(
        "db", "derive", "placements", str(grasps), "--name", "second", "-o", str(placements)
    )
    assert result.returncode == 0, result.stderr
    assert read_yaml(placements).name == "second"
    result = _baton(
        "db",
        "derive",
        "--name",
        "bad name",
        "placements",
        str(grasps),
        "-o",
        str(tmp_path / "3.yaml"),
    )
    assert result.returncode == 2 and "name: String should match pattern" in result.stderr
    assert not (tmp_path / "3.yaml").exists()


def test_a_stage_on_a_folder_scenes_output_asks_for_the_folder(tmp_path: Path) -> None:
    """The header records the binding's id, not the user's folder: a later stage without
    --scene says to give it (not 'scene not found'); with it, the stage runs."""
    folder = shutil.copytree(scenes_dir() / "vito", tmp_path / "my_cell")
    binding = folder / "binding.yaml"
    text = binding.read_text()
    assert "\nscene: vito\n" in text, text[:200]
    binding.write_text(text.replace("\nscene: vito\n", "\nscene: my_cell\n", 1))
    grasps, placements = tmp_path / "1.yaml", tmp_path / "2.yaml"
    result = _baton("db", "derive", "grasps", "--scene", str(folder), "-o", str(grasps))
    assert result.returncode == 0, result.stderr
    assert read_yaml(grasps).derived.scene == "my_cell"  # type: ignore[union-attr]
    result = _baton("db", "derive", "placements", str(grasps), "-o", str(placements))
    assert result.returncode == 2 and not placements.exists(), result.stderr
    assert "derived from scene 'my_cell', which is not a shipped scene" in result.stderr
    assert "give its folder (or binding file) with --scene" in result.stderr
    again = ["db", "derive", "placements", str(grasps), "--scene", str(folder)]
    assert _baton(*again, "-o", str(placements)).returncode == 0 and placements.exists()


def test_ctrl_c_stops_cleanly_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "db.yaml"
    proc = subprocess.Popen(
        [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", "vito", "-o", str(out)],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    assert proc.stderr is not None
    deadline = time.monotonic() + 60
    seen = ""
    while time.monotonic() < deadline:
        line = proc.stderr.readline()
        seen += line
        if line.startswith("workspaces:"):
            break
    assert "workspaces:" in seen, seen
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole group
    try:
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    rest = proc.stderr.read()
    assert proc.returncode == 130, seen + rest
    assert "interrupted: nothing written" in rest and "Traceback" not in rest
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_readme_derive_commands_parse() -> None:
    """Every ``baton db derive`` and ``baton plan`` line of the README's section parses."""
    from baton.cli.main import build_parser

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Deriving a database", 1)[1].split("\n## ", 1)[0]
    lines = [
        line.split("#", 1)[0].split()
        for line in section.splitlines()
        if line.startswith(("baton db derive", "baton plan"))
    ]
    assert sum(w[1] == "db" for w in lines) >= 6 and sum(w[1] == "plan" for w in lines) >= 3
    parser = build_parser()
    for words in lines:
        args = parser.parse_args(words[1:])
        assert callable(args.func)
        if words[1] == "db":
            assert args.output is not None


SMALL = [
    "--cell", "0.16", "--cell-rotations", "2", "--min-cells", "1", "--positions", "2",
    "--rotations", "1", "--handoff-samples", "1", "--handoff-rotations", "2",
]  # fmt: skip


def test_same_seed_same_file_whatever_the_jobs(tmp_path: Path) -> None:
    texts = []
    for jobs in ("1", "2"):
        out = tmp_path / f"small{jobs}.yaml"
        result = _baton(
            "db", "derive", "--scene", "vito", "--seed", "3", "--name", "small",
            "--jobs", jobs, *SMALL, "-o", str(out),
        )  # fmt: skip
        assert result.returncode == 0, result.stderr
        texts.append(out.read_text())
    assert texts[0] == texts[1]
    db = read_yaml(tmp_path / "small1.yaml")
    assert db.derived is not None and db.derived.seed == 3
    assert db.derived.parameters["reachability.positions"] == 2
    assert sum(len(g.transitions) for g in db.grasps) > 0


def test_reachability_and_transitions_check_a_hand_written_database(tmp_path: Path) -> None:
    """The later stages also run on a hand-written database (a shipped one, by name): its
    reachability and transitions are re-derived from IK and the grippers."""
    reach, trans = tmp_path / "r.yaml", tmp_path / "t.yaml"
    result = _baton(
        "db", "derive", "reachability", "vito_cylinder", "--scene", "vito",
        "--positions", "2", "--rotations", "1", "-o", str(reach),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    result = _baton("db", "derive", "transitions", str(reach), "--handoff-samples", "1",
                    "--handoff-rotations", "2", "-o", str(trans))  # fmt: skip
    assert result.returncode == 0, result.stderr
    db = read_yaml(trans)
    assert db.derived is not None and db.derived.stages[-2:] == ["reachability", "transitions"]
    arcs = {(g.id, t.to) for g in db.grasps for t in g.transitions}
    # the hand-written picks of the upright cylinder by the top grasps are confirmed by IK
    assert {("table_upright", "right_top"), ("table_upright", "left_top")} <= arcs
    # a database bound to another scene is refused before any IK
    result = _baton("db", "derive", "reachability", "paper_fig4", "--scene", "vito",
                    "-o", str(tmp_path / "x.yaml"))  # fmt: skip
    assert (
        result.returncode == 2 and "not bound; bound: left_hand, right_hand, table" in result.stderr
    )


def test_derive_writes_a_cost_model_and_stages_keep_it(tmp_path: Path) -> None:
    first, second = tmp_path / "1.yaml", tmp_path / "2.yaml"
    for args in (
        ["grasps", "--scene", "vito", "--costs", "quality=1", "-o", str(first)],
        ["placements", str(first), "-o", str(second)],
    ):
        done = _baton("db", "derive", *args)
        assert done.returncode == 0, done.stderr
    for path in (first, second):
        costs = read_yaml(path).costs
        assert costs is not None and costs.quality_weight == 1.0 and costs.move == 1.0
    bad = _baton("db", "derive", "grasps", "--scene", "vito", "--costs", "speed=1",
                 "-o", str(tmp_path / "3.yaml"))  # fmt: skip
    assert bad.returncode == 2 and "unknown cost 'speed'" in bad.stderr
    assert not (tmp_path / "3.yaml").exists()


def test_an_object_given_twice_is_a_usage_error(tmp_path: Path) -> None:
    """It was a traceback (a duplicate object id in the database built; outside tester)."""
    out = tmp_path / "dup.yaml"
    result = _baton("db", "derive", "--scene", "vito_objects", "--objects", "cylinder",
                    "sphere", "cylinder", "-o", str(out))  # fmt: skip
    assert result.returncode == 2 and not out.exists()
    assert result.stderr == "baton db derive: error: --objects: cylinder given more than once\n"


def test_objects_no_hand_can_grasp_are_said_by_scene_check_and_all_at_once_by_derive(
    tmp_path: Path,
) -> None:
    """vito_objects with hands that close only to 90 mm (closed controls 10 mm into the
    travel): the box (50 mm), the cylinder (70) and the sphere (80) fit none. scene check
    said nothing of it, and derive stopped at the box (outside trial)."""
    folder = tmp_path / "scene"
    shutil.copytree(scenes_dir() / "vito_objects", folder)
    binding = folder / "binding.yaml"
    text = binding.read_text()
    assert text.count("closed: [0.05, 0.05]") == 2
    binding.write_text(text.replace("closed: [0.05, 0.05]", "closed: [0.01, 0.01]"))
    check = _baton("scene", "check", str(folder), "--samples", "0")
    assert check.returncode == 0, check.stderr
    for name in ("box", "cylinder", "sphere"):
        assert (
            f"warning: {name}: baton db derive cannot derive its grasps (no hand can grasp it "
            "(every face is outside the grippers' opening: left_hand 90-110 mm"
        ) in check.stdout, check.stdout
    out = tmp_path / "db.yaml"
    result = _baton("db", "derive", "--scene", str(folder), "-o", str(out))
    assert result.returncode == 2, result.stderr
    for name in ("box", "cylinder", "sphere"):
        assert f"object '{name}': no hand can grasp it" in result.stderr, result.stderr
    assert not out.exists()


def test_every_object_derive_cannot_take_is_named_with_the_ones_it_can(tmp_path: Path) -> None:
    """vito_objects with the sphere a capsule and the box's geom turned on its body: derive
    named the first refused object only, and a capsule turned on its body read 'offset'
    before 'capsule' (outside trial). Both are named, the type first, and the others."""
    folder = tmp_path / "scene"
    shutil.copytree(scenes_dir() / "vito_objects", folder)
    xml = folder / "scene.xml"
    text = xml.read_text()
    sphere = '<geom name="sphere" type="sphere" size="0.04"'
    box = '<geom name="box" type="box" size="0.025 0.025 0.075"'
    assert sphere in text and box in text
    text = text.replace(
        sphere, '<geom name="sphere" type="capsule" size="0.03 0.02" quat="0.7071068 0.7071068 0 0"'
    )
    xml.write_text(text.replace(box, box + ' quat="0.7071068 0 0 0.7071068"'))
    out = tmp_path / "db.yaml"
    result = _baton("db", "derive", "--scene", str(folder), "-o", str(out))
    assert result.returncode == 2, result.stderr
    assert "object 'box': geom 'box' is turned from its body frame (its pos/quat)" in result.stderr
    assert "object 'sphere' has a capsule geom; derivation supports" in result.stderr
    assert "--objects cylinder derives the others" in result.stderr, result.stderr
    assert not out.exists()
