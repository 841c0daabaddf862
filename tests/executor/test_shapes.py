"""Any bound object: a box and a sphere picked, carried, handed off and placed by the
executor, and the monitor reading poses with the planner's symmetry rule."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pytest

from baton import transforms as tf
from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.monitor import check_step
from baton.executor.runner import run_step
from baton.executor.sim import Simulation
from baton.scenes.symmetry import Symmetry
from baton.schemas.execution import ExecuteRequest, ExecutionEvent
from tests.executor import gantry

RUN_TIMEOUT = 90.0
HALF_TURN_Z = tf.matrix_to_quat(tf.rot_z(math.pi))
QUARTER_TURN_Z = tf.matrix_to_quat(tf.rot_z(math.pi / 2))


def _simulation(shape: str) -> Simulation:
    m = gantry.model(shape)
    return Simulation(m, gantry.index(m, shape))


def _execute(sim: Simulation, shape: str, plan) -> list[ExecutionEvent]:
    events: list[ExecutionEvent] = []
    ex = Executor(sim, ExecutorConfig(scene="gantry"), events=events.append)
    try:
        target = plan.cartesian.object_poses[-1]
        ack = ex.submit(ExecuteRequest(object=shape, plan=plan, target_pose=target))
        assert ack.ok, ack.message
        assert ex.wait_idle(RUN_TIMEOUT)
    finally:
        ex.close()
    return events


@pytest.fixture(params=["box", "sphere"])
def shape(request: pytest.FixtureRequest) -> Iterator[str]:
    yield request.param


def test_the_scene_index_reads_each_shapes_symmetry_from_its_geom(shape: str) -> None:
    sim = _simulation(shape)
    assert sim.symmetry(shape) == Symmetry.of_shape(shape)
    assert sim.index.object(shape).geoms == frozenset({sim.model.geom(f"{shape}_geom").id})


def test_a_box_and_a_sphere_are_picked_handed_off_and_placed(shape: str) -> None:
    sim = _simulation(shape)
    plan = gantry.handoff_plan(shape=shape)
    events = _execute(sim, shape, plan)
    kinds = [e.kind for e in events]
    failures = [e.message for e in events if e.kind in ("step_failed", "plan_failed")]
    assert kinds[-1] == "plan_done", failures
    assert "step_failed" not in kinds, failures
    target = plan.cartesian.object_poses[-1]
    err = sim.symmetry(shape).pose_error(sim.object_pose(shape), target)
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert sim.touching(shape) == {"table"}


def test_a_box_planned_in_its_half_turned_frame_is_no_slip() -> None:
    """The planner may pick a box in its frame turned 180 degrees about z (the same physical
    pose): every expected pose of the plan is in that frame, and the monitor agrees."""
    sim = _simulation("box")
    plan = gantry.handoff_plan(shape="box", quaternion_wxyz=HALF_TURN_Z)
    events = _execute(sim, "box", plan)
    kinds = [e.kind for e in events]
    assert kinds[-1] == "plan_done", [e.message for e in events if e.kind == "step_failed"]
    assert "step_failed" not in kinds


def _pick(sim: Simulation, plan) -> list:
    """Run the plan's steps up to and including the lift; return them."""
    steps = []
    for step in plan.cartesian.steps:
        assert run_step(sim, step, "box", between=lambda: True)
        steps.append(step)
        if step.kind == "lift":
            return steps
    raise AssertionError("the plan has no lift")


def test_a_held_box_read_in_a_half_turned_frame_is_held_and_in_a_quarter_turn_slipped() -> None:
    sim = _simulation("box")
    plan = gantry.handoff_plan(shape="box")
    lift = _pick(sim, plan)[-1]
    assert check_step(sim, lift, "box").ok

    def expecting(quaternion_wxyz):
        pose = lift.expected_object_pose.model_copy(update={"quaternion_wxyz": quaternion_wxyz})
        return lift.model_copy(update={"expected_object_pose": pose})

    half = check_step(sim, expecting(HALF_TURN_Z), "box")
    assert half.ok, half.message
    quarter = check_step(sim, expecting(QUARTER_TURN_Z), "box")
    assert not quarter.ok and quarter.reason == "slipped", quarter.message
    assert quarter.error.orientation_rad == pytest.approx(math.pi / 2, abs=math.radians(5))
    # a tilt no symmetry explains is a slip too
    tilt = tf.matrix_to_quat(tf.rot_x(math.radians(30)))
    assert check_step(sim, expecting(tilt), "box").reason == "slipped"
    # read without the box's symmetry, the half turn would have been a slip
    wrong = Symmetry("none").orientation_error(sim.object_pose("box").quaternion_wxyz, HALF_TURN_Z)
    assert wrong == pytest.approx(math.pi, abs=math.radians(5))


def test_an_object_held_down_on_the_table_off_its_target_is_misplaced_not_dropped() -> None:
    """A lower that sets the object down in the wrong place, the hand still closed on it,
    was reported ``dropped`` ('rests on table instead of being held'; robot trial); the
    hand holds it, it is misplaced. Off the table and out of tolerance it is a slip."""
    sim = _simulation("box")
    plan = gantry.handoff_plan(shape="box")
    steps = []
    for step in plan.cartesian.steps:
        assert run_step(sim, step, "box", between=lambda: True)
        steps.append(step)
        if step.kind == "close":
            break
    close = steps[-1]
    assert check_step(sim, close, "box").ok
    assert "table" in sim.touching("box") and close.holder in sim.touching("box")
    expected = close.expected_object_pose
    off = expected.model_copy(
        update={"position": (expected.position[0] + 0.04, *expected.position[1:])}
    )
    lower = close.model_copy(update={"kind": "lower", "expected_object_pose": off})
    check = check_step(sim, lower, "box")
    assert not check.ok and check.reason == "misplaced", check.message
    assert f"held by {close.holder}" in check.message and "table" in check.message
    assert check_step(sim, close.model_copy(update={"kind": "lower"}), "box").ok
