"""Messages of the executor (``PREFIX/execution/**``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AfterValidator, Field

from baton.schemas.cartesian import CartesianPlan, Name, StepKind
from baton.schemas.common import FiniteFloat, Id, NonNegative, Pose, Strict
from baton.schemas.limits import (
    MAX_HANDS,
    MAX_ID_LENGTH,
    MAX_JOINTS,
    MAX_MESSAGE_LENGTH,
    MAX_OBJECTS,
    MAX_STEP_DURATION_S,
    MAX_STEPS,
)
from baton.schemas.wire import Plan

PlanId = Annotated[str, Field(min_length=1, max_length=MAX_ID_LENGTH)]
"""A plan id (the request id it came from, or a fresh one)."""


def _clip(text: str) -> str:
    if len(text) <= MAX_MESSAGE_LENGTH:
        return text
    return text[: MAX_MESSAGE_LENGTH - 1] + "\u2026"


Message = Annotated[str, AfterValidator(_clip)]
"""Free text for people (``limits.MAX_MESSAGE_LENGTH`` characters at most; longer is cut)."""
StepIndex = Annotated[int, Field(ge=0, lt=MAX_STEPS)]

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
    "misplaced",  # on its support but not where the plan expects it (free, or still held)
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

    plan_id: PlanId | None = None
    object: Id
    plan: Plan
    target_pose: Pose | None = None
    """The request's target, for replanning after a failure."""


class ExecutionState(Strict):
    """Published at a steady rate on ``PREFIX/execution/state``: what 'vision' sees."""

    sim_time: NonNegative
    wall_time: float
    joint_names: Annotated[list[Name], Field(max_length=MAX_JOINTS)]
    joint_positions: Annotated[list[FiniteFloat], Field(max_length=MAX_JOINTS)]
    hands: Annotated[
        dict[Name, Annotated[float, Field(ge=0.0, le=1.0)]], Field(max_length=MAX_HANDS)
    ]
    """Closure of every hand actuator command, by end-effector id."""
    objects: Annotated[dict[Id, Pose], Field(max_length=MAX_OBJECTS)]
    """World-frame pose of every simulated object, by object id."""
    plan_id: PlanId | None = None
    step_index: StepIndex | None = None
    executor_id: PlanId | None = None
    """The publishing executor (its token ``PREFIX/alive/executor/<id>``); a planner takes
    observations only from executors it knows."""


class ExecutionEvent(Strict):
    """Published on ``PREFIX/execution/events`` for every step and plan transition."""

    kind: EventKind
    plan_id: PlanId | None = None
    step_index: StepIndex | None = None
    step_kind: Name | None = None
    sim_time: NonNegative = 0.0
    wall_time: float = 0.0
    message: Message = ""
    object_pose: Pose | None = None
    attempt: int = 0
    reason: FailureKind | None = None
    """Set on ``plan_rejected``, ``step_failed``, ``plan_failed``, ``stopped``, ``error``."""
    executor_id: PlanId | None = None
    object_contacts: list[str] = Field(default_factory=list)
    """On ``step_done`` / ``step_failed``: the MJCF geoms touching the object then."""
    end_effectors: Annotated[list[Id], Field(max_length=MAX_HANDS)] = Field(default_factory=list)
    """On a step's events: the end-effectors the step moves (of the plan being run, which
    after a replan is not the plan first accepted); empty on other events."""


class ExecutorAck(Strict):
    """Reply of the executor's queryables (``run``, ``stop``, ``inject``), sent at once."""

    ok: bool
    plan_id: PlanId | None = None
    message: Message = ""
    reason: FailureKind | None = None
    executor_id: PlanId | None = None


_Newtons = Annotated[float, Field(ge=-1e4, le=1e4, allow_inf_nan=False)]
_Metres = Annotated[float, Field(ge=-10.0, le=10.0, allow_inf_nan=False)]


class FailureInjection(Strict):
    """Body of ``PREFIX/execution/inject`` (only with ``baton execute --test-hooks``):
    push the object during a chosen step of the next or current plan, once."""

    step_index: Annotated[int, Field(ge=0, lt=MAX_STEPS)] | None = None
    """Index into the plan's steps; ``None``: the first step of kind ``step_kind``."""
    step_kind: StepKind | None = None
    at_fraction: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5
    """When during the step's motion (0 start, 1 end) the push begins."""
    force: tuple[_Newtons, _Newtons, _Newtons]
    """Force on the object (N, world frame), each component within 10 kN."""
    point: tuple[_Metres, _Metres, _Metres] = (0.0, 0.0, 0.0)
    """Where the force acts, in the object's frame (m from its centre of mass frame), each
    component within 10 m."""
    duration_s: Annotated[float, Field(gt=0.0, le=MAX_STEP_DURATION_S)] = 0.05
    """How long the push lasts (s), at most a step's longest duration."""


class ExecuteCartesian(Strict):
    """A bare cartesian plan to run (testing and replay)."""

    plan: CartesianPlan


class StopRequest(Strict):
    """Body of ``PREFIX/execution/stop``: an empty payload or ``{}``. Only a query on exactly
    that key stops the robot; a wildcard query (``PREFIX/**``) never does."""


class ResetRequest(Strict):
    """Body of ``PREFIX/execution/reset``: the robot back to keyframe ``home``, hands open,
    each listed object placed at its pose (then left to settle). A simulation set-up, never
    part of executing a plan; refused while one runs."""

    objects: Annotated[dict[Id, Pose], Field(max_length=MAX_OBJECTS)] = Field(default_factory=dict)
