"""The derivation pipeline: a scene in, a ``baton-db/1`` database out, stage by stage.

``start`` builds the skeleton (the scene's objects with their shapes, its hands and
surfaces, one placeholder workspace per surface covering its top face); then
``grasps -> placements -> workspaces -> reachability -> transitions``, each a function
``(Context, Database) -> Database``. Everything that can be refused (unknown scene or
object, unsupported shape, a gripper too narrow for every face) is refused by ``start``
and the grasps stage, before any IK runs.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from baton.derive.context import Context
from baton.derive.grasps import derive_grasps
from baton.derive.mirror import mirror_hands, parse_mirror
from baton.derive.placements import derive_placements
from baton.derive.reachability import derive_reachability
from baton.derive.shapes import object_records
from baton.derive.transitions import derive_transitions
from baton.derive.workspaces import derive_workspaces, surface_grid
from baton.schemas.database import Database, GraspRecord
from baton.schemas.errors import SceneError

Stage = Callable[[Context, Database], Database]


def start(ctx: Context, objects: list[str] | None, name: str) -> Database:
    """The skeleton database of ``objects`` (default: all the scene binds)."""
    records = object_records(ctx.scene, objects)
    binding = ctx.scene.binding
    if not binding.hands:
        raise SceneError(f"scene {ctx.scene.name!r} has no hands")
    if not binding.surfaces:
        raise SceneError(f"scene {ctx.scene.name!r} has no support surface to place objects on")
    _ = ctx.grippers  # refuse a hand without a usable gripper now
    workspaces = []
    for surface in sorted(binding.surfaces):
        grid = surface_grid(ctx, surface)
        n, m = grid.shape
        z0 = float(grid.T_world_surface[2, 3])
        workspaces.append(
            {
                "id": f"{surface}_all",
                "name": f"{surface} (whole top, until workspaces are derived)",
                "polygon": [grid.corner_world(*c) for c in ((0, 0), (n, 0), (n, m), (0, m))],
                "z": (round(z0, 4), round(z0 + ctx.workspace.height, 4)),
            }
        )
    end_effectors = [
        {"id": h, "name": h.replace("_", " ").title(), "movable": True, "workspaces": []}
        for h in sorted(binding.hands)
    ] + [
        {"id": s, "name": s.replace("_", " ").title(), "movable": False, "workspaces": [f"{s}_all"]}
        for s in sorted(binding.surfaces)
    ]
    return Database.model_validate(
        {
            "format": "baton-db/1",
            "name": name,
            "description": (
                f"Derived by baton db derive from scene {ctx.scene.name!r} "
                f"(objects: {', '.join(r.id for r in records)})."
            ),
            "objects": [r.model_dump() for r in records],
            "end_effectors": end_effectors,
            "workspaces": workspaces,
            "derived": ctx.header("start", None),
        }
    )


def grasps_stage(ctx: Context, db: Database) -> Database:
    started = time.perf_counter()
    movable = {e.id: e.movable for e in db.end_effectors}
    multi = len(db.objects) > 1
    grasps: list[GraspRecord] = [g for g in db.grasps if not movable[g.end_effector]]
    grippers = {h: g for h, g in ctx.grippers.items() if movable.get(h)}
    mirror = None
    if ctx.grasp.mirror is not None:  # refused before anything is derived
        mirror = parse_mirror(ctx.grasp.mirror, sorted(grippers))
    refused = []
    for obj in db.objects:
        try:
            derived = derive_grasps(obj, grippers, ctx.grasp, ctx.report)
        except SceneError as exc:  # every object's said at once, not the first only
            refused.append(exc.message)
            continue
        for g in derived:
            grasps.append(g.model_copy(update={"id": f"{obj.id}.{g.id}"}) if multi else g)
    if refused:
        raise SceneError("; ".join(refused))
    if mirror is not None:
        grasps = mirror_hands(ctx.scene, db.objects, grasps, *mirror, ctx.report)
    ctx.report.timings["grasps"] = time.perf_counter() - started
    return _replace_grasps(ctx, db, grasps, "grasps")


def placements_stage(ctx: Context, db: Database) -> Database:
    started = time.perf_counter()
    movable = {e.id: e.movable for e in db.end_effectors}
    surfaces = [e.id for e in db.end_effectors if not e.movable]
    multi = len(db.objects) > 1
    grasps = [g for g in db.grasps if movable[g.end_effector]]
    for obj in db.objects:
        grasps.extend(
            derive_placements(obj, surfaces, ctx.report, prefix=f"{obj.id}." if multi else "")
        )
    ctx.report.timings["placements"] = time.perf_counter() - started
    return _replace_grasps(ctx, db, grasps, "placements")


def _replace_grasps(ctx: Context, db: Database, grasps: list[GraspRecord], stage: str) -> Database:
    ids = {g.id for g in grasps}
    clean = [
        g.model_copy(update={"transitions": [t for t in g.transitions if t.to in ids]})
        for g in grasps
    ]
    previous = db.derived.model_dump() if db.derived else None
    return Database.model_validate(
        {
            **db.model_dump(exclude={"grasps", "derived"}),
            "grasps": [g.model_dump() for g in clean],
            "derived": ctx.header(stage, previous),
        }
    )


STAGES: dict[str, Stage] = {
    "grasps": grasps_stage,
    "placements": placements_stage,
    "workspaces": derive_workspaces,
    "reachability": derive_reachability,
    "transitions": derive_transitions,
}


def derive(ctx: Context, objects: list[str] | None, name: str) -> Database:
    """Every stage in order, from the scene alone."""
    db = start(ctx, objects, name)
    started = time.perf_counter()
    for stage in STAGES.values():
        db = stage(ctx, db)
    ctx.report.timings["total"] = time.perf_counter() - started
    return db
