"""An outside tester's cell (``tests/scenes/data/tri_ur``: three UR-like 6-joint arms, a
table and a higher shelf at the edge of two arms' reach, grippers whose second finger
follows the first through a joint equality constraint, a box), derived as a user derives it.

The shelf got no workspace, and nothing said so: every hand's probe of its cells picks the
box from above, which the arms cannot do up there; they can from the side. Now a hand
that reaches none of a surface's cells from above probes them again with its most nearly
horizontal grasp, the box is carried to the shelf in MuJoCo, and a surface no hand reaches
is reported."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from baton.schemas.common import Pose
from baton.schemas.database import Database
from baton.service.database import read_yaml
from tests.derive.carry import carry_in_mujoco

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "tests" / "scenes" / "data" / "tri_ur"
ON_TABLE = Pose(position=(-0.15, -0.2, 0.81))  # standing: 6 cm half-height on a top at 0.75
ON_SHELF = Pose(position=(-0.45, -0.1, 0.92))  # on the shelf's top at 0.86


def _derive(scene: Path, out: Path, *stage: str) -> subprocess.CompletedProcess[str]:
    cmd = [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", f"{scene}/"]
    return subprocess.run(
        [*cmd, "--seed", "0", "--json", "-o", str(out), *stage],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )


@pytest.fixture(scope="module")
def derived(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Path, Database, Any]]:
    out = tmp_path_factory.mktemp("tri_ur") / "tri_ur.yaml"
    done = _derive(SCENE, out)
    assert done.returncode == 0, done.stderr
    yield out, read_yaml(out), json.loads(done.stdout)


def test_the_shelf_the_arms_reach_only_from_the_side_gets_a_workspace(
    derived: tuple[Path, Database, Any],
) -> None:
    _, db, report = derived
    by_surface = {e.id: set(e.workspaces) for e in db.end_effectors if not e.movable}
    assert by_surface["shelf"] == {"shelf_middle"}, by_surface
    reached = {e.id: set(e.workspaces) for e in db.end_effectors if e.movable}
    assert "shelf_middle" in reached["arm_a"] and "shelf_middle" in reached["arm_b"]
    assert "shelf_middle" not in reached["arm_c"]  # out of its arm's length
    probed = report["counters"][
        "workspace cells probed again from the side (a hand that reached none)"
    ]
    assert probed == 20  # the shelf's 10 cells, for arms a and b
    adjacent = {w.id: set(w.adjacent) for w in db.workspaces}
    assert len(adjacent["shelf_middle"]) == 2  # a table workspace of arm a's, one of arm b's
    assert all(w.startswith("table_") for w in adjacent["shelf_middle"])


def test_the_box_is_carried_from_the_table_to_the_shelf_in_mujoco(
    derived: tuple[Path, Database, Any],
) -> None:
    path, _, _ = derived
    plan, sim = carry_in_mujoco(path, SCENE, "box", ON_TABLE, ON_SHELF)
    assert plan.states[-1].workspace == "shelf_middle"
    assert sim.touching("box") == {"shelf"}


def test_a_surface_no_hand_reaches_is_reported(tmp_path: Path) -> None:
    """Arm c alone: the shelf is out of its arm's length; the report says the shelf got no
    workspace, and why (it said nothing)."""
    folder = shutil.copytree(SCENE, tmp_path / "tri_ur")
    binding = folder / "binding.yaml"
    text = binding.read_text()
    start, end = text.index("  arm_a:"), text.index("  arm_c:")
    binding.write_text(text[:start] + text[end:])
    skeleton = tmp_path / "1.yaml"
    assert _derive(folder, skeleton, "grasps").returncode == 0
    placed = tmp_path / "2.yaml"
    assert _derive(folder, placed, "placements", str(skeleton)).returncode == 0
    done = _derive(folder, tmp_path / "3.yaml", "workspaces", str(placed))
    assert done.returncode == 0, done.stderr
    entries = json.loads(done.stdout)["entries"]
    (shelf,) = [e for e in entries if e["stage"] == "workspaces" and e["item"] == "shelf"]
    assert shelf["verdict"] == "dropped"
    assert shelf["reason"].startswith("none of its 10 cells of 0.08 m is reached"), shelf
    assert "arm_c with arm_c_" in shelf["reason"]


def _copy(tmp_path: Path, file: str, old: str, new: str) -> Path:
    """A copy of the scene with ``old`` replaced by ``new`` (once) in ``file``."""
    folder = shutil.copytree(SCENE, tmp_path / "tri_ur")
    path = folder / file
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return folder


def _check(folder: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "baton.cli", "scene", "check", f"{folder}/", "--samples", "0"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_a_hand_bound_by_its_actuator_finds_the_finger_an_equality_couples(
    tmp_path: Path,
) -> None:
    """``hand: {actuators: [a_grip]}`` without finger_geoms: the right pad, on the joint an
    equality constraint couples to the driven one, is a finger too (only the left was: the
    derivation could not model the gripper, and the palm-to-fingers check warned falsely);
    listing the coupled joint as a finger joint says what to do instead."""
    folder = shutil.copytree(SCENE, tmp_path / "tri_ur")
    binding = folder / "binding.yaml"
    text = binding.read_text()
    for arm in "abc":
        text = text.replace(f"    finger_geoms: [{arm}_pad_l, {arm}_pad_r]\n", "")
    assert "finger_geoms" not in text
    binding.write_text(text)
    done = _check(folder)
    assert done.returncode == 0, done.stderr
    fingers = "fingers: a_pad_l (a_finger_l, travels 45 mm), a_pad_r (a_finger_r, travels 45 mm)"
    assert fingers in done.stdout, done.stdout
    assert "derivation: gripper opens 0.1 m, closes to 0.01 m" in done.stdout
    assert "degrees off" not in done.stdout
    both = "hand: {joints: [a_finger_l, a_finger_r], open: [0.0, 0.0], closed: [0.045, 0.045]}"
    binding.write_text(
        text.replace("hand: {actuators: [a_grip], open: [0.0], closed: [0.045]}", both, 1)
    )
    done = _check(folder)
    assert done.returncode == 2
    assert (
        "end_effectors.arm_a.hand: joint 'a_finger_r' has no actuator of its own: it follows "
        "joint 'a_finger_l' through equality constraint 'a_mimic'; list only the driven joint"
    ) in done.stderr, done.stderr


def test_a_home_keyframe_outside_an_arm_joints_range_is_an_error(tmp_path: Path) -> None:
    """It passed ``scene check``; every demo trial then failed on the observed joints, and
    the arm buried in its pedestal turned off that pair's collision checks."""
    home = '<key name="home" qpos="0 0.3 1.6'
    folder = _copy(tmp_path, "scene.xml", home, '<key name="home" qpos="0 2.5 1.6')
    done = _check(folder)
    assert done.returncode == 2
    assert (
        "home_keyframe: keyframe 'home' puts arm joint 'a_j2' of 'arm_a' at 2.5, outside its "
        "range [-2, 2]"
    ) in done.stderr, done.stderr


def test_without_handoffs_a_box_says_how_to_get_them(derived: tuple[Path, Database, Any]) -> None:
    """Grasps at a box's face centres leave no room for a second gripper: no handoff was
    derived, and nothing said why (outside tester)."""
    _, db, report = derived
    movable = {e.id for e in db.end_effectors if e.movable}
    of = {g.id: g.end_effector for g in db.grasps}
    assert not any(
        of[g.id] in movable and of[t.to] in movable for g in db.grasps for t in g.transitions
    )
    (hint,) = [
        e
        for e in report["entries"]
        if e["stage"] == "transitions" and e["item"] == "box" and "no handoff" in e["reason"]
    ]
    assert "--box-positions 3" in hint["reason"]


@pytest.mark.slow
def test_box_grasps_along_the_faces_hand_the_box_over_in_mujoco(tmp_path: Path) -> None:
    """``--box-positions 3``: grasps at three places along each face, so one hand holds the
    box beside the other's grasp; arm a's corner of the table to arm b's, handed over."""
    out = tmp_path / "tri_ur.yaml"
    done = _derive(SCENE, out, "--box-positions", "3")
    assert done.returncode == 0, done.stderr
    db = read_yaml(out)
    assert {"arm_a_x_from_py_z0", "arm_a_x_from_py_z1", "arm_a_x_from_py_z2"} <= {
        g.id for g in db.grasps
    }
    ws = {w.id: w for w in db.workspaces}
    reached = {e.id: set(e.workspaces) for e in db.end_effectors}
    only_a = sorted(reached["arm_a"] - reached["arm_b"] - reached["arm_c"])
    only_b = sorted(reached["arm_b"] - reached["arm_a"] - reached["arm_c"])
    assert only_a and only_b

    def centre(w: str) -> Pose:
        xs, ys = zip(*(ws[w].polygon or []), strict=True)
        return Pose(position=(sum(xs) / len(xs), sum(ys) / len(ys), 0.81))

    plan, _ = carry_in_mujoco(out, SCENE, "box", centre(only_a[0]), centre(only_b[0]))
    assert "handoff" in [a.kind for a in plan.actions]


def test_random_demo_pairs_reach_the_shelf_and_its_one_workspace(
    derived: tuple[Path, Database, Any],
) -> None:
    """A surface with one workspace had no placement for random pairs: the demo never drew
    an end there (outside tester: a tray). Pairs of one face still need two workspaces."""
    import numpy as np

    from baton.demo.experiments import random_pair
    from baton.demo.resting import RestingPlaces
    from baton.scenes.loader import load_scene
    from baton.service.semantic.localize import localize

    _, db, _ = derived
    places = RestingPlaces(db, load_scene(SCENE), "box")
    assert {p.surface for p in places.placements} == {"table", "shelf"}
    rng = np.random.default_rng(0)
    surfaces = {"any": set(), "same": set()}
    for i in range(40):
        for faces in surfaces:
            pair = random_pair(rng, places, index=i, same_face=faces == "same")
            for pose in (pair.start_pose, pair.target_pose):
                surfaces[faces].add(localize(db, "box", pose).end_effector)
    assert surfaces == {"any": {"table", "shelf"}, "same": {"table"}}
