"""Types shared by every schema: identifiers, finite numbers, poses, semantic states."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    StringConstraints,
    field_validator,
)

ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_.-]{0,63}$"

Id = Annotated[str, StringConstraints(pattern=ID_PATTERN)]
"""A record id: a letter, then up to 63 of letters, digits, ``_``, ``.``, ``-``."""


def _finite(value: float) -> float:
    if not math.isfinite(value):
        raise ValueError(f"number must be finite, got {value!r}")
    return value + 0.0  # -0.0 becomes 0.0: SQLite does not keep the sign of zero


FiniteFloat = Annotated[float, AfterValidator(_finite)]
Vector2 = tuple[FiniteFloat, FiniteFloat]
Vector3 = tuple[FiniteFloat, FiniteFloat, FiniteFloat]
Vector4 = tuple[FiniteFloat, FiniteFloat, FiniteFloat, FiniteFloat]


class Strict(BaseModel):
    """Base of every schema model: unknown keys are errors, instances are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Pose(Strict):
    """A rigid pose: position in metres, orientation as a unit quaternion (w, x, y, z).

    The quaternion is normalised on validation; a zero quaternion is an error.
    """

    position: Vector3
    quaternion_wxyz: Vector4 = (1.0, 0.0, 0.0, 0.0)

    @field_validator("quaternion_wxyz")
    @classmethod
    def _normalise(cls, q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        norm = math.hypot(*q)  # scaled: no overflow to inf (1e300) or underflow to 0 on the way
        if not math.isfinite(norm):
            raise ValueError(f"quaternion norm overflows (not a finite number): {q!r}")
        if norm == 0.0:
            raise ValueError("quaternion must not be zero")
        if abs(norm - 1.0) <= 1e-15:
            return q  # already unit: keep it bit for bit, so validation is idempotent
        if norm < 1e-150:  # tiny (even subnormal) components: scale up first, exactly
            largest = max(abs(c) for c in q)
            q = (q[0] / largest, q[1] / largest, q[2] / largest, q[3] / largest)
            norm = math.hypot(*q)
        unit = (q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm)
        if abs(math.hypot(*unit) - 1.0) > 1e-9:  # an internal invariant of the scaling above
            raise ValueError(f"quaternion {q!r} cannot be normalised")
        return unit


class State(Strict):
    """A semantic state S(e, g, w): end-effector e holds the object with grasp g in workspace w."""

    end_effector: Id
    grasp: Id
    workspace: Id

    def __str__(self) -> str:
        return f"{self.end_effector}:{self.grasp}:{self.workspace}"

    @classmethod
    def parse(cls, text: str) -> State:
        """Parse the CLI form ``E:G:W``."""
        parts = text.split(":")
        if len(parts) != 3:
            raise ValueError(f"state {text!r} must be END_EFFECTOR:GRASP:WORKSPACE, e.g. e1:g3:w3")
        return cls(end_effector=parts[0], grasp=parts[1], workspace=parts[2])


# allow_inf_nan=False first: NaN (and -inf) is "Input should be a finite number", not a
# misleading "greater than or equal to 0"; _finite still turns -0.0 into 0.0.
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False), AfterValidator(_finite)]
Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False), AfterValidator(_finite)]
UnitInterval = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False), AfterValidator(_finite)]

MAX_COST = 1e9
"""The largest cost of one arc (or cost weight): a path of even 10^9 arcs sums to at most
1e18, far from overflow, so Dijkstra's sums stay finite and exact enough to compare."""
Cost = Annotated[float, Field(ge=0.0, le=MAX_COST, allow_inf_nan=False), AfterValidator(_finite)]
"""An arc cost or cost weight: finite, ``0 <= cost <= MAX_COST``."""

Seed = Annotated[int, Field(ge=0, le=2**63 - 1)]
"""A random seed: a non-negative 64-bit integer."""
