"""Pose arithmetic of the executor: quaternions (w, x, y, z), pose errors modulo symmetry.

The monitor compares simulated object poses with the poses a plan expects. A cylinder looks
the same after any rotation about its axis and after a half turn about a diameter (its two
ends are alike), so its orientation error is the angle between the two axes, folded into
[0, pi/2]. An object without symmetry uses the full rotation angle.
"""

from __future__ import annotations

import math
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import NDArray

from baton.schemas.common import Pose

Vector = NDArray[np.float64]

Symmetry = Literal["none", "axis", "cylinder"]
"""``axis``: any rotation about the local z axis; ``cylinder``: that and a flip of the axis."""


class PoseError(NamedTuple):
    position_m: float
    orientation_rad: float

    def within(self, position_m: float, orientation_rad: float) -> bool:
        return self.position_m <= position_m and self.orientation_rad <= orientation_rad


def quat_to_matrix(q_wxyz: Vector | tuple[float, ...]) -> Vector:
    w, x, y, z = (float(c) for c in q_wxyz)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def quat_multiply(a: Vector | tuple[float, ...], b: Vector | tuple[float, ...]) -> Vector:
    aw, ax, ay, az = (float(c) for c in a)
    bw, bx, by, bz = (float(c) for c in b)
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def rotation_angle(a: Vector | tuple[float, ...], b: Vector | tuple[float, ...]) -> float:
    """Angle of the rotation taking orientation ``a`` to ``b`` (both unit quaternions)."""
    dot = abs(float(np.dot(np.asarray(a, dtype=float), np.asarray(b, dtype=float))))
    na = float(np.linalg.norm(a))
    nb = float(np.linalg.norm(b))
    return 2.0 * math.acos(min(1.0, dot / (na * nb)))


def axis_angle(a: Vector | tuple[float, ...], b: Vector | tuple[float, ...]) -> float:
    """Angle between the local z axes of two orientations."""
    za = quat_to_matrix(a)[:, 2]
    zb = quat_to_matrix(b)[:, 2]
    return math.acos(max(-1.0, min(1.0, float(np.dot(za, zb)))))


def orientation_error(
    a: Vector | tuple[float, ...], b: Vector | tuple[float, ...], symmetry: Symmetry
) -> float:
    if symmetry == "none":
        return rotation_angle(a, b)
    angle = axis_angle(a, b)
    if symmetry == "cylinder":
        angle = min(angle, math.pi - angle)
    return angle


def pose_error(actual: Pose, expected: Pose, symmetry: Symmetry) -> PoseError:
    dp = np.subtract(actual.position, expected.position)
    return PoseError(
        position_m=float(np.linalg.norm(dp)),
        orientation_rad=orientation_error(
            actual.quaternion_wxyz, expected.quaternion_wxyz, symmetry
        ),
    )


def pose_from_arrays(position: Vector, quaternion_wxyz: Vector) -> Pose:
    q = np.asarray(quaternion_wxyz, dtype=float)
    if q[0] < 0:
        q = -q  # one of the two equal quaternions, w >= 0, for readable messages
    return Pose(
        position=(float(position[0]), float(position[1]), float(position[2])),
        quaternion_wxyz=(float(q[0]), float(q[1]), float(q[2]), float(q[3])),
    )
