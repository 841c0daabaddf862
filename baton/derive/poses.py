"""4x4 homogeneous transforms for the derivation, and their conversion to database poses.

Kept local to the derivation (plain numpy, frame-explicit names ``T_a_b``: coordinates in
b to a) so the stages do not depend on the geometric layer's transform helpers.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from baton.schemas.common import Pose

DECIMALS = 6


def transform(rotation: np.ndarray | None = None, position: object = (0.0, 0.0, 0.0)) -> np.ndarray:
    T = np.eye(4)
    if rotation is not None:
        T[:3, :3] = rotation
    T[:3, 3] = np.asarray(position, dtype=float)
    return T


def frame(z: ArrayLike, x: ArrayLike) -> np.ndarray:
    """The rotation whose columns are x, y = z cross x, z (z and x orthonormalised)."""
    zu = np.asarray(z, dtype=float)
    zu = zu / np.linalg.norm(zu)
    xu = np.asarray(x, dtype=float)
    xu = xu - np.dot(xu, zu) * zu
    xu = xu / np.linalg.norm(xu)
    return np.column_stack([xu, np.cross(zu, xu), zu])


def rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def inverse(T: np.ndarray) -> np.ndarray:
    R, p = T[:3, :3], T[:3, 3]
    return transform(R.T, -R.T @ p)


def to_pose(T: np.ndarray) -> Pose:
    """A database pose (rounded: derived files stay readable and reproducible)."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(T[:3, :3]).reshape(9))
    if q[0] < 0 or (q[0] == 0 and next((c for c in q[1:] if abs(c) > 1e-12), 1.0) < 0):
        q = -q
    clean = [0.0 if abs(v) < 1e-12 else round(float(v), 8) for v in q]
    position = [0.0 if abs(v) < 1e-12 else round(float(v), DECIMALS) for v in T[:3, 3]]
    return Pose(position=tuple(position), quaternion_wxyz=tuple(clean))  # type: ignore[arg-type]


def from_pose(pose: Pose) -> np.ndarray:
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, np.asarray(pose.quaternion_wxyz, dtype=float))
    return transform(R.reshape(3, 3), pose.position)
