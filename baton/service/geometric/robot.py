"""What the semantic -> cartesian conversion needs of a robot, as one small interface.

The implementation (``baton/service/geometric/vito_robot.py``-style adapters) wraps the scene's
MuJoCo model, the mink IK and the FCL collision checker; the conversion never touches
those libraries directly.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from baton.transforms import Matrix

if TYPE_CHECKING:
    from baton.service.geometric.collision import CollisionReport

Vector = NDArray[np.float64]
Joints = Mapping[str, float]


@dataclass(frozen=True)
class Held:
    """The object held by a hand: its pose in the hand's end-effector site frame."""

    end_effector: str
    T_site_object: Matrix


@dataclass(frozen=True)
class ObjectPlacement:
    """Where the object is during a check: held by a hand, or free at a world pose."""

    object_id: str | None = None
    """The object (None: no object in the check)."""
    held: Held | None = None
    T_world_object: Matrix | None = None
    touching: frozenset[str] = frozenset()
    """Hands whose fingers may touch the object (grasping or releasing it)."""
    on_surface: bool = False
    """The object may touch the support surface (it rests on it or is just leaving it)."""
    obstacles: tuple[tuple[str, Matrix], ...] = ()
    """Other objects, fixed at these world poses (``T_world_object``), resting on surfaces."""


class RobotModel(Protocol):
    scene_name: str

    def hands(self) -> Sequence[str]:
        """Movable end-effector ids the robot has."""
        ...

    def arm_joints(self, end_effector: str) -> list[str]: ...

    def limits(self, joints: Sequence[str]) -> tuple[Vector, Vector]: ...

    def velocity_limits(self, joints: Sequence[str]) -> Vector: ...

    def home(self) -> dict[str, float]:
        """Arm joint positions of the home keyframe (every arm joint, by MJCF name)."""
        ...

    def site_pose(self, end_effector: str, q: Joints) -> Matrix:
        """World pose of the hand's end-effector site at joint positions ``q``."""
        ...

    def site_positions(
        self, end_effector: str, q: Joints, joints: Sequence[str], samples: Vector
    ) -> Vector:
        """World positions of the hand's site (n, 3) at each row of ``samples`` (values of
        ``joints``), every other joint at ``q``: ``site_pose`` many times, at once."""
        ...

    def site_frames(
        self, end_effector: str, q: Joints, joints: Sequence[str], samples: Vector
    ) -> tuple[Vector, Vector]:
        """As :meth:`site_positions`, with the site's world rotation matrices (n, 3, 3)."""
        ...

    def solve_ik(
        self,
        end_effector: str,
        T_world_site: Matrix,
        q_seed: Joints,
        rng: np.random.Generator,
        *,
        attempts: int = 4,
        placement: ObjectPlacement | None = None,
        why: list[str] | None = None,
    ) -> Vector | None:
        """Arm joints (in ``arm_joints`` order) putting the site at the pose, or None.

        With ``placement``, only solutions collision-free in that situation are accepted;
        ``why`` gets ``"collision"`` (accurate solutions, all in collision) or ``"ik"`` (none
        accurate) appended when there is none."""
        ...

    def validity(
        self, q_fixed: Joints, moving: Sequence[str], placement: ObjectPlacement
    ) -> Callable[[Vector], bool]:
        """A collision check over the ``moving`` joints, the others held at ``q_fixed``."""
        ...

    def colliding(self, q: Joints, placement: ObjectPlacement) -> CollisionReport | None:
        """What collides at ``q`` (the exact check: geom pairs closer than the margin, the
        closest), to say so in a failure's reason; None when the robot cannot tell."""
        ...

    def sweep_radii(self, joints: Sequence[str], placement: ObjectPlacement) -> Vector:
        """For each joint, a bound (any configuration) of how far from its axis the geometry
        it moves in ``placement`` reaches, held object included: a turn of ``dq`` moves no
        point more than its radius times ``dq``."""
        ...
