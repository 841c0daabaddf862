"""The 3D scene from the MJCF: every body's geoms as Rerun primitives, posed by kinematics."""

from __future__ import annotations

import time
from collections.abc import Iterable

import numpy as np
import rerun as rr

from baton.viewer import entities
from baton.viewer.colors import Rgba, from_unit_rgba
from baton.viewer.kinematics import GeomSpec, SceneModel
from baton.viewer.timelines import at_wall

PLANE_HALF_EXTENT = 2.0
"""Half-extent drawn for an infinite MJCF plane (size 0)."""


def xyzw(quat_wxyz: Iterable[float]) -> list[float]:
    """Rerun quaternions are (x, y, z, w); ours and MuJoCo's are (w, x, y, z)."""
    w, x, y, z = quat_wxyz
    return [x, y, z, w]


def quaternion(quat_wxyz: Iterable[float]) -> rr.Quaternion:
    return rr.Quaternion(xyzw=xyzw(quat_wxyz))


def geom_archetype(geom: GeomSpec, color: Rgba | None = None) -> rr.AsComponents:
    """The Rerun primitive of one MJCF geom, in the geom's own frame."""
    c = color if color is not None else from_unit_rgba(geom.rgba)
    sx, sy, sz = geom.size
    if geom.kind == "box":
        return rr.Boxes3D(half_sizes=[[sx, sy, sz]], colors=[c], fill_mode="Solid")
    if geom.kind == "plane":
        hx = sx if sx > 0 else PLANE_HALF_EXTENT
        hy = sy if sy > 0 else PLANE_HALF_EXTENT
        return rr.Boxes3D(half_sizes=[[hx, hy, 0.0]], colors=[c], fill_mode="Solid")
    if geom.kind == "capsule":
        # MuJoCo: centred on the geom frame along z; Rerun: from the translation along +z.
        return rr.Capsules3D(
            lengths=[2 * sy], radii=[sx], translations=[[0, 0, -sy]], colors=[c], fill_mode="Solid"
        )
    if geom.kind == "cylinder":
        return rr.Cylinders3D(
            lengths=[2 * sy], radii=[sx], centers=[[0, 0, 0]], colors=[c], fill_mode="Solid"
        )
    if geom.kind == "sphere":
        return rr.Ellipsoids3D(half_sizes=[[sx, sx, sx]], colors=[c], fill_mode="Solid")
    if geom.kind == "ellipsoid":
        return rr.Ellipsoids3D(half_sizes=[[sx, sy, sz]], colors=[c], fill_mode="Solid")
    assert geom.kind == "mesh" and geom.mesh_vertices is not None
    return rr.Mesh3D(
        vertex_positions=geom.mesh_vertices,
        triangle_indices=geom.mesh_faces,
        albedo_factor=c,
    )


def log_geoms(
    rec: rr.RecordingStream,
    parent: str,
    geoms: Iterable[GeomSpec],
    *,
    color: Rgba | None = None,
    static: bool = True,
) -> int:
    """Log geoms under ``parent`` (a body frame), each with its pose in that frame."""
    n = 0
    for geom in geoms:
        path = f"{parent}/{entities.part(geom.name)}"
        rec.log(
            path,
            rr.Transform3D(
                translation=geom.pos_in_body, quaternion=quaternion(geom.quat_wxyz_in_body)
            ),
            geom_archetype(geom, color),
            static=static,
        )
        n += 1
    return n


def log_scene(
    rec: rr.RecordingStream, scene: SceneModel, *, wall_time: float | None = None
) -> None:
    """Log the scene in its reference pose: fixed bodies static, moving ones at the wall
    time the viewer learnt of the scene, not on ``sim_time`` (a viewer started mid-execution
    showed the home pose from sim time 0 to the first real frame, a pose that never was:
    outside trial); the first execution state puts them on ``sim_time``."""
    rec.log(entities.WORLD, rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    bodies = list(scene.body_names)
    qpos = scene.default_qpos()[None, :]
    poses = scene.body_poses(qpos, bodies)
    changing = set(scene.moving_bodies) | set(scene.free_bodies)
    at_wall(rec, time.time() if wall_time is None else wall_time)
    for i, body in enumerate(bodies):
        transform = rr.Transform3D(
            translation=poses.positions[0, i], quaternion=quaternion(poses.quats_wxyz[0, i])
        )
        rec.log(entities.scene_body(body), transform, static=body not in changing)
    for body in bodies:
        log_geoms(rec, entities.scene_body(body), scene.geoms([body]))


def log_body_columns(
    rec: rr.RecordingStream,
    bodies: list[str],
    positions: np.ndarray,
    quats_wxyz: np.ndarray,
    time_columns: list[rr.TimeColumn],
) -> None:
    """Body world poses over time, one ``send_columns`` per body: arrays (n, len(bodies), 3|4)."""
    for i, body in enumerate(bodies):
        rec.send_columns(
            entities.scene_body(body),
            indexes=time_columns,
            columns=rr.Transform3D.columns(
                translation=positions[:, i, :],
                quaternion=quats_wxyz[:, i, [1, 2, 3, 0]],
            ),
        )
