"""The semantic graph of an object (the paper's Fig. 5) and a plan on it (Fig. 6-8).

Rerun draws one graph per entity and cannot colour single edges, so the graph is logged in
layers that share node ids and positions: ``moves`` (workspace changes, undirected, like
Fig. 5's dashed lines) and ``transitions`` (grasp changes, directed), both static, and
``plan`` (the current plan: start and target blue, the path red) and ``filtered`` (arcs
geometric planning rejected, orange), both on wall time so each new plan replaces the last.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import rerun as rr
from numpy.typing import NDArray

from baton.schemas.cartesian import FilteredArc
from baton.schemas.common import State
from baton.schemas.graph import GraphInfo
from baton.viewer import colors, entities
from baton.viewer.timelines import at_wall

COLUMN_SPACING = 220.0
ROW_SPACING = 60.0
NODE_RADIUS = 12.0
PLAN_NODE_RADIUS = 17.0

MOVES = "moves"
TRANSITIONS = "transitions"
PLAN = "plan"
FILTERED = "filtered"
LEGEND = "legend"
LAYERS = (LEGEND, MOVES, TRANSITIONS, PLAN, FILTERED)


def node_id(state: State) -> str:
    return str(state)


def graph_width(lay: GraphLayout) -> float:
    """Horizontal room a logged graph takes, its row legend included."""
    if not len(lay.positions):
        return 0.0
    return float(lay.positions[:, 0].max() - lay.positions[:, 0].min()) + 0.6 * COLUMN_SPACING


@dataclass(frozen=True)
class GraphLayout:
    """Where each node of a graph is drawn: a column per workspace, a row per (hand, grasp)."""

    node_ids: tuple[str, ...]
    positions: NDArray[np.float32]
    colors: tuple[colors.Rgba, ...]
    labels: tuple[str, ...]
    index: dict[str, int]

    def position_of(self, nid: str) -> list[float]:
        i = self.index.get(nid)
        if i is None:  # a state the graph does not have: drawn apart, below the graph
            x = float(self.positions[:, 0].min(initial=0.0))
            return [x, float(self.positions[:, 1].max(initial=0.0) + 2 * ROW_SPACING)]
        return [float(self.positions[i, 0]), float(self.positions[i, 1])]


def workspace_order(info: GraphInfo) -> list[str]:
    """Columns left to right: by polygon centroid (the robot's left, +y, first) when every
    workspace has geometry, else along adjacency from an end of the chain, else by id."""
    used = sorted({n.state.workspace for n in info.nodes})
    records = {w.id: w for w in info.workspaces}
    if used and all(records.get(w) is not None and records[w].polygon for w in used):

        def centroid_key(wid: str) -> tuple[float, float, str]:
            poly = np.asarray(records[wid].polygon, dtype=np.float64)
            cx, cy = poly.mean(axis=0)
            return (-float(cy), float(cx), wid)

        return sorted(used, key=centroid_key)
    adjacency: dict[str, set[str]] = {w: set() for w in used}
    for arc in info.arcs:
        if arc.kind == "move":
            a, b = info.nodes[arc.source].state.workspace, info.nodes[arc.target].state.workspace
            adjacency[a].add(b)
            adjacency[b].add(a)
    order: list[str] = []
    remaining = set(used)
    while remaining:
        start = min(remaining, key=lambda w: (len(adjacency[w] & remaining), w))
        frontier = [start]
        while frontier:
            w = frontier.pop(0)
            if w not in remaining:
                continue
            remaining.discard(w)
            order.append(w)
            frontier.extend(sorted(adjacency[w] & remaining))
    return order


def end_effector_order(info: GraphInfo) -> list[str]:
    """Rows top to bottom: half the hands, then the surfaces, then the other hands (Fig. 5)."""
    movable: dict[str, bool] = {}
    for n in info.nodes:
        movable[n.state.end_effector] = n.movable
    hands = sorted(e for e, m in movable.items() if m)
    surfaces = sorted(e for e, m in movable.items() if not m)
    half = (len(hands) + 1) // 2
    return hands[:half] + surfaces + hands[half:]


def short_labels(info: GraphInfo) -> dict[tuple[str, str], str]:
    """A label per (end-effector, grasp): the grasp id without the prefix all grasps of that
    end-effector share up to a separator (``left_top`` -> ``top``, as Fig. 5's T/B/S)."""
    by_ee: dict[str, set[str]] = {}
    for n in info.nodes:
        by_ee.setdefault(n.state.end_effector, set()).add(n.state.grasp)
    out: dict[tuple[str, str], str] = {}
    for ee, grasps in by_ee.items():
        first, last = min(grasps), max(grasps)
        common = next(
            (i for i, (a, b) in enumerate(zip(first, last, strict=False)) if a != b), len(first)
        )
        prefix = first[:common] if len(grasps) > 1 else ""
        cut = max((prefix.rfind(sep) for sep in "_-."), default=-1) + 1
        for g in grasps:
            out[(ee, g)] = g[cut:] or g
    return out


def layout(info: GraphInfo, *, x_offset: float = 0.0) -> GraphLayout:
    """Grid positions; ``x_offset`` shifts the graph right (several objects side by side)."""
    columns = {w: i for i, w in enumerate(workspace_order(info))}
    rows: dict[tuple[str, str], int] = {}
    grasps = {(n.state.end_effector, n.state.grasp) for n in info.nodes}
    for ee in end_effector_order(info):
        for grasp in sorted(g for e, g in grasps if e == ee):
            rows[(ee, grasp)] = len(rows)
    labels = short_labels(info)
    palette = colors.end_effector_colors([(n.state.end_effector, n.movable) for n in info.nodes])
    ids = tuple(node_id(n.state) for n in info.nodes)
    positions = np.array(
        [
            [
                x_offset + columns[n.state.workspace] * COLUMN_SPACING,
                rows[(n.state.end_effector, n.state.grasp)] * ROW_SPACING,
            ]
            for n in info.nodes
        ],
        dtype=np.float32,
    ).reshape(len(info.nodes), 2)
    return GraphLayout(
        node_ids=ids,
        positions=positions,
        colors=tuple(palette[n.state.end_effector] for n in info.nodes),
        labels=tuple(labels[(n.state.end_effector, n.state.grasp)] for n in info.nodes),
        index={nid: i for i, nid in enumerate(ids)},
    )


def log_graph(rec: rr.RecordingStream, info: GraphInfo, *, x_offset: float = 0.0) -> GraphLayout:
    """Log the whole graph of ``info.object`` (static) and return its layout."""
    lay = layout(info, x_offset=x_offset)

    def nodes(show_labels: bool) -> rr.GraphNodes:
        return rr.GraphNodes(
            list(lay.node_ids),
            positions=lay.positions,
            colors=list(lay.colors),
            labels=list(lay.labels),
            show_labels=show_labels,
            radii=[NODE_RADIUS] * len(lay.node_ids),
        )

    moves: set[tuple[str, str]] = set()
    transitions: list[tuple[str, str]] = []
    for arc in info.arcs:
        a, b = lay.node_ids[arc.source], lay.node_ids[arc.target]
        if arc.kind == "move":
            moves.add((a, b) if a <= b else (b, a))
        else:
            transitions.append((a, b))
    _log_legend(rec, info, lay)
    rec.log(
        entities.graph_layer(info.object, MOVES),
        nodes(show_labels=False),
        rr.GraphEdges(sorted(moves), graph_type="undirected"),
        static=True,
    )
    rec.log(
        entities.graph_layer(info.object, TRANSITIONS),
        nodes(show_labels=False),
        rr.GraphEdges(transitions, graph_type="directed"),
        static=True,
    )
    return lay


def _log_legend(rec: rr.RecordingStream, info: GraphInfo, lay: GraphLayout) -> None:
    """Row headers (end-effector and grasp) left of the grid, column headers (workspaces)
    above it: label-only nodes of their own, so the graph's nodes stay plain circles."""
    names = {w.id: w.name or w.id for w in info.workspaces}
    rows: dict[str, tuple[float, str, colors.Rgba]] = {}
    columns: dict[str, float] = {}
    for i, node in enumerate(info.nodes):
        x, y = float(lay.positions[i, 0]), float(lay.positions[i, 1])
        key = f"{node.state.end_effector}:{node.state.grasp}"
        rows[key] = (y, f"{node.state.end_effector} {lay.labels[i]}", lay.colors[i])
        columns[node.state.workspace] = x
    ids = [f"row {k}" for k in rows] + [f"column {w}" for w in columns]
    # the graph's own left edge (``initial=0`` put every object's row headers at the first
    # graph's left: an outside trial's three objects had their labels on top of each other)
    left = float(lay.positions[:, 0].min()) if len(lay.positions) else 0.0
    positions = [[left - 0.6 * COLUMN_SPACING, y] for y, _, _ in rows.values()] + [
        [x, -ROW_SPACING] for x in columns.values()
    ]
    labels = [label for _, label, _ in rows.values()] + [names.get(w, w) for w in columns]
    legend_colors = [c for _, _, c in rows.values()] + [(200, 200, 200, 255)] * len(columns)
    rec.log(
        entities.graph_layer(info.object, LEGEND),
        rr.GraphNodes(
            ids, positions=positions, labels=labels, colors=legend_colors, show_labels=True
        ),
        static=True,
    )


def _highlight(
    rec: rr.RecordingStream,
    path: str,
    lay: GraphLayout,
    nids: Sequence[str],
    node_colors: Sequence[colors.Rgba],
    edges: Sequence[tuple[str, str]],
    labels: Sequence[str],
) -> None:
    if not nids:
        rec.log(path, rr.Clear(recursive=False))
        return
    rec.log(
        path,
        rr.GraphNodes(
            list(nids),
            positions=[lay.position_of(n) for n in nids],
            colors=list(node_colors),
            labels=list(labels),
            show_labels=False,
            radii=[PLAN_NODE_RADIUS] * len(nids),
        ),
        rr.GraphEdges(list(edges), graph_type="directed"),
    )


def log_plan_on_graph(
    rec: rr.RecordingStream,
    object_id: str,
    lay: GraphLayout,
    states: Sequence[State],
    filtered_arcs: Sequence[FilteredArc],
    *,
    wall_time: float,
    sim_time: float | None = None,
) -> None:
    """Highlight a plan on the graph: its states and arcs, and the arcs that were filtered."""
    at_wall(rec, wall_time, sim_time)
    path_ids: list[str] = []
    for s in states:  # a state repeats only in a degenerate plan; draw it once
        if node_id(s) not in path_ids:
            path_ids.append(node_id(s))
    # the start blue and the target red, as the 3D view draws their poses (both were blue)
    ends = {node_id(states[-1]): colors.TARGET, node_id(states[0]): colors.START} if states else {}
    _highlight(
        rec,
        entities.graph_layer(object_id, PLAN),
        lay,
        path_ids,
        [ends.get(n, colors.PATH) for n in path_ids],
        [(node_id(a), node_id(b)) for a, b in zip(states[:-1], states[1:], strict=True)],
        path_ids,
    )
    filtered_ids: list[str] = []
    for arc in filtered_arcs:
        for s in (arc.source, arc.target):
            if node_id(s) not in filtered_ids:
                filtered_ids.append(node_id(s))
    _highlight(
        rec,
        entities.graph_layer(object_id, FILTERED),
        lay,
        filtered_ids,
        [colors.FILTERED] * len(filtered_ids),
        [(node_id(a.source), node_id(a.target)) for a in filtered_arcs],
        filtered_ids,
    )
