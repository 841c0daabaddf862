"""Stage ``workspaces``: segment each surface into a grid and merge cells by which hands
reach them.

Every cell of a surface's top face gets a signature, the set of hands that can pick the
object resting in it (one random position in the cell, ``rotations`` rotations about the
normal, the hand's best surface-clear grasp, the planner's IK with collisions). Cells out
of an arm's length are skipped without IK. Connected cells of one non-empty signature
form a region; a region's outline (or, if it has a hole or a pinch, its convex hull)
is a workspace polygon, regions sharing a cell edge are adjacent. Regions are named
by their lateral order as seen by the robot (``left``, ``middle``, ``right`` for three);
regions laid out along x instead (arms facing each other) by the hands that reach them.
Each surface is probed with the object resting on that surface. Across surfaces, a hand
that reaches workspaces on two of them carries the object between the two nearest it
reaches: those are made adjacent, so an object can be moved to another table.
"""

from __future__ import annotations

import time
from collections import Counter, deque
from dataclasses import dataclass
from itertools import combinations

import numpy as np

from baton.derive.cells import TableCell
from baton.derive.clearance import surface_clearance
from baton.derive.context import Context
from baton.derive.outline import cell_outline
from baton.derive.poses import from_pose
from baton.derive.tables import table_cell_db
from baton.polygons import convex_hull
from baton.schemas.database import Database, EndEffectorRecord, GraspRecord, WorkspaceRecord
from baton.schemas.errors import SceneError
from baton.service.semantic.localize import signed_depth

Cell = tuple[int, int]

PROBE_BORDER = 0.02
"""The inset of Reachability's polygon sampler."""

SIDE_PROBE_Z = 0.7072
"""A probe grasp whose approach has a vertical component below this (within 45 degrees of
horizontal) picks from the side."""
LATERAL_NAMES = {1: ["middle"], 2: ["left", "right"], 3: ["left", "middle", "right"]}


@dataclass(frozen=True)
class SurfaceGrid:
    surface: str
    T_world_surface: np.ndarray
    origin: tuple[float, float]
    """Surface-frame (x, y) of the grid's corner (0, 0)."""
    size: float
    shape: tuple[int, int]

    def corner_world(self, i: float, j: float) -> tuple[float, float]:
        local = np.array([self.origin[0] + i * self.size, self.origin[1] + j * self.size, 0.0, 1.0])
        world = self.T_world_surface @ local
        return (round(float(world[0]), 4), round(float(world[1]), 4))

    def cell_polygon(self, cell: Cell, shrink: float = 0.0) -> list[tuple[float, float]]:
        """The cell's corners in the world; ``shrink`` (0..0.5 of the cell) moves them in."""
        i, j = cell
        a, b = shrink, 1.0 - shrink
        return [self.corner_world(i + u, j + v) for u, v in ((a, a), (b, a), (b, b), (a, b))]


def surface_grid(ctx: Context, surface: str) -> SurfaceGrid:
    scene = ctx.scene
    binding = scene.surface(surface)
    model, data = scene.model, scene.make_data()
    site = model.site(binding.frame_site).id
    T = np.eye(4)
    T[:3, :3] = data.site_xmat[site].reshape(3, 3)
    T[:3, 3] = data.site_xpos[site]
    if abs(T[2, 2] - 1.0) > 1e-6:
        raise SceneError(f"surface {surface!r}: workspaces need a horizontal surface (z up)")
    gid = model.geom(binding.geom).id
    user = scene.user_binding.surfaces.get(surface) if scene.user_binding else None
    if int(model.geom_type[gid]) == 6 and (user is None or user.polygon is None):  # mjGEOM_BOX
        centre = np.linalg.inv(T) @ np.append(data.geom_xpos[gid], 1.0)
        half = model.geom_size[gid][:2]
    elif surface in scene.tops:  # a mesh or polygon: the top face the loader read
        top = scene.tops[surface]
        corners = np.array([[x, y, top.height, 1.0] for x, y in top.outline])
        local = (np.linalg.inv(T) @ corners.T).T[:, :2]
        lo, hi = local.min(axis=0), local.max(axis=0)
        centre, half = (lo + hi) / 2, (hi - lo) / 2
    else:
        raise SceneError(
            f"surface {surface!r}: geom {binding.geom!r} has no top face to be segmented"
        )
    n = np.maximum(1, np.floor(2 * half / ctx.workspace.cell).astype(int))
    origin = centre[:2] - n * ctx.workspace.cell / 2
    return SurfaceGrid(
        surface, T, (float(origin[0]), float(origin[1])), ctx.workspace.cell, (int(n[0]), int(n[1]))
    )


def arm_reach(ctx: Context, hand: str) -> tuple[np.ndarray, float]:
    """(world position of the first arm joint, an upper bound of the site's distance to it)."""
    scene = ctx.scene
    model, data = scene.model, scene.make_data()
    joints = [model.joint(j).id for j in scene.hand(hand).arm_joints]
    anchors = [data.xanchor[j].copy() for j in joints]
    site = data.site_xpos[model.site(scene.hand(hand).site).id]
    points = [*anchors, site]
    reach = sum(float(np.linalg.norm(b - a)) for a, b in zip(points, points[1:], strict=False))
    return anchors[0], reach


def probe_grasps(
    ctx: Context, db: Database, surface: str
) -> dict[str, list[tuple[GraspRecord, GraspRecord]]]:
    """Per hand: the (placement, grasp) pairs used to test the cells of ``surface``, in the
    order tried: the first object's first placement on that surface (the object resting on
    it, in its frame) with the hand's grasp clear of the surface whose approach is most
    nearly straight down (the one least sensitive to the object's rotation about the
    normal), then with its most nearly horizontal one, if that approach is within 45
    degrees of horizontal, for a hand that reached no cell from above (a surface high at the
    edge of an arm's reach, picked from the side). Empty when the object has no placement on the surface (reported)."""
    obj = db.objects[0].id
    if not any(g.object == obj and not _movable(db, g.end_effector) for g in db.grasps):
        raise SceneError(f"object {obj!r} has no placements; run the placements stage first")
    placements = [g for g in db.grasps if g.object == obj and g.end_effector == surface]
    if not placements:
        ctx.report.drop("workspaces", surface, f"object {obj!r} has no placement on it")
        return {}
    placement = placements[0]
    assert placement.object_in_end_effector is not None
    T_surface_object = from_pose(placement.object_in_end_effector)
    out = {}
    for hand, gripper in ctx.grippers.items():
        candidates = []
        for g in db.grasps:
            if g.object != obj or g.end_effector != hand or g.approach is None:
                continue
            if surface_clearance(gripper, T_surface_object, g) < ctx.reach.margin:
                continue
            T_surface_site = T_surface_object @ from_pose(g.approach[-1])
            candidates.append((float(T_surface_site[2, 2]), g.id, g))  # approach z, down = -1
        if not candidates:
            ctx.report.drop("workspaces", hand, f"no grasp clear of the surface in {placement.id}")
            continue
        down = min(candidates, key=lambda c: (c[0], c[1]))
        side = min(candidates, key=lambda c: (abs(c[0]), c[1]))
        out[hand] = [(placement, down[2])]
        if side is not down and abs(side[0]) < SIDE_PROBE_Z:
            out[hand].append((placement, side[2]))
    return out


def derive_workspaces(ctx: Context, db: Database) -> Database:
    start = time.perf_counter()
    surfaces = sorted(e.id for e in db.end_effectors if not e.movable)
    workspaces: list[WorkspaceRecord] = []
    found: list[_Found] = []
    reached: dict[str, list[str]] = {e.id: [] for e in db.end_effectors}
    unclear: list[tuple[str, str]] = []  # (hand, surface): no probe grasp clears the surface
    for surface in surfaces:
        grid = surface_grid(ctx, surface)
        probes = probe_grasps(ctx, db, surface)
        if any(g.end_effector == surface and g.object == db.objects[0].id for g in db.grasps):
            unclear += [(h, surface) for h in sorted(ctx.grippers) if h not in probes]
        signatures = _smooth(_signatures(ctx, db, grid, probes))
        kept = _merge_small(_regions(signatures), signatures, ctx)
        if probes and not kept:
            tried = "; ".join(
                f"{h} with {', '.join(g.id for _, g in p)}" for h, p in sorted(probes.items())
            )
            ctx.report.drop(
                "workspaces",
                surface,
                f"none of its {grid.shape[0] * grid.shape[1]} cells of {grid.size:g} m is "
                f"reached (in regions of --min-cells {ctx.workspace.min_cells} or more) by "
                f"any hand, the object resting as in {probes[next(iter(probes))][0][0].id}: "
                f"{tried}",
            )
        names = _names(grid, kept, surface, len(surfaces) > 1)
        for (cells, hands), wid in zip(kept, names, strict=True):
            outline = cell_outline(cells)
            if outline is not None:
                polygon = [grid.corner_world(*c) for c in outline]
            else:
                corners = [c for cell in cells for c in grid.cell_polygon(cell)]
                polygon = convex_hull(corners)
                ctx.report.keep("workspaces", wid, "outline not simple: convex hull used")
            z0 = float(grid.T_world_surface[2, 3])
            workspaces.append(
                WorkspaceRecord(
                    id=wid,
                    name=wid.replace("_", " ").title(),
                    adjacent=[
                        names[k]
                        for k, (other, _) in enumerate(kept)
                        if other is not cells and _touch(cells, other)
                    ],
                    polygon=polygon,
                    z=(round(z0, 4), round(z0 + ctx.workspace.height, 4)),
                )
            )
            found.append(_Found(wid, surface, polygon, hands))
            reached[surface].append(wid)
            for h in sorted(hands):
                reached[h].append(wid)
            ctx.report.keep(
                "workspaces", wid, f"{len(cells)} cells reached by {', '.join(sorted(hands))}"
            )
    if not workspaces:
        if unclear and len(unclear) == len(ctx.grippers) * len(surfaces):
            hand, surface = unclear[0]
            raise SceneError(
                f"no hand has a grasp of {db.objects[0].id!r} whose gripper clears a surface "
                f"by --margin {ctx.reach.margin:g} m with the object resting on it (e.g. "
                f"{hand} on {surface}); no workspace can be derived: check the tool frame's "
                "depth and the fingers' length"
            )
        raise SceneError("no surface cell is reached by any hand; no workspace can be derived")
    workspaces = _linked_across_surfaces(ctx, workspaces, found)
    end_effectors = [e.model_copy(update={"workspaces": reached[e.id]}) for e in db.end_effectors]
    ctx.report.timings["workspaces"] = time.perf_counter() - start
    return _with(ctx, db, workspaces, end_effectors)


@dataclass(frozen=True)
class _Found:
    """A workspace as derived: its surface, world polygon and the hands reaching it."""

    id: str
    surface: str
    polygon: list[tuple[float, float]]
    hands: frozenset[str]


def _linked_across_surfaces(
    ctx: Context, workspaces: list[WorkspaceRecord], found: list[_Found]
) -> list[WorkspaceRecord]:
    """Workspaces of different surfaces made adjacent where a hand carries the object from
    one to the other: per hand and pair of surfaces it reaches, the two nearest workspaces
    it reaches (on one surface, adjacency is the cells' shared edges)."""
    links: dict[frozenset[str], set[str]] = {}
    for hand in sorted({h for f in found for h in f.hands}):
        on: dict[str, list[_Found]] = {}
        for f in found:
            if hand in f.hands:
                on.setdefault(f.surface, []).append(f)
        for a, b in combinations(sorted(on), 2):
            near = min(
                ((x, y) for x in on[a] for y in on[b]),
                key=lambda p: (_gap(p[0].polygon, p[1].polygon), p[0].id, p[1].id),
            )
            links.setdefault(frozenset((near[0].id, near[1].id)), set()).add(hand)
    extra: dict[str, list[str]] = {}
    for pair, hands in sorted(links.items(), key=lambda kv: sorted(kv[0])):
        first, second = sorted(pair)
        extra.setdefault(first, []).append(second)
        extra.setdefault(second, []).append(first)
        ctx.report.keep(
            "adjacency",
            f"{first} <-> {second}",
            f"adjacent across surfaces: {', '.join(sorted(hands))} reach both",
        )
    return [
        w.model_copy(update={"adjacent": [*w.adjacent, *extra.get(w.id, [])]}) for w in workspaces
    ]


def _gap(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> float:
    """How near two polygons are in the plane: the least distance from a vertex of one to the
    outline of the other (polygons that overlap in the plane, a shelf over a table, rank by
    how near their outlines come)."""
    return min(
        min(abs(signed_depth(b, x, y)) for x, y in a),
        min(abs(signed_depth(a, x, y)) for x, y in b),
    )


def _with(
    ctx: Context,
    db: Database,
    workspaces: list[WorkspaceRecord],
    end_effectors: list[EndEffectorRecord],
) -> Database:
    previous = db.derived.model_dump() if db.derived else None
    # grasps keep no transitions: the reachability and transitions stages redo them
    grasps = [g.model_copy(update={"transitions": []}) for g in db.grasps]
    return Database.model_validate(
        {
            **db.model_dump(exclude={"workspaces", "end_effectors", "grasps", "derived"}),
            "workspaces": [w.model_dump() for w in workspaces],
            "end_effectors": [e.model_dump() for e in end_effectors],
            "grasps": [g.model_dump() for g in grasps],
            "derived": ctx.header("workspaces", {**(previous or {}), "capability": []}),
        }
    )


def _movable(db: Database, ee: str) -> bool:
    return next(e.movable for e in db.end_effectors if e.id == ee)


ON_TOP_TOLERANCE = 1e-4
"""Metres: a cell corner this close outside the top face is on it (corners are rounded)."""


def _on_top(cell: Cell, grid: SurfaceGrid, outline: tuple[tuple[float, float], ...]) -> bool:
    """Whether the cell lies wholly on the surface's top face: a grid over a polygon, or over
    the bounding box of a turned table, has cells past its edges, where an object falls."""
    polygon = list(outline)
    return all(signed_depth(polygon, x, y) >= -ON_TOP_TOLERANCE for x, y in grid.cell_polygon(cell))


def _signatures(
    ctx: Context,
    db: Database,
    grid: SurfaceGrid,
    probes: dict[str, list[tuple[GraspRecord, GraspRecord]]],
) -> dict[Cell, frozenset[str]]:
    """The hands reaching each cell: each hand's first probe on every cell within its
    arm's length, then, for a hand that reached none of them, its next probe."""
    reach = {h: arm_reach(ctx, h) for h in probes}
    pending: list[tuple[Cell, str]] = []
    face = ctx.scene.tops.get(grid.surface)
    for i in range(grid.shape[0]):
        for j in range(grid.shape[1]):
            if face is not None and not _on_top((i, j), grid, face.outline):
                ctx.report.count("workspace cells not wholly on the surface's top face")
                continue
            cx, cy = grid.corner_world(i + 0.5, j + 0.5)
            top = np.array([cx, cy, grid.T_world_surface[2, 3]])
            for hand in probes:
                base, length = reach[hand]
                if np.linalg.norm(top - base) > length:
                    ctx.report.count("workspace cells out of arm's length")
                    continue
                pending.append(((i, j), hand))
    hands: dict[Cell, set[str]] = {}
    for k in range(max((len(p) for p in probes.values()), default=0)):
        tried = [(cell, hand) for cell, hand in pending if k < len(probes[hand])]
        if k > 0 and tried:
            ctx.report.count(
                "workspace cells probed again from the side (a hand that reached none)",
                len(tried),
            )
        tasks = [
            _probe_task(ctx, db, grid, cell, hand, *probes[hand][k], k) for cell, hand in tried
        ]
        results = ctx.pool.run("workspaces", tasks, ctx.progress)
        reached: set[str] = set()
        for (cell, hand), result in zip(tried, results, strict=True):
            ctx.report.count("IK solves", result.ik_solves)
            if result.successes:
                hands.setdefault(cell, set()).add(hand)
                reached.add(hand)
        pending = [(cell, hand) for cell, hand in tried if hand not in reached]
    return {cell: frozenset(h) for cell, h in hands.items()}


def _probe_task(
    ctx: Context,
    db: Database,
    grid: SurfaceGrid,
    cell: Cell,
    hand: str,
    placement: GraspRecord,
    grasp: GraspRecord,
    round_: int,
) -> TableCell:
    i, j = cell
    # a square 5 mm beyond the sampler's border: the probe lands near the centre
    shrink = max(0.0, 0.5 - (PROBE_BORDER + 0.005) / grid.size)
    z = float(grid.T_world_surface[2, 3])
    ws = WorkspaceRecord(
        id="cell",
        polygon=grid.cell_polygon(cell, shrink),
        z=(z, z + ctx.workspace.height),
    )
    suffix = f"/{round_}" if round_ else ""  # round 0 keeps its key (and its random draws)
    return TableCell(
        key=f"workspaces/{grid.surface}/{i}/{j}/{hand}{suffix}",
        db_json=table_cell_db(db, hand, grasp, placement, ws),
        hand=hand,
        grasp=grasp.id,
        workspace="cell",
        positions=1,
        rotations=ctx.workspace.rotations,
        probe=True,
    )


def _regions(signatures: dict[Cell, frozenset[str]]) -> list[tuple[set[Cell], frozenset[str]]]:
    seen: set[Cell] = set()
    out = []
    for cell in sorted(signatures):
        if cell in seen:
            continue
        sig = signatures[cell]
        component, queue = {cell}, deque([cell])
        seen.add(cell)
        while queue:
            i, j = queue.popleft()
            for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
                if n not in seen and signatures.get(n) == sig:
                    seen.add(n)
                    component.add(n)
                    queue.append(n)
        out.append((component, sig))
    return out


def _smooth(signatures: dict[Cell, frozenset[str]]) -> dict[Cell, frozenset[str]]:
    """One pass of a majority filter over each cell and its four neighbours (sampling noise
    at region borders); a tie keeps the cell's own signature. Unreached cells count too."""
    out: dict[Cell, frozenset[str]] = {}
    empty: frozenset[str] = frozenset()
    for i, j in set(signatures) | {
        (i + di, j + dj) for i, j in signatures for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
    }:
        own = signatures.get((i, j), empty)
        votes: dict[frozenset[str], int] = {}
        for n in ((i, j), (i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            sig = signatures.get(n, empty)
            votes[sig] = votes.get(sig, 0) + 1
        top = max(votes.values())
        winner = (
            own
            if votes.get(own) == top
            else min((s for s, v in votes.items() if v == top), key=lambda s: sorted(s))
        )
        if winner and (i, j) in signatures:
            out[(i, j)] = winner
    return out


def _merge_small(
    regions: list[tuple[set[Cell], frozenset[str]]],
    signatures: dict[Cell, frozenset[str]],
    ctx: Context,
) -> list[tuple[set[Cell], frozenset[str]]]:
    """Regions under ``min_cells`` join the neighbouring region they share most edges with
    (with that region's signature); isolated ones are dropped. A small region is kept when
    it holds the only cells of the surface two of its hands both reach (merged, the two
    would share no workspace there: no handoff, no regrasp between them)."""
    sig = dict(signatures)
    kept_small: set[Cell] = set()
    for _ in range(len(regions)):
        small = [
            r for r in regions if len(r[0]) < ctx.workspace.min_cells and not (r[0] & kept_small)
        ]
        if not small:
            break
        cells, hands = min(small, key=lambda r: (len(r[0]), sorted(r[0])))
        only = _only_shared(cells, hands, regions)
        if only is not None:
            kept_small |= cells
            ctx.report.keep(
                "workspaces",
                f"{len(cells)} cells reached by {', '.join(sorted(hands))}",
                f"under --min-cells {ctx.workspace.min_cells}, kept: the only cells "
                f"{only[0]} and {only[1]} both reach",
            )
            continue
        borders: dict[frozenset[str], int] = {}
        for i, j in cells:
            for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
                if n in sig and n not in cells:
                    borders[sig[n]] = borders.get(sig[n], 0) + 1
        label = f"{len(cells)} cells reached by {', '.join(sorted(hands))}"
        if borders:
            target = max(borders, key=lambda s: (borders[s], sorted(s)))
            for c in cells:
                sig[c] = target
            ctx.report.drop(  # as a workspace of its own: its cells join a kept one
                "workspaces", label, f"merged into the region of {', '.join(sorted(target))}"
            )
        else:
            for c in cells:
                del sig[c]
            ctx.report.drop(
                "workspaces", label, f"isolated, fewer than {ctx.workspace.min_cells} cells"
            )
        regions = _regions(sig)
    return regions


def _only_shared(
    cells: set[Cell], hands: frozenset[str], regions: list[tuple[set[Cell], frozenset[str]]]
) -> tuple[str, str] | None:
    """A pair of ``hands`` that no other region's hands include, if any."""
    for pair in combinations(sorted(hands), 2):
        if not any(c is not cells and set(pair) <= h for c, h in regions):
            return pair
    return None


def _touch(a: set[Cell], b: set[Cell]) -> bool:
    return any((i + di, j + dj) in b for i, j in a for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)))


LATERAL_SPREAD = 0.5
"""Regions whose centres spread along the world's y less than this fraction of their spread
along x are not told apart by the robot's left and right (+y): they are named by the hands
that reach them."""


def _names(
    grid: SurfaceGrid, regions: list[tuple[set[Cell], frozenset[str]]], surface: str, many: bool
) -> list[str]:
    """Names by lateral order, +y of the world being the robot's left; regions laid out
    along x instead (arms facing each other across the table: every centre at y = 0, and the
    region one arm alone reaches was called ``middle``; outside trial) by the hands that reach
    them (``left_hand_only``, ``shared``, ``right_hand_only``), in order along x."""
    centres = [
        np.mean([grid.corner_world(i + 0.5, j + 0.5) for i, j in cells], axis=0)
        for cells, _ in regions
    ]
    xs, ys = [float(c[0]) for c in centres], [float(c[1]) for c in centres]
    if len(regions) > 1 and np.ptp(ys) < LATERAL_SPREAD * np.ptp(xs):
        order = sorted(range(len(regions)), key=lambda k: xs[k])
        labels = _by_hands([regions[k][1] for k in order])
    else:
        order = sorted(range(len(regions)), key=lambda k: -ys[k])
        labels = LATERAL_NAMES.get(len(regions), [f"w{k + 1}" for k in range(len(regions))])
    names = [""] * len(regions)
    for rank, k in enumerate(order):
        names[k] = f"{surface}_{labels[rank]}" if many else labels[rank]
    return names


def _by_hands(signatures: list[frozenset[str]]) -> list[str]:
    """``HAND_only`` for a region one hand reaches, ``shared`` for one every hand of the
    surface reaches, the hands joined by ``_and_`` otherwise; a repeated name is numbered
    (``shared_2``), and one over 48 characters (an id has 64, with the surface's prefix) is
    ``w`` and its rank."""
    every = frozenset().union(*signatures)
    seen: Counter[str] = Counter()
    out: list[str] = []
    for rank, hands in enumerate(signatures):
        if len(hands) == 1:
            name = f"{next(iter(hands))}_only"
        elif hands == every:
            name = "shared"
        else:
            name = "_and_".join(sorted(hands))
        if len(name) > 48:
            name = f"w{rank + 1}"
        seen[name] += 1
        out.append(name if seen[name] == 1 else f"{name}_{seen[name]}")
    return out
