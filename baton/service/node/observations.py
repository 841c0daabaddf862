"""The latest object poses and robot joints the executor publishes on
``PREFIX/execution/state`` ("vision").

A plan request without ``start`` starts from the pose observed last for its object; a
cartesian plan without ``start_joints`` starts from the joints observed last.
"""

from __future__ import annotations

import logging
import time

from pydantic import ValidationError

from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionState

log = logging.getLogger(__name__)

WARN_EVERY_S = 10.0


class Observations:
    """Latest pose per object id; updated from subscriber callbacks, read by workers."""

    def __init__(self) -> None:
        self._poses: dict[str, Pose] = {}
        self._joints: dict[str, float] | None = None
        self._received_at: float | None = None
        self._last_warning = 0.0
        self.rejected = 0

    def update_from_json(self, payload: bytes) -> bool:
        """Take the object poses of one ``ExecutionState`` message; False if it is invalid."""
        try:
            state = ExecutionState.model_validate_json(payload)
        except ValidationError as exc:
            self.rejected += 1
            now = time.monotonic()
            if now - self._last_warning > WARN_EVERY_S:
                self._last_warning = now
                log.warning(
                    "ignoring invalid ExecutionState (%d so far): %s",
                    self.rejected,
                    exc.errors()[0]["msg"] if exc.errors() else exc,
                )
            return False
        self.update(state.objects)
        self._joints = dict(zip(state.joint_names, state.joint_positions, strict=False))
        return True

    def update(self, poses: dict[str, Pose]) -> None:
        merged = dict(self._poses)
        merged.update(poses)
        self._poses = merged  # one reference assignment: readers see old or new, never half
        self._received_at = time.monotonic()

    def pose_of(self, object_id: str) -> Pose | None:
        return self._poses.get(object_id)

    @property
    def joints(self) -> dict[str, float] | None:
        """The robot's joint positions last observed (MJCF names), or None."""
        return self._joints

    @property
    def age_s(self) -> float | None:
        """Seconds since the last observation, or None if there was none."""
        if self._received_at is None:
            return None
        return time.monotonic() - self._received_at
