"""A test-only cartesian stage for the gantry world: the real semantic plan of the Vito
database (experiment 1's shape: pick, move, handoff, move, place) with a hand-made gantry
handoff plan between the request's poses. It lets the executor node be tested against a
real planner node over Zenoh before (and independently of) the geometric planner."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose
from baton.schemas.errors import GeometricFailure
from baton.schemas.wire import Plan, PlanRequest
from baton.service.planner import Planner
from tests.executor import gantry


class GantryStage:
    scene_name = "gantry"

    def __init__(self) -> None:
        self.requests: list[PlanRequest] = []

    def remembered_failures(self) -> list[FilteredArc]:
        return []

    def convert(
        self,
        request: PlanRequest,
        plan: Plan,
        *,
        start_pose: Pose | None,
        target_pose: Pose | None,
        deadline: float | None,
        cancel: threading.Event | None,
        initial_joints: dict[str, float] | None,
    ) -> CartesianPlan:
        self.requests.append(request)
        kinds = [a.kind for a in plan.actions]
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


def gantry_factory(stage: GantryStage):
    def make(path: Path, scene: str | None) -> Planner:
        planner = Planner.from_path(path)
        planner.cartesian = stage
        return planner

    return make
