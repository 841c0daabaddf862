"""An outside tester's cell (``tests/scenes/data/overhead``: two 7-joint arms hanging from a
beam, a mesh table top, a tray, a cylinder and a sphere) and what the tester's mistakes in
it got from ``scene check`` and ``db derive``: silence, or a message pointing elsewhere."""

from __future__ import annotations

import shutil
from pathlib import Path

from tests.zenoh_util import run_baton

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "tests" / "scenes" / "data" / "overhead"


_baton = run_baton


def _copy(tmp_path: Path, file: str, old: str, new: str) -> Path:
    folder = shutil.copytree(SCENE, tmp_path / "overhead")
    path = folder / file
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    return folder


def test_objects_overlapping_at_home_are_a_warning(tmp_path: Path) -> None:
    """The sphere inside the cylinder, and the cylinder sunk 6 cm into the table: MuJoCo
    throws them apart when the simulation starts; ``scene check`` said nothing."""
    done = _baton("scene", "check", f"{SCENE}/", "--samples", "0")
    assert done.returncode == 0 and "throwing the object" not in done.stdout
    inside = _copy(tmp_path / "a", "scene.xml", '<body name="ball" pos="0.60 0.15 0.785">',
                   '<body name="ball" pos="0.62 -0.15 0.80">')  # fmt: skip
    done = _baton("scene", "check", f"{inside}/", "--samples", "0")
    assert done.returncode == 0
    assert (
        "warning: cylinder: at home its geom cyl_geom (body cyl) and geom ball_geom (body ball) "
        "overlap by"
    ) in done.stdout, done.stdout
    sunk = _copy(tmp_path / "b", "scene.xml", '<body name="cyl" pos="0.60 -0.15 0.82">',
                 '<body name="cyl" pos="0.60 -0.15 0.76">')  # fmt: skip
    done = _baton("scene", "check", f"{sunk}/", "--samples", "0")
    assert "and geom table_top (body table) overlap by 60.0 mm" in done.stdout, done.stdout


def test_a_gripper_that_meets_the_table_says_so(tmp_path: Path) -> None:
    """The tool frame 1.5 cm less deep: every sphere grasp's pads meet the table. Derived
    alone, the sphere's error said no cell was reached (scene check said 15/20 were);
    derived with the cylinder, it was written with no hand grasp and nothing said."""
    offset = "offset: {position: [0, 0, 0.09]"
    folder = _copy(tmp_path, "binding.yaml", offset, "offset: {position: [0, 0, 0.075]")
    assert offset not in (folder / "binding.yaml").read_text()
    done = _baton("db", "derive", "--scene", f"{folder}/", "--objects", "sphere", "-o",
                  str(tmp_path / "sphere.yaml"))  # fmt: skip
    assert done.returncode == 2
    assert (
        "no hand has a grasp of 'sphere' whose gripper clears a surface by --margin 0.01 m"
    ) in done.stderr, done.stderr
    done = _baton("db", "derive", "--scene", f"{folder}/", "-o", str(tmp_path / "both.yaml"))
    assert done.returncode == 0, done.stderr
    assert (
        "dropped sphere: no hand grasp of this object is left (the grasps and reachability "
        "stages dropped every one, as they say): no hand can pick it up"
    ) in done.stdout, done.stdout


def test_the_only_hand_reaching_the_tray_keeps_it_whatever_its_other_grasps(
    tmp_path: Path,
) -> None:
    """``--angles 4`` gives the right hand more grasps for the table than reach the tray:
    the tray, which no other hand reaches, was dropped ('only 5/14 grasps reach it') and no
    plan reached it. The hand keeps it, with the grasps that reach all its workspaces."""
    from baton.service.database import read_yaml

    out = tmp_path / "angles4.yaml"
    done = _baton("db", "derive", "--scene", f"{SCENE}/", "--angles", "4", "-v", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "kept: no hand would reach surface tray otherwise" in done.stdout, done.stdout
    db = read_yaml(out)
    reached = {e.id: set(e.workspaces) for e in db.end_effectors}
    assert "tray_middle" in reached["right"] and "tray_middle" not in reached["left"]
    done = _baton("plan", "--db", str(out), "--object", "cylinder", "--start-pose",
                  "0.6,-0.4,0.82", "--target-pose", "0.5,-0.7,0.67")  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    assert "tray:cylinder.tray_upright:tray_middle" in done.stdout


def test_an_arm_joint_left_out_of_the_binding_is_a_warning(tmp_path: Path) -> None:
    """Six of the seven arm joints listed passed without a word: the planner never moves
    the seventh."""
    arm = "arm_joints: [l_j1, l_j2, l_j3, l_j4, l_j5, l_j6, l_j7]"
    folder = _copy(
        tmp_path, "binding.yaml", arm, "arm_joints: [l_j1, l_j2, l_j3, l_j4, l_j5, l_j6]"
    )
    done = _baton("scene", "check", f"{folder}/", "--samples", "0")
    assert done.returncode == 0, done.stderr
    assert (
        "warning: left: joint(s) l_j7 lie between its first arm joint and its tool frame but "
        "are not in arm_joints"
    ) in done.stdout, done.stdout
    done = _baton("scene", "check", f"{SCENE}/", "--samples", "0")
    assert "not in arm_joints" not in done.stdout
