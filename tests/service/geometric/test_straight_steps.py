"""Straight steps (approach, lift, lower, retreat) stay straight: on a 6-joint arm (the Twin6
scene) two IK solutions of poses 8 cm apart may lie on different branches, and the joint
line between them swings the hand far off the segment; such a step is infeasible, one on
the seed's branch is kept."""

from __future__ import annotations

import numpy as np
import pytest

from baton.scenes.loader import load_scene
from baton.schemas.common import State
from baton.service.geometric.registry import motion_planner
from baton.service.geometric.robot import ObjectPlacement
from baton.service.geometric.scene_robot import SceneRobot
from baton.service.geometric.steps import ConversionSettings, StepBuilder, StepInfeasible, World
from baton.transforms import translated

HAND = "right_hand"
ARC = (
    State(end_effector="right_hand", grasp="right_top", workspace="right"),
    State(end_effector="table", grasp="table_upright", workspace="right"),
)


@pytest.fixture(scope="module")
def robot() -> SceneRobot:
    return SceneRobot(load_scene("twin6"))


def _builder(robot: SceneRobot, obstacles: tuple[tuple[str, np.ndarray], ...] = ()) -> StepBuilder:
    return StepBuilder(
        robot,
        motion_planner("rrt_connect", max_checks=1000),
        seed=0,
        settings=ConversionSettings(),
        deadline=None,
        cancel=None,
        object_id="cylinder",
        obstacles=obstacles,
    )


def _poses_and_branches(robot: SceneRobot) -> tuple[dict[str, float], np.ndarray, np.ndarray]:
    """Joints above a place pose, and two IK solutions of the pose 8 cm lower: one on the
    same branch, one on another (found from random seeds)."""
    joints = robot.arm_joints(HAND)
    rng = np.random.default_rng(0)
    down = np.diag([1.0, -1.0, -1.0, 1.0])
    down[:3, 3] = (0.50, -0.50, 0.95)
    q_above = robot.solve_ik(HAND, down, robot.home(), rng, placement=ObjectPlacement())
    assert q_above is not None
    start = robot.home() | dict(zip(joints, map(float, q_above), strict=True))
    lowered = translated(down, (0.0, 0.0, -0.08))
    near = robot.solve_ik(HAND, lowered, start, rng, attempts=1, placement=ObjectPlacement())
    assert near is not None
    for _ in range(200):
        seed = dict(zip(joints, rng.uniform(-np.pi, np.pi, len(joints)), strict=True))
        far = robot.solve_ik(HAND, lowered, start | seed, rng, attempts=1)
        if far is not None and np.max(np.abs(far - q_above)) > 1.5:
            return start, near, far
    raise AssertionError("no IK solution on another branch found")


def test_a_step_on_the_seeds_branch_is_straight_and_kept(robot: SceneRobot) -> None:
    start, near, _ = _poses_and_branches(robot)
    builder = _builder(robot)
    joints = robot.arm_joints(HAND)
    line = np.array([[start[j] for j in joints], near])
    assert builder.straight_stray(HAND, start, joints, line) < 0.01
    world = World(dict(start), np.eye(4), "table", None)
    builder.straight_step("lower", 0, HAND, world, [near], ObjectPlacement(), arc=ARC)
    assert [s.kind for s in builder.steps] == ["lower"]


def test_a_step_across_ik_branches_is_infeasible(robot: SceneRobot) -> None:
    start, _, far = _poses_and_branches(robot)
    builder = _builder(robot)
    joints = robot.arm_joints(HAND)
    line = np.array([[start[j] for j in joints], far])
    assert builder.straight_stray(HAND, start, joints, line) > 0.05
    world = World(dict(start), np.eye(4), "table", None)
    with pytest.raises(StepInfeasible, match="strays .* from a straight line") as info:
        builder.straight_step("lower", 0, HAND, world, [far], ObjectPlacement(), arc=ARC)
    assert info.value.reason == "ik"
    assert builder.steps == [] and world.q == start  # nothing emitted, the world unchanged


def test_the_check_before_a_motion_says_what_the_step_would(robot: SceneRobot) -> None:
    """``straight_blocked`` (run before a candidate's motion is planned) and the step it
    stands for agree: None for the step that is kept, the step's own reason otherwise."""
    start, near, far = _poses_and_branches(robot)
    builder = _builder(robot)
    joints = robot.arm_joints(HAND)
    q0 = [start[j] for j in joints]
    kept = np.array([q0, near])
    assert builder.straight_blocked("lower", HAND, start, kept, ObjectPlacement()) is None
    blocked = builder.straight_blocked("lower", HAND, start, np.array([q0, far]), ObjectPlacement())
    assert blocked is not None and blocked[1] == "ik" and "strays" in blocked[0]
    assert builder.steps == []  # a check emits nothing


def test_an_ik_chain_says_why_it_has_no_solution(robot: SceneRobot) -> None:
    """Out of reach: ``ik``; reached only with the hand inside an obstacle: ``collision``."""
    builder = _builder(robot)
    far_away = np.eye(4)
    far_away[:3, 3] = (3.0, 0.0, 1.0)
    why: list[str] = []
    assert builder.ik_chain(HAND, [far_away], robot.home(), why) is None
    assert why == ["ik"]
    start, _, _ = _poses_and_branches(robot)
    site = robot.site_pose(HAND, start)
    boxed = _builder(robot, obstacles=(("cylinder", site),))  # an object where the hand must be
    why = []
    assert boxed.ik_chain(HAND, [site], start, why) is None
    assert why == ["collision"]


def test_a_straight_step_whose_wrist_swings_round_is_infeasible() -> None:
    """An expert review's lift on Vito (left arm, from a random pair, seed 7): the hand kept to
    its 8 cm line within 8 mm while the wrist swung half a turn and back, turning the held
    cylinder upside down and 30 mm into the table. Its joint line now fails the straight
    step's orientation bound; the hand's position bound alone passed it."""
    robot = SceneRobot(load_scene("vito"))
    builder = _builder(robot)
    joints = robot.arm_joints("left_hand")
    down = [0.94749, 2.091993, 0.989884, -1.696503, -1.201403, 0.232001, -2.829185]
    up = [1.022777, 1.881786, 1.325222, -1.850217, 0.375556, 0.265325, 1.688914]
    start = robot.home() | dict(zip(joints, down, strict=True))
    line = np.array([down, up])
    stray, turn = builder.straight_strays("left_hand", start, joints, line)
    assert stray < builder.s.straight_deviation  # what let it through
    assert np.degrees(turn) > 90
    blocked = builder.straight_blocked("lift", "left_hand", start, line, ObjectPlacement())
    assert blocked is not None and blocked[1] == "ik"
    assert "turns its hand" in blocked[0] and "at most 10 deg" in blocked[0]


def test_a_straight_step_turning_steadily_is_kept(robot: SceneRobot) -> None:
    """A wrist turning at an even rate between the waypoints (one joint, about a fixed
    axis) is the steady turn itself: no orientation stray."""
    start, near, _ = _poses_and_branches(robot)
    builder = _builder(robot)
    joints = robot.arm_joints(HAND)
    q0 = np.array([start[j] for j in joints])
    turned = q0.copy()
    turned[-1] += 1.0  # the last joint alone: the site turns about one axis
    _, turn = builder.straight_strays(HAND, start, joints, np.array([q0, turned]))
    assert turn < 1e-6


def test_a_collision_failure_names_the_geoms_that_collide(robot: SceneRobot) -> None:
    """An IK whose solutions all collide, a configuration in collision and a straight step
    through an obstacle each say which geoms collided (outside trials were told only
    "(collision)"; a gripper's pads in a table top were found by replaying the plan)."""
    start, near, _ = _poses_and_branches(robot)
    site = robot.site_pose(HAND, start)
    boxed = _builder(robot, obstacles=(("cylinder", site),))  # an object where the hand is
    assert boxed.collided() == ""  # nothing noted yet
    why: list[str] = []
    assert boxed.ik_chain(HAND, [site], start, why) is None
    said = boxed.collided(why)
    assert said.startswith("; last collision: ") and "cylinder" in said, said
    assert "mm into each other" in said or "within the 10 mm margin" in said
    assert boxed.collided(["ik", "ik", "collision"]) == ""  # not mostly collisions
    # a configuration checked in collision, then a straight step into the object
    placement = boxed.placement()
    joints = robot.arm_joints(HAND)
    assert not boxed.config_valid(start, HAND, np.array([start[j] for j in joints]), placement)
    assert "cylinder" in boxed.collided()
    clear = _builder(robot, obstacles=(("cylinder", translated(site, (0.0, 0.0, -0.04))),))
    world = World(dict(start), np.eye(4), "table", None)
    with pytest.raises(StepInfeasible) as info:
        clear.straight_step("lower", 0, HAND, world, [near], clear.placement(), arc=ARC)
    assert info.value.reason == "collision"
    assert info.value.message.startswith("lower of right_hand collides; last collision: ")
    assert "cylinder" in info.value.message
