"""Simplification of a state path into actions (paper Sec. IV-D).

Consecutive workspace changes with one grasp merge into a single ``move``; every grasp
transition becomes a ``pick`` (surface -> hand), ``place`` (hand -> surface) or
``handoff`` (hand -> hand).
"""

from __future__ import annotations

from baton.schemas.database import primitive_of
from baton.schemas.wire import Action
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import Path


def simplify(graph: SemanticGraph, path: Path) -> list[Action]:
    """The actions of a path; each action's cost is the sum of its arcs' costs."""
    nodes, dist = path.nodes, path.distances
    actions: list[Action] = []
    i = 0
    while i < len(nodes) - 1:
        here = graph.state(nodes[i])
        if graph.state(nodes[i + 1]).grasp == here.grasp:  # same grasp: a move arc
            j = i
            while j < len(nodes) - 1 and graph.state(nodes[j + 1]).grasp == here.grasp:
                j += 1
            via = [graph.state(n).workspace for n in nodes[i : j + 1]]
            actions.append(
                Action.model_construct(
                    kind="move",
                    start=here,
                    end=graph.state(nodes[j]),
                    cost=dist[j] - dist[i],
                    via=via,
                )
            )
            i = j
        else:
            giver, receiver = nodes[i], nodes[i + 1]
            actions.append(
                Action.model_construct(
                    kind=primitive_of(graph.is_movable(giver), graph.is_movable(receiver)),
                    start=here,
                    end=graph.state(receiver),
                    cost=dist[i + 1] - dist[i],
                    via=[here.workspace],
                )
            )
            i += 1
    return actions
