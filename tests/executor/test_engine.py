"""The executor engine on the gantry world: real MuJoCo physics, hand-made plans."""

from __future__ import annotations

import logging
import math
import time

import numpy as np
import pytest

from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.cartesian import JointTrajectory
from baton.schemas.common import Pose
from baton.schemas.execution import ExecuteRequest, FailureInjection
from baton.schemas.wire import PlanReply
from tests.executor import gantry

RUN_TIMEOUT = 60.0


def _target(plan):
    return plan.cartesian.object_poses[-1]


CLOSE_PUSH = FailureInjection(
    step_kind="close", at_fraction=0.0, force=(4.0, 0.0, 0.0), point=(0, 0, -0.1), duration_s=0.1
)
"""A push as the gripper closes that makes it miss the cylinder: the step fails."""


def _run(ex, plan, **kw):
    ack = ex.submit(ExecuteRequest(object="cylinder", plan=plan, target_pose=_target(plan), **kw))
    assert ack.ok, ack.message
    assert ex.wait_idle(RUN_TIMEOUT)
    return ack


def test_pick_and_place_reaches_the_target(sim, recorder, make_executor):
    ex = make_executor()
    plan = gantry.pick_place_plan()
    _run(ex, plan)
    n = len(plan.cartesian.steps)
    assert recorder.kinds() == ["plan_accepted"] + ["step_started", "step_done"] * n + ["plan_done"]
    err = pose_error(sim.object_pose("cylinder"), _target(plan), Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert sim.touching("cylinder") == {"table"}
    done = recorder.of("plan_done")[0]
    assert done.object_pose is not None
    assert done.sim_time > 5.0  # the trajectories' duration, simulated


def test_handoff_leaves_only_the_receiver_touching(sim, recorder, make_executor):
    plan = gantry.handoff_plan()
    steps = plan.cartesian.steps
    retreat = next(
        k for k, s in enumerate(steps) if s.kind == "retreat" and s.holder == "left_hand"
    )
    seen = {}

    def after_step(event, sim_):
        if event.step_index == retreat:
            seen["geoms"] = sim_.contacts_of("cylinder")
            seen["z"] = sim_.object_pose("cylinder").position[2]

    recorder.hooks["step_done"] = after_step
    _run(make_executor(), plan)
    assert recorder.kinds()[-1] == "plan_done"
    left = sim.index.hands["left_hand"]
    right = sim.index.hands["right_hand"]
    assert seen["geoms"], "nothing holds the object after the handoff"
    assert seen["geoms"] <= left.finger_geoms, sim.geom_names(seen["geoms"])
    assert not seen["geoms"] & right.geoms
    assert seen["z"] > gantry.TABLE_Z + 0.2  # in the air, held by the left hand alone
    err = pose_error(sim.object_pose("cylinder"), _target(plan), Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)


def test_a_mismatched_object_pose_is_rejected_and_nothing_moves(
    sim, recorder, make_executor, caplog
):
    ex = make_executor()
    plan = gantry.pick_place_plan(start=gantry.START + np.array([0.0, 0.08, 0.0]))
    qpos, t = sim.data.qpos.copy(), sim.time
    with caplog.at_level(logging.INFO, logger="baton.executor.engine"):
        ack = ex.submit(ExecuteRequest(object="cylinder", plan=plan))
    # a failure is logged as one (an operator's grep for WARNING found none: outside trial)
    assert [r.levelno for r in caplog.records if "event plan_rejected" in r.getMessage()] == [
        logging.WARNING
    ]
    assert not ack.ok and ack.reason == "mismatch"
    assert "cylinder" in ack.message and "8.0 cm" in ack.message
    assert recorder.kinds() == ["plan_rejected"]
    assert recorder.events[0].reason == "mismatch"
    assert sim.time == t and np.array_equal(sim.data.qpos, qpos)


def test_mismatched_initial_joints_are_rejected(sim, recorder, make_executor):
    import mujoco

    ex = make_executor()
    adr = sim.index.qpos_address("right_z")
    sim.data.qpos[adr] += 0.2  # the robot is not where the plan starts
    mujoco.mj_forward(sim.model, sim.data)
    sim.hold_current()
    sim.run(0.1)
    ack = ex.submit(ExecuteRequest(object="cylinder", plan=gantry.pick_place_plan()))
    assert not ack.ok and ack.reason == "mismatch" and "right_z" in ack.message


def _with_step(plan, k, **update):
    cart = plan.cartesian
    steps = list(cart.steps)
    steps[k] = steps[k].model_copy(update=update)
    return plan.model_copy(update={"cartesian": cart.model_copy(update={"steps": steps})})


@pytest.mark.parametrize(
    "breaking, expected",
    [
        ("unknown_joint", "not arm joints"),
        ("jump", "jump"),
        ("unknown_hand", "not a hand"),
        ("no_cartesian", "no cartesian part"),
        ("other_scene", "scene 'vito'"),
        ("unknown_object", "object 'cube'"),
    ],
)
def test_malformed_plans_are_rejected(sim, recorder, make_executor, breaking, expected):
    ex = make_executor()
    plan = gantry.pick_place_plan()
    obj = "cylinder"
    traj = plan.cartesian.steps[1].trajectory
    if breaking == "unknown_joint":
        plan = _with_step(
            plan,
            1,
            trajectory=traj.model_copy(update={"joint_names": ["right_x", "elbow", "right_z"]}),
        )
    elif breaking == "jump":
        rows = [[p[0], p[1] + 0.3, p[2]] for p in traj.positions]
        plan = _with_step(
            plan,
            1,
            trajectory=JointTrajectory(
                joint_names=traj.joint_names, times=traj.times, positions=rows
            ),
        )
    elif breaking == "unknown_hand":
        step = plan.cartesian.steps[2]
        plan = _with_step(plan, 2, hand=[step.hand[0].model_copy(update={"end_effector": "tail"})])
    elif breaking == "no_cartesian":
        plan = plan.model_copy(update={"cartesian": None})
    elif breaking == "other_scene":
        plan = plan.model_copy(
            update={"cartesian": plan.cartesian.model_copy(update={"scene": "vito"})}
        )
    elif breaking == "unknown_object":
        obj = "cube"
    qpos = sim.data.qpos.copy()
    ack = ex.submit(ExecuteRequest(object=obj, plan=plan))
    assert not ack.ok and ack.reason == "invalid"
    assert expected in ack.message, ack.message
    assert recorder.kinds() == ["plan_rejected"]
    assert np.array_equal(sim.data.qpos, qpos)
    # and the executor still works afterwards
    _run(ex, gantry.pick_place_plan())
    assert recorder.kinds()[-1] == "plan_done"


def test_a_second_plan_is_refused_while_one_runs(make_executor):
    ex = make_executor(speed=2.0)  # paced, so the first one is surely still running
    first = ex.submit(ExecuteRequest(object="cylinder", plan=gantry.pick_place_plan()))
    assert first.ok
    second = ex.submit(ExecuteRequest(object="cylinder", plan=gantry.pick_place_plan()))
    assert not second.ok and second.reason == "busy" and first.plan_id in second.message
    ex.stop()
    assert ex.wait_idle(10)


def test_stop_halts_the_arms(sim, recorder, make_executor):
    ex = make_executor(speed=1.0)
    ex.submit(ExecuteRequest(object="cylinder", plan=gantry.pick_place_plan()))
    time.sleep(0.5)
    ack = ex.stop()
    assert ack.ok
    assert ex.wait_idle(5)
    assert recorder.kinds()[-1] == "stopped"
    assert recorder.events[-1].reason == "stopped"
    stopped = recorder.events[-1]  # the step it stopped in, as the message says
    assert stopped.step_index is not None and stopped.step_kind is not None
    assert f"step {stopped.step_index + 1} ({stopped.step_kind})" in stopped.message
    assert sim.time < 2.0  # stopped within the first steps, not run to the end
    held = sim.data.qpos[sim.index.arm_qpos].copy()
    sim.run(1.0)
    assert np.allclose(sim.data.qpos[sim.index.arm_qpos], held, atol=2e-3)


def test_a_push_is_detected_and_the_plan_replanned_from_the_observed_pose(
    sim, recorder, make_executor
):
    ex = make_executor()
    plan = gantry.pick_place_plan()
    ex.inject(CLOSE_PUSH)
    _run(ex, plan)
    kinds = recorder.kinds()
    failed = recorder.of("step_failed")
    assert len(failed) == 1 and failed[0].step_kind == "close"
    assert failed[0].reason in ("dropped", "slipped")
    requested = recorder.of("replan_requested")[0]
    assert requested.attempt == 1
    pushed = requested.object_pose.position
    assert abs(pushed[0] - gantry.START[0]) > 0.02  # replanned from where it really is
    assert kinds.index("replanned") > kinds.index("replan_requested") > kinds.index("step_failed")
    assert kinds[-1] == "plan_done" and recorder.events[-1].attempt == 1
    err = pose_error(sim.object_pose("cylinder"), _target(plan), Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)


def test_the_executor_gives_up_after_max_replans(sim, recorder, make_executor):
    ex = make_executor(max_replans=0)
    ex.inject(CLOSE_PUSH)
    _run(ex, gantry.pick_place_plan())
    last = recorder.events[-1]
    assert last.kind == "plan_failed" and last.reason == "gave_up"
    assert "close" in last.message or "slipped" in last.message or "dropped" in last.message
    assert "replan_requested" not in recorder.kinds()


def test_a_failed_replan_ends_the_plan_with_the_planners_reason(sim, recorder, make_executor):
    from baton.schemas.wire import ErrorInfo

    def refuse(request):
        return PlanReply(ok=False, error=ErrorInfo(code="no_plan", message="nothing connects"))

    ex = make_executor(replanner=refuse)
    ex.inject(CLOSE_PUSH)
    _run(ex, gantry.pick_place_plan())
    last = recorder.events[-1]
    assert last.kind == "plan_failed" and last.reason == "planner"
    assert "no_plan" in last.message


def test_a_stop_while_waiting_for_the_replan_stops_at_once(sim, recorder, make_executor):
    """A stop acknowledged during the wait for the planner was carried out only once the
    planner answered, up to the replan timeout, and the robot ran the new plan's first step
    before stopping (outside trial: the planner down, then back)."""
    import threading

    asked, release = threading.Event(), threading.Event()
    replanned: list[object] = []

    def slow(request):
        asked.set()
        release.wait(10)  # a planner that answers only when let
        reply = PlanReply(ok=True, plan=gantry.pick_place_plan())
        replanned.append(reply)
        return reply

    ex = make_executor(replanner=slow)
    ex.inject(CLOSE_PUSH)
    plan = gantry.pick_place_plan()
    ack = ex.submit(ExecuteRequest(object="cylinder", plan=plan, target_pose=_target(plan)))
    assert ack.ok, ack.message
    assert asked.wait(20)
    steps_before = len(recorder.of("step_started"))
    assert ex.stop().ok
    assert ex.wait_idle(2)  # not the 10 s the planner takes
    last = recorder.events[-1]
    assert last.kind == "stopped" and last.reason == "stopped"
    assert "waiting for the replan" in last.message
    release.set()
    time.sleep(0.2)
    assert len(recorder.of("step_started")) == steps_before  # the late plan never ran
    assert "replanned" not in recorder.kinds()


def test_a_physics_blow_up_is_a_typed_failure_not_a_crash(sim, recorder, make_executor):
    def corrupt(event, sim_):
        if event.step_index == 1:
            sim_.data.qvel[:] = np.nan

    recorder.hooks["step_started"] = corrupt
    ex = make_executor(max_replans=0)
    _run(ex, gantry.pick_place_plan())
    kinds = recorder.kinds()
    assert "error" in kinds
    err = recorder.of("error")[0]
    assert err.reason == "physics" and err.step_index == 1
    assert recorder.events[-1].kind == "plan_failed"
    assert np.all(np.isfinite(sim.data.qpos))  # the last good state was restored
    # the executor is usable again
    sim.reset()
    recorder.hooks.clear()
    _run(ex, gantry.pick_place_plan())
    assert recorder.events[-1].kind == "plan_done"


def test_a_hand_that_does_not_let_go_is_not_released(sim, recorder, make_executor):
    plan = gantry.pick_place_plan()
    k_open = next(k for k, s in enumerate(plan.cartesian.steps) if s.kind == "open")
    stuck = _with_step(
        plan,
        k_open,
        hand=[plan.cartesian.steps[k_open].hand[0].model_copy(update={"closure": 1.0})],
    )
    # without the servo: the plan's lowering leaves the cylinder 0.4 mm above the table, so a
    # hand still closed is seen at the open (with it, the cylinder is set on the table, and the
    # hand that does not let go is seen as it retreats)
    _run(make_executor(max_replans=0, servo=None), stuck)
    failed = recorder.of("step_failed")
    assert len(failed) == 1 and failed[0].step_kind == "open"
    assert failed[0].reason == "not_released" and "right_hand" in failed[0].message
    assert set(failed[0].object_contacts) & {"right_pad_a", "right_pad_b"}


def test_the_next_plan_is_accepted_as_soon_as_the_last_event_is_out(sim, recorder, make_executor):
    import threading

    ex = make_executor()
    finished = threading.Event()
    recorder.hooks["plan_done"] = lambda event, sim_: finished.set()
    plan = gantry.pick_place_plan()
    assert ex.submit(ExecuteRequest(object="cylinder", plan=plan)).ok
    assert finished.wait(RUN_TIMEOUT)
    # the object is now at the first plan's target: plan from there, submitted at once
    second = gantry.pick_place_plan(
        start=np.array(plan.cartesian.object_poses[-1].position), target=gantry.START
    )
    ack = ex.submit(ExecuteRequest(object="cylinder", plan=second))
    assert ack.reason != "busy", ack.message
    assert ack.ok, ack.message
    assert ex.wait_idle(RUN_TIMEOUT)
    assert recorder.kinds().count("plan_done") == 2


def test_the_replan_event_says_the_observed_pose_was_localised_outside(
    sim, recorder, make_executor
):
    # The planner reports a start pose it localised to a workspace the object lies just
    # outside (Plan.localized); the executor's `replanned` event says which was done.
    from baton.schemas.common import State
    from baton.schemas.wire import LocalizedPose
    from tests.executor.conftest import gantry_replanner

    def localising(request):
        reply = gantry_replanner(request)
        note = LocalizedPose(
            endpoint="start",
            state=State(end_effector="table", grasp="upright", workspace="w_right"),
            outside_m=0.004,
            tolerance_m=0.02,
        )
        return reply.model_copy(
            update={"plan": reply.plan.model_copy(update={"localized": [note]})}
        )

    ex = make_executor(replanner=localising)
    ex.inject(CLOSE_PUSH)
    _run(ex, gantry.pick_place_plan())
    (replanned,) = recorder.of("replanned")
    assert " steps (pick " in replanned.message and ", place " in replanned.message
    assert "4.0 mm outside every workspace" in replanned.message
    assert "localised to the nearest, w_right (tolerance 20.0 mm)" in replanned.message
    assert recorder.kinds()[-1] == "plan_done"


def test_a_plan_with_nothing_to_do_is_done_at_once(sim, recorder, make_executor):
    """The planner answers a target where the object already is with no actions and no steps:
    the executor is done with it, saying how far the object is from the target (it refused it
    as 'the plan has no steps', and a replan that found nothing left to do ended
    'plan_failed': robot re-trial)."""
    ex = make_executor()
    plan = gantry.pick_place_plan()
    cart = plan.cartesian
    still = cart.model_copy(update={"steps": [], "object_poses": cart.object_poses[:1]})
    empty = plan.model_copy(update={"cartesian": still, "actions": [], "states": plan.states[:1]})
    ack = ex.submit(ExecuteRequest(object="cylinder", plan=empty, target_pose=cart.object_poses[0]))
    assert ack.ok, ack.message
    assert ex.wait_idle(RUN_TIMEOUT)
    assert recorder.kinds() == ["plan_accepted", "plan_done"]
    assert " mm, " in recorder.of("plan_done")[0].message


def test_a_reset_says_where_it_put_the_objects(make_executor):
    """A reset naming no object ended its acknowledgement 'reset; objects at ' (outside
    tester); one naming objects says where each settled."""
    ex = make_executor()
    bare = ex.reset({})
    assert bare.ok and bare.message == "reset to the scene's home"
    pose = gantry.pick_place_plan().cartesian.object_poses[0]
    placed = ex.reset({"cylinder": pose})
    assert placed.ok and placed.message.startswith("reset; objects at cylinder (")


def test_a_reset_into_another_geom_is_refused_and_changes_nothing(sim, make_executor):
    """A cylinder reset into another body was thrown off the table by the settling, the
    others pushed over, and the reset said ok (outside trial)."""
    ex = make_executor()
    pose = gantry.pick_place_plan().cartesian.object_poses[0]
    assert ex.reset({"cylinder": pose}).ok
    before = sim.object_pose("cylinder")
    time_before = sim.time
    sunk = Pose(position=(pose.position[0], pose.position[1], gantry.TABLE_Z - 0.02))
    refused = ex.reset({"cylinder": sunk})
    assert not refused.ok and refused.reason == "invalid"
    assert refused.message.startswith("the objects would start inside something: cylinder ")
    assert "mm into " in refused.message
    assert sim.object_pose("cylinder") == before and sim.time == time_before


def test_a_push_that_blows_the_physics_up_is_not_restored_with_the_last_good_state(
    sim, recorder, make_executor
):
    """A 400 N push during the lift ran the physics away (``physics``); the last good state
    was restored with the push in it (MuJoCo's integration state holds the applied forces),
    so the recovery blew up again and every later plan failed at its first step, the object
    held in the air, until an operator reset (operations trial). The push ends with the
    failure: the recovery lets go, and the world steps on."""
    ex = make_executor(max_replans=0)
    ex.inject(
        FailureInjection(
            step_kind="lift", at_fraction=0.0, force=(400.0, 0.0, 200.0), duration_s=0.3
        )
    )
    _run(ex, gantry.pick_place_plan())
    errors = recorder.of("error")
    assert errors and errors[0].reason == "physics", recorder.kinds()
    assert recorder.events[-1].kind == "plan_failed"
    assert not sim.data.xfrc_applied.any()
    sim.run(1.0)  # raised PhysicsError: the push acted on
    assert sim.hand_closure("right_hand") == 0.0  # the recovery opened the hand


def test_an_inject_ack_says_what_it_arms_and_what_it_replaces(make_executor):
    """A second push silently replaced the first, and one named by index and kind did not
    say it fires only where both match (outside trial)."""
    ex = make_executor()
    first = ex.inject(FailureInjection(step_kind="lift", force=(1.0, 0.0, 0.0)))
    assert first.ok and first.message.endswith("armed for the first lift step")
    both = ex.inject(FailureInjection(step_index=2, step_kind="lift", force=(1.0, 0.0, 0.0)))
    assert both.message.endswith(
        "armed for the step 3 (step_index 2) if it is a lift step; it replaces the push "
        "armed before, not yet fired"
    )
