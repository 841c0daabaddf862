"""The executor on the real Vito scene with a hand-made plan (mink IK, no planner): the
gripper holds the cylinder by friction through pick, lift, carry, lower and release."""

from __future__ import annotations

import math

import pytest

from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.scene import load_simulation
from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.execution import ExecuteRequest, FailureInjection


@pytest.fixture(scope="module")
def plan():
    from tests.executor.vito_ik import top_pick_place_plan

    return top_pick_place_plan()


def _executor(sim, events, **config):
    return Executor(sim, ExecutorConfig(scene="vito", **config), events=events.append)


def test_vito_picks_carries_and_places_the_cylinder_by_friction(plan):
    sim = load_simulation("vito")
    events: list = []
    ex = _executor(sim, events, max_replans=0)
    lifted: dict = {}

    def watch(event):
        events.append(event)
        if event.kind == "step_done" and event.step_kind == "carry":
            lifted["touching"] = sim.touching("cylinder")
            lifted["z"] = sim.object_pose("cylinder").position[2]

    ex._events = watch
    assert ex.submit(ExecuteRequest(object="cylinder", plan=plan)).ok
    assert ex.wait_idle(120)
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events if "fail" in e.kind]
    assert lifted["touching"] == {"right_hand"}  # held by the fingers alone, in the air
    assert lifted["z"] > 0.85
    target = plan.cartesian.object_poses[-1]
    err = pose_error(sim.object_pose("cylinder"), target, Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert sim.touching("cylinder") == {"table"}


def test_vito_knocked_out_of_the_hand_is_a_reported_drop(plan):
    sim = load_simulation("vito")
    events: list = []
    ex = _executor(sim, events, max_replans=0)
    ex.inject(
        FailureInjection(
            step_kind="carry", at_fraction=0.3, force=(0.0, 0.0, -120.0), duration_s=0.05
        )
    )
    assert ex.submit(ExecuteRequest(object="cylinder", plan=plan)).ok
    assert ex.wait_idle(120)
    failed = [e for e in events if e.kind == "step_failed"]
    assert len(failed) == 1 and failed[0].step_kind == "carry"
    assert failed[0].reason in ("dropped", "slipped")
    assert events[-1].kind == "plan_failed" and events[-1].reason == "gave_up"


def test_vito_recovers_from_a_push_and_replans_from_the_observed_pose(plan):
    from baton.schemas.wire import PlanReply
    from tests.executor.vito_ik import top_pick_place_plan

    sim = load_simulation("vito")
    events: list = []
    requests: list = []

    def replan(request):
        requests.append(request)
        made = top_pick_place_plan(
            start=request.start.pose.position, target=request.target.pose.position
        )
        return PlanReply(ok=True, request_id=request.request_id, plan=made)

    ex = Executor(
        sim, ExecutorConfig(scene="vito", max_replans=1), events=events.append, replanner=replan
    )
    ex.inject(
        FailureInjection(
            step_kind="close",
            at_fraction=0.0,
            force=(0.0, 4.0, 0.0),
            point=(0, 0, -0.1),
            duration_s=0.1,
        )
    )
    target = plan.cartesian.object_poses[-1]
    assert ex.submit(ExecuteRequest(object="cylinder", plan=plan, target_pose=target)).ok
    assert ex.wait_idle(120)
    kinds = [e.kind for e in events]
    assert kinds[-1] == "plan_done", [(e.kind, e.message) for e in events if e.reason]
    failed = next(e for e in events if e.kind == "step_failed")
    assert failed.step_kind == "close" and failed.reason in ("slipped", "dropped")
    (request,) = requests
    assert request.start.pose.position[1] > -0.24  # pushed towards +y, replanned from there
    assert request.start_joints is not None  # the arms retraced to the plan's start
    home = plan.cartesian.initial_joints
    assert max(abs(request.start_joints[j] - v) for j, v in home.items()) < 0.05
    err = pose_error(sim.object_pose("cylinder"), target, Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
