"""Messages of the planner's wire contract (``contracts/wire.md``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_serializer, model_validator

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import (
    FiniteFloat,
    Id,
    NonNegative,
    Pose,
    Positive,
    Seed,
    State,
    Strict,
)
from baton.schemas.costs import CostModel
from baton.schemas.errors import ErrorCode
from baton.schemas.limits import MAX_ARCS, MAX_JOINTS, MAX_NAME_LENGTH, MAX_OBJECTS, MAX_STEPS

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
    """Overrides of the service's cost model, field by field: a field left out keeps the
    service's value (its ``--costs``, else the database's ``costs:``, else the contract's
    default). Serialised with only the fields set, so the JSON means what the model does."""
    exclude_arcs: Annotated[list[ArcRef], Field(max_length=MAX_ARCS)] = Field(default_factory=list)
    """Arcs (source state -> target state) the plan must not use, e.g. a handoff that failed
    in execution. A state the graph does not have is ``unknown_state``; a pair of known states
    that is no arc of the graph excludes nothing (it may have been one before a reload)."""
    seed: Seed | None = None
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
    obstacles: Annotated[dict[Id, Pose], Field(max_length=MAX_OBJECTS)] | None = None
    """Other objects of the scene at these world poses: fixed obstacles of a cartesian plan
    (the hands, the arms and the carried object keep clear of them). Omitted: the poses the
    executor last published for the scene's other objects (none without an executor); ``{}``:
    no obstacles."""

    @field_serializer("costs")
    def _only_the_costs_set(self, costs: CostModel | None) -> dict[str, float] | None:
        # All fields would turn a partial override into a full one on the other side.
        return None if costs is None else costs.model_dump(exclude_unset=True)

    @model_validator(mode="after")
    def _obstacles_are_other_objects(self) -> PlanRequest:
        if self.obstacles and self.object in self.obstacles:
            raise ValueError(
                f"obstacles name the planned object {self.object!r}; list the other objects"
            )
        return self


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


class LocalizedPose(Strict):
    """A start or target pose that lay in no workspace but within the planner's localisation
    tolerance of one, and was localised to that (nearest) workspace."""

    endpoint: Literal["start", "target"]
    state: State
    outside_m: NonNegative
    """How far outside the workspace's region the pose lies."""
    tolerance_m: NonNegative


class Plan(Strict):
    cost: NonNegative
    states: Annotated[list[State], Field(max_length=MAX_STEPS + 1)]
    actions: Annotated[list[Action], Field(max_length=MAX_STEPS)]
    cartesian: CartesianPlan | None = None
    filtered_arcs: Annotated[list[FilteredArc], Field(max_length=MAX_ARCS)] = Field(
        default_factory=list
    )
    localized: Annotated[list[LocalizedPose], Field(max_length=2)] = Field(default_factory=list)
    """Poses localised to a workspace they lie just outside (empty: none were)."""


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


MAX_RELOAD_ERROR = 500


class ReloadStatus(Strict):
    """The hot reload of a planner's database file, as ``PREFIX/info`` reports it.

    Times are Unix seconds. A changed file is loaded once it has been stable for
    ``settle_s`` (or at once when it was replaced by a rename); until then, and when it does
    not load, the planner keeps serving the database it has.
    """

    enabled: bool
    settle_s: NonNegative
    loaded_at: NonNegative
    """When the database being served was loaded."""
    reloads: Annotated[int, Field(ge=0)] = 0
    failures: Annotated[int, Field(ge=0)] = 0
    pending_since: NonNegative | None = None
    """A change was seen at this time and is waiting to settle (None: nothing pending)."""
    last_attempt_at: NonNegative | None = None
    last_result: Literal["loaded", "failed"] | None = None
    last_error: Annotated[str, Field(max_length=MAX_RELOAD_ERROR)] | None = None
    """Why the last attempt failed (the database's own error, file paths left out)."""
    missing_since: NonNegative | None = None
    """The database file has been missing since this time (the loaded one is still served);
    None: it is there."""


class TimeoutInfo(Strict):
    """How a service sets a plan's deadline: a request's ``timeout_s``, else ``default_s``,
    never more than ``max_s`` (None: no deadline without ``timeout_s`` / no cap)."""

    default_s: NonNegative | None = None
    max_s: NonNegative | None = None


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
    reload: ReloadStatus | None = None
    """The database hot reload (None: not served by a node, e.g. an in-process planner)."""
    localize_tolerance_m: NonNegative | None = None
    """How far outside every workspace a start or target pose may lie and still be localised
    to the nearest one (reported per plan in ``Plan.localized``)."""
    timeouts: TimeoutInfo | None = None
    """The service's planning deadlines (None: not served by a node)."""
    costs: CostModel | None = None
    """The default cost model of plans (the database's ``costs`` under the service's
    ``--costs``); a request's ``costs`` override it field by field. None: the contract's."""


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
