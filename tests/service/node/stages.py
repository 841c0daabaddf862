"""A test-only cartesian stage: the semantic plan plus an object-pose-only CartesianPlan,
after an optional delay. It exists to test the node's scheduling and its forwarding of
cartesian plans to the executor, not geometry (the real stage has its own tests)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose
from baton.schemas.errors import PlanningTimeout
from baton.schemas.wire import Plan, PlanRequest
from baton.service.planner import Planner


class DelayedPoseStage:
    scene_name = "test-poses"

    def __init__(self, delay_s: float = 0.0) -> None:
        self.delay_s = delay_s
        self.running = 0
        self._lock = threading.Lock()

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
        with self._lock:
            self.running += 1
        try:
            end = time.monotonic() + self.delay_s
            while time.monotonic() < end:
                if cancel is not None and cancel.is_set():
                    raise PlanningTimeout("cancelled")
                if deadline is not None and time.monotonic() > deadline:
                    raise PlanningTimeout("deadline passed during cartesian planning")
                time.sleep(0.01)
        finally:
            with self._lock:
                self.running -= 1
        poses = [start_pose or Pose(position=(0.0, 0.0, 0.0))] * len(plan.states)
        return CartesianPlan(
            scene=self.scene_name, seed=request.seed or 0, object_poses=poses, steps=[]
        )


def factory_with_stage(stage: DelayedPoseStage):
    def make(path: Path, scene: str | None) -> Planner:
        planner = Planner.from_path(path)
        planner.cartesian = stage
        return planner

    return make
