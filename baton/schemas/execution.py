"""Messages of the executor (``PREFIX/execution/**``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from baton.schemas.cartesian import CartesianPlan, StepKind
from baton.schemas.common import FiniteFloat, Id, NonNegative, Pose, Positive, Strict, Vector3
from baton.schemas.wire import Plan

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

FailureKind = Literal[
    "dropped",  # the object is not in the hand that should hold it
    "slipped",  # the object is in the hand but far from where the plan expects it
    "not_released",  # a hand still touches the object after opening / retreating
    "misplaced",  # the object is free but not where the plan expects it
    "physics",  # the simulation became unstable (baton.schemas.errors.PhysicsError)
    "stopped",  # a stop query halted the robot
    "mismatch",  # the plan's start is not the robot's / object's current state
    "invalid",  # the plan is malformed for this scene
    "busy",  # another plan is running
    "planner",  # the replan request failed
    "gave_up",  # the replan budget is used up
]
"""Why a plan was rejected or a step failed (``ExecutionEvent.reason``)."""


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
    reason: FailureKind | None = None
    """Set on ``plan_rejected``, ``step_failed``, ``plan_failed``, ``stopped``, ``error``."""
    executor_id: str | None = None
    object_contacts: list[str] = Field(default_factory=list)
    """On ``step_done`` / ``step_failed``: the MJCF geoms touching the object then."""


class ExecutorAck(Strict):
    """Reply of the executor's queryables (``run``, ``stop``, ``inject``), sent at once."""

    ok: bool
    plan_id: str | None = None
    message: str = ""
    reason: FailureKind | None = None
    executor_id: str | None = None


class FailureInjection(Strict):
    """Body of ``PREFIX/execution/inject`` (only with ``baton execute --test-hooks``):
    push the object during a chosen step of the next or current plan, once."""

    step_index: Annotated[int, Field(ge=0)] | None = None
    """Index into the plan's steps; ``None``: the first step of kind ``step_kind``."""
    step_kind: StepKind | None = None
    at_fraction: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    """When during the step's motion (0 start, 1 end) the push begins."""
    force: Vector3
    """Force on the object (N, world frame)."""
    point: Vector3 = (0.0, 0.0, 0.0)
    """Where the force acts, in the object's frame (m from its centre of mass frame)."""
    duration_s: Positive = 0.05


class ExecuteCartesian(Strict):
    """A bare cartesian plan to run (testing and replay)."""

    plan: CartesianPlan


class ResetRequest(Strict):
    """Body of ``PREFIX/execution/reset``: the robot back to keyframe ``home``, hands open,
    each listed object placed at its pose (then left to settle). A simulation set-up, never
    part of executing a plan; refused while one runs."""

    objects: dict[Id, Pose] = Field(default_factory=dict)
