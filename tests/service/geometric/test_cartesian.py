"""Cartesian plans for the paper's experiments and random pairs, checked independently
(MuJoCo contacts, joint limits, continuity, the object ends at the target)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baton.demo.experiments import paper_experiments
from baton.scenes.loader import load_scene
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings
from baton.transforms import from_pose
from tests.service.geometric.replay import Replayer, continuity, within_limits


@pytest.fixture(scope="module")
def planner(vito_path):
    return build_planner(vito_path, "vito")


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito")


def _request(start, target, **kw):
    return PlanRequest(
        object="cylinder",
        start=Endpoint(pose=start),
        target=Endpoint(pose=target),
        level="cartesian",
        **kw,
    )


def _assert_sound(scene, reply, target):
    assert reply.ok, reply.error
    cart = reply.plan.cartesian
    assert cart is not None and cart.scene == "vito" and cart.steps
    assert len(cart.object_poses) == len(reply.plan.states)
    assert within_limits(scene, cart) == []
    assert continuity(cart) == []
    findings = Replayer(scene).check(cart)
    assert findings == [], findings[:5]
    final = from_pose(cart.steps[-1].expected_object_pose)
    goal = from_pose(target)
    assert np.linalg.norm(final[:3, 3] - goal[:3, 3]) < 1e-3
    # the cylinder is symmetric about its axis: compare the axes
    assert math.acos(min(1.0, abs(float(final[:3, 2] @ goal[:3, 2])))) < 0.01


@pytest.mark.parametrize("index", [0, 1])
def test_paper_experiments_have_sound_cartesian_plans(planner, scene, index):
    exp = paper_experiments()[index]
    reply = planner.plan(_request(exp.start_pose, exp.target_pose, seed=1))
    _assert_sound(scene, reply, exp.target_pose)
    kinds = [s.kind for s in reply.plan.cartesian.steps]
    assert "close" in kinds and "open" in kinds
    if index == 0:
        handoff = [s for s in reply.plan.cartesian.steps if len(s.end_effectors) == 2]
        assert handoff, "the handoff moves both arms at once"


@pytest.mark.parametrize("split_share", [0.25, 0.0])
def test_the_handoff_arms_move_one_after_the_other_else_together(vito_path, scene, split_share):
    """Giver alone, then receiver alone (two one-arm problems), unless that is switched
    off: then one problem of both arms. Steps as the conversion builds them (unmerged)."""
    settings = GeometricSettings(simultaneous=False, split_share=split_share)
    exp = paper_experiments()[0]
    reply = build_planner(vito_path, "vito", settings).plan(
        _request(exp.start_pose, exp.target_pose, seed=1)
    )
    _assert_sound(scene, reply, exp.target_pose)
    steps = reply.plan.cartesian.steps
    close = next(
        i
        for i, s in enumerate(steps)
        if s.kind == "close" and i > 0 and "left_hand" in s.end_effectors[0]
    )
    moves = [s.end_effectors for s in steps[:close] if s.kind == "move"][-2:]
    if split_share > 0.0:
        assert moves == [["right_hand"], ["left_hand"]]
    else:
        assert moves[-1] == ["right_hand", "left_hand"]


def test_same_seed_same_plan(planner):
    exp = paper_experiments()[0]
    a = planner.plan(_request(exp.start_pose, exp.target_pose, seed=5))
    b = planner.plan(_request(exp.start_pose, exp.target_pose, seed=5))
    assert a.ok and b.ok
    assert a.plan.cartesian.model_dump() == b.plan.cartesian.model_dump()


@pytest.mark.slow
def test_random_pairs(planner, scene):
    from baton.demo.experiments import random_pair
    from baton.demo.resting import RestingPlaces

    places = RestingPlaces(planner.database, scene, "cylinder")
    rng = np.random.default_rng(11)
    ok = 0
    failures = []
    for i in range(20):
        # feasible pairs: both upright or both lying (the database has no grasp sequence
        # that turns an upright cylinder onto its side), in two different workspaces
        pair = random_pair(rng, places, index=i)
        reply = planner.plan(_request(pair.start_pose, pair.target_pose, seed=i))
        if reply.ok:
            _assert_sound(scene, reply, pair.target_pose)
            ok += 1
        else:
            failures.append(reply.error.message)
    assert ok >= 19, failures


def test_the_independent_replay_finds_a_collision(planner, scene):
    """The MuJoCo replay is a real check: a hand driven into the table top is caught."""
    exp = paper_experiments()[0]
    reply = planner.plan(_request(exp.start_pose, exp.target_pose, seed=1))
    cart = reply.plan.cartesian
    robot = planner.cartesian.robot
    site = robot.site_pose("right_hand", robot.home())
    site[:3, 3] = (0.5, -0.3, 0.66)  # 4 cm below the table top
    q = robot.solve_ik("right_hand", site, robot.home(), np.random.default_rng(0))
    assert q is not None
    step = cart.steps[0]
    names = step.trajectory.joint_names
    bad = step.trajectory.model_copy(update={"positions": [list(q) for _ in step.trajectory.times]})
    broken = cart.model_copy(update={"steps": [step.model_copy(update={"trajectory": bad})]})
    assert names == robot.arm_joints("right_hand")
    findings = Replayer(scene).check(broken)
    assert any("table_top" in f.pair for f in findings)


def test_start_joints_are_checked_and_used(planner):
    exp = paper_experiments()[1]
    bad = planner.plan(_request(exp.start_pose, exp.target_pose, start_joints={"elbow": 0.1}))
    assert not bad.ok and bad.error.code == "invalid_request"
    assert "elbow" in bad.error.message and "right_j1" in bad.error.message
    home = planner.cartesian.robot.home()
    moved = dict(home, right_j2=home["right_j2"] + 0.1)
    reply = planner.plan(_request(exp.start_pose, exp.target_pose, start_joints=moved, seed=1))
    assert reply.ok, reply.error
    assert reply.plan.cartesian.initial_joints["right_j2"] == pytest.approx(moved["right_j2"])
    first = reply.plan.cartesian.steps[0].trajectory
    j = first.joint_names.index("right_j2")
    assert first.positions[0][j] == pytest.approx(moved["right_j2"])


@pytest.mark.parametrize("past", [1e-6, 0.004])
def test_a_start_joint_a_hair_past_its_limit_is_taken_at_the_limit(planner, past):
    """A joint held at its limit reads a little past it (MuJoCo's limits are soft). A
    trial's executor reported 2.400000985 for a joint limited to 2.4, and every arc was then
    filtered as a 'collision', the motion planner's start being outside its bounds."""
    exp = paper_experiments()[0]
    home = planner.cartesian.robot.home()
    _, upper = planner.cartesian.robot.limits(["left_j4"])
    reply = planner.plan(
        _request(
            exp.start_pose,
            exp.target_pose,
            start_joints=dict(home, left_j4=float(upper[0]) + past),
        )
    )
    assert reply.ok, reply.error
    assert reply.plan.cartesian.initial_joints["left_j4"] == pytest.approx(float(upper[0]))
    far = planner.plan(
        _request(exp.start_pose, exp.target_pose, start_joints=dict(home, left_j4=3.0))
    )
    assert not far.ok and far.error.code == "invalid_request"
    assert "left_j4 = 3.0000 is outside its limits" in far.error.message


def test_a_target_with_its_centre_of_mass_at_the_table_edge_is_refused(vito_path, tmp_path):
    """A trial's box, its centre of mass 1 mm inside the table's edge, was planned, set down
    and fell to the floor. Here the table ends at x = 0.72 m (a polygon top face), under the
    left workspace's far corner; within the localisation tolerance of that workspace."""
    import shutil

    from baton.scenes.loader import scenes_dir
    from tests.vito_poses import UPRIGHT, UPRIGHT_Z

    folder = shutil.copytree(scenes_dir() / "vito", tmp_path / "vito")
    binding = folder / "binding.yaml"
    text = binding.read_text()
    table = "    geom: table_top\n"
    assert text.count(table) == 1
    edge = (
        "    polygon: [[0.25, -0.65], [0.72, -0.65], [0.72, 0.65], [0.25, 0.65]]\n    height: 0.7\n"
    )
    binding.write_text(text.replace(table, table + edge))
    planner = build_planner(vito_path, folder)
    exp = paper_experiments()[0]

    def to(x: float):
        target = Pose(position=(x, 0.30, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
        return planner.plan(_request(exp.start_pose, target))

    near = to(0.715)
    assert not near.ok and near.error.code == "invalid_request"
    assert "5.0 mm inside the edge of the surface's top face" in near.error.message
    assert "at least 10 mm inside" in near.error.message
    inside = to(0.69)
    assert inside.ok or "centre of mass" not in inside.error.message
    # a start the request gives is checked alike (a start past a turned table's edge was
    # planned from: outside trial); an observed one is where the object is, and is not
    start = Pose(position=(0.715, -0.30, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
    off = planner.plan(_request(start, exp.target_pose))
    assert not off.ok and off.error.code == "invalid_request"
    assert off.error.message.startswith("the start pose rests object 'cylinder' on 'table'")
    assert "5.0 mm inside the edge" in off.error.message and "give where it is" in off.error.message


@pytest.mark.parametrize("off", [-0.025, 0.025])
def test_a_target_a_little_inside_or_above_the_table_is_placed_at_its_resting_height(
    planner, scene, off
):
    """A target within the 3 cm height tolerance of the upright placement is that placement:
    it is planned at the height the cylinder rests at, 2.5 cm from where it was asked. At the
    asked height the executor saw the object rest on the surface before the lower ended, four
    times, and gave up (robot trial: a block 3 cm into a tray)."""
    from tests.vito_poses import UPRIGHT, UPRIGHT_Z

    exp = paper_experiments()[0]
    x, y, _ = exp.target_pose.position
    asked = Pose(position=(x, y, UPRIGHT_Z + off), quaternion_wxyz=UPRIGHT)
    reply = planner.plan(_request(exp.start_pose, asked, seed=1))
    assert reply.ok, reply.error
    cart = reply.plan.cartesian
    assert reply.plan.states[-1].grasp == "table_upright"
    for final in (cart.object_poses[-1], cart.steps[-1].expected_object_pose):
        assert final.position[2] == pytest.approx(UPRIGHT_Z, abs=1e-9)
        assert final.position[:2] == pytest.approx((x, y), abs=1e-9)
    _assert_sound(scene, reply, Pose(position=(x, y, UPRIGHT_Z), quaternion_wxyz=UPRIGHT))
