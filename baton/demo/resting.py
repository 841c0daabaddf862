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
from baton.transforms import Matrix, T_world_site, from_pose, inverse, make, rot_z, to_pose

__all__ = ["SAMPLE_MARGIN", "Placement", "RestingPlaces"]

log = logging.getLogger(__name__)

SAMPLE_MARGIN = 0.04
"""Drawn positions keep this far (m) inside their workspace's edges."""
CLEARANCE = 0.01
"""Drawn positions keep this far (m) from the other objects' footprints."""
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


def _inside(x: float, y: float, polygon: list[tuple[float, float]]) -> bool:
    inside = False
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def _distance_to_edges(x: float, y: float, polygon: list[tuple[float, float]]) -> float:
    best = math.inf
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        dx, dy = x2 - x1, y2 - y1
        t = max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy or 1.0)))
        best = min(best, math.hypot(x - (x1 + t * dx), y - (y1 + t * dy)))
    return best


def _footprints(scene: Scene, data: mujoco.MjData) -> dict[str, tuple[float, float, float]]:
    """(x, y, radius) of each of the scene's objects at home (``data``): its body's
    position and the radius of a sphere about the body that holds its geoms."""
    m = scene.model
    out = {}
    for oid, obj in sorted(scene.index.objects.items()):
        centre = data.xpos[obj.body]
        radius = max(
            (
                float(np.linalg.norm(data.geom_xpos[g] - centre)) + float(m.geom_rbound[g])
                for g in obj.geoms
            ),
            default=0.0,
        )
        out[oid] = (float(centre[0]), float(centre[1]), radius)
    return out


def room(
    workspace: WorkspaceRecord, margin: float, *, first: bool = False
) -> list[tuple[float, float]]:
    """Points of a grid over ``workspace``'s bounds inside it and ``margin`` from its edges
    (empty: no position keeps the margin there); ``first``: stop at the first one."""
    polygon = [(float(x), float(y)) for x, y in workspace.polygon or []]
    if len(polygon) < 3:
        return []
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    if min(max(xs) - min(xs), max(ys) - min(ys)) < 2 * margin:
        return []
    found = []
    for x in np.linspace(min(xs), max(xs), ROOM_GRID):
        for y in np.linspace(min(ys), max(ys), ROOM_GRID):
            if _inside(x, y, polygon) and _distance_to_edges(x, y, polygon) >= margin:
                found.append((float(x), float(y)))
                if first:
                    return found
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
        own = footprints.pop(object_id, None)
        self._radius = own[2] if own else 0.0
        self._others = list(footprints.values())
        surfaces = {e.id: e for e in db.end_effectors if not e.movable}
        roomy = {w.id for w in db.workspaces if room(w, SAMPLE_MARGIN, first=True)}
        narrow = sorted(w.id for w in db.workspaces if w.polygon and w.id not in roomy)
        if narrow:
            log.warning(
                "workspace(s) %s: no position %g m inside the edges; random pairs are not "
                "drawn there",
                ", ".join(narrow),
                SAMPLE_MARGIN,
            )
        workspaces = {w.id: w for w in db.workspaces if w.id in roomy}
        placements: list[Placement] = []
        for g in db.grasps:
            if g.object != object_id or g.end_effector not in surfaces:
                continue
            placement = self._placement(g, surfaces[g.end_effector].workspaces, workspaces)
            if placement is None:
                continue
            site = scene.index.surface(g.end_effector).frame_site
            placements.append(
                Placement(
                    g.id,
                    g.end_effector,
                    T_world_site(data, site),
                    placement[0],
                    placement[1],
                )
            )
        if not placements:
            raise DemoError(
                f"object {object_id!r} has no placement on a surface of database {db.name!r} "
                "with a workspace with a polygon (a table grasp with object_in_end_effector) "
                f"with room for a position {SAMPLE_MARGIN} m inside its edges; random pairs "
                "need one"
            )
        self.placements = tuple(placements)

    def _clear(self, x: float, y: float) -> bool:
        """The object at (x, y) keeps ``CLEARANCE`` from the other objects' footprints where
        the scene has them at home (a pair drawn on top of one failed as the planner's)."""
        return all(
            math.hypot(x - ox, y - oy) >= self._radius + r + CLEARANCE for ox, oy, r in self._others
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
            if (
                _inside(x, y, polygon)
                and _distance_to_edges(x, y, polygon) >= SAMPLE_MARGIN
                and self._clear(x, y)
            ):
                break
        else:  # a sliver of room: one of the grid points that keep the margin
            inner = [p for p in room(workspace, SAMPLE_MARGIN) if self._clear(*p)]
            if not inner:
                raise DemoError(
                    f"workspace {workspace.id!r} has no position {SAMPLE_MARGIN} m inside its "
                    "edges and clear of the other objects where the scene has them"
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
