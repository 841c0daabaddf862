"""Why "the derived low side grasp slips a lying cylinder" on ``vito_objects``: it does not
slip. The grasp (``side_0``, 3 cm below the middle of the axis) holds a lying cylinder; a
plan that lays the cylinder down on the left carries it, 20 cm long across the hand, through
the box standing at its home place, because the planner checks collisions with the object
it moves only. The same plan, executed with the box elsewhere, ends on its target.

Measured when this was found (seed 1): with the box at home the cylinder touches the box
during the carry, tilts 10 degrees in the hand and is left 5 cm off its target ("still
holds the object off the table after open"); with the box moved away it ends 0.5 mm from
the target. No derivation rule would change this; other objects as obstacles of the planner
is future work (docs/design.md)."""

from __future__ import annotations

import math
from typing import Any

import pytest

from baton.databases import shipped_database
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings

H = math.sqrt(0.5)
START = Pose(position=(0.55, -0.25, 0.80))  # the cylinder's home: upright on the right
LYING_LEFT = Pose(position=(0.62, 0.45, 0.735), quaternion_wxyz=(H, 0.0, H, 0.0))
BOX_AWAY = Pose(position=(0.75, -0.55, 0.775))  # on the table, off every path to the left
BUDGETS = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)


def _run(box: Pose | None) -> tuple[list[str], Any, Pose, Pose]:
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.schemas.execution import ExecuteRequest

    sim = load_simulation("vito_objects")
    events: list[Any] = []
    executor = Executor(
        sim, ExecutorConfig(scene="vito_objects", max_replans=0), events=events.append
    )
    try:
        objects = {"cylinder": START} | ({"box": box} if box is not None else {})
        assert executor.reset(objects).ok
        box_before = sim.object_pose("box")
        planner = build_planner(shipped_database("vito_objects"), "vito_objects", BUDGETS)
        reply = planner.plan(
            PlanRequest(
                object="cylinder",
                start=Endpoint(pose=START),
                target=Endpoint(pose=LYING_LEFT),
                level="cartesian",
                seed=1,
            )
        )
        assert reply.ok and reply.plan is not None, reply.error
        events.clear()
        assert executor.submit(ExecuteRequest(object="cylinder", plan=reply.plan)).ok
        assert executor.wait_idle(300)
        grasps = [s.grasp for s in reply.plan.states]
        return grasps, events[-1], box_before, sim.object_pose("box")
    finally:
        executor.close()


def _moved(a: Pose, b: Pose) -> float:
    return math.dist(a.position, b.position)


@pytest.mark.slow
def test_the_low_side_grasp_holds_a_lying_cylinder_and_the_box_was_in_the_way() -> None:
    grasps, last, before, after = _run(BOX_AWAY)
    assert "cylinder.left_side_0" in grasps and grasps[-1] == "cylinder.table_lying"
    assert last.kind == "plan_done", last.message
    assert _moved(before, after) < 0.002  # nothing touched the box

    same, failed, before, after = _run(None)  # the box at its home place
    assert same == grasps  # the planner does not see the box: the same plan
    assert failed.kind == "plan_failed"
    assert _moved(before, after) > 0.005, "the failure came from somewhere else"
