"""Draw an object's semantic state graph like the paper's Fig. 5 (and a plan like Figs. 6-8).

Nodes are coloured by end-effector and labelled with grasp and workspace, grouped in one
box per workspace. Move arcs (same grasp, adjacent workspace) are dashed, transition arcs
(grasp change inside a workspace) solid; a pair of opposite arcs is drawn as one
double-headed edge. A highlighted plan shows its start and target nodes blue and its path red.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

MOVABLE_COLOURS = ("cyan", "palegreen", "gold", "plum", "lightskyblue", "khaki", "pink")
SURFACE_COLOURS = ("tomato", "sandybrown", "rosybrown", "salmon")
START_COLOUR, PATH_COLOUR = "royalblue", "red"
FORMATS = (".svg", ".png", ".pdf", ".dot", ".gv")


@dataclass(frozen=True)
class Edge:
    source: int
    target: int
    kind: str
    both_ways: bool


def merge_arcs(arcs: Iterable[tuple[int, int, str, float]]) -> list[Edge]:
    """One edge per pair of nodes and kind; ``both_ways`` when the opposite arc exists too."""
    directed = {(s, t, k) for s, t, k, _ in arcs}
    edges = []
    for s, t, k in sorted(directed):
        reverse = (t, s, k) in directed
        if reverse and s > t:
            continue  # drawn with its twin
        edges.append(Edge(s, t, k, reverse))
    return edges


def build_dot(db: Any, graph: Any, path_nodes: list[int] | None = None) -> Any:
    """A ``graphviz.Digraph`` of ``graph`` (a SemanticGraph of ``db``), optionally a plan."""
    import graphviz

    colour = _colours(db)
    grasp_names = {g.id: g.name or g.id for g in db.grasps}
    ws_names = {w.id: w.name or w.id for w in db.workspaces}
    on_path = set(path_nodes or [])
    endpoints = {path_nodes[0], path_nodes[-1]} if path_nodes else set()
    path_steps = set(zip(path_nodes or [], (path_nodes or [])[1:], strict=False))

    dot = graphviz.Digraph(name=f"{db.name}:{graph.object_id}")
    dot.attr(rankdir="LR", label=f"{db.name}: object {graph.object_id}", fontname="Helvetica")
    dot.attr("node", shape="circle", style="filled", fontname="Helvetica", fontsize="10")
    states = graph.states
    by_workspace: dict[str, list[int]] = {}
    for i, state in enumerate(states):
        by_workspace.setdefault(state.workspace, []).append(i)
    for wid in (w.id for w in db.workspaces):
        with dot.subgraph(name=f"cluster_{wid}") as box:
            box.attr(label=f"{wid} {ws_names[wid]}", style="rounded", color="grey60")
            for i in by_workspace.get(wid, []):
                state = states[i]
                attrs = {"fillcolor": colour[state.end_effector], "tooltip": str(state)}
                if i in endpoints:
                    attrs["fillcolor"] = START_COLOUR
                    attrs["fontcolor"] = "white"
                if i in on_path:
                    attrs.update(color=PATH_COLOUR, penwidth="3")
                name = grasp_names[state.grasp]
                shown = state.grasp if name == state.grasp else f"{state.grasp}\n{name}"
                label = f"{shown}\n{state.workspace}"
                box.node(f"n{i}", label=label, **attrs)
    for edge in merge_arcs(graph.arcs()):
        source, target = edge.source, edge.target
        attrs = {"style": "dashed" if edge.kind == "move" else "solid"}
        if edge.both_ways:
            attrs["dir"] = "both"
        if (target, source) in path_steps:
            source, target = target, source  # point the plan's way
        if (source, target) in path_steps:
            if edge.both_ways:  # the arc back is no step of the plan: drawn on its own
                back = {"style": attrs["style"], "dir": "forward"}
                dot.edge(f"n{target}", f"n{source}", **back)
            attrs.update(color=PATH_COLOUR, penwidth="3", dir="forward")
        dot.edge(f"n{source}", f"n{target}", **attrs)
    return dot


def _colours(db: Any) -> dict[str, str]:
    out: dict[str, str] = {}
    movable = [e for e in db.end_effectors if e.movable]
    surfaces = [e for e in db.end_effectors if not e.movable]
    for k, e in enumerate(movable):
        out[e.id] = MOVABLE_COLOURS[k % len(MOVABLE_COLOURS)]
    for k, e in enumerate(surfaces):
        out[e.id] = SURFACE_COLOURS[k % len(SURFACE_COLOURS)]
    return out


def draw_state_graph(args: argparse.Namespace) -> int:
    """``baton db graph``: write the picture; returns the exit code."""
    import graphviz

    from baton.schemas.common import State
    from baton.schemas.errors import DatabaseError, InvalidRequest
    from baton.service.database import load_database
    from baton.service.database.atomic import write_bytes_atomically
    from baton.service.semantic.graph import SemanticGraph
    from baton.service.semantic.search import shortest_path

    output: Path = args.output
    suffix = output.suffix.lower()
    if suffix not in FORMATS:
        raise InvalidRequest(f"{output}: unknown picture type; allowed: {', '.join(FORMATS)}")
    if (args.plan_from is None) != (args.plan_to is None):
        raise InvalidRequest("give both --plan-from and --plan-to, or neither")
    db = load_database(args.source).db
    graph = SemanticGraph.build(db, args.object)
    if graph.num_states > args.max_nodes:
        raise DatabaseError(
            f"object {args.object!r} has {graph.num_states} states, more than --max-nodes "
            f"{args.max_nodes}; a picture that large is unreadable"
        )
    path_nodes = None
    if args.plan_from is not None:
        try:
            start, target = State.parse(args.plan_from), State.parse(args.plan_to)
        except ValueError as exc:
            raise InvalidRequest(str(exc)) from None
        found = shortest_path(graph, graph.index_of(start), graph.index_of(target))
        path_nodes = list(found.nodes)
        print(f"plan cost {found.cost:g}: " + " -> ".join(str(graph.state(i)) for i in path_nodes))
    dot = build_dot(db, graph, path_nodes)
    if suffix in (".dot", ".gv"):
        data = dot.source.encode("utf-8")
    else:
        try:
            data = dot.pipe(format=suffix[1:])
        except graphviz.ExecutableNotFound:
            raise OSError(
                "the Graphviz 'dot' program is not installed; write a .dot file instead"
            ) from None
    write_bytes_atomically(output, data)
    print(f"wrote {output}: {graph.num_states} states, {graph.num_arcs} arcs")
    return 0
