"""Simultaneous motions (issue 10): the scheduler merges independent steps of different hands.

The sequential plans are the real planner's (mink IK, OMPL, MuJoCo collision checks) for the
paper's two experiments; the scheduled plans are checked independently of the scheduler: by
MuJoCo's own contacts along the merged trajectories (each merged step allowed exactly the
object contacts its sequential steps were allowed), by aligning them with the sequential
steps they run (holders and object poses at step ends, each hand's motions unchanged and in
order), and physically, by executing them in MuJoCo. Constructed plans make a pair of
motions that collide only when run together.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from baton.demo.experiments import paper_experiments
from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.scene import load_simulation
from baton.scenes.loader import load_scene
from baton.scenes.symmetry import pose_error
from baton.schemas.cartesian import CartesianPlan, CartesianStep
from baton.schemas.execution import ExecuteRequest
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.motion import JointPath, first_invalid
from baton.service.geometric.robot import ObjectPlacement
from baton.service.geometric.schedule import DELAYS, merge_chains, schedule_plan
from baton.service.geometric.settings import GeometricSettings
from baton.service.geometric.step_effects import independent, step_effects
from baton.service.geometric.timing import time_parametrize
from baton.transforms import from_pose
from tests.service.geometric.replay import Replayer, continuity, touching_hands, within_limits

RESOLUTION = 0.02


def _request(exp, **kw):
    return PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
        seed=1,
        **kw,
    )


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito")


@pytest.fixture(scope="module")
def sequential_planner(vito_path):
    return build_planner(vito_path, "vito", GeometricSettings(simultaneous=False))


@pytest.fixture(scope="module")
def robot(sequential_planner):
    return sequential_planner.cartesian.robot


@pytest.fixture(scope="module")
def plans(sequential_planner, robot):
    """Per experiment: (the sequential plan, its scheduled version, the scheduler's stats)."""
    out = []
    for exp in paper_experiments():
        reply = sequential_planner.plan(_request(exp))
        assert reply.ok, reply.error
        off = reply.plan.cartesian
        on, stats = schedule_plan(
            off,
            robot,
            holder=reply.plan.states[0].end_effector,
            object_id=exp.object,
            resolution=RESOLUTION,
        )
        out.append((reply.plan, off, on, stats))
    return out


def _end(step: CartesianStep) -> dict[str, float]:
    traj = step.trajectory
    return dict(zip(traj.joint_names, traj.positions[-1], strict=True)) if traj else {}


def covered(off: CartesianPlan, on: CartesianPlan) -> list[list[int]]:
    """For each step of the scheduled plan, the sequential steps it runs (aligned by the
    joint positions every arm has at its end)."""
    out: list[list[int]] = []
    k = 0
    q = dict(off.initial_joints)
    for step in on.steps:
        if off.steps[k] == step:
            out.append([k])
            q |= _end(step)
            k += 1
            continue
        target = q | _end(step)
        members: list[int] = []
        q_off = dict(q)
        while True:
            q_off |= _end(off.steps[k])
            members.append(k)
            k += 1
            if len(members) >= 2 and all(abs(q_off[j] - target[j]) < 1e-9 for j in target):
                break
        out.append(members)
        q = target
    assert k == len(off.steps), "the scheduled plan does not run every sequential step"
    return out


@pytest.mark.parametrize("index", [0, 1])
def test_scheduling_merges_steps_of_different_hands_and_shortens_the_plan(plans, index):
    _, off, on, stats = plans[index]
    groups = [g for g in covered(off, on) if len(g) > 1]
    assert groups and stats.groups == len(groups)
    assert on.duration < off.duration - 0.5, (off.duration, on.duration)
    assert stats.duration_before_s == pytest.approx(off.duration)
    assert stats.duration_after_s == pytest.approx(on.duration)
    for group in groups:
        hands = {h for m in group for h in off.steps[m].end_effectors}
        assert len(hands) >= 2  # steps of one hand alone are never merged


@pytest.mark.parametrize("index", [0, 1])
def test_a_merged_plan_is_collision_free_at_every_sampled_instant(plans, scene, index):
    _, off, on, _ = plans[index]
    allowed = {
        i: set().union(*(touching_hands(off.steps[m]) for m in group))
        for i, group in enumerate(covered(off, on))
    }
    assert Replayer(scene).check(on, samples_per_second=200.0, touching=allowed) == []
    assert within_limits(scene, on) == [] and continuity(on) == []


@pytest.mark.parametrize("index", [0, 1])
def test_no_merged_step_changes_who_holds_the_object_when(plans, index):
    plan, off, on, _ = plans[index]
    holder = plan.states[0].end_effector
    before = [holder] + [s.holder for s in off.steps]
    for i, group in enumerate(covered(off, on)):
        last = off.steps[group[-1]]
        assert on.steps[i].holder == last.holder
        assert on.steps[i].expected_object_pose == last.expected_object_pose
        if len(group) > 1:
            for m in group:
                assert off.steps[m].hand == []  # no close or open inside a merged step
                assert off.steps[m].holder == before[group[0]]  # the holder stays
    assert [s.holder for s in on.steps][-1] == off.steps[-1].holder
    assert on.object_poses == off.object_poses


@pytest.mark.parametrize("index", [0, 1])
def test_steps_sharing_a_hand_run_one_after_another_unchanged(plans, robot, index):
    """In a merged step, each hand's joints follow that hand's sequential steps one after
    the other from the start, each as planned, then hold: no two steps of a hand overlap."""
    _, off, on, _ = plans[index]
    for i, group in enumerate(covered(off, on)):
        if len(group) == 1:
            continue
        merged = on.steps[i].trajectory
        times = np.asarray(merged.times)
        columns = dict(zip(merged.joint_names, np.asarray(merged.positions).T, strict=True))
        for hand in {h for m in group for h in off.steps[m].end_effectors}:
            mine = [m for m in group if hand in off.steps[m].end_effectors]
            t0 = 0.0
            for m in mine:
                traj = off.steps[m].trajectory
                ts = np.asarray(traj.times) - traj.times[0]
                for j, name in enumerate(traj.joint_names):
                    got = np.interp(t0 + ts, times, columns[name])
                    expected = np.asarray(traj.positions)[:, j]
                    assert np.allclose(got, expected, atol=1e-9), (i, hand, m, name)
                t0 += ts[-1]
        assert merged.times[-1] == pytest.approx(
            max(
                sum(
                    off.steps[m].trajectory.duration
                    for m in group
                    if h in off.steps[m].end_effectors
                )
                for h in on.steps[i].end_effectors
            )
        )


def test_a_hand_about_to_touch_the_object_waits_for_another_hand_releasing_it(plans, robot):
    """Experiment 2: the right hand retreats from the cylinder it placed, then parks; the left
    hand moves to its pre-grasp. The park may overlap that move, the retreat may not."""
    plan, off, _, _ = plans[1]
    effects = step_effects(
        robot,
        off.steps,
        initial_joints=off.initial_joints,
        T_world_object=from_pose(off.object_poses[0]),
        holder=plan.states[0].end_effector,
        object_id="cylinder",
    )
    kinds = [(s.kind, tuple(s.end_effectors)) for s in off.steps]
    retreat = kinds.index(("retreat", ("right_hand",)))
    park, pregrasp = retreat + 1, retreat + 2
    assert kinds[park] == ("move", ("right_hand",))
    assert kinds[pregrasp] == ("move", ("left_hand",))
    assert kinds[pregrasp + 1] == ("approach", ("left_hand",))
    assert effects[retreat].involves and effects[pregrasp].involves
    assert not effects[park].involves
    assert not independent(effects[retreat], effects[pregrasp])
    assert independent(effects[park], effects[pregrasp])
    close = kinds.index(("close", ("right_hand",)))
    assert effects[close].holder_changes and not effects[close].mergeable


# ---------------------------------------------------------------- constructed plans
def _out_and_back(robot, hand: str, target_xyz) -> CartesianStep:
    """A move of ``hand`` from home to a pose at ``target_xyz`` and back (IK by mink)."""
    home = robot.home()
    T = robot.site_pose(hand, home).copy()
    T[:3, 3] = target_xyz
    q = robot.solve_ik(hand, T, home, np.random.default_rng(0), placement=ObjectPlacement())
    assert q is not None
    joints = robot.arm_joints(hand)
    q_home = np.array([home[j] for j in joints])
    timed = time_parametrize(JointPath(np.stack([q_home, q, q_home])), 1.0, 2.0, 0.02)
    return CartesianStep(
        kind="move",
        action_index=0,
        end_effectors=[hand],
        trajectory=timed.to_joint_trajectory(joints),
        holder="table",
        expected_object_pose=paper_experiments()[0].start_pose,
    )


def _plan(robot, steps) -> CartesianPlan:
    return CartesianPlan(
        scene="vito",
        seed=0,
        object_poses=[paper_experiments()[0].start_pose],
        initial_joints=robot.home(),
        steps=steps,
    )


def _sequentially_valid(robot, step: CartesianStep) -> bool:
    placement = ObjectPlacement(
        object_id="cylinder",
        T_world_object=from_pose(step.expected_object_pose),
        on_surface=True,
    )
    traj = step.trajectory
    check = robot.validity(robot.home(), traj.joint_names, placement)
    return first_invalid(np.asarray(traj.positions), check, RESOLUTION) is None


def _schedule(robot, plan):
    return schedule_plan(plan, robot, holder="table", object_id="cylinder", resolution=RESOLUTION)


def _merged_naively(plan: CartesianPlan, offsets) -> CartesianPlan:
    """Both steps of ``plan`` in one step, the second starting ``offsets[1]`` s later,
    however they collide (what the scheduler must not emit unchecked)."""
    first = plan.steps[0]
    together = merge_chains(plan.steps, [[0], [1]], plan.initial_joints, offsets)
    trajectory = first.trajectory.model_copy(
        update={
            "joint_names": together.joint_names,
            "times": together.times.tolist(),
            "positions": together.positions.tolist(),
        }
    )
    step = first.model_copy(
        update={"end_effectors": ["right_hand", "left_hand"], "trajectory": trajectory}
    )
    return plan.model_copy(update={"steps": [step]})


def _hover(robot, hand: str, target_xyz, dwell_s: float) -> CartesianStep:
    """``hand`` from home to a pose at ``target_xyz`` (1.5 s), held there ``dwell_s``, back."""
    step = _out_and_back(robot, hand, target_xyz)
    traj = step.trajectory
    home, there = traj.positions[0], traj.positions[len(traj.positions) // 2]
    times = [0.0, 1.5, 1.5 + dwell_s, 3.0 + dwell_s]
    hovering = traj.model_copy(update={"times": times, "positions": [home, there, there, home]})
    return step.model_copy(update={"trajectory": hovering})


def test_a_pair_that_collides_whenever_it_overlaps_stays_sequential(robot, scene):
    """The right hand holds still between the arms for 8 s; the left hand's trip there and
    back, started at once or after any of the delays, meets it."""
    right = _hover(robot, "right_hand", (0.45, 0.0, 1.0), dwell_s=8.0)
    left = _out_and_back(robot, "left_hand", (0.45, 0.0, 1.0))
    assert _sequentially_valid(robot, right) and _sequentially_valid(robot, left)
    plan = _plan(robot, [right, left])
    assert Replayer(scene).check(plan) == []  # one after the other: sound
    for share in DELAYS:
        delay = share * right.trajectory.duration
        assert Replayer(scene).check(_merged_naively(plan, [0.0, delay])) != [], share
    scheduled, stats = _schedule(robot, plan)
    assert scheduled.steps == plan.steps
    assert stats.groups == 0 and stats.rejected == 1


def test_a_pair_that_collides_when_started_together_starts_later(robot, scene):
    right = _out_and_back(robot, "right_hand", (0.45, 0.0, 1.0))
    left = _out_and_back(robot, "left_hand", (0.45, 0.0, 1.0))
    plan = _plan(robot, [right, left])
    assert Replayer(scene).check(_merged_naively(plan, [0.0, 0.0])) != []  # the hands meet
    at_once, stats = schedule_plan(
        plan, robot, holder="table", object_id="cylinder", resolution=RESOLUTION, delays=[0.0]
    )
    assert at_once.steps == plan.steps and stats.rejected == 1
    scheduled, stats = _schedule(robot, plan)
    assert stats.groups == 1 and stats.rejected == 0
    (step,) = scheduled.steps
    assert Replayer(scene).check(scheduled, touching={0: set()}) == []
    traj = step.trajectory
    left_columns = [traj.joint_names.index(j) for j in robot.arm_joints("left_hand")]
    home = np.array([robot.home()[j] for j in robot.arm_joints("left_hand")])
    rows = np.asarray(traj.positions)[:, left_columns]
    moving = np.flatnonzero(np.any(np.abs(rows - home) > 1e-9, axis=1))
    starts = traj.times[int(moving[0]) - 1]
    assert starts >= 0.25 * right.trajectory.duration - 0.03  # the left hand waits, then goes
    duration = right.trajectory.duration + left.trajectory.duration
    assert traj.duration < duration - 0.5


def test_a_pair_clear_of_each_other_is_merged_and_stays_collision_free(robot, scene):
    right = _out_and_back(robot, "right_hand", (0.45, -0.15, 1.0))
    left = _out_and_back(robot, "left_hand", (0.45, 0.15, 1.0))
    plan = _plan(robot, [right, left])
    scheduled, stats = _schedule(robot, plan)
    assert stats.groups == 1 and len(scheduled.steps) == 1
    (step,) = scheduled.steps
    assert set(step.end_effectors) == {"right_hand", "left_hand"}
    assert step.trajectory.duration == pytest.approx(
        max(right.trajectory.duration, left.trajectory.duration)
    )
    assert Replayer(scene).check(scheduled, touching={0: set()}) == []
    assert continuity(scheduled) == []


def test_steps_sharing_a_hand_are_never_merged(robot):
    right = _out_and_back(robot, "right_hand", (0.45, -0.15, 1.0))
    again = _out_and_back(robot, "right_hand", (0.45, -0.25, 1.0))
    scheduled, stats = _schedule(robot, _plan(robot, [right, again]))
    assert len(scheduled.steps) == 2 and stats.groups == 0
    left = _out_and_back(robot, "left_hand", (0.45, 0.15, 1.0))
    both = merge_chains([right, left], [[0], [1]], robot.home())
    two_hands = right.model_copy(
        update={
            "end_effectors": ["right_hand", "left_hand"],
            "trajectory": right.trajectory.model_copy(
                update={
                    "joint_names": both.joint_names,
                    "times": both.times.tolist(),
                    "positions": both.positions.tolist(),
                }
            ),
        }
    )
    scheduled, stats = _schedule(robot, _plan(robot, [two_hands, left]))
    assert len(scheduled.steps) == 2 and stats.groups == 0  # left_hand is in both


def test_a_move_before_an_approach_does_not_overlap_a_retreat(robot):
    """Both involve the object (one is about to touch it, the other has just released it):
    they stay sequential even though their motions are clear of each other."""
    retreat = _out_and_back(robot, "right_hand", (0.45, -0.15, 1.0)).model_copy(
        update={"kind": "retreat"}
    )
    move = _out_and_back(robot, "left_hand", (0.45, 0.15, 1.0))
    approach = move.model_copy(update={"kind": "approach"})
    approach = approach.model_copy(
        update={
            "trajectory": approach.trajectory.model_copy(
                update={
                    "times": [0.0, 0.5],
                    "positions": [approach.trajectory.positions[-1]] * 2,
                }
            )
        }
    )
    scheduled, stats = _schedule(robot, _plan(robot, [retreat, move, approach]))
    assert len(scheduled.steps) == 3 and stats.groups == 0
    park = retreat.model_copy(update={"kind": "move"})
    scheduled, stats = _schedule(robot, _plan(robot, [park, move, approach]))
    assert stats.groups == 1 and set(scheduled.steps[0].end_effectors) == {
        "right_hand",
        "left_hand",
    }


# ---------------------------------------------------------------- settings and physics
def test_a_settings_file_switches_it_off_and_a_bad_value_is_refused(vito_path, vito_db, tmp_path):
    from baton.service.geometric.stage import build_cartesian_stage
    from baton.service.node.settings import NodeSettings
    from baton.settings import SettingsError, load_one

    file = tmp_path / "serve.yaml"
    file.write_text(f"db: {vito_path}\ngeometric:\n  simultaneous: false\n")
    settings = load_one(NodeSettings, settings_file=file, environ={}).geometric
    assert settings.simultaneous is False
    assert build_cartesian_stage(vito_db, "vito", settings).settings.simultaneous is False
    assert GeometricSettings().conversion().simultaneous is True
    file.write_text(f"db: {vito_path}\ngeometric:\n  simultaneous: sometimes\n")
    with pytest.raises(SettingsError, match="simultaneous"):
        load_one(NodeSettings, settings_file=file, environ={})


def test_the_setting_switches_it_off_and_on(vito_path, plans):
    on_planner = build_planner(vito_path, "vito")
    assert on_planner.cartesian.settings.simultaneous
    _, off, _, _ = plans[0]
    reply = on_planner.plan(_request(paper_experiments()[0]))
    assert reply.ok, reply.error
    assert len(reply.plan.cartesian.steps) < len(off.steps)
    assert reply.plan.cartesian.duration < off.duration


@pytest.mark.parametrize("index", [0, 1])
def test_scheduled_vito_experiments_succeed_in_mujoco_and_finish_sooner(
    vito_path, sequential_planner, index
):
    exp = paper_experiments()[index]
    simulated = {}
    for name, planner in (
        ("sequential", sequential_planner),
        ("simultaneous", build_planner(vito_path, "vito")),
    ):
        reply = planner.plan(_request(exp))
        assert reply.ok, reply.error
        sim = load_simulation("vito")
        events: list = []
        executor = Executor(
            sim,
            ExecutorConfig(scene="vito", max_replans=0),
            events=events.append,
        )
        try:
            assert executor.reset({exp.object: exp.start_pose}).ok
            ack = executor.submit(
                ExecuteRequest(object=exp.object, plan=reply.plan, target_pose=exp.target_pose)
            )
            assert ack.ok, ack.message
            assert executor.wait_idle(300.0)
        finally:
            executor.close()
        last = events[-1]
        assert last.kind == "plan_done", [(e.kind, e.message) for e in events if e.reason]
        err = pose_error(sim.object_pose(exp.object), exp.target_pose, sim.symmetry(exp.object))
        assert err.position_m < 0.01 and err.orientation_rad < math.radians(5), err
        accepted = next(e for e in events if e.kind == "plan_accepted")
        simulated[name] = last.sim_time - accepted.sim_time
    assert simulated["simultaneous"] < simulated["sequential"] - 1.0, simulated


# ---------------------------------------------------------------- any number of hands
class LineRobot:
    """Three one-joint arms sliding along x (hand ``hk`` at x = its joint); two hands closer
    than 0.1 m collide. Only the grouping rules are under test here: the real robot's
    checks are the Vito tests above."""

    scene_name = "line"
    HANDS = ("h0", "h1", "h2")

    def hands(self):
        return list(self.HANDS)

    def arm_joints(self, hand):
        return [f"{hand}_x"]

    def home(self):
        return {f"{h}_x": float(k) for k, h in enumerate(self.HANDS)}

    def site_pose(self, hand, q):
        T = np.eye(4)
        T[0, 3] = q[f"{hand}_x"]
        return T

    def sweep_radii(self, joints, placement):
        return np.ones(len(joints))  # slide joints: every point moves as far as the joint

    def validity(self, q_fixed, moving, placement):
        def check(values):
            q = dict(q_fixed) | dict(zip(moving, values, strict=True))
            xs = sorted(q[f"{h}_x"] for h in self.HANDS)
            return all(b - a >= 0.1 for a, b in zip(xs, xs[1:], strict=False))

        return check


def _slide(hand: str, xs, *, kind="move", holder="table", object_x=5.0) -> CartesianStep:
    from baton.schemas.cartesian import JointTrajectory
    from baton.schemas.common import Pose

    return CartesianStep(
        kind=kind,
        action_index=0,
        end_effectors=[hand],
        trajectory=JointTrajectory(
            joint_names=[f"{hand}_x"],
            times=[float(k) for k in range(len(xs))],
            positions=[[float(x)] for x in xs],
        ),
        holder=holder,
        expected_object_pose=Pose(position=(object_x, 0.0, 0.0), quaternion_wxyz=(1, 0, 0, 0)),
    )


def _line_plan(steps, holder_object_x=2.0) -> CartesianPlan:
    from baton.schemas.common import Pose

    return CartesianPlan(
        scene="line",
        seed=0,
        object_poses=[Pose(position=(holder_object_x, 0, 0), quaternion_wxyz=(1, 0, 0, 0))],
        initial_joints=LineRobot().home(),
        steps=steps,
    )


def _line_schedule(plan, holder, delays=DELAYS):
    return schedule_plan(
        plan,
        LineRobot(),
        holder=holder,
        object_id="box",
        resolution=0.01,
        dt=0.5,
        delays=delays,
    )


def test_three_hands_run_at_once_when_independent():
    steps = [
        _slide("h0", [0.0, -0.5, 0.0], object_x=2.0, holder="h2"),
        _slide("h1", [1.0, 1.4, 1.0], object_x=2.0, holder="h2"),
        _slide("h2", [2.0, 2.5], kind="carry", holder="h2", object_x=2.5),
    ]
    plan = _line_plan(steps)
    scheduled, stats = _line_schedule(plan, holder="h2")
    assert stats.groups == 1 and len(scheduled.steps) == 1
    (step,) = scheduled.steps
    assert step.kind == "carry" and step.holder == "h2"  # the step that handles the object
    assert sorted(step.end_effectors) == ["h0", "h1", "h2"]
    assert step.trajectory.duration == 2.0


def test_three_hands_a_colliding_pair_stays_apart_the_third_joins_the_free_one():
    steps = [
        _slide("h0", [0.0, 0.85, 0.0], object_x=2.0, holder="h2"),  # towards h1's home
        _slide("h1", [1.0, 0.15, 1.0], object_x=2.0, holder="h2"),  # towards h0's home
        _slide("h2", [2.0, 2.5], kind="carry", holder="h2", object_x=2.5),
    ]
    plan = _line_plan(steps)
    scheduled, stats = _line_schedule(plan, holder="h2", delays=[0.0])
    assert [s.end_effectors for s in scheduled.steps] == [["h0"], ["h1", "h2"]]
    assert stats.rejected == 1


def test_three_hands_one_about_to_touch_the_object_moves_with_the_carry():
    steps = [
        _slide("h2", [2.0, 2.5], kind="carry", holder="h2", object_x=2.5),
        _slide("h1", [1.0, 1.3], object_x=2.5, holder="h2"),  # to its pre-grasp ...
        _slide("h1", [1.3, 1.3], kind="approach", object_x=2.5, holder="h2"),  # ... then on
        _slide("h0", [0.0, -0.5], object_x=2.5, holder="h2"),
    ]
    scheduled, _ = _line_schedule(_line_plan(steps), holder="h2")
    # h1's move to where the carry brings the object runs with the carry (it does not touch
    # the object meanwhile); its approach, which does, waits for the carry to end; h0,
    # which never touches the object, joins h1's approach
    assert [s.end_effectors for s in scheduled.steps] == [["h2", "h1"], ["h1", "h0"]]
    assert scheduled.steps[0].kind == "carry"  # the step that changes the object
    assert scheduled.steps[1].kind == "approach"


def test_an_approach_waits_for_the_carry_that_brings_the_object():
    steps = [
        _slide("h2", [2.0, 2.5], kind="carry", holder="h2", object_x=2.5),
        _slide("h1", [1.0, 1.3], kind="approach", object_x=2.5, holder="h2"),
    ]
    scheduled, stats = _line_schedule(_line_plan(steps), holder="h2")
    assert [s.end_effectors for s in scheduled.steps] == [["h2"], ["h1"]]
    assert stats.groups == 0


@pytest.mark.parametrize(
    ("kw", "match"),
    [({"resolution": 0.0}, "resolution and dt"), ({"delays": [0.5, 1.0]}, r"\[0, 1\)")],
)
def test_bad_scheduler_arguments_are_refused(kw, match):
    plan = _line_plan([_slide("h0", [0.0, -0.5], holder="h2")])
    args = {"holder": "h2", "object_id": "box", "resolution": 0.01} | kw
    with pytest.raises(ValueError, match=match):
        schedule_plan(plan, LineRobot(), **args)


def test_a_lift_ends_its_chain_so_the_grasp_is_still_checked_after_it():
    steps = [
        _slide("h2", [2.0, 2.2], kind="lift", holder="h2", object_x=2.2),
        _slide("h2", [2.2, 2.6], kind="carry", holder="h2", object_x=2.6),
        _slide("h0", [0.0, -0.5, 0.0], object_x=2.6, holder="h2"),
    ]
    scheduled, _ = _line_schedule(_line_plan(steps), holder="h2")
    assert [(s.kind, s.end_effectors) for s in scheduled.steps] == [
        ("lift", ["h2"]),
        ("carry", ["h2", "h0"]),
    ]


def test_a_lower_merged_after_its_carry_says_when_it_starts():
    """The giver's long move away beside the receiver's carry and lower: one ``lower`` step
    whose own motion starts once the carry is done (``kind_start_s``), where the executor
    measures the object in the hand; a step that was not merged starts at once."""
    steps = [
        _slide("h0", [0.0, -0.5, -1.0, -0.5, 0.0], object_x=2.0, holder="h2"),  # 4 s
        _slide("h2", [2.0, 2.5, 2.8], kind="carry", holder="h2", object_x=2.8),  # 2 s
        _slide("h2", [2.8, 2.9], kind="lower", holder="h2", object_x=2.9),  # 1 s
    ]
    scheduled, stats = _line_schedule(_line_plan(steps), holder="h2")
    assert stats.groups == 1
    (step,) = scheduled.steps
    assert step.kind == "lower" and sorted(step.end_effectors) == ["h0", "h2"]
    assert step.kind_start_s == 2.0
    assert all(s.kind_start_s == 0.0 for s in steps)
