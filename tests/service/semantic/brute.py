"""An independent, deliberately naive implementation of the contract's graph and search,
used as the oracle of the property tests (built from the records, not from SemanticGraph)."""

from __future__ import annotations

from baton.schemas.database import Database

Node = tuple[str, str, str]


def contract_arcs(db: Database, object_id: str, move: float = 1.0, transition: float = 2.0):
    ees = {e.id: e for e in db.end_effectors}
    adjacent = set()
    for w in db.workspaces:
        for o in w.adjacent:
            adjacent.add((w.id, o))
            adjacent.add((o, w.id))
    grasps = [g for g in db.grasps if g.object == object_id]
    by_id = {g.id: g for g in grasps}
    nodes = {(g.end_effector, g.id, w) for g in grasps for w in ees[g.end_effector].workspaces}
    arcs: dict[tuple[Node, Node], float] = {}
    for g in grasps:
        ee = ees[g.end_effector]
        if ee.movable:
            for wi in ee.workspaces:
                for wj in ee.workspaces:
                    if (wi, wj) in adjacent:
                        arcs[((ee.id, g.id, wi), (ee.id, g.id, wj))] = move
        for t in g.transitions:
            other = by_id[t.to]
            for w in ee.workspaces:
                if w in ees[other.end_effector].workspaces:
                    arcs[((ee.id, g.id, w), (other.end_effector, other.id, w))] = (
                        transition + t.cost
                    )
    return nodes, arcs


def bellman_ford(nodes, arcs, source: Node, excluded=frozenset()):
    dist = {n: float("inf") for n in nodes}
    dist[source] = 0.0
    for _ in range(len(nodes)):
        changed = False
        for (u, v), w in arcs.items():
            if (u, v) in excluded:
                continue
            if dist[u] + w < dist[v] - 1e-12:
                dist[v] = dist[u] + w
                changed = True
        if not changed:
            break
    return dist
