"""Messages of the planner's wire contract (``contracts/wire.md``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import FiniteFloat, Id, NonNegative, Pose, Positive, State, Strict
from baton.schemas.errors import ErrorCode
from baton.schemas.limits import MAX_ARCS, MAX_JOINTS, MAX_NAME_LENGTH, MAX_STEPS

Level = Literal["semantic", "cartesian"]
ActionKind = Literal["move", "pick", "place", "handoff"]

MAX_REQUEST_ID = 128


class Endpoint(Strict):
    """A start or target: exactly one of a semantic ``state`` or a world-frame object ``pose``."""

    state: State | None = None
    pose: Pose | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> Endpoint:
        if (self.state is None) == (self.pose is None):
            raise ValueError("give exactly one of 'state' or 'pose'")
        return self


class CostModel(Strict):
    """Arc costs; the defaults are the contract's (and the paper's reference implementation)."""

    move: NonNegative = 1.0
    transition: NonNegative = 2.0
    quality_weight: NonNegative = 0.0
    """Adds ``quality_weight * (1 - quality)`` of the receiving grasp to a transition."""


class ArcRef(Strict):
    source: State
    target: State


class PlanRequest(Strict):
    request_id: Annotated[str, Field(max_length=MAX_REQUEST_ID)] | None = None
    object: Id
    start: Endpoint | None = None
    """Omitted: the latest object pose observed by the executor."""
    target: Endpoint
    level: Level = "semantic"
    execute: bool = False
    costs: CostModel | None = None
    exclude_arcs: Annotated[list[ArcRef], Field(max_length=MAX_ARCS)] = Field(default_factory=list)
    seed: int | None = None
    timeout_s: Positive | None = None
    start_joints: (
        Annotated[
            dict[Annotated[str, Field(max_length=MAX_NAME_LENGTH)], FiniteFloat],
            Field(max_length=MAX_JOINTS),
        ]
        | None
    ) = None
    """Robot joint positions (MJCF names) a cartesian plan starts from; omitted: the latest
    observed by the executor, else the scene's home configuration."""


class Action(Strict):
    """One simplified step of a semantic plan (Sec. IV-D).

    ``move``: ``start`` and ``end`` share end-effector and grasp, ``via`` lists the workspaces
    passed through. ``pick``/``place``/``handoff``: ``start`` is the giver's state, ``end`` the
    receiver's, both in the same workspace.
    """

    kind: ActionKind
    start: State
    end: State
    cost: NonNegative
    via: list[Id] = Field(default_factory=list)


class Plan(Strict):
    cost: NonNegative
    states: Annotated[list[State], Field(max_length=MAX_STEPS + 1)]
    actions: Annotated[list[Action], Field(max_length=MAX_STEPS)]
    cartesian: CartesianPlan | None = None
    filtered_arcs: Annotated[list[FilteredArc], Field(max_length=MAX_ARCS)] = Field(
        default_factory=list
    )


class ErrorInfo(Strict):
    code: ErrorCode
    message: str


class PlanReply(Strict):
    ok: bool
    request_id: str | None = None
    plan: Plan | None = None
    error: ErrorInfo | None = None
    timing_ms: dict[str, NonNegative] = Field(default_factory=dict)
    planner_id: str | None = None

    @model_validator(mode="after")
    def _consistent(self) -> PlanReply:
        if self.ok and (self.plan is None or self.error is not None):
            raise ValueError("an ok reply has a plan and no error")
        if not self.ok and self.error is None:
            raise ValueError("a failed reply has an error")
        return self


class ObjectInfo(Strict):
    id: Id
    grasps: int
    states: int
    arcs: int


class ServiceInfo(Strict):
    """What a planner serves (reply of ``PREFIX/info``)."""

    database: str
    database_version: str
    """SHA-256 of the loaded database content."""
    counts: dict[str, int]
    objects: list[ObjectInfo]
    version: str
    planner_id: str | None = None
    scene: str | None = None


class PlanPublication(Strict):
    """Published on ``PREFIX/plans/semantic`` (``plan.cartesian`` left out) and, when the plan
    has a cartesian part, on ``PREFIX/plans/cartesian`` (the whole plan), for every plan a
    planner produces."""

    request_id: str | None = None
    planner_id: str | None = None
    object: Id
    level: Level
    database_version: str
    plan: Plan
    execute: bool = False
