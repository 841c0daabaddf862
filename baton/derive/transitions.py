"""Stage ``transitions``: picks, places and handoffs between the derived grasps.

- Pick and place (a surface and a hand): kept when the reachability stage found the hand
  grasp feasible on that placement (share >= ``threshold``) in a workspace both the
  surface and the hand keep; both directions are written.
- Handoff (two hands): first the grippers alone, in the object frame: the receiver coming
  in along its approach must stay ``margin`` clear of the giver holding the object (FCL
  distance); then, in each workspace both hands keep, object poses in the air above it
  are sampled and both arms solved at once with collisions (the planner's handoff check).
  Kept when at least one sampled pose works.

Each kept transition's extra cost comes from its clearance and the two grasps' qualities
(:func:`baton.derive.quality.transition_cost`).
"""

from __future__ import annotations

import re
import time
from collections import defaultdict

import numpy as np

from baton.derive.cells import HandoffCell
from baton.derive.clearance import pair_clearance, surface_clearance
from baton.derive.context import Context
from baton.derive.poses import from_pose
from baton.derive.quality import transition_cost
from baton.derive.tables import handoff_cell_db
from baton.schemas.common import State
from baton.schemas.database import Database, GraspRecord, TransitionRecord
from baton.schemas.errors import SceneError


def derive_transitions(ctx: Context, db: Database) -> Database:
    start = time.perf_counter()
    if db.derived is None or not db.derived.capability:
        raise SceneError("the database has no capability map; run the reachability stage first")
    movable = {e.id: e.movable for e in db.end_effectors}
    ee_ws = {e.id: set(e.workspaces) for e in db.end_effectors}
    grasps = {g.id: g for g in db.grasps}
    arcs: dict[str, dict[str, float]] = defaultdict(dict)  # from -> to -> cost

    # ------------------------------------------------------------ picks and places
    for c in db.derived.capability:
        g, p = grasps.get(c.grasp), grasps.get(c.placement or "")
        if g is None or p is None or c.fraction < ctx.reach.threshold:
            continue
        if c.workspace not in ee_ws[g.end_effector] or c.workspace not in ee_ws[p.end_effector]:
            continue
        if g.id in arcs[p.id]:
            continue
        assert p.object_in_end_effector is not None
        clearance = surface_clearance(
            ctx.grippers[g.end_effector], from_pose(p.object_in_end_effector), g
        )
        cost = transition_cost(clearance, g.quality or 1.0, 1.0)
        arcs[p.id][g.id] = cost
        arcs[g.id][p.id] = cost
        ctx.report.keep(
            "transitions", f"{p.id} <-> {g.id}", f"pick/place in {c.workspace}, cost +{cost}"
        )

    # ------------------------------------------------------------ handoffs
    cells: list[HandoffCell] = []
    clearances: dict[tuple[str, str], float] = {}
    hand_grasps = sorted((g for g in db.grasps if movable[g.end_effector]), key=lambda g: g.id)
    workspaces = {w.id: w for w in db.workspaces}
    for giver in hand_grasps:
        for receiver in hand_grasps:
            if giver.object != receiver.object or giver.end_effector == receiver.end_effector:
                continue
            label = f"{giver.id} -> {receiver.id}"
            shared = sorted(ee_ws[giver.end_effector] & ee_ws[receiver.end_effector])
            if not shared:
                ctx.report.drop("transitions", label, "no workspace both hands reach")
                continue
            d = pair_clearance(
                ctx.grippers[giver.end_effector],
                giver,
                ctx.grippers[receiver.end_effector],
                receiver,
            )
            if d < ctx.reach.margin:
                gap = (
                    f"{1000 * d:.0f} mm apart" if d >= 0 else f"{-1000 * d:.0f} mm into each other"
                )
                ctx.report.drop(
                    "transitions",
                    label,
                    f"grippers {gap} (margin {1000 * ctx.reach.margin:.0f} mm)",
                )
                continue
            clearances[(giver.id, receiver.id)] = d
            for wid in shared:
                cells.append(
                    HandoffCell(
                        key=f"handoff/{giver.id}/{receiver.id}/{wid}",
                        db_json=handoff_cell_db(db, giver, receiver, workspaces[wid]),
                        giver=giver.id,
                        receiver=receiver.id,
                        workspace=wid,
                        samples=ctx.handoff.samples,
                        rotations=ctx.handoff.rotations,
                    )
                )
    results = ctx.pool.run("transitions", cells, ctx.progress)
    feasible: dict[tuple[str, str], list[str]] = defaultdict(list)
    for cell, r in zip(cells, results, strict=True):
        ctx.report.count("IK solves", r.ik_solves)
        if r.successes:
            feasible[(cell.giver, cell.receiver)].append(
                f"{cell.workspace} {r.successes}/{r.samples}"
            )
    for (a, b), d in clearances.items():
        label = f"{a} -> {b}"
        if not feasible[(a, b)]:
            ctx.report.drop("transitions", label, "no sampled handoff pose with collision-free IK")
            continue
        cost = transition_cost(d, grasps[a].quality or 1.0, grasps[b].quality or 1.0)
        arcs[a][b] = cost
        ctx.report.keep(
            "transitions",
            label,
            f"handoff, grippers {1000 * d:.0f} mm apart, IK {'; '.join(feasible[(a, b)])}, "
            f"cost +{cost}",
        )

    _report_unhanded(ctx, db, arcs, movable)
    _report_unjoined_rests(ctx, db, arcs, movable)
    out: list[GraspRecord] = []
    for g in db.grasps:
        ts = [TransitionRecord(to=to, cost=cost) for to, cost in sorted(arcs[g.id].items())]
        out.append(g.model_copy(update={"transitions": ts}))
    ctx.report.timings["transitions"] = time.perf_counter() - start
    previous = db.derived.model_dump()
    derived = Database.model_validate(
        {
            **db.model_dump(exclude={"grasps", "derived"}),
            "grasps": [g.model_dump() for g in out],
            "derived": ctx.header("transitions", previous),
        }
    )
    _report_stranded_rests(ctx, derived)
    return derived


def stranded_rests(db: Database) -> dict[str, list[State]]:
    """Per object, its resting states (a way it rests, in a workspace of its surface) no
    arc leaves or enters: no hand that grasps it from that rest reaches that workspace."""
    from baton.service.semantic.graph import SemanticGraph

    found: dict[str, list[State]] = {}
    for obj in db.objects:
        graph = SemanticGraph.build(db, obj.id)
        out_degree, movable = np.diff(graph.arc_indptr), graph.movable
        stranded = [
            graph.state(n)
            for n in range(graph.num_states)
            if not movable[n] and not out_degree[n] and not graph.in_degree[n]
        ]
        if stranded:
            found[obj.id] = stranded
    return found


def _report_stranded_rests(ctx: Context, db: Database) -> None:
    """Report :func:`stranded_rests`: every plan from or to the object resting so there is
    ``no_plan`` (a hand's side grasps dropped for missing one workspace left a lying
    cylinder on one side of a table with no hand to pick it; URDF trial)."""
    for obj, stranded in stranded_rests(db).items():
        shown = ", ".join(f"{s.grasp} in {s.workspace}" for s in stranded[:8])
        more = f", and {len(stranded) - 8} more" if len(stranded) > 8 else ""
        ctx.report.drop(
            "transitions",
            obj,
            f"{len(stranded)} of its resting states no hand picks it from or places it in "
            f"({shown}{more}): no hand whose grasp joins that rest reaches that workspace, so "
            "plans from or to the object resting so there are no_plan (the reachability "
            "stage says which hand grasps it dropped)",
        )


def _report_unhanded(
    ctx: Context, db: Database, arcs: dict[str, dict[str, float]], movable: dict[str, bool]
) -> None:
    """Report an object no hand grasp is left of, and one that got no handoff although
    several hands grasp it, with the grasps stage's option that may give it some (its defaults put a box's grasps at its faces'
    centres, and a cylinder's or a sphere's side grasps in one direction)."""
    hands_of: dict[str, set[str]] = defaultdict(set)
    handed: set[str] = set()
    hand_of = {g.id: g.end_effector for g in db.grasps}
    for g in db.grasps:
        if movable[g.end_effector]:
            hands_of[g.object].add(g.end_effector)
            if any(movable[hand_of[t]] for t in arcs[g.id]):
                handed.add(g.object)
    grasps_of: dict[str, list[str]] = defaultdict(list)
    for g in db.grasps:
        if movable[g.end_effector]:
            grasps_of[g.object].append(g.id)
    for obj in db.objects:
        if not hands_of[obj.id]:
            ctx.report.drop(
                "transitions",
                obj.id,
                "no hand grasp of this object is left (the grasps and reachability stages "
                "dropped every one, as they say): no hand can pick it up",
            )
            continue
        if obj.shape is None or obj.shape.type not in ("box", "cylinder", "sphere"):
            continue
        if len(hands_of[obj.id]) > 1 and obj.id not in handed:
            kind = obj.shape.type
            hint = _handoff_hint(kind, grasps_of[obj.id])
            ctx.report.drop(
                "transitions",
                obj.id,
                f"no handoff of this {kind} (the handoffs dropped say why)"
                + (f": {hint}" if hint else ""),
            )


def _handoff_hint(kind: str, grasps: list[str]) -> str | None:
    """The grasps stage's option that may give an object without a handoff some, read from
    the hand grasps it kept (their ids say the options: ``side_k_aM`` from several
    directions, ``x_from_py_zN`` at several places along a face), or None when it already
    had them (an outside trial was told to use the --angles 2 it had given)."""
    if kind == "box":
        if any(re.search(r"_z\d+(_|$)", g) for g in grasps):
            return None
        return (
            "grasps at its faces' centres only (the grasps stage's default) leave no room "
            "for a second gripper; derive its grasps with --box-positions 3 for grasps along "
            "each face too"
        )
    side = [g for g in grasps if re.search(r"(^|_)side(_|$)", g)]
    if not side:
        return (
            "no side grasp of it is left (the grasps and reachability stages say why), and "
            "two hands' top and base grasps never meet"
        )
    if any(re.search(r"_a\d+(_|$)", g) for g in side):
        return None
    return (
        "side grasps from one direction only (the grasps stage's --angles 1) meet; derive "
        "its grasps with --angles 2 or more"
    )


def _report_unjoined_rests(
    ctx: Context, db: Database, arcs: dict[str, dict[str, float]], movable: dict[str, bool]
) -> None:
    """Report an object whose resting grasps (the ways it rests on a surface) fall into
    groups no chain of transitions joins: no plan takes it from resting one way to resting
    another (a small box whose side grasps all touch the table is only ever picked from
    above, so it never changes the face it rests on; outside trial)."""
    group = {g.id: g.id for g in db.grasps}

    def root(g: str) -> str:
        while group[g] != g:
            group[g] = group[group[g]]
            g = group[g]
        return g

    for a, targets in arcs.items():
        for b in targets:
            group[root(a)] = root(b)
    for obj in db.objects:
        rests = [g.id for g in db.grasps if g.object == obj.id and not movable[g.end_effector]]
        groups: dict[str, list[str]] = defaultdict(list)
        for g in rests:
            groups[root(g)].append(g)
        if len(groups) < 2:
            continue
        shown = "; ".join(", ".join(members) for members in list(groups.values())[:6])
        more = f"; and {len(groups) - 6} more" if len(groups) > 6 else ""
        ctx.report.drop(
            "transitions",
            obj.id,
            f"its {len(rests)} resting grasps fall into {len(groups)} groups that no chain of "
            f"grasps joins ({shown}{more}): no plan takes it from resting as one group says "
            "to resting as another (no hand grasp picks it one way and places it the other; "
            "the grasps and reachability stages say which were dropped)",
        )
