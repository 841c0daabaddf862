"""Rigid transforms with explicit frames: ``T_a_b`` maps coordinates in frame b to frame a.

A small immutable value type for the geometric layer's seams (IK targets, attached
objects, grasp poses), converting to and from the wire ``Pose`` and MuJoCo's
``xpos``/``xmat``. The quaternion is (w, x, y, z), as in MuJoCo and the database.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
import numpy.typing as npt

from baton.schemas.common import Pose

Vector3 = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]


def _unit(q: npt.ArrayLike) -> Quaternion:
    arr = np.asarray(q, dtype=float)
    norm = float(np.linalg.norm(arr))
    if not math.isfinite(norm) or norm < 1e-12:
        raise ValueError(f"quaternion must be finite and non-zero, got {arr.tolist()}")
    arr = arr / norm
    if arr[0] < 0.0:  # one canonical sign: w >= 0
        arr = -arr
    return (float(arr[0]), float(arr[1]), float(arr[2]), float(arr[3]))


@dataclass(frozen=True)
class Transform:
    """A rigid transform: ``translation`` in metres, rotation as a unit quaternion (w, x, y, z)."""

    translation: Vector3 = (0.0, 0.0, 0.0)
    quaternion_wxyz: Quaternion = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        t = tuple(float(v) for v in self.translation)
        if len(t) != 3 or not all(math.isfinite(v) for v in t):
            raise ValueError(f"translation must be 3 finite numbers, got {self.translation!r}")
        object.__setattr__(self, "translation", t)
        object.__setattr__(self, "quaternion_wxyz", _unit(self.quaternion_wxyz))

    # ------------------------------------------------------------ constructors
    @classmethod
    def identity(cls) -> Transform:
        return cls()

    @classmethod
    def from_pose(cls, pose: Pose) -> Transform:
        return cls(pose.position, pose.quaternion_wxyz)

    @classmethod
    def from_matrix(cls, rotation: npt.ArrayLike, translation: npt.ArrayLike) -> Transform:
        """From a 3x3 rotation matrix and a translation."""
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.asarray(rotation, dtype=float).reshape(9))
        t = np.asarray(translation, dtype=float)
        return cls((t[0], t[1], t[2]), (quat[0], quat[1], quat[2], quat[3]))

    @classmethod
    def from_homogeneous(cls, matrix: npt.ArrayLike) -> Transform:
        m = np.asarray(matrix, dtype=float)
        return cls.from_matrix(m[:3, :3], m[:3, 3])

    # ------------------------------------------------------------ views
    @property
    def position(self) -> np.ndarray:
        return np.array(self.translation)

    @property
    def quaternion(self) -> np.ndarray:
        return np.array(self.quaternion_wxyz)

    @property
    def rotation(self) -> np.ndarray:
        """The 3x3 rotation matrix."""
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, self.quaternion)
        return mat.reshape(3, 3)

    def homogeneous(self) -> np.ndarray:
        out = np.eye(4)
        out[:3, :3] = self.rotation
        out[:3, 3] = self.translation
        return out

    def to_pose(self) -> Pose:
        return Pose(position=self.translation, quaternion_wxyz=self.quaternion_wxyz)

    # ------------------------------------------------------------ algebra
    def __matmul__(self, other: Transform) -> Transform:
        """Composition: ``T_a_b @ T_b_c == T_a_c``."""
        quat = np.zeros(4)
        mujoco.mju_mulQuat(quat, self.quaternion, other.quaternion)
        return Transform(tuple(self.apply(other.position)), tuple(quat))  # type: ignore[arg-type]

    def inverse(self) -> Transform:
        conj = np.zeros(4)
        mujoco.mju_negQuat(conj, self.quaternion)
        moved = np.zeros(3)
        mujoco.mju_rotVecQuat(moved, -self.position, conj)
        return Transform(tuple(moved), tuple(conj))  # type: ignore[arg-type]

    def apply(self, points: npt.ArrayLike) -> np.ndarray:
        """Map points (shape (3,) or (n, 3)) from the source frame to the target frame."""
        pts = np.asarray(points, dtype=float)
        return pts @ self.rotation.T + self.position

    # ------------------------------------------------------------ distances
    def distance(self, other: Transform) -> float:
        """Distance between the two origins, in metres."""
        return float(np.linalg.norm(self.position - other.position))

    def angle_to(self, other: Transform) -> float:
        """Angle of the rotation taking this orientation to ``other``'s, in [0, pi]."""
        dot = abs(float(np.dot(self.quaternion, other.quaternion)))
        return 2.0 * math.acos(min(1.0, dot))
