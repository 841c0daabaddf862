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

import math
from dataclasses import dataclass

import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.common import Pose
from baton.schemas.database import Database, GraspRecord, WorkspaceRecord
from baton.schemas.errors import DemoError
from baton.transforms import Matrix, T_world_site, from_pose, inverse, make, rot_z, to_pose

__all__ = ["Placement", "RestingPlaces"]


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
        surfaces = {e.id: e for e in db.end_effectors if not e.movable}
        workspaces = {w.id: w for w in db.workspaces}
        data = scene.make_data()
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
                "with two workspaces with polygons (a table grasp with object_in_end_effector); "
                "random pairs need one"
            )
        self.placements = tuple(placements)

    @staticmethod
    def _placement(
        g: GraspRecord, listed: list[str], workspaces: dict[str, WorkspaceRecord]
    ) -> tuple[Matrix, tuple[WorkspaceRecord, ...]] | None:
        if g.object_in_end_effector is None:
            return None
        chosen = tuple(
            w for w in workspaces.values() if w.id in listed and w.polygon and len(w.polygon) >= 3
        )
        if len(chosen) < 2:
            return None
        return from_pose(g.object_in_end_effector), chosen

    def sample(
        self,
        rng: np.random.Generator,
        placement: Placement,
        workspace: WorkspaceRecord,
        *,
        margin: float = 0.04,
    ) -> Pose:
        """A resting pose in ``workspace`` (``margin`` from its edges), turned about the
        surface normal by a random angle."""
        polygon = [(float(x), float(y)) for x, y in workspace.polygon or []]
        if len(polygon) < 3:
            raise DemoError(f"workspace {workspace.id!r} has no polygon")
        xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
        for _ in range(1000):
            x, y = rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))
            if _inside(x, y, polygon) and _distance_to_edges(x, y, polygon) >= margin:
                break
        else:
            raise DemoError(f"workspace {workspace.id!r} is too small for a margin of {margin} m")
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
