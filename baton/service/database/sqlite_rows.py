"""Rebuild a :class:`~baton.schemas.database.Database` from the rows of a compiled SQLite file."""

from __future__ import annotations

import json
import sqlite3
from collections import defaultdict
from typing import Any

from baton.schemas import database as schema
from baton.schemas.database import Database


def database_from_rows(conn: sqlite3.Connection, meta: dict[str, str]) -> Database:
    """Every table of ``conn`` as a Database, each record validated by pydantic.

    The cross-record rules (:func:`baton.schemas.database.reference_problems`) are not re-run:
    the schema's keys, foreign keys and trigger enforce the same rules in SQLite, and the
    content hash (checked by the caller) catches any edit made without them.
    """
    build = _Validated()

    vertices: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for wid, x, y in conn.execute(
        "SELECT workspace, x, y FROM workspace_vertices ORDER BY workspace, idx"
    ):
        vertices[wid].append((x, y))
    reach: dict[str, list[str]] = defaultdict(list)
    for eid, wid in conn.execute(
        "SELECT end_effector, workspace FROM reachability ORDER BY end_effector, ord"
    ):
        reach[eid].append(wid)
    neighbours: dict[str, set[str]] = defaultdict(set)
    for a, b in conn.execute("SELECT workspace_a, workspace_b FROM adjacency"):
        neighbours[a].add(b)
        neighbours[b].add(a)
    approach: dict[str, list[Any]] = defaultdict(list)
    for gid, *pose in conn.execute(
        "SELECT grasp, px, py, pz, qw, qx, qy, qz FROM approach_poses ORDER BY grasp, step"
    ):
        approach[gid].append(build.pose(pose))
    hand: dict[str, list[float]] = defaultdict(list)
    for gid, value in conn.execute("SELECT grasp, value FROM hand_closures ORDER BY grasp, step"):
        hand[gid].append(value)
    transitions: dict[str, list[Any]] = defaultdict(list)
    for source, target, cost in conn.execute(
        "SELECT source, target, cost FROM transitions ORDER BY source, ord"
    ):
        transitions[source].append(build.record(schema.TransitionRecord, to=target, cost=cost))

    objects = [
        build.record(schema.ObjectRecord, id=oid, name=name, shape=build.shape(row))
        for oid, name, *row in conn.execute(
            "SELECT id, name, shape_type, radius, height, size_x, size_y, size_z, mesh_path "
            "FROM objects ORDER BY ord"
        )
    ]
    end_effectors = [
        build.record(
            schema.EndEffectorRecord,
            id=eid,
            name=name,
            movable=bool(movable),
            workspaces=reach[eid],
        )
        for eid, name, movable in conn.execute(
            "SELECT id, name, movable FROM end_effectors ORDER BY ord"
        )
    ]
    ws_rows = conn.execute("SELECT id, name, z_min, z_max FROM workspaces ORDER BY ord").fetchall()
    order = {row[0]: i for i, row in enumerate(ws_rows)}
    workspaces = [
        build.record(
            schema.WorkspaceRecord,
            id=wid,
            name=name,
            adjacent=sorted(neighbours[wid], key=order.__getitem__),
            polygon=vertices.get(wid),
            z=(z_min, z_max) if z_min is not None else None,
        )
        for wid, name, z_min, z_max in ws_rows
    ]
    grasps = [
        build.record(
            schema.GraspRecord,
            id=gid,
            object=obj,
            end_effector=eid,
            name=name,
            transitions=transitions[gid],
            quality=quality,
            approach=approach.get(gid),
            object_in_end_effector=build.pose(oie) if oie[0] is not None else None,
            hand=hand.get(gid),
        )
        for gid, obj, eid, name, quality, *oie in conn.execute(
            "SELECT id, object, end_effector, name, quality, "
            "oie_px, oie_py, oie_pz, oie_qw, oie_qx, oie_qy, oie_qz FROM grasps ORDER BY ord"
        )
    ]
    return build.database(
        format=meta["format"],
        name=meta["name"],
        description=meta.get("description"),
        objects=objects,
        end_effectors=end_effectors,
        workspaces=workspaces,
        grasps=grasps,
        costs=json.loads(meta["costs"]) if "costs" in meta else None,
        derived=json.loads(meta["derived"]) if "derived" in meta else None,
    )


class _Validated:
    """Builds plain dicts and validates the whole database at the end."""

    def record(self, model: type[Any], **fields: Any) -> Any:
        return fields

    def pose(self, row: list[float]) -> Any:
        return {"position": row[:3], "quaternion_wxyz": row[3:]}

    def shape(self, row: list[Any]) -> Any:
        return _shape(row, lambda model, **kw: kw)

    def database(self, **fields: Any) -> Database:
        return Database.model_validate(fields, context={"skip_references": True})


def _shape(row: list[Any], make: Any) -> Any:
    kind, radius, height, sx, sy, sz, mesh = row
    if kind == "cylinder":
        return make(schema.CylinderShape, type=kind, radius=radius, height=height)
    if kind == "box":
        return make(schema.BoxShape, type=kind, size=(sx, sy, sz))
    if kind == "sphere":
        return make(schema.SphereShape, type=kind, radius=radius)
    if kind == "mesh":
        return make(schema.MeshShape, type=kind, path=mesh)
    return None
