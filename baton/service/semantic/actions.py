"""Simplification of a state path into actions (paper Sec. IV-D).

Consecutive workspace changes with one grasp merge into a single ``move``; every grasp
transition becomes a ``pick`` (surface -> hand), ``place`` (hand -> surface) or
``handoff`` (hand -> hand).
"""

from __future__ import annotations

import math

from baton.schemas.common import State
from baton.schemas.database import primitive_of
from baton.schemas.wire import Action
from baton.service.semantic.construct import construct
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import Path


def simplify(graph: SemanticGraph, path: Path, states: list[State] | None = None) -> list[Action]:
    """The actions of a path; each action's cost is the sum of its arcs' costs (the arcs'
    own, not differences of the path's running costs).

    ``states``: the path's states, when the caller has them already.
    """
    nodes, arc = path.nodes, path.arcs
    if states is None:
        states = [graph.state(n) for n in nodes]
    grasps = [s.grasp for s in states]
    movable = graph.movable  # a list, cached: read per transition
    last = len(nodes) - 1
    actions: list[Action] = []
    i = 0
    while i < last:
        here = states[i]
        if grasps[i + 1] == grasps[i]:  # same grasp: a move arc
            j = i + 1
            while j < last and grasps[j + 1] == grasps[i]:
                j += 1
            actions.append(
                construct(
                    Action,
                    {
                        "kind": "move",
                        "start": here,
                        "end": states[j],
                        "cost": arc[i] if j == i + 1 else math.fsum(arc[i:j]),
                        "via": [s.workspace for s in states[i : j + 1]],
                    },
                )
            )
            i = j
        else:
            kind = primitive_of(movable[nodes[i]], movable[nodes[i + 1]])
            actions.append(
                construct(
                    Action,
                    {
                        "kind": kind,
                        "start": here,
                        "end": states[i + 1],
                        "cost": arc[i],
                        "via": [here.workspace],
                    },
                )
            )
            i += 1
    return actions
