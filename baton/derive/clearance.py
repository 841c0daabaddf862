"""Gripper clearances in the object's frame: to a support surface, and between two hands
holding the object at once (the paper's end-effector collision check, arms left out)."""

from __future__ import annotations

import numpy as np

from baton.derive.gripper import Gripper, gripper_distance, surface_distance
from baton.derive.poses import from_pose
from baton.schemas.database import GraspRecord


def approach_poses(grasp: GraspRecord, steps: int = 3) -> list[np.ndarray]:
    """T_object_site along the approach: every pose, with ``steps`` interpolated positions
    between consecutive ones (the rotation of the later pose)."""
    assert grasp.approach is not None
    poses = [from_pose(p) for p in grasp.approach]
    out = [poses[0]]
    for a, b in zip(poses, poses[1:], strict=False):
        for t in np.linspace(0.0, 1.0, steps + 2)[1:]:
            T = b.copy()
            T[:3, 3] = (1 - t) * a[:3, 3] + t * b[:3, 3]
            out.append(T)
    return out


def surface_clearance(gripper: Gripper, T_surface_object: np.ndarray, grasp: GraspRecord) -> float:
    """Smallest distance of the gripper to the surface along the grasp's approach, with the
    object resting at ``T_surface_object``."""
    return min(surface_distance(gripper, T_surface_object @ T) for T in approach_poses(grasp))


def pair_clearance(
    holder: Gripper, held: GraspRecord, mover: Gripper, moving: GraspRecord
) -> float:
    """Smallest distance between a gripper holding ``held`` and one coming in along
    ``moving``'s approach (both in the object frame)."""
    assert held.approach is not None
    T_hold = from_pose(held.approach[-1])
    return min(gripper_distance(holder, T_hold, mover, T) for T in approach_poses(moving))
