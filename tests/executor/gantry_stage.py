"""A test-only cartesian stage for the gantry world: the real semantic plan of the Vito
database (experiment 1's shape: pick, move, handoff, move, place) with a hand-made gantry
handoff plan between the request's poses. It lets the executor node be tested against a
real planner node over Zenoh before (and independently of) the geometric planner."""

from __future__ import annotations

import numpy as np

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose
from baton.schemas.errors import GeometricFailure
from baton.schemas.wire import PlanRequest
from baton.service.cartesian import Conversion
from tests.executor import gantry


class GantryStage:
    scene_name = "gantry"
    bound_objects = None
    scene_objects: dict[str, Pose] = {}

    def __init__(self) -> None:
        self.requests: list[PlanRequest] = []

    def remembered_failures(self) -> list[FilteredArc]:
        return []

    def convert(self, job: Conversion) -> CartesianPlan:
        self.requests.append(job.request)
        kinds = [a.kind for a in job.plan.actions]
        start_pose, target_pose = job.start_pose, job.target_pose
        if kinds != ["pick", "move", "handoff", "move", "place"] or not (
            start_pose and target_pose
        ):
            raise GeometricFailure(
                f"the gantry stage only plans right-to-left handoffs, not {kinds}"
            )
        made = gantry.handoff_plan(
            start=np.array(start_pose.position), target=np.array(target_pose.position)
        )
        return made.cartesian
