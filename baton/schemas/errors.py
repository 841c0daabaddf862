"""The root of Baton's error tree.

Every error a user can cause is a :class:`BatonError` with a wire ``code`` from the
contract (``contracts/wire.md``), so the planner facade can turn it into an error reply
without guessing. Messages name the offending record and, where it helps, the valid
alternatives.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar, Literal, get_args

if TYPE_CHECKING:
    from baton.schemas.cartesian import FilteredArc

ErrorCode = Literal[
    "invalid_request",
    "unknown_object",
    "unknown_state",
    "pose_outside_workspaces",
    "no_matching_grasp",
    "no_plan",
    "geometric_failure",
    "scene_mismatch",
    "timeout",
    "unavailable",
    "invalid_observation",
    "internal",
]

REQUEST_ERROR_CODES: frozenset[str] = frozenset(
    {
        "invalid_request",
        "unknown_object",
        "unknown_state",
        "pose_outside_workspaces",
        "no_matching_grasp",
    }
)
"""Codes caused by the request itself (``baton plan`` exits 2 for these, 1 otherwise)."""


_BY_CODE: dict[str, type[BatonError]] = {}


class BatonError(Exception):
    """Root of all Baton errors.

    A subclass declared with ``wire_code=`` (``class NoPlan(BatonError, wire_code="no_plan")``)
    is THE class of that code: a client turns a wire error with that code back into it
    (:func:`error_class`). Exactly one class per code; other subclasses inherit their code or
    set ``code`` without claiming it.
    """

    code: ClassVar[ErrorCode] = "internal"

    def __init_subclass__(cls, *, wire_code: ErrorCode | None = None, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if wire_code is not None:
            if wire_code in _BY_CODE:
                raise TypeError(
                    f"{cls.__name__} and {_BY_CODE[wire_code].__name__} both claim wire code "
                    f"{wire_code!r}"
                )
            cls.code = wire_code
            _BY_CODE[wire_code] = cls

    def __init__(self, message: str, *, details: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.details = details


class DatabaseError(BatonError):
    """A grasp database that cannot be read, validated or written."""

    code: ClassVar[ErrorCode] = "invalid_request"


class SceneError(BatonError):
    """A scene (MJCF or binding) that does not load or does not match the database."""

    code: ClassVar[ErrorCode] = "internal"


class SceneMismatch(SceneError, wire_code="scene_mismatch"):
    """The scene and the database do not fit: an end-effector, object or surface of the
    database (or of a request) that the scene binding does not bind."""


class DemoError(SceneError):
    """A scene's demo file (``demo.yaml``) that is missing, malformed, or does not fit its
    scene or database."""


class InvalidRequest(BatonError, wire_code="invalid_request"):
    """A request that is malformed or inconsistent (the message says which field)."""


class CostsError(InvalidRequest):
    """A cost model (``--costs``, a database's ``costs:``) that is not valid: names the
    cost and the known ones."""


class UnknownChoice(InvalidRequest, ValueError):
    """A name that is not one of a registry's (a motion planner, ...); the message lists the
    known names. A ValueError too, so pydantic validators report it as a validation error."""


class UnknownObject(BatonError, wire_code="unknown_object"):
    """An object id the database does not have (the message lists the known ones)."""


class UnknownState(BatonError, wire_code="unknown_state"):
    """A state the object's semantic graph does not have."""


class PoseOutsideWorkspaces(BatonError, wire_code="pose_outside_workspaces"):
    """A pose that lies in no workspace (the message names the closest)."""


class NoMatchingGrasp(BatonError, wire_code="no_matching_grasp"):
    """A pose that no grasp of the workspace explains (the message names the closest)."""


class NoPlan(BatonError, wire_code="no_plan"):
    """No semantic plan connects the start and the target."""


class GeometricFailure(BatonError, wire_code="geometric_failure"):
    """A plan or step with no feasible geometric realisation."""


class IKFailure(GeometricFailure):
    """Inverse kinematics found no accurate, collision-free solution."""


class ArcInfeasible(GeometricFailure):
    """One arc of a semantic plan has no feasible geometric realisation (``arc`` names it
    and the reason); the planner facade filters the arc and searches again."""

    def __init__(self, arc: FilteredArc, *, details: dict[str, Any] | None = None) -> None:
        super().__init__(arc.detail, details=details)
        self.arc = arc


class PlanningTimeout(BatonError, wire_code="timeout"):
    """The request's deadline passed (or it was cancelled) before a plan was found."""


class Unavailable(BatonError, wire_code="unavailable"):
    """No planner answered (service not running, wrong prefix or endpoint), or the replica
    could not take the request (overloaded, shutting down)."""


MotionFailureReason = Literal["collision", "no_path", "timeout"]
"""Why a joint-space motion failed; a subset of ``baton.schemas.cartesian.FailureReason``."""


class MotionFailure(GeometricFailure):
    """A collision-free joint path between two configurations was not found."""

    reason: MotionFailureReason = "no_path"


class InvalidEndpoint(MotionFailure):
    """The start or the goal configuration is itself invalid (in collision or out of limits)."""

    reason: MotionFailureReason = "collision"

    def __init__(
        self,
        message: str,
        *,
        which: Literal["start", "goal"],
        details: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(message, details=details)
        self.which = which


class NoPathFound(MotionFailure):
    """The motion planner gave up: ``reason`` is ``no_path`` (search effort exhausted,
    the problem is likely infeasible) or ``timeout`` (the time budget ran out first)."""

    def __init__(
        self,
        message: str,
        *,
        reason: Literal["no_path", "timeout"],
        details: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(message, details=details)
        self.reason = reason


class MotionCancelled(NoPathFound):
    """Planning was stopped through its cancel event (reported with reason ``timeout``)."""

    def __init__(self, message: str, *, details: dict[str, Any] | None = None) -> None:
        super().__init__(message, reason="timeout", details=details)


class InvalidObservation(BatonError, wire_code="invalid_observation"):
    """What the executor published on ``PREFIX/execution/state`` (used because the request
    left ``start`` / ``start_joints`` out) cannot be planned from: not the request's fault."""


class PhysicsError(BatonError):
    """The simulation became unstable: a MuJoCo warning (bad qacc, contact buffer full, ...)
    or a non-finite state. Raised at the step boundary, as dm_control does."""

    code: ClassVar[ErrorCode] = "internal"


class ExecutionRejected(BatonError):
    """A plan the executor will not run: malformed for the scene, or its start does not
    match the robot's and the object's current state, or the executor is busy."""

    code: ClassVar[ErrorCode] = "invalid_request"


_BY_CODE["internal"] = BatonError


def error_class(code: str) -> type[BatonError]:
    """The error class of a wire code (:class:`BatonError`, i.e. ``internal``, if unknown)."""
    return _BY_CODE.get(code, BatonError)


def wire_codes() -> tuple[str, ...]:
    """Every code of :data:`ErrorCode`."""
    return get_args(ErrorCode)
