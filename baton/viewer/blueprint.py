"""The layout the viewer opens with: the scene in 3D, the semantic graph, the logs and a
plot of joint positions, on the wall-time timeline."""

from __future__ import annotations

import rerun.blueprint as rrb
from rerun.blueprint import archetypes as bpa

from baton.viewer import entities
from baton.viewer.timelines import WALL_TIME

EYE_POSITION = (2.2, -1.6, 1.9)
"""Where the 3D view looks from at start: front right of a robot facing +x, above its table."""
EYE_TARGET = (0.45, 0.0, 0.8)


def default_blueprint() -> rrb.Blueprint:
    # The graph is laid out by the viewer (columns per workspace, rows per grasp): forces off,
    # so the nodes stay where they were put.
    graph = rrb.GraphView(
        origin=entities.GRAPH,
        name="Semantic graph",
        force_link=bpa.ForceLink(enabled=False),
        force_many_body=bpa.ForceManyBody(enabled=False),
        force_position=bpa.ForcePosition(enabled=False),
        force_collision_radius=bpa.ForceCollisionRadius(enabled=False),
        force_center=bpa.ForceCenter(enabled=False),
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(
                    origin=entities.WORLD,
                    name="Scene",
                    eye_controls=rrb.EyeControls3D(
                        position=EYE_POSITION, look_target=EYE_TARGET, eye_up=(0.0, 0.0, 1.0)
                    ),
                ),
                rrb.Tabs(
                    rrb.TimeSeriesView(origin=entities.JOINTS, name="Joint positions"),
                    rrb.TimeSeriesView(origin=entities.HANDS, name="Hands"),
                ),
                row_shares=[3, 1],
            ),
            rrb.Vertical(
                graph,
                rrb.Tabs(
                    rrb.TextLogView(origin=entities.LOG, name="Log"),
                    rrb.TextLogView(origin=entities.LOG_EVENTS, name="Execution events"),
                    rrb.TextDocumentView(origin="info", name="Service"),
                ),
                row_shares=[3, 2],
            ),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(timeline=WALL_TIME, state="collapsed"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )
