"""A cylinder lying on the table at any roll about its axis is picked with the side grasps
its resting grasp was derived for, turned to where they come from above.

An outside tester's cylinder fell during a carry and lay rolled about its axis. The
planner tried eight turns about the axis, 45 degrees apart, from the observed roll: the
nearest to a grasp from above was 11.7 degrees off it, and its fingers reached into the
table (trial 6: the close missed the cylinder, twice per hand; trial 9: no plan, every pick
a collision). Its turns now start from the roll at which the surface grasp rests it."""

from __future__ import annotations

from pathlib import Path

import pytest

from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner

CELL = Path(__file__).resolve().parents[2] / "scenes" / "data" / "panda_pair"

# Where the tester's trials 6 and 9 left the cylinder, and where they were taking it.
DROPS = {
    "trial 6": (
        Pose(
            position=(-0.011372, 0.149744, 0.444793),
            quaternion_wxyz=(0.595412, -0.660387, 0.252763, -0.381424),
        ),
        Pose(
            position=(-0.041810, 0.279946, 0.445),
            quaternion_wxyz=(0.651994, -0.273687, 0.651994, 0.273687),
        ),
    ),
    "trial 9": (
        Pose(
            position=(0.252005, 0.086718, 0.444796),
            quaternion_wxyz=(0.516663, -0.219568, 0.672759, 0.481918),
        ),
        Pose(position=(0.206245, 0.020623, 0.48), quaternion_wxyz=(0.275779, 0.0, 0.0, -0.961221)),
    ),
}


@pytest.fixture(scope="module")
def planner():
    return build_planner(CELL / "panda2.yaml", str(CELL))


@pytest.mark.parametrize("trial", list(DROPS))
def test_a_rolled_lying_cylinder_is_picked_up(planner, trial: str) -> None:
    start, target = DROPS[trial]
    reply = planner.plan(
        PlanRequest(
            object="cylinder",
            start=Endpoint(pose=start),
            target=Endpoint(pose=target),
            level="cartesian",
            seed=1,
        )
    )
    assert reply.ok, reply.error
    assert reply.plan is not None and reply.plan.actions[0].kind == "pick"
    assert reply.plan.actions[0].start.grasp == "cylinder.table_lying"
