"""Stage ``reachability``: a capability map by IK sampling, and the reachability table.

For every hand grasp, placement and workspace of the placement's surface: if the gripper
stays clear of the surface along the approach, sample ``positions`` object poses resting
in the workspace (``rotations`` about the normal each) and run the planner's reachability
check (approach, grasp and a 10 cm lift, each a collision-free IK solution). The share of
positions that succeed is recorded per (hand, grasp, placement, workspace) in the
``derived.capability`` header (the transitions stage turns it into picks and places).

A hand keeps a workspace when at least half of its grasps reach it (share >=
``threshold``), or when no hand would otherwise reach that workspace's surface (then the
hand whose grasps reaching it are the most); a grasp that misses one of its hand's kept workspaces is dropped, so every
node of the semantic graph can be made cartesian. A grasp's quality becomes its shape
quality times its mean share over the hand's workspaces (so run this stage on grasps with
shape qualities: the grasps or workspaces stage's output, or a hand-written file; on its
own output it would scale them twice).
"""

from __future__ import annotations

import math
import time
from collections import defaultdict

from baton.derive.cells import TableCell
from baton.derive.clearance import surface_clearance
from baton.derive.context import Context
from baton.derive.poses import from_pose
from baton.derive.quality import reach_quality
from baton.derive.tables import table_cell_db
from baton.schemas.database import (
    CapabilityRecord,
    Database,
    EndEffectorRecord,
    GraspRecord,
)
from baton.schemas.errors import SceneError


def derive_reachability(ctx: Context, db: Database) -> Database:
    start = time.perf_counter()
    movable = {e.id: e.movable for e in db.end_effectors}
    ee_ws = {e.id: list(e.workspaces) for e in db.end_effectors}
    workspaces = {w.id: w for w in db.workspaces}
    tasks: list[TableCell] = []
    for obj in db.objects:
        placements = [g for g in db.grasps if g.object == obj.id and not movable[g.end_effector]]
        grasps = [g for g in db.grasps if g.object == obj.id and movable[g.end_effector]]
        if not placements:
            raise SceneError(f"object {obj.id!r} has no placements; run the placements stage")
        for g in grasps:
            if g.approach is None:
                raise SceneError(f"grasp {g.id!r} has no approach poses; reachability needs them")
            gripper = ctx.grippers[g.end_effector]
            for p in placements:
                assert p.object_in_end_effector is not None
                clearance = surface_clearance(gripper, from_pose(p.object_in_end_effector), g)
                if clearance < ctx.reach.margin:
                    ctx.report.drop(
                        "reachability",
                        f"{g.end_effector}/{g.id} on {p.id}",
                        f"gripper {_gap(clearance)} {p.end_effector} "
                        f"(margin {1000 * ctx.reach.margin:.0f} mm)",
                    )
                    continue
                # the hand's workspaces from the workspaces stage, if it assigned any
                candidates = [w for w in ee_ws[p.end_effector] if w in ee_ws[g.end_effector]]
                for wid in candidates or ee_ws[p.end_effector]:
                    ws = workspaces[wid]
                    if not ws.has_geometry:
                        raise SceneError(f"workspace {wid!r} has no polygon; derive workspaces")
                    tasks.append(
                        TableCell(
                            key=f"reach/{g.id}/{p.id}/{wid}",
                            db_json=table_cell_db(db, g.end_effector, g, p, ws),
                            hand=g.end_effector,
                            grasp=g.id,
                            workspace=wid,
                            positions=ctx.reach.positions,
                            rotations=ctx.reach.rotations,
                        )
                    )
    results = ctx.pool.run("reachability", tasks, ctx.progress)
    capability: list[CapabilityRecord] = []
    best: dict[tuple[str, str], dict[str, float]] = defaultdict(
        dict
    )  # (hand, grasp) -> ws -> share
    for task, r in zip(tasks, results, strict=True):
        ctx.report.count("IK solves", r.ik_solves)
        share = r.successes / r.samples if r.samples else 0.0
        _, _, placement, _ = task.key.split("/")
        capability.append(
            CapabilityRecord(
                end_effector=task.hand,
                grasp=task.grasp,
                workspace=task.workspace,
                placement=placement,
                fraction=round(share, 3),
                samples=r.samples,
            )
        )
        cell = best[(task.hand, task.grasp)]
        cell[task.workspace] = max(cell.get(task.workspace, 0.0), share)
        verdict = ctx.report.keep if share >= ctx.reach.threshold else ctx.report.drop
        verdict(
            "reachability",
            f"{task.hand}/{task.grasp} on {placement} in {task.workspace}",
            f"IK {r.successes}/{r.samples}",
        )
    grasps, end_effectors = _select(ctx, db, best)
    derived = (db.derived.model_dump() if db.derived else {}) | {
        "capability": [c.model_dump() for c in capability]
    }
    ctx.report.timings["reachability"] = time.perf_counter() - start
    return Database.model_validate(
        {
            **db.model_dump(exclude={"grasps", "end_effectors", "derived"}),
            "grasps": [g.model_dump() for g in grasps],
            "end_effectors": [e.model_dump() for e in end_effectors],
            "derived": ctx.header("reachability", derived),
        }
    )


def _reach_lost_surfaces(
    ctx: Context,
    db: Database,
    best: dict[tuple[str, str], dict[str, float]],
    grasps_of: dict[str, list[str]],
    kept_ws: dict[str, list[str]],
) -> None:
    """A surface none of whose workspaces any hand keeps, though some grasps reach one
    (the only hand reaching a tray, with most of its grasps made for the table): the hand
    whose grasps reaching it also reach its other workspaces are the most keeps it, and
    its other grasps are dropped; else the surface could not be used at all."""
    thr = ctx.reach.threshold
    hands = [e.id for e in db.end_effectors if e.movable]
    for surface in (e for e in db.end_effectors if not e.movable):
        if any(w in kept_ws[h] for h in hands for w in surface.workspaces):
            continue
        options = []
        for h in hands:
            for w in surface.workspaces:
                wanted = [*kept_ws[h], w]
                fit = [
                    g
                    for g in grasps_of.get(h, [])
                    if all(best[(h, g)].get(x, 0.0) >= thr for x in wanted)
                ]
                if fit:
                    options.append((len(fit), h, w))
        if not options:
            continue
        n, h, w = max(options, key=lambda o: (o[0], o[1], o[2]))
        kept_ws[h].append(w)
        ctx.report.keep(
            "reachability",
            f"{h} in {w}",
            f"only {n}/{len(grasps_of[h])} of its grasps reach it, kept: no hand would reach "
            f"surface {surface.id} otherwise (its grasps that miss it are dropped)",
        )


def _select(
    ctx: Context, db: Database, best: dict[tuple[str, str], dict[str, float]]
) -> tuple[list[GraspRecord], list[EndEffectorRecord]]:
    thr = ctx.reach.threshold
    kept_ws: dict[str, list[str]] = {}
    grasps_of: dict[str, list[str]] = defaultdict(list)
    for hand, gid in best:
        grasps_of[hand].append(gid)
    for e in db.end_effectors:
        if not e.movable:
            kept_ws[e.id] = list(e.workspaces)
            continue
        gids = grasps_of.get(e.id, [])
        counts = {
            w.id: sum(best[(e.id, g)].get(w.id, 0.0) >= thr for g in gids) for w in db.workspaces
        }
        need = max(1, math.ceil(len(gids) / 2))
        kept_ws[e.id] = [w for w, n in counts.items() if n >= need]
        for w, n in counts.items():
            item = f"{e.id} in {w}"
            if n >= need:
                ctx.report.keep("reachability", item, f"{n}/{len(gids)} grasps reach it")
            elif n:
                ctx.report.drop("reachability", item, f"only {n}/{len(gids)} grasps reach it")
    _reach_lost_surfaces(ctx, db, best, grasps_of, kept_ws)
    grasps = []
    movable = {e.id: e.movable for e in db.end_effectors}
    for g in db.grasps:
        if not movable[g.end_effector]:
            grasps.append(g)
            continue
        shares = best.get((g.end_effector, g.id), {})
        ws = kept_ws[g.end_effector]
        missing = [w for w in ws if shares.get(w, 0.0) < thr]
        if not ws or missing:
            ctx.report.drop(
                "reachability",
                f"{g.end_effector}/{g.id}",
                f"misses {', '.join(missing) or 'every workspace'} of its hand",
            )
            continue
        mean = sum(shares[w] for w in ws) / len(ws)
        quality = reach_quality(g.quality or 1.0, mean)
        grasps.append(g.model_copy(update={"quality": quality}))
    kept = {g.id for g in grasps}
    grasps = [
        g.model_copy(update={"transitions": [t for t in g.transitions if t.to in kept]})
        for g in grasps
    ]
    end_effectors = [e.model_copy(update={"workspaces": kept_ws[e.id]}) for e in db.end_effectors]
    return grasps, end_effectors


def _gap(distance: float) -> str:
    """A signed distance as words: "5 mm from" (apart), "55 mm into" (sunk in)."""
    mm = round(1000 * abs(distance))
    return f"{mm} mm into" if distance < 0 else f"{mm} mm from"
