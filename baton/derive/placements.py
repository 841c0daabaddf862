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


MIN_TIP_ANGLE_DEG = 10.0
"""A resting pose is kept when the object must tilt at least this far about an edge of its
support before it tips over (a 40 cm bar stood on its 3 cm end tips past 4 degrees: placed
by a hand that lets go a little off level, it falls; outside trial). The Vito cylinder
upright tips past 19 degrees, a bottle of 7 cm by 25 cm past 16."""


def tipping(obj: ObjectRecord, name: str) -> tuple[float, float, float] | None:
    """(the tilt in radians past which the object resting as ``name`` tips over, the
    height of its centre (its shape's centre, the body frame's origin), the least reach of
    its support from under that centre), or None for a pose that rolls rather than tips (a
    sphere; a lying cylinder across its axis: the rolling friction warning's concern)."""
    shape = obj.shape
    if isinstance(shape, CylinderShape):
        if name == "upright":
            height, reach = shape.height / 2, shape.radius
        else:  # lying: it rolls across its axis; along it, it tips about an end
            height, reach = shape.radius, shape.height / 2
    elif isinstance(shape, BoxShape):
        axis = {"x": 0, "y": 1, "z": 2}[name[-1]]
        half = [s / 2 for s in shape.size]
        height = half[axis]
        reach = min(h for k, h in enumerate(half) if k != axis)
    else:
        return None
    return math.atan2(reach, height), height, reach


def _steady(
    obj: ObjectRecord, poses: dict[str, np.ndarray], report: Report, where: str
) -> set[str]:
    """The resting poses kept: those tipping past :data:`MIN_TIP_ANGLE_DEG` (each dropped
    one reported once). Every shape keeps one: a box on its largest face tips past 45
    degrees, a cylinder upright or lying past 45 by one or the other."""
    angles = {name: tipping(obj, name) for name in poses}
    steady = {n for n, a in angles.items() if a is None or math.degrees(a[0]) >= MIN_TIP_ANGLE_DEG}
    for name in sorted(set(poses) - steady):
        angle, height, reach = angles[name] or (0.0, 0.0, 0.0)
        report.drop(
            "placements",
            f"{where}{name}",
            f"tips over too easily: its centre {1e3 * height:.0f} mm up, its support reaching "
            f"{1e3 * reach:.0f} mm from under it, it tips past {math.degrees(angle):.1f} deg "
            f"(at least {MIN_TIP_ANGLE_DEG:g})",
        )
    return steady


def derive_placements(
    obj: ObjectRecord, surfaces: list[str], report: Report, *, prefix: str = ""
) -> list[GraspRecord]:
    out = []
    poses = resting_poses(obj)
    steady = _steady(obj, poses, report, f"{obj.id}/")
    for surface in sorted(surfaces):
        for name, T in poses.items():
            if name not in steady:
                continue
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
