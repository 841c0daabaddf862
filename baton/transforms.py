"""Rigid transforms: the one vocabulary of the service, the executor and the viewer.

Names say their frames: ``T_a_b`` is the pose of frame b expressed in frame a (a 4x4
homogeneous NumPy matrix), so ``T_world_site = T_world_object @ T_object_site``; ``R_a_b`` is
its 3x3 rotation. Quaternions are (w, x, y, z), as in MuJoCo and the database, and every
quaternion operation goes through MuJoCo's own ``mju_*`` routines; nothing here writes a
quaternion formula by hand. :class:`Transform` is the immutable value type of the same
algebra, for the seams where a hashable, validated pose is wanted (IK targets, attached
objects).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt
from numpy.typing import NDArray

from baton.schemas.common import Pose

if TYPE_CHECKING:
    import mujoco
else:

    class _MujocoOnFirstUse:
        """MuJoCo, imported when a quaternion routine first needs it (a semantic plan of
        states never does; the import takes a tenth of a second), then in its place."""

        def __getattr__(self, name: str) -> Any:
            import mujoco as module

            globals()["mujoco"] = module
            return getattr(module, name)

    mujoco = _MujocoOnFirstUse()

__all__ = [
    "Matrix",
    "QuaternionWXYZ",
    "T_world_body",
    "T_world_site",
    "Transform",
    "axis_angle_quat",
    "from_pos_quat",
    "from_pose",
    "inverse",
    "make",
    "matrix_to_quat",
    "pose_from_arrays",
    "quat_angle",
    "quat_conjugate",
    "quat_multiply",
    "quat_normalized",
    "quat_rotate",
    "quat_to_matrix",
    "rot_axis",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotation_angle",
    "to_pose",
    "translated",
    "up_in_frame",
]

Matrix = NDArray[np.float64]
QuaternionWXYZ = tuple[float, float, float, float]
QuatLike = npt.ArrayLike
"""A quaternion (w, x, y, z) as a tuple, list or array."""


# ---------------------------------------------------------------- quaternions
def quat_normalized(q: QuatLike) -> NDArray[np.float64]:
    """The unit quaternion of ``q`` with one canonical sign (w >= 0); ValueError if zero."""
    arr = np.array(q, dtype=np.float64).reshape(4)
    norm = float(np.linalg.norm(arr))
    if not math.isfinite(norm) or norm < 1e-12:
        raise ValueError(f"quaternion must be finite and non-zero, got {arr.tolist()}")
    mujoco.mju_normalize4(arr)
    if arr[0] < 0.0:
        arr = -arr
    return arr


def quat_to_matrix(q: QuatLike) -> Matrix:
    """``R_a_b`` of a unit quaternion ``q_a_b`` (MuJoCo's conversion)."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(q, dtype=np.float64).reshape(4))
    return mat.reshape(3, 3)


def matrix_to_quat(r: npt.ArrayLike) -> QuaternionWXYZ:
    """Unit quaternion (w >= 0) of a 3x3 rotation (MuJoCo's conversion)."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(r, dtype=np.float64).reshape(9))
    u = quat_normalized(q)
    return (float(u[0]), float(u[1]), float(u[2]), float(u[3]))


def quat_multiply(a: QuatLike, b: QuatLike) -> NDArray[np.float64]:
    """``q_a_c = q_a_b * q_b_c`` (rotation ``b`` applied first)."""
    out = np.zeros(4)
    mujoco.mju_mulQuat(
        out, np.asarray(a, dtype=np.float64).reshape(4), np.asarray(b, dtype=np.float64).reshape(4)
    )
    return out


def quat_conjugate(q: QuatLike) -> NDArray[np.float64]:
    """The inverse rotation of a unit quaternion."""
    out = np.zeros(4)
    mujoco.mju_negQuat(out, np.asarray(q, dtype=np.float64).reshape(4))
    return out


def quat_rotate(q: QuatLike, v: npt.ArrayLike) -> NDArray[np.float64]:
    """Vector ``v`` rotated by the unit quaternion ``q``."""
    out = np.zeros(3)
    mujoco.mju_rotVecQuat(
        out, np.asarray(v, dtype=np.float64).reshape(3), np.asarray(q, dtype=np.float64).reshape(4)
    )
    return out


def axis_angle_quat(axis: npt.ArrayLike, angle: float) -> NDArray[np.float64]:
    """Unit quaternion of a rotation of ``angle`` (rad) about ``axis`` (normalised here)."""
    a = np.array(axis, dtype=np.float64).reshape(3)
    norm = float(np.linalg.norm(a))
    if not math.isfinite(norm) or norm < 1e-12:
        raise ValueError(f"rotation axis must be finite and non-zero, got {a.tolist()}")
    out = np.zeros(4)
    mujoco.mju_axisAngle2Quat(out, a / norm, float(angle))
    return out


def quat_angle(a: QuatLike, b: QuatLike) -> float:
    """Angle (rad, in [0, pi]) of the rotation taking orientation ``a`` to ``b``."""
    ua, ub = quat_normalized(a), quat_normalized(b)
    dot = abs(float(np.dot(ua, ub)))
    return 2.0 * math.acos(min(1.0, dot))


# ---------------------------------------------------------------- 4x4 matrices
def make(rotation: npt.ArrayLike | None = None, translation: npt.ArrayLike | None = None) -> Matrix:
    """``T`` from a 3x3 rotation and a translation (identity and zero by default)."""
    t = np.eye(4)
    if rotation is not None:
        t[:3, :3] = np.asarray(rotation, dtype=np.float64).reshape(3, 3)
    if translation is not None:
        t[:3, 3] = np.asarray(translation, dtype=np.float64).reshape(3)
    return t


def from_pos_quat(position: npt.ArrayLike, quaternion_wxyz: QuatLike) -> Matrix:
    return make(quat_to_matrix(quaternion_wxyz), position)


def from_pose(pose: Pose) -> Matrix:
    return from_pos_quat(pose.position, pose.quaternion_wxyz)


def to_pose(t: Matrix) -> Pose:
    return Pose.model_construct(
        position=(float(t[0, 3]), float(t[1, 3]), float(t[2, 3])),
        quaternion_wxyz=matrix_to_quat(t[:3, :3]),
    )


def pose_from_arrays(position: npt.ArrayLike, quaternion_wxyz: QuatLike) -> Pose:
    """A validated ``Pose`` from MuJoCo arrays (``xpos``/``xquat``), w >= 0."""
    p = np.asarray(position, dtype=np.float64).reshape(3)
    q = quat_normalized(quaternion_wxyz)
    return Pose(
        position=(float(p[0]), float(p[1]), float(p[2])),
        quaternion_wxyz=(float(q[0]), float(q[1]), float(q[2]), float(q[3])),
    )


def inverse(t: Matrix) -> Matrix:
    """``T_b_a`` of ``T_a_b``."""
    r = t[:3, :3]
    out = np.eye(4)
    out[:3, :3] = r.T
    out[:3, 3] = -r.T @ t[:3, 3]
    return out


def rot_axis(axis: npt.ArrayLike, angle: float) -> Matrix:
    """3x3 rotation of ``angle`` about ``axis``."""
    return quat_to_matrix(axis_angle_quat(axis, angle))


def rot_x(theta: float) -> Matrix:
    return rot_axis((1.0, 0.0, 0.0), theta)


def rot_y(theta: float) -> Matrix:
    return rot_axis((0.0, 1.0, 0.0), theta)


def rot_z(theta: float) -> Matrix:
    return rot_axis((0.0, 0.0, 1.0), theta)


def translated(t: Matrix, offset: npt.ArrayLike) -> Matrix:
    """``t`` moved by a world-frame offset."""
    out = t.copy()
    out[:3, 3] = out[:3, 3] + np.asarray(offset, dtype=np.float64)
    return out


def rotation_angle(r: npt.ArrayLike) -> float:
    """Angle (rad, in [0, pi]) of a 3x3 rotation."""
    m = np.asarray(r, dtype=np.float64)
    return float(math.acos(max(-1.0, min(1.0, (float(np.trace(m)) - 1.0) / 2.0))))


def rotation_vector(r: npt.ArrayLike) -> NDArray[np.float64]:
    """Axis times angle (rad) of a 3x3 rotation of less than a half turn (zero for none);
    the angle by atan2, exact for small turns where ``acos`` of the trace is not."""
    m = np.asarray(r, dtype=np.float64)
    w = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    norm = float(np.linalg.norm(w))  # 2 sin(angle)
    if norm < 1e-15:
        return np.zeros(3)
    return w / norm * math.atan2(norm / 2.0, (float(np.trace(m)) - 1.0) / 2.0)


def up_in_frame(quaternion_wxyz: QuatLike) -> NDArray[np.float64]:
    """World +z expressed in frame b, for the orientation ``q_world_b``: R_world_b's third row."""
    return quat_to_matrix(quaternion_wxyz)[2].copy()


# ---------------------------------------------------------------- MuJoCo frames
def T_world_site(data: mujoco.MjData, site: int) -> Matrix:
    """World pose of a site after ``mj_kinematics``."""
    return make(data.site_xmat[site].reshape(3, 3), data.site_xpos[site])


def T_world_body(data: mujoco.MjData, body: int) -> Matrix:
    """World pose of a body after ``mj_kinematics``."""
    return make(data.xmat[body].reshape(3, 3), data.xpos[body])


# ---------------------------------------------------------------- the value type
Vector3 = tuple[float, float, float]


@dataclass(frozen=True)
class Transform:
    """A rigid transform ``T_a_b``: ``translation`` in metres, rotation as a unit quaternion
    (w, x, y, z, w >= 0). A thin immutable view of the functions above."""

    translation: Vector3 = (0.0, 0.0, 0.0)
    quaternion_wxyz: QuaternionWXYZ = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        t = tuple(float(v) for v in self.translation)
        if len(t) != 3 or not all(math.isfinite(v) for v in t):
            raise ValueError(f"translation must be 3 finite numbers, got {self.translation!r}")
        q = quat_normalized(self.quaternion_wxyz)
        object.__setattr__(self, "translation", t)
        object.__setattr__(
            self, "quaternion_wxyz", (float(q[0]), float(q[1]), float(q[2]), float(q[3]))
        )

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
        t = np.asarray(translation, dtype=float).reshape(3)
        return cls((float(t[0]), float(t[1]), float(t[2])), matrix_to_quat(rotation))

    @classmethod
    def from_homogeneous(cls, matrix: npt.ArrayLike) -> Transform:
        m = np.asarray(matrix, dtype=float)
        return cls.from_matrix(m[:3, :3], m[:3, 3])

    # ------------------------------------------------------------ views
    @property
    def position(self) -> NDArray[np.float64]:
        return np.array(self.translation)

    @property
    def quaternion(self) -> NDArray[np.float64]:
        return np.array(self.quaternion_wxyz)

    @property
    def rotation(self) -> Matrix:
        """The 3x3 rotation matrix."""
        return quat_to_matrix(self.quaternion_wxyz)

    def homogeneous(self) -> Matrix:
        return from_pos_quat(self.translation, self.quaternion_wxyz)

    def to_pose(self) -> Pose:
        return Pose(position=self.translation, quaternion_wxyz=self.quaternion_wxyz)

    # ------------------------------------------------------------ algebra
    def __matmul__(self, other: Transform) -> Transform:
        """Composition: ``T_a_b @ T_b_c == T_a_c``."""
        return Transform(
            _vec3(self.apply(other.position)),
            _quat4(quat_multiply(self.quaternion_wxyz, other.quaternion_wxyz)),
        )

    def inverse(self) -> Transform:
        conj = quat_conjugate(self.quaternion_wxyz)
        return Transform(_vec3(quat_rotate(conj, -self.position)), _quat4(conj))

    def apply(self, points: npt.ArrayLike) -> NDArray[np.float64]:
        """Map points (shape (3,) or (n, 3)) from frame b to frame a."""
        pts = np.asarray(points, dtype=float)
        return pts @ self.rotation.T + self.position

    # ------------------------------------------------------------ distances
    def distance(self, other: Transform) -> float:
        """Distance between the two origins, in metres."""
        return float(np.linalg.norm(self.position - other.position))

    def angle_to(self, other: Transform) -> float:
        """Angle of the rotation taking this orientation to ``other``'s, in [0, pi]."""
        return quat_angle(self.quaternion_wxyz, other.quaternion_wxyz)


def _vec3(v: Sequence[float] | NDArray[np.float64]) -> Vector3:
    return (float(v[0]), float(v[1]), float(v[2]))


def _quat4(q: Sequence[float] | NDArray[np.float64]) -> QuaternionWXYZ:
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))
