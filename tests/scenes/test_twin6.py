"""The shipped Twin6 scene (``baton/scenes/twin6``): two 6-joint UR-like arms and
parallel-link hinge grippers, written as published models are (the robot in an included
file, unnamed actuators, no tool site, no keyframe, a box table top). It loads through the
general binding, indexes, sits still at home, and each hand reaches the workspaces its
derived database lists, and not the other hand's, with the planner's IK and collision world."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from baton.databases import shipped_database
from baton.scenes.loader import Scene, load_scene, scenes_dir
from baton.schemas.common import Pose
from baton.service.database import read_yaml
from baton.service.geometric.reachability import Reachability
from baton.service.semantic.localize import signed_depth
from tests.derive.shipped import assert_derive_writes_the_shipped_file

ARM = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
SIDES = {"left_hand": "left", "right_hand": "right"}


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("twin6")


@pytest.fixture(scope="module")
def reach(scene: Scene) -> Reachability:
    return Reachability(scene, read_yaml(shipped_database("twin6_cylinder")))


def test_the_mjcf_is_written_as_published_models_are() -> None:
    folder = scenes_dir() / "twin6"
    robot = (folder / "twin6.xml").read_text(encoding="utf-8")
    scene_xml = (folder / "scene.xml").read_text(encoding="utf-8")
    assert '<include file="twin6.xml"/>' in scene_xml
    assert "<site" not in robot + scene_xml and "<keyframe" not in robot + scene_xml
    assert "<position name=" not in robot  # actuators unnamed
    assert "baton/" not in robot + scene_xml


def test_twin6_binds_two_six_joint_hands_and_a_box_table(scene: Scene) -> None:
    m = scene.model
    assert sorted(scene.index.hands) == ["left_hand", "right_hand"]
    for hand_id, side in SIDES.items():
        hand = scene.index.hand(hand_id)
        assert hand.arm_joints == tuple(f"{side}_{j}" for j in ARM)
        # the position actuator driving each joint, found by the loader
        for joint, a in zip(hand.arm_joints, hand.arm_actuators, strict=True):
            assert m.actuator_trnid[a, 0] == m.joint(joint).id
            assert m.actuator(int(a)).name == f"baton/{joint}"
        assert [int(m.actuator_trnid[a, 0]) for a in hand.actuators] == [
            m.joint(f"{side}_finger_a").id,
            m.joint(f"{side}_finger_b").id,
        ]
        assert {m.geom(g).name for g in hand.finger_geoms} == {
            f"{side}_finger_a",
            f"{side}_finger_b",
        }
        assert hand.finger_geoms < hand.geoms
    top = scene.tops["table"]
    assert top.height == pytest.approx(0.70, abs=1e-9)
    np.testing.assert_allclose(top.bounds, [[0.25, -0.80], [0.95, 0.80]], atol=1e-9)


def test_the_tool_frame_is_between_the_gripping_pads(scene: Scene) -> None:
    """Closed on the 70 mm cylinder, the pads are parallel, on both sides of the tool
    frame's x axis, and the fingertips 15 mm beyond it along z (the grasps' convention)."""
    m = scene.model
    d = scene.make_data()
    hand = scene.index.hand("right_hand")
    # the finger angle at which the pads are 70 mm apart (found by bisection on FK)
    a = m.joint("right_finger_a").qposadr[0]
    b = m.joint("right_finger_b").qposadr[0]
    pads = [m.geom("right_finger_a").id, m.geom("right_finger_b").id]

    def pose(theta: float) -> tuple[np.ndarray, np.ndarray]:
        for finger, adr in (("a", a), ("b", b)):
            d.qpos[adr] = theta
            d.qpos[m.joint(f"right_finger_{finger}_pad").qposadr[0]] = -theta
        mujoco.mj_kinematics(m, d)
        R = d.site_xmat[hand.site].reshape(3, 3)
        centres = np.array([R.T @ (d.geom_xpos[g] - d.site_xpos[hand.site]) for g in pads])
        axes = np.array([R.T @ d.geom_xmat[g].reshape(3, 3)[:, 2] for g in pads])
        return centres, axes

    lo, hi = 0.0, 0.9
    half_thickness = float(m.geom_size[pads[0]][0])
    for _ in range(40):
        mid = (lo + hi) / 2
        centres, _ = pose(mid)
        gap = abs(centres[0, 0] - centres[1, 0]) - 2 * half_thickness
        lo, hi = (mid, hi) if gap > 0.070 else (lo, mid)
    centres, axes = pose(lo)
    np.testing.assert_allclose(axes, [[0, 0, 1], [0, 0, 1]], atol=1e-9)  # parallel pads
    assert centres[0, 0] == pytest.approx(-centres[1, 0], abs=1e-9)  # symmetric about the site
    np.testing.assert_allclose(centres[:, 1], 0.0, atol=1e-9)
    tips = centres[:, 2] + float(m.geom_size[pads[0]][2])
    np.testing.assert_allclose(tips, 0.015, atol=1e-3)


def test_the_robot_sits_still_at_home_without_contacts(scene: Scene) -> None:
    m, d = scene.model, scene.make_data()
    home = scene.index.home()
    for _ in range(500):
        mujoco.mj_step(m, d)
    pairs = {frozenset((m.geom(c.geom1).name, m.geom(c.geom2).name)) for c in d.contact[: d.ncon]}
    assert pairs == {frozenset(("cylinder", "table_top"))}  # the cylinder stands, nothing else
    for hand_id in SIDES:
        hand = scene.index.hand(hand_id)
        joints = [home[j] for j in hand.arm_joints]
        assert np.max(np.abs(d.qpos[hand.arm_qpos] - joints)) < 0.01
        np.testing.assert_allclose(d.ctrl[hand.actuators], hand.ctrl_open)


def test_the_database_fits_the_scene(scene: Scene) -> None:
    db = read_yaml(shipped_database("twin6_cylinder"))
    scene.check_database(db)
    reach_of = {e.id: set(e.workspaces) for e in db.end_effectors}
    assert reach_of["left_hand"] == {"left", "middle"}
    assert reach_of["right_hand"] == {"right", "middle"}


@pytest.mark.parametrize(
    ("hand", "grasp", "workspace"),
    [
        ("right_hand", "right_top", "right"),
        ("right_hand", "right_top", "middle"),
        ("left_hand", "left_top", "left"),
        ("left_hand", "left_top", "middle"),
    ],
)
def test_each_hand_reaches_its_workspaces(
    reach: Reachability, hand: str, grasp: str, workspace: str
) -> None:
    """Picks of the upright cylinder (approach, grasp, 10 cm lift; collision-free)."""
    cell = reach.table_grasp_cell(
        hand, grasp, workspace, np.random.default_rng(3), positions=10, rotations=2
    )
    assert cell.positions == 10
    assert cell.reachable >= 9, cell


@pytest.mark.parametrize(
    ("hand", "grasp", "workspace"),
    [("right_hand", "right_top", "left"), ("left_hand", "left_top", "right")],
)
def test_no_hand_reaches_the_other_hands_side(
    reach: Reachability, hand: str, grasp: str, workspace: str
) -> None:
    cell = reach.table_grasp_cell(
        hand, grasp, workspace, np.random.default_rng(3), positions=4, rotations=2
    )
    assert cell.positions == 4 and cell.reachable == 0, cell


@pytest.mark.slow
def test_the_shipped_database_is_what_derive_writes(tmp_path: Path) -> None:
    """``baton db derive --scene twin6 --seed 0`` writes the shipped file, unedited."""
    assert_derive_writes_the_shipped_file("twin6", "twin6_cylinder", tmp_path)


def test_the_demo_experiments_hand_off_between_the_exclusive_sides() -> None:
    """``demo.yaml``: its database is shipped, each start lies where only one hand reaches
    and its target where only the other hand does."""
    demo = yaml.safe_load((scenes_dir() / "twin6" / "demo.yaml").read_text(encoding="utf-8"))
    db = read_yaml(shipped_database(demo["database"]))
    scene_objects = set(load_scene("twin6").binding.objects)

    def hands_at(pose: Pose) -> set[str]:
        x, y, _ = pose.position
        inside = {w.id for w in db.workspaces if w.polygon and signed_depth(w.polygon, x, y) > 0}
        return {e.id for e in db.end_effectors if e.movable and inside & set(e.workspaces)}

    ends = []
    for experiment in demo["experiments"]:
        assert experiment["object"] in scene_objects
        start, target = Pose(**experiment["start"]), Pose(**experiment["target"])
        ends.append((hands_at(start), hands_at(target)))
    assert ends == [({"right_hand"}, {"left_hand"}), ({"left_hand"}, {"right_hand"})]
