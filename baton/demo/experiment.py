"""One demo experiment: move an object from a start pose to a target pose."""

from __future__ import annotations

from dataclasses import dataclass

from baton.schemas.common import Pose

__all__ = ["Experiment"]


@dataclass(frozen=True)
class Experiment:
    name: str
    description: str
    object: str
    start_pose: Pose
    target_pose: Pose
