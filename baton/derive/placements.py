"""Stage ``placements``: the object's stable resting poses on each support surface.

A placement is a grasp of the (non-movable) surface: ``object_in_end_effector`` is the
object's pose in the surface frame (origin on the surface, z along its normal). A box
rests on any of its six faces (``face_mz``: its -z face down), a cylinder upright or lying
on its side (upside down is the upright pose again, by the cylinder's end symmetry), a
sphere in one pose.
"""

from __future__ import annotations

import math

import numpy as np

from baton.derive.poses import to_pose, transform
from baton.derive.report import Report
from baton.schemas.database import BoxShape, CylinderShape, GraspRecord, ObjectRecord, SphereShape
from baton.schemas.errors import SceneError


def _rx(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def resting_poses(obj: ObjectRecord) -> dict[str, np.ndarray]:
    """T_surface_object of every stable resting pose, by name."""
    shape = obj.shape
    if isinstance(shape, CylinderShape):
        return {
            "upright": transform(position=(0.0, 0.0, shape.height / 2)),
            "lying": transform(_ry(math.pi / 2), (0.0, 0.0, shape.radius)),
        }
    if isinstance(shape, BoxShape):
        hx, hy, hz = (s / 2 for s in shape.size)
        return {
            "face_mz": transform(position=(0.0, 0.0, hz)),
            "face_pz": transform(_rx(math.pi), (0.0, 0.0, hz)),
            "face_mx": transform(_ry(-math.pi / 2), (0.0, 0.0, hx)),
            "face_px": transform(_ry(math.pi / 2), (0.0, 0.0, hx)),
            "face_my": transform(_rx(math.pi / 2), (0.0, 0.0, hy)),
            "face_py": transform(_rx(-math.pi / 2), (0.0, 0.0, hy)),
        }
    if isinstance(shape, SphereShape):
        return {"resting": transform(position=(0.0, 0.0, shape.radius))}
    raise SceneError(f"object {obj.id!r} has no shape with resting poses: {shape!r}")


def derive_placements(
    obj: ObjectRecord, surfaces: list[str], report: Report, *, prefix: str = ""
) -> list[GraspRecord]:
    out = []
    for surface in sorted(surfaces):
        for name, T in resting_poses(obj).items():
            gid = f"{prefix}{surface}_{name}"
            out.append(
                GraspRecord(
                    id=gid,
                    object=obj.id,
                    end_effector=surface,
                    name=gid,
                    object_in_end_effector=to_pose(T),
                )
            )
            report.keep("placements", f"{surface}/{gid}", f"rests at {T[2, 3]:.3f} m")
    return out
