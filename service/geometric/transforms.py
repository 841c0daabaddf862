"""Rigid transforms as 4x4 homogeneous matrices, and conversions to and from ``Pose``.

Names say their frames: ``T_a_b`` is the pose of frame b expressed in frame a, so
``T_world_site = T_world_object @ T_object_site``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from schemas.common import Pose

Matrix = NDArray[np.float64]


def quat_to_matrix(q: tuple[float, float, float, float] | NDArray[np.float64]) -> Matrix:
    """3x3 rotation of a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(c) for c in q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quat(r: Matrix) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z), w >= 0, of a 3x3 rotation (Shepperd's method)."""
    m = r
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = (0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = ((m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s)
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s)
    n = math.sqrt(sum(c * c for c in q))
    sign = -1.0 if q[0] < 0 else 1.0
    return (sign * q[0] / n, sign * q[1] / n, sign * q[2] / n, sign * q[3] / n)


def from_pose(pose: Pose) -> Matrix:
    t = np.eye(4)
    t[:3, :3] = quat_to_matrix(pose.quaternion_wxyz)
    t[:3, 3] = pose.position
    return t


def to_pose(t: Matrix) -> Pose:
    return Pose.model_construct(
        position=(float(t[0, 3]), float(t[1, 3]), float(t[2, 3])),
        quaternion_wxyz=matrix_to_quat(t[:3, :3]),
    )


def make(rotation: Matrix | None = None, translation: NDArray[np.float64] | None = None) -> Matrix:
    t = np.eye(4)
    if rotation is not None:
        t[:3, :3] = rotation
    if translation is not None:
        t[:3, 3] = translation
    return t


def inverse(t: Matrix) -> Matrix:
    r = t[:3, :3]
    out = np.eye(4)
    out[:3, :3] = r.T
    out[:3, 3] = -r.T @ t[:3, 3]
    return out


def rot_z(theta: float) -> Matrix:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_axis(axis: NDArray[np.float64], angle: float) -> Matrix:
    """Rotation of ``angle`` about a unit ``axis`` (Rodrigues)."""
    a = axis / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def translated(t: Matrix, offset: NDArray[np.float64] | tuple[float, float, float]) -> Matrix:
    """``t`` moved by a world-frame offset."""
    out = t.copy()
    out[:3, 3] = out[:3, 3] + np.asarray(offset, dtype=np.float64)
    return out


def rotation_angle(r: Matrix) -> float:
    """Angle (rad) of a 3x3 rotation."""
    return float(math.acos(max(-1.0, min(1.0, (np.trace(r) - 1.0) / 2.0))))
