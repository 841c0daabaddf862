"""The semantic graph of one object, as published for viewers (reply of ``PREFIX/graph``)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from baton.schemas.common import Id, NonNegative, State, Strict
from baton.schemas.database import Shape, WorkspaceRecord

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
    workspaces: list[WorkspaceRecord] = Field(default_factory=list)
    """The workspaces the nodes use, with their polygons and height bands when the database
    has them (viewers draw them; the graph itself needs only the ids)."""
    object_shape: Shape | None = None
    """The object's shape from the database, for viewers that have no scene."""


class GraphQuery(Strict):
    object: Id
