"""Rigid transforms as 4x4 homogeneous matrices, and conversions to and from ``Pose``.

The matrix toolbox of the planning code's hot paths; ``frames.Transform`` is the immutable
value type at the kinematics/collision seams. Both convert quaternions with MuJoCo's own
routines.

Names say their frames: ``T_a_b`` is the pose of frame b expressed in frame a, so
``T_world_site = T_world_object @ T_object_site``.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from numpy.typing import NDArray

from baton.schemas.common import Pose

Matrix = NDArray[np.float64]


def quat_to_matrix(q: tuple[float, float, float, float] | NDArray[np.float64]) -> Matrix:
    """3x3 rotation of a unit quaternion (w, x, y, z) (MuJoCo's conversion)."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(q, dtype=np.float64))
    return mat.reshape(3, 3)


def matrix_to_quat(r: Matrix) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z), w >= 0, of a 3x3 rotation (MuJoCo's conversion)."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(r, dtype=np.float64).reshape(9))
    q /= np.linalg.norm(q)
    if q[0] < 0:
        q = -q
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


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
