"""Where an object can rest, for random start/target pairs on any scene.

Everything comes from the database and the scene, nothing from one robot: the object's
placements are its grasps on non-movable end-effectors (surfaces), each with its resting
pose in the surface frame (``object_in_end_effector``); the surface frame in the world is
the binding's frame site, read from the scene's home configuration; the positions are drawn
inside the polygons of the workspaces the surface lists. A resting pose at world (x, y) is
``T_world_surface @ T(u, v, 0) @ R_z(yaw) @ T_surface_object``, (u, v) being (x, y) in the
surface frame.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.common import Pose
from baton.schemas.database import Database, GraspRecord, WorkspaceRecord
from baton.schemas.errors import DemoError
from baton.service.semantic.localize import signed_depth
from baton.transforms import Matrix, T_world_site, from_pose, inverse, make, rot_z, to_pose

__all__ = ["SAMPLE_MARGIN", "Placement", "RestingPlaces"]

log = logging.getLogger(__name__)

SAMPLE_MARGIN = 0.04
"""Drawn positions keep this far (m) inside their workspace's edges."""
CLEARANCE = 0.03
"""Drawn positions keep this far (m) from the other objects' footprints: room for a finger
and the planner's 1 cm collision margin (in a cluttered cell a sphere 1 and 1.5 cm from a
post had no plan, 2 cm and more had; at 1 cm such pairs were drawn and counted as planning
failures)."""
ROOM_GRID = 41
"""Points per side of the grid over a workspace's bounds where room for the margin is
looked for (a derived workspace may be one grid cell wide: no point keeps the margin)."""


@dataclass(frozen=True)
class Placement:
    """One way the object rests on one surface, and the workspaces it can rest in there."""

    grasp: str
    surface: str
    T_world_surface: Matrix
    T_surface_object: Matrix
    workspaces: tuple[WorkspaceRecord, ...]
    radius: float = 0.0
    """How far, across, the object reaches from the drawn point resting this way (m)."""


_ROUND_ENDS = (int(mujoco.mjtGeom.mjGEOM_CYLINDER), int(mujoco.mjtGeom.mjGEOM_CAPSULE))


def _reach(m: mujoco.MjModel, g: int, offset: np.ndarray, R: np.ndarray) -> float:
    """How far from the vertical line through a body's origin geom ``g`` reaches, the geom
    at ``offset`` from that origin and turned ``R`` (both in the world's axes)."""
    kind, size = int(m.geom_type[g]), m.geom_size[g]
    if kind == int(mujoco.mjtGeom.mjGEOM_SPHERE):
        return float(np.hypot(*offset[:2])) + float(size[0])
    if kind in _ROUND_ENDS:  # each end's circle reaches at most its radius sideways
        ends = (offset + R[:, 2] * size[1], offset - R[:, 2] * size[1])
        return max(float(np.hypot(*e[:2])) for e in ends) + float(size[0])
    centre, half = m.geom_aabb[g, :3], m.geom_aabb[g, 3:]  # a box about the geom, its frame
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    points = offset + (centre + corners * half) @ R.T
    return float(np.max(np.hypot(points[:, 0], points[:, 1])))


def _footprints(scene: Scene, data: mujoco.MjData) -> dict[str, tuple[float, float, float]]:
    """(x, y, radius) of each of the scene's objects at home (``data``): its body's
    position and how far from it its geoms reach, across (seen from above)."""
    m = scene.model
    out = {}
    for oid, obj in sorted(scene.index.objects.items()):
        centre = data.xpos[obj.body]
        radius = max(
            (
                _reach(m, g, data.geom_xpos[g] - centre, data.geom_xmat[g].reshape(3, 3))
                for g in obj.geoms
            ),
            default=0.0,
        )
        out[oid] = (float(centre[0]), float(centre[1]), radius)
    return out


def _resting_radius(scene: Scene, object_id: str, R_world_object: np.ndarray) -> float:
    """How far, across, the object's geoms reach from its origin when it rests turned
    ``R_world_object`` (any turn about the vertical keeps it)."""
    m = scene.model
    obj = scene.index.objects.get(object_id)
    if obj is None:
        return 0.0
    reach = 0.0
    for g in obj.geoms:
        R_body_geom = np.empty(9)
        mujoco.mju_quat2Mat(R_body_geom, m.geom_quat[g])
        R = R_world_object @ R_body_geom.reshape(3, 3)
        reach = max(reach, _reach(m, g, R_world_object @ m.geom_pos[g], R))
    return reach


def room(workspace: WorkspaceRecord, margin: float) -> list[tuple[float, float]]:
    """Points of a grid over ``workspace``'s bounds inside it and ``margin`` from its edges
    (empty: no position keeps the margin there)."""
    polygon = [(float(x), float(y)) for x, y in workspace.polygon or []]
    if len(polygon) < 3:
        return []
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    if min(max(xs) - min(xs), max(ys) - min(ys)) < 2 * margin:
        return []
    found = []
    for x in np.linspace(min(xs), max(xs), ROOM_GRID):
        for y in np.linspace(min(ys), max(ys), ROOM_GRID):
            if signed_depth(polygon, x, y) >= margin:
                found.append((float(x), float(y)))
    return found


class RestingPlaces:
    """The placements of one object in one database on one scene."""

    def __init__(self, db: Database, scene: Scene, object_id: str) -> None:
        objects = sorted(o.id for o in db.objects)
        if object_id not in objects:
            raise DemoError(
                f"database {db.name!r} has no object {object_id!r}; its objects: "
                f"{', '.join(objects)}"
            )
        self.object = object_id
        data = scene.make_data()
        footprints = _footprints(scene, data)
        footprints.pop(object_id, None)
        self._others = list(footprints.values())
        surfaces = {e.id: e for e in db.end_effectors if not e.movable}
        rooms = {w.id: room(w, SAMPLE_MARGIN) for w in db.workspaces}
        narrow = sorted(w.id for w in db.workspaces if w.polygon and not rooms[w.id])
        if narrow:
            log.warning(
                "workspace(s) %s: no position %g m inside the edges; random pairs are not "
                "drawn there",
                ", ".join(narrow),
                SAMPLE_MARGIN,
            )
        workspaces = {w.id: w for w in db.workspaces if rooms[w.id]}
        placements: list[Placement] = []
        for g in db.grasps:
            if g.object != object_id or g.end_effector not in surfaces:
                continue
            placement = self._placement(g, surfaces[g.end_effector].workspaces, workspaces)
            if placement is None:
                continue
            T_world_surface = T_world_site(data, scene.index.surface(g.end_effector).frame_site)
            T_surface_object, listed = placement
            R = T_world_surface[:3, :3] @ T_surface_object[:3, :3]
            # the drawn point is the surface frame's; the object's origin may sit off it
            off = float(np.hypot(T_surface_object[0, 3], T_surface_object[1, 3]))
            radius = off + _resting_radius(scene, object_id, R)
            roomy = tuple(w for w in listed if any(self._clear(*p, radius) for p in rooms[w.id]))
            crowded = [w.id for w in listed if w not in roomy]
            if crowded:
                log.warning(
                    "workspace(s) %s: no position %g m inside the edges and %g m clear of "
                    "the other objects where the scene has them, for %s resting as %s "
                    "(%.3f m across from its origin); random pairs are not drawn there",
                    ", ".join(crowded),
                    SAMPLE_MARGIN,
                    CLEARANCE,
                    object_id,
                    g.id,
                    radius,
                )
            if roomy:
                placements.append(
                    Placement(
                        g.id, g.end_effector, T_world_surface, T_surface_object, roomy, radius
                    )
                )
        if not placements:
            raise DemoError(
                f"object {object_id!r} has no placement on a surface of database {db.name!r} "
                "with a workspace with a polygon (a table grasp with object_in_end_effector) "
                f"with room for a position {SAMPLE_MARGIN} m inside its edges and clear of the "
                "other objects where the scene has them; random pairs need one"
            )
        self.placements = tuple(placements)
        self._rooms = rooms

    def _clear(self, x: float, y: float, radius: float) -> bool:
        """The object at (x, y), ``radius`` across, keeps ``CLEARANCE`` from the other
        objects where the scene has them at home (a pair drawn on top of one failed as the
        planner's)."""
        return all(
            math.hypot(x - ox, y - oy) >= radius + r + CLEARANCE for ox, oy, r in self._others
        )

    @staticmethod
    def _placement(
        g: GraspRecord, listed: list[str], workspaces: dict[str, WorkspaceRecord]
    ) -> tuple[Matrix, tuple[WorkspaceRecord, ...]] | None:
        if g.object_in_end_effector is None:
            return None
        chosen = tuple(
            w for w in workspaces.values() if w.id in listed and w.polygon and len(w.polygon) >= 3
        )
        if not chosen:
            return None
        return from_pose(g.object_in_end_effector), chosen

    def sample(
        self,
        rng: np.random.Generator,
        placement: Placement,
        workspace: WorkspaceRecord,
    ) -> Pose:
        """A resting pose in ``workspace`` (:data:`SAMPLE_MARGIN` from its edges), turned
        about the surface normal by a random angle."""
        polygon = [(float(x), float(y)) for x, y in workspace.polygon or []]
        if len(polygon) < 3:
            raise DemoError(f"workspace {workspace.id!r} has no polygon")
        xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
        for _ in range(1000):
            x, y = rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))
            if signed_depth(polygon, x, y) >= SAMPLE_MARGIN and self._clear(x, y, placement.radius):
                break
        else:  # a sliver of room: one of the grid points that keep the margin
            points = self._rooms.get(workspace.id) or room(workspace, SAMPLE_MARGIN)
            inner = [p for p in points if self._clear(*p, placement.radius)]
            if not inner:  # the placement's workspaces all have some (see __init__)
                raise DemoError(
                    f"workspace {workspace.id!r} has no position {SAMPLE_MARGIN} m inside its "
                    f"edges and clear of the other objects where the scene has them, for "
                    f"{self.object} resting as {placement.grasp}"
                )
            x, y = inner[int(rng.integers(len(inner)))]
        yaw = float(rng.uniform(-math.pi, math.pi))
        T_ws = placement.T_world_surface
        local = inverse(T_ws) @ np.array([x, y, T_ws[2, 3], 1.0])
        T_world_object = (
            T_ws
            @ make(translation=(float(local[0]), float(local[1]), 0.0))
            @ make(rotation=rot_z(yaw))
            @ placement.T_surface_object
        )
        return to_pose(T_world_object)
