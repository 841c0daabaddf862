"""A test-only cartesian stage: the semantic plan plus an object-pose-only CartesianPlan,
after an optional delay. It exists to test the node's scheduling and its forwarding of
cartesian plans to the executor, not geometry (the real stage has its own tests)."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from pathlib import Path

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose
from baton.schemas.errors import PlanningTimeout
from baton.service.cartesian import CartesianStage, Conversion
from baton.service.planner import Planner


class DelayedPoseStage:
    scene_name = "test-poses"
    bound_objects = None
    scene_objects: dict[str, Pose] = {}

    def __init__(self, delay_s: float = 0.0) -> None:
        self.delay_s = delay_s
        self.running = 0
        self._lock = threading.Lock()

    def remembered_failures(self) -> list[FilteredArc]:
        return []

    def convert(self, job: Conversion) -> CartesianPlan:
        with self._lock:
            self.running += 1
        try:
            end = time.monotonic() + self.delay_s
            while time.monotonic() < end:
                if job.cancel is not None and job.cancel.is_set():
                    raise PlanningTimeout("cancelled")
                if job.deadline is not None and time.monotonic() > job.deadline:
                    raise PlanningTimeout("deadline passed during cartesian planning")
                time.sleep(0.01)
        finally:
            with self._lock:
                self.running -= 1
        poses = [job.start_pose or Pose(position=(0.0, 0.0, 0.0))] * len(job.plan.states)
        return CartesianPlan(
            scene=self.scene_name, seed=job.request.seed or 0, object_poses=poses, steps=[]
        )


def factory_with_stage(stage: CartesianStage) -> Callable[[Path, str | None], Planner]:
    """A node's planner factory: the real database, ``stage`` injected as the geometry."""
    return lambda path, _scene: Planner.from_path(path, cartesian=stage)
