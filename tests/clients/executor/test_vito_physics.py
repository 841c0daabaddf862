"""The executor on the real Vito scene with a hand-made plan (mink IK, no planner): the
gripper holds the cylinder by friction through pick, lift, carry, lower and release."""

from __future__ import annotations

import math

import pytest

from clients.executor.engine import Executor, ExecutorConfig
from clients.executor.geometry import pose_error
from clients.executor.scene import load_simulation
from schemas.execution import ExecuteRequest, FailureInjection


@pytest.fixture(scope="module")
def plan():
    from tests.clients.executor.vito_ik import top_pick_place_plan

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
    err = pose_error(sim.object_pose("cylinder"), target, "cylinder")
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert sim.touching("cylinder") == {"table"}
    assert ex.meter.factor > 3.0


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
