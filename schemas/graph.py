"""The semantic graph of one object, as published for viewers (reply of ``PREFIX/graph``)."""

from __future__ import annotations

from typing import Literal

from schemas.common import Id, NonNegative, State, Strict

ArcKind = Literal["move", "transition"]


class GraphNode(Strict):
    state: State
    movable: bool


class GraphArc(Strict):
    source: int
    """Index into ``GraphInfo.nodes``."""
    target: int
    kind: ArcKind
    cost: NonNegative


class GraphInfo(Strict):
    database: str
    object: Id
    nodes: list[GraphNode]
    arcs: list[GraphArc]


class GraphQuery(Strict):
    object: Id
