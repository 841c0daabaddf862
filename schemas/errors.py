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
