"""Why "the derived low side grasp slips a lying cylinder" on ``vito_objects``: it does not
slip, and no derived grasp seen failing there did. The grasp (``side_0``, 3 cm below the
middle of the axis) holds a lying cylinder; a plan that lays the cylinder down on the left
carries it, 20 cm long across the hand, through the box standing at its home place, because
the planner checks collisions with the object it moves only. The same plan, executed with
the box elsewhere, ends on its target.

Measured when this was found (seed 1): with the box at home the cylinder touches the box
during the carry, tilts 10 degrees in the hand and is left 5 cm off its target ("still
holds the object off the table after open"); with the box moved away it ends 0.5 mm from
the target. The same holds for the box laid down on the right, whose hand "does not hold
the object after close" when the cylinder stands at home. No derivation rule changes this.
The planner now takes the other objects as obstacles (the request's ``obstacles``, else the
poses the executor publishes): told where the obstacle stands, it plans around it."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import pytest

from baton.databases import shipped_database
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings

H = math.sqrt(0.5)
BUDGETS = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)


@dataclass(frozen=True)
class Case:
    object: str
    start: Pose
    target: Pose
    grasp: str
    """A grasp the plan uses (the one that seemed to slip)."""
    obstacle: str
    away: Pose
    """Where the obstacle is put instead of its home place: on the table, off the path."""


CASES = {
    # the cylinder from its home (upright, right) laid down on the left; the box at home
    # (0.55, 0.25) is in the way of the 20 cm cylinder carried across the left hand
    "lying-cylinder": Case(
        "cylinder",
        Pose(position=(0.55, -0.25, 0.80)),
        Pose(position=(0.62, 0.45, 0.735), quaternion_wxyz=(H, 0.0, H, 0.0)),
        "cylinder.left_side_0",
        "box",
        Pose(position=(0.75, -0.55, 0.775)),
    ),
    # the box turned over and laid down on the right; the cylinder at home (0.55, -0.25)
    # is in the way ("right_hand does not hold the object after close")
    "lying-box": Case(
        "box",
        Pose(position=(0.52, -0.42, 0.775)),
        Pose(position=(0.52, -0.42, 0.725), quaternion_wxyz=(H, 0.0, -H, 0.0)),
        "box.right_y_from_px",
        "cylinder",
        Pose(position=(0.75, 0.55, 0.80)),
    ),
}


def _run(
    case: Case, obstacle_away: bool, tell_planner: bool = False
) -> tuple[list[str], Any, float]:
    """(the plan's grasps, the last execution event, how far the obstacle moved);
    ``tell_planner``: the request lists the other objects where the simulation has them."""
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.schemas.execution import ExecuteRequest

    sim = load_simulation("vito_objects")
    events: list[Any] = []
    executor = Executor(
        sim, ExecutorConfig(scene="vito_objects", max_replans=0), events=events.append
    )
    try:
        objects = {case.object: case.start}
        if obstacle_away:
            objects[case.obstacle] = case.away
        assert executor.reset(objects).ok
        before = sim.object_pose(case.obstacle)
        planner = build_planner(shipped_database("vito_objects"), "vito_objects", BUDGETS)
        reply = planner.plan(
            PlanRequest(
                object=case.object,
                start=Endpoint(pose=case.start),
                target=Endpoint(pose=case.target),
                level="cartesian",
                seed=1,
                obstacles={case.obstacle: sim.object_pose(case.obstacle)} if tell_planner else {},
            )
        )
        assert reply.ok and reply.plan is not None, reply.error
        events.clear()
        assert executor.submit(ExecuteRequest(object=case.object, plan=reply.plan)).ok
        assert executor.wait_idle(300)
        moved = math.dist(before.position, sim.object_pose(case.obstacle).position)
        return [s.grasp for s in reply.plan.states], events[-1], moved
    finally:
        executor.close()


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(CASES))
def test_the_grasp_holds_and_the_other_object_was_in_the_way(name: str) -> None:
    case = CASES[name]
    grasps, last, moved = _run(case, obstacle_away=True)
    assert case.grasp in grasps and last.kind == "plan_done", (grasps, last.message)
    assert moved < 0.002  # nothing touched the obstacle

    same, failed, moved = _run(case, obstacle_away=False)  # the obstacle at its home place
    assert same == grasps  # the planner does not see it: the same plan
    assert failed.kind == "plan_failed"
    assert moved > 0.005, "the failure came from somewhere else"


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(CASES))
def test_told_where_the_other_object_stands_the_planner_keeps_clear_of_it(name: str) -> None:
    """The same request as the failing one above, with the obstacle at its home place,
    except that the request says where it stands: the plan succeeds and leaves it alone."""
    case = CASES[name]
    grasps, last, moved = _run(case, obstacle_away=False, tell_planner=True)
    assert last.kind == "plan_done", (grasps, last.message)
    assert moved < 0.002, f"the obstacle moved {moved * 1e3:.1f} mm"
