"""The root of Baton's error tree.

Every error a user can cause is a :class:`BatonError` with a wire ``code`` from the
contract (``contracts/wire.md``), so the planner facade can turn it into an error reply
without guessing. Messages name the offending record and, where it helps, the valid
alternatives.
"""

from __future__ import annotations

from typing import Any, Literal

ErrorCode = Literal[
    "invalid_request",
    "unknown_object",
    "unknown_state",
    "pose_outside_workspaces",
    "no_matching_grasp",
    "no_plan",
    "geometric_failure",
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


class BatonError(Exception):
    """Root of all Baton errors."""

    code: ErrorCode = "internal"

    def __init__(self, message: str, *, details: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.details = details


class DatabaseError(BatonError):
    """A grasp database that cannot be read, validated or written."""

    code: ErrorCode = "invalid_request"


class SceneError(BatonError):
    """A scene (MJCF or binding) that does not load or does not match the database."""

    code: ErrorCode = "internal"


class InvalidRequest(BatonError):
    code: ErrorCode = "invalid_request"


class UnknownObject(BatonError):
    code: ErrorCode = "unknown_object"


class UnknownState(BatonError):
    code: ErrorCode = "unknown_state"


class PoseOutsideWorkspaces(BatonError):
    code: ErrorCode = "pose_outside_workspaces"


class NoMatchingGrasp(BatonError):
    code: ErrorCode = "no_matching_grasp"


class NoPlan(BatonError):
    code: ErrorCode = "no_plan"


class GeometricFailure(BatonError):
    code: ErrorCode = "geometric_failure"


class IKFailure(GeometricFailure):
    """Inverse kinematics found no accurate, collision-free solution."""


class PlanningTimeout(BatonError):
    code: ErrorCode = "timeout"


class Unavailable(BatonError):
    """No planner answered (service not running, wrong prefix or endpoint)."""

    code: ErrorCode = "unavailable"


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


class InvalidObservation(BatonError):
    """What the executor published on ``PREFIX/execution/state`` (used because the request
    left ``start`` / ``start_joints`` out) cannot be planned from: not the request's fault."""

    code: ErrorCode = "invalid_observation"


class PhysicsError(BatonError):
    """The simulation became unstable: a MuJoCo warning (bad qacc, contact buffer full, ...)
    or a non-finite state. Raised at the step boundary, as dm_control does."""

    code: ErrorCode = "internal"


class ExecutionRejected(BatonError):
    """A plan the executor will not run: malformed for the scene, or its start does not
    match the robot's and the object's current state, or the executor is busy."""

    code: ErrorCode = "invalid_request"
