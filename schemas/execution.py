"""Messages of the executor (``PREFIX/execution/**``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from schemas.cartesian import CartesianPlan
from schemas.common import FiniteFloat, Id, NonNegative, Pose, Strict
from schemas.wire import Plan

EventKind = Literal[
    "plan_accepted",
    "plan_rejected",
    "step_started",
    "step_done",
    "step_failed",
    "replan_requested",
    "replanned",
    "plan_done",
    "plan_failed",
    "stopped",
    "error",
]


class ExecuteRequest(Strict):
    """Body of the ``PREFIX/execution/run`` query: a plan to execute."""

    plan_id: str | None = None
    object: Id
    plan: Plan
    target_pose: Pose | None = None
    """The request's target, for replanning after a failure."""


class ExecutionState(Strict):
    """Published at a steady rate on ``PREFIX/execution/state``: what 'vision' sees."""

    sim_time: NonNegative
    wall_time: float
    joint_names: list[str]
    joint_positions: list[FiniteFloat]
    hands: dict[str, Annotated[float, Field(ge=0.0, le=1.0)]]
    """Closure of every hand actuator command, by end-effector id."""
    objects: dict[str, Pose]
    """World-frame pose of every simulated object, by object id."""
    plan_id: str | None = None
    step_index: int | None = None


class ExecutionEvent(Strict):
    """Published on ``PREFIX/execution/events`` for every step and plan transition."""

    kind: EventKind
    plan_id: str | None = None
    step_index: int | None = None
    step_kind: str | None = None
    sim_time: NonNegative = 0.0
    wall_time: float = 0.0
    message: str = ""
    object_pose: Pose | None = None
    attempt: int = 0


class ExecuteCartesian(Strict):
    """A bare cartesian plan to run (testing and replay)."""

    plan: CartesianPlan
