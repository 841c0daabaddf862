"""The executor's servo (``baton/executor/servo.py``) on the real Vito scene: an object that
slipped in the hand is still placed where the plan says, and the other hand of a handoff
grasps it where it is.

Vito's gripper holds the cylinder too firmly for a push to make it slip without dropping it,
so a test slides the cylinder along the finger pads between two steps (a few millimetres,
velocity zero): what a slip leaves behind, the pads still touching the cylinder's side.
Every test runs the same plan with and without the servo, so each shows what it changes.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

import mujoco
import numpy as np
import pytest

from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.scene import load_simulation
from baton.executor.servo import ServoLimits
from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.execution import ExecuteRequest, ExecutionEvent
from baton.schemas.wire import Plan


@pytest.fixture(scope="module")
def pick_place() -> Plan:
    from tests.executor.vito_ik import top_pick_place_plan

    return top_pick_place_plan()


@pytest.fixture(scope="module")
def handoff() -> Plan:
    """The paper's experiment 1 as the planner makes it: the right hand picks, hands the
    cylinder to the left hand in the air, the left hand places it."""
    from baton.service.factory import build_planner
    from tests.benchmarks.bench_cartesian import default_database
    from tests.vito_poses import experiment_request

    reply = build_planner(default_database(), "vito").plan(experiment_request(0, level="cartesian"))
    assert reply.ok and reply.plan is not None, reply.error
    return reply.plan


def _run(
    plan: Plan,
    slip: Sequence[float],
    servo: ServoLimits | None,
    *,
    lying_off: Sequence[float] = (0.0, 0.0, 0.0),
    done: bool = True,
) -> tuple[float, list[ExecutionEvent], np.ndarray]:
    """Run ``plan`` with the cylinder slid by ``slip`` (world frame, metres) right after the
    first lift, and standing ``lying_off`` from the plan's start; the final position error
    (m), the events and the arm targets at the end (``done``: the plan must end done)."""
    sim = load_simulation("vito")
    cart = plan.cartesian
    assert cart is not None
    start = cart.object_poses[0]
    at = tuple(p + d for p, d in zip(start.position, lying_off, strict=True))
    sim.reset({"cylinder": start.model_copy(update={"position": at})})
    sim.settle_objects_on_surfaces()
    events: list[ExecutionEvent] = []
    slipped: list[bool] = []

    def watch(event: ExecutionEvent) -> None:
        events.append(event)
        if event.kind == "step_done" and event.step_kind == "lift" and not slipped:
            slipped.append(True)
            adr = sim.index.object("cylinder").qpos_address
            sim.data.qpos[adr : adr + 3] += np.asarray(slip)
            mujoco.mj_forward(sim.model, sim.data)

    ex = Executor(sim, ExecutorConfig(scene="vito", max_replans=0, servo=servo), events=watch)
    try:
        assert ex.submit(ExecuteRequest(object="cylinder", plan=plan)).ok
        assert ex.wait_idle(120)
    finally:
        ex.close()
    if not done:
        return math.nan, events, sim.arm_targets()
    assert events[-1].kind == "plan_done", [e.message for e in events if "fail" in e.kind]
    assert slipped
    err = pose_error(sim.object_pose("cylinder"), cart.object_poses[-1], Symmetry("cylinder"))
    assert err.orientation_rad < math.radians(3)
    return err.position_m, events, sim.arm_targets()


def _notes(events: list[ExecutionEvent]) -> dict[str, str]:
    return {
        f"{e.step_kind} {e.step_index}": e.message
        for e in events
        if e.kind == "step_started" and e.message.startswith("servo:")
    }


def _shift_mm(note: str) -> float:
    return float(note.split(" shifted ")[1].split(" mm")[0])


def test_an_object_slipped_in_the_hand_is_placed_where_the_plan_says(pick_place):
    slip = (0.0, 0.008, 0.0)  # along the pads of the top grasp
    off, _events, _ = _run(pick_place, slip, servo=None)
    on, events, targets = _run(pick_place, slip, servo=ServoLimits())
    assert off > 0.006  # the slip goes into the placement
    assert on < 0.0015
    notes = _notes(events)
    (lower,) = [n for k, n in notes.items() if k.startswith("lower")]
    assert lower.startswith("servo: right_hand shifted")
    assert 6.0 < _shift_mm(lower) < 10.0
    # ramped out over the last move: the arms end where the plan ends
    last = pick_place.cartesian.steps[-1].trajectory
    assert last is not None
    sim = load_simulation("vito")
    actuators = [sim.index.actuator_of_joint[j] for j in last.joint_names]
    order = {int(a): k for k, a in enumerate(sim.index.arm_actuators)}
    np.testing.assert_allclose(
        [targets[order[a]] for a in actuators], last.positions[-1], atol=1e-9
    )


def test_the_receiving_hand_grasps_the_object_where_the_giving_hand_holds_it(handoff):
    slip = (0.006, 0.0, 0.0)
    off, _events, _ = _run(handoff, slip, servo=None)
    on, events, _ = _run(handoff, slip, servo=ServoLimits())
    assert off > 0.004
    assert on < 0.0015
    approach = [n for k, n in _notes(events).items() if k.startswith("approach")]
    assert any(n.startswith("servo: left_hand shifted") for n in approach), approach


def test_a_shift_past_the_limits_is_left_to_the_monitor(pick_place):
    slip = (0.0, 0.008, 0.0)
    err, events, _ = _run(pick_place, slip, servo=ServoLimits(max_position_m=0.005))
    assert not [k for k in _notes(events) if k.startswith("lower")]
    assert err > 0.006


def test_baton_execute_and_demo_take_no_servo():
    from baton.cli.commands import demo, execute
    from baton.executor.settings import ExecutorSettings

    for command in (execute, demo):
        parser = argparse.ArgumentParser()
        command.register(parser.add_subparsers())
        name = command.__name__.rsplit(".", 1)[1]
        assert parser.parse_args([name, "--no-servo"]).servo is False
        assert parser.parse_args([name]).servo in (None, True)
    assert ExecutorSettings().servo is True
    assert ExecutorSettings.model_validate({"servo": False}).servo is False


def test_an_object_lying_off_the_plan_is_grasped_where_it_lies_and_not_taken_for_a_slip(
    pick_place,
):
    """The cylinder stands 15 mm from where the plan picks it: more than the 1 cm the monitor
    allows a grasp, less than the servo's 3 cm. The approach goes to the cylinder, the hand
    closes on it as the plan holds it, and the monitor expects it where it was measured (it
    was expected at the plan's pose and reported ``slipped`` after ``close``: robot trial)."""
    off = (0.0, 0.015, 0.0)
    on, events, _ = _run(pick_place, (0.0, 0.0, 0.0), ServoLimits(), lying_off=off)
    notes = _notes(events)
    (approach,) = [n for k, n in notes.items() if k.startswith("approach")]
    assert approach.startswith("servo: right_hand shifted") and 13.0 < _shift_mm(approach) < 17
    assert on < 0.0015  # placed where the plan says
    _, without, _ = _run(pick_place, (0.0, 0.0, 0.0), None, lying_off=off, done=False)
    assert without[-1].kind != "plan_done"  # the grasp without the servo is 15 mm off


def test_in_a_merged_step_the_hand_ending_at_the_object_is_the_one_that_approaches(pick_place):
    """A step the scheduler merged names every hand that moves in it, the object's not always
    first: the left hand moving off while the right one approaches is the right one's
    approach (the note named the hand moving off: robot trial)."""
    from baton.executor.servo import _moving_hand
    from baton.schemas.common import Pose

    (approach,) = [s for s in pick_place.cartesian.steps if s.kind == "approach"]
    x, y, z = approach.expected_object_pose.position
    right = Pose(position=(x, y, z + 0.03))  # the hand's frame between the fingers, at it
    merged = approach.model_copy(
        update={
            "end_effectors": ["left_hand", "right_hand"],
            "end_effector_poses": {
                "left_hand": Pose(position=(0.3, 0.6, 1.1)),
                "right_hand": right,
            },
        }
    )
    sim = load_simulation("vito")
    assert approach.holder == "table"
    assert _moving_hand(merged, sim) == "right_hand"
    alone = approach.model_copy(update={"end_effector_poses": {}})
    assert _moving_hand(alone, sim) == "right_hand"


@pytest.fixture(scope="module")
def twin6_handoff() -> Plan:
    """Twin6's experiment 1 as the planner makes it: after the handoff the scheduler runs the
    giver's move away beside the receiver's carry and lower, one merged ``lower`` step."""
    from baton.demo.scene_demo import load_scene_demo
    from baton.schemas.wire import Endpoint, PlanRequest
    from baton.service.factory import build_planner

    demo = load_scene_demo("twin6")
    exp = demo.experiments[0]
    request = PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
        seed=1,
    )
    reply = build_planner(demo.database, "twin6").plan(request)
    assert reply.ok and reply.plan is not None, reply.error
    return reply.plan


def test_a_lower_merged_after_its_carry_corrects_the_slip_of_the_carry(twin6_handoff):
    """The servo measures the object in the hand when a merged step's lower starts, after its
    carry, not when the step starts: the cylinder slips 8 mm along the pads halfway through
    the carry and is still placed where the plan says (measured at the step's start, before
    the carry, the slip went into the placement: 8.6 mm, as without the servo; a slip
    before the step undone by one during the carry was corrected for, 16 mm off where the
    uncorrected arm placed it 7.6 mm off: outside tester)."""
    cart = twin6_handoff.cartesian
    assert cart is not None
    (k,) = [i for i, s in enumerate(cart.steps) if s.kind == "lower"]
    merged = cart.steps[k]
    assert merged.end_effectors == ["right_hand", "left_hand"] and merged.holder == "left_hand"
    assert cart.steps[k - 1].kind == "retreat"  # the giver's, right after the handoff
    assert merged.trajectory is not None
    assert 0.5 < merged.kind_start_s < merged.trajectory.duration  # its carry comes first

    def run(servo: ServoLimits | None) -> tuple[float, list[ExecutionEvent]]:
        sim = load_simulation("twin6")
        sim.reset({"cylinder": cart.object_poses[0]})
        sim.settle_objects_on_surfaces()
        hand = sim.index.hands["left_hand"]
        adr = sim.index.object("cylinder").qpos_address
        started: list[float] = []
        slipped: list[bool] = []
        events: list[ExecutionEvent] = []

        def watch(event: ExecutionEvent) -> None:
            events.append(event)
            if event.kind == "step_started" and event.step_index == k:
                started.append(sim.time)

        def slip(_sim: object) -> None:
            if started and not slipped and sim.time >= started[0] + merged.kind_start_s / 2:
                slipped.append(True)  # along the pads: the tool frame's y
                along = sim.data.site_xmat[hand.site].reshape(3, 3)[:, 1]
                sim.data.qpos[adr : adr + 3] += 0.008 * along
                mujoco.mj_forward(sim.model, sim.data)

        config = ExecutorConfig(scene="twin6", max_replans=0, servo=servo)
        ex = Executor(sim, config, events=watch, on_frame=slip)
        try:
            assert ex.submit(ExecuteRequest(object="cylinder", plan=twin6_handoff)).ok
            assert ex.wait_idle(120)
        finally:
            ex.close()
        assert events[-1].kind == "plan_done", [e.message for e in events if "fail" in e.kind]
        assert slipped
        err = pose_error(sim.object_pose("cylinder"), cart.object_poses[-1], Symmetry("cylinder"))
        return err.position_m, events

    off, _ = run(None)
    on, events = run(ServoLimits())
    assert off > 0.006  # the slip goes into the placement
    assert on < 0.0015
    (done,) = [e for e in events if e.kind == "step_done" and e.step_index == k]
    assert done.message.startswith("servo: left_hand shifted"), done.message
    assert 6.0 < _shift_mm(done.message) < 10.0
