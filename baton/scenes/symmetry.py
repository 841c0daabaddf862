"""One symmetry rule per object, used by the planner and by the executor's monitor alike.

An object's shape decides which of its frames are the same physical pose:

- ``box``: the half turns about its x, y and z axes (a cuboid looks the same after each);
- ``cylinder``: any rotation about its z axis, and a half turn about a diameter (its two
  ends are alike);
- ``sphere``: every rotation;
- ``none`` (a mesh, or no shape): only the identity.

The planner tries an object pose in the frames that keep the object's z axis where it is
(:meth:`Symmetry.upright_frames`: it rests on the same face), the monitor measures an
orientation error as the smallest angle to any symmetric frame
(:meth:`Symmetry.orientation_error`). Both come from the same :class:`Symmetry`, so a box
the planner grasped in its 180-degree-rotated frame is never read as "slipped".
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple, get_args

import numpy as np

from baton.schemas.common import Pose
from baton.schemas.errors import SceneError
from baton.schemas.scene import SymmetryKind
from baton.transforms import (
    Matrix,
    QuatLike,
    axis_angle_quat,
    make,
    quat_angle,
    quat_multiply,
    quat_to_matrix,
    rot_x,
    rot_z,
)

if TYPE_CHECKING:
    import mujoco
    from numpy.typing import NDArray

__all__ = ["PoseError", "Symmetry", "SymmetryKind", "pose_error"]

SYMMETRY_KINDS: tuple[str, ...] = get_args(SymmetryKind)


@functools.cache
def _half_turns() -> tuple[QuatLike, ...]:
    """A cuboid's half turns about its x, y and z axes (made on first use: no MuJoCo at
    import, for the planner's semantic side)."""
    return tuple(
        axis_angle_quat(axis, math.pi)
        for axis in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    )


_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])

_BOX_HALF_TURN_SIGNS = np.array(
    [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]]
)
"""A direction in the object frame after each of a cuboid's half turns (none, about x, y, z)."""


def _geom_kind(geom_type: int) -> SymmetryKind | None:
    import mujoco  # only here: the planner's semantic side uses Symmetry without MuJoCo

    kinds: dict[int, SymmetryKind] = {
        int(mujoco.mjtGeom.mjGEOM_BOX): "box",
        int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
        int(mujoco.mjtGeom.mjGEOM_CAPSULE): "cylinder",  # as round about its axis, ends alike
        int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    }
    return kinds.get(geom_type)


def _angle(a: NDArray[np.float64], b: NDArray[np.float64]) -> float:
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(np.dot(a, b)))


def _from_axis(v: NDArray[np.float64]) -> float:
    """The angle between ``v`` and the z axis, either way (0 .. pi/2); atan2, not acos:
    exact near the axis, where acos of a rounded 0.9999999999999999 is 1.5e-8."""
    return math.atan2(math.hypot(float(v[0]), float(v[1])), abs(float(v[2])))


class PoseError(NamedTuple):
    position_m: float
    orientation_rad: float

    def within(self, position_m: float, orientation_rad: float) -> bool:
        return self.position_m <= position_m and self.orientation_rad <= orientation_rad


@dataclass(frozen=True)
class Symmetry:
    """The symmetry group of one object's shape (see the module docstring)."""

    kind: SymmetryKind = "none"

    def __post_init__(self) -> None:
        if self.kind not in SYMMETRY_KINDS:
            raise SceneError(
                f"unknown symmetry {self.kind!r}; symmetries: {', '.join(SYMMETRY_KINDS)}"
            )

    # ------------------------------------------------------------ sources
    @classmethod
    def of_shape(cls, shape_type: str | None) -> Symmetry:
        """The rule of a database shape type (``box``, ``cylinder``, ``sphere``, ``mesh``)."""
        if shape_type in ("box", "cylinder", "sphere"):
            return cls(shape_type)  # type: ignore[arg-type]
        return cls("none")

    @classmethod
    def of_geoms(cls, model: mujoco.MjModel, geoms: list[int] | tuple[int, ...]) -> Symmetry:
        """The rule of an MJCF object: its one colliding geom's type, centred on the body."""
        colliding = [
            g for g in geoms if int(model.geom_contype[g]) or int(model.geom_conaffinity[g])
        ]
        if len(colliding) != 1:
            return cls("none")
        g = colliding[0]
        kind = _geom_kind(int(model.geom_type[g]))
        centred = np.allclose(model.geom_pos[g], 0.0) and np.allclose(model.geom_quat[g], _IDENTITY)
        return cls(kind) if kind is not None and centred else cls("none")

    # ------------------------------------------------------------ the planner's question
    def upright_frames(self, samples: int) -> list[Matrix]:
        """``T_object_frame`` of every frame about the object's z axis that is the same
        physical pose, nearest to the identity first: two for a box, ``samples`` evenly
        spaced ones for a cylinder or a sphere, the identity alone otherwise."""
        if self.kind == "none":
            return [np.eye(4)]
        count = 2 if self.kind == "box" else max(1, samples)
        steps = sorted(range(count), key=lambda i: min(i, count - i))
        return [make(rot_z(2 * math.pi * i / count)) for i in steps]

    def symmetric_frames(self, samples: int) -> list[Matrix]:
        """Every frame the planner may try for one physical pose: the upright frames, then
        (for a cylinder or a box) the same composed with a half turn about the object's x
        axis, which turns it end over end: the other end up, the same body in the same
        place. A lying cylinder can then be taken from either side; the monitor forgives
        the same turns."""
        upright = self.upright_frames(samples)
        if self.kind not in ("cylinder", "box"):
            return upright
        flip = make(rot_x(math.pi))
        return upright + [F @ flip for F in upright]

    # ------------------------------------------------------------ resting on a surface
    def up_error(self, up: NDArray[np.float64], rest_up: NDArray[np.float64]) -> float:
        """Smallest angle (rad) between two unit directions in the object frame (the world's
        up as the object sees it, and as a resting pose has it) over the frames that are the
        same physical pose: a lying cylinder rolled about its axis, or an upright one on its
        other end, rests as it did; a box turned half over rests as it did; a sphere always."""
        u = np.asarray(up, dtype=float)
        r = np.asarray(rest_up, dtype=float)
        if self.kind == "sphere":
            return 0.0
        if self.kind == "cylinder":  # only the angle to the axis counts, from either end
            return abs(_from_axis(u) - _from_axis(r))
        if self.kind == "box":
            return min(_angle(u * signs, r) for signs in _BOX_HALF_TURN_SIGNS)
        return _angle(u, r)

    # ------------------------------------------------------------ the monitor's question
    def orientation_error(self, actual: QuatLike, expected: QuatLike) -> float:
        """Smallest angle (rad) between ``actual`` and any frame symmetric to ``expected``."""
        if self.kind == "sphere":
            return 0.0
        if self.kind == "cylinder":
            za = quat_to_matrix(actual)[:, 2]
            zb = quat_to_matrix(expected)[:, 2]
            angle = math.acos(max(-1.0, min(1.0, float(np.dot(za, zb)))))
            return min(angle, math.pi - angle)
        best = quat_angle(actual, expected)
        if self.kind == "box":
            for turn in _half_turns():
                best = min(best, quat_angle(actual, quat_multiply(expected, turn)))
        return best

    def pose_error(self, actual: Pose, expected: Pose) -> PoseError:
        return pose_error(actual, expected, self)


def pose_error(actual: Pose, expected: Pose, symmetry: Symmetry) -> PoseError:
    """Position and orientation error of ``actual`` against ``expected``, modulo symmetry."""
    dp = np.subtract(actual.position, expected.position)
    return PoseError(
        position_m=float(np.linalg.norm(dp)),
        orientation_rad=symmetry.orientation_error(
            actual.quaternion_wxyz, expected.quaternion_wxyz
        ),
    )
