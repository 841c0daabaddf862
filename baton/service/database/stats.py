"""Counts of a database's tables and of the state graph each object defines (no graph built)."""

from __future__ import annotations

from dataclasses import dataclass

from baton.schemas.database import Database


@dataclass(frozen=True)
class GraphCounts:
    object_id: str
    grasps: int
    states: int
    move_arcs: int
    transition_arcs: int

    @property
    def arcs(self) -> int:
        return self.move_arcs + self.transition_arcs


@dataclass(frozen=True)
class DatabaseCounts:
    objects: int
    end_effectors: int
    workspaces: int
    grasps: int
    transitions: int
    reachability: int
    adjacent_pairs: int
    graphs: tuple[GraphCounts, ...]


def graph_counts(db: Database, object_id: str) -> GraphCounts:
    """States and arcs of ``object_id``'s graph, as the contract defines them."""
    reach = {e.id: set(e.workspaces) for e in db.end_effectors}
    movable = {e.id: e.movable for e in db.end_effectors}
    pairs = _adjacent_pairs(db)
    grasps = [g for g in db.grasps if g.object == object_id]
    ee_of = {g.id: g.end_effector for g in grasps}
    states = sum(len(reach[g.end_effector]) for g in grasps)
    moves_per_ee = {
        eid: 2 * sum(1 for a, b in pairs if a in ws and b in ws) for eid, ws in reach.items()
    }
    move_arcs = sum(moves_per_ee[g.end_effector] for g in grasps if movable[g.end_effector])
    transition_arcs = sum(
        len(reach[g.end_effector] & reach[ee_of[t.to]])
        for g in grasps
        for t in g.transitions
        if t.to in ee_of
    )
    return GraphCounts(object_id, len(grasps), states, move_arcs, transition_arcs)


def database_counts(db: Database) -> DatabaseCounts:
    return DatabaseCounts(
        objects=len(db.objects),
        end_effectors=len(db.end_effectors),
        workspaces=len(db.workspaces),
        grasps=len(db.grasps),
        transitions=sum(len(g.transitions) for g in db.grasps),
        reachability=sum(len(e.workspaces) for e in db.end_effectors),
        adjacent_pairs=len(_adjacent_pairs(db)),
        graphs=tuple(graph_counts(db, o.id) for o in db.objects),
    )


def _adjacent_pairs(db: Database) -> set[tuple[str, str]]:
    return {
        (min(w.id, other), max(w.id, other))
        for w in db.workspaces
        for other in w.adjacent
        if other != w.id
    }
