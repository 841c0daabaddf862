"""Workspaces as coloured polygons at the bottom of their height band, with their names."""

from __future__ import annotations

from collections.abc import Sequence

import rerun as rr

from baton.schemas.database import WorkspaceRecord
from baton.viewer import entities
from baton.viewer.colors import workspace_color

OUTLINE_RADIUS = 0.004
"""Line radius of a workspace outline, metres."""
OUTLINE_LIFT = 0.002
"""The bottom outline is drawn this far above ``z_min``, so a table top at ``z_min`` does not
hide it."""


def log_workspaces(rec: rr.RecordingStream, workspaces: Sequence[WorkspaceRecord]) -> int:
    """Log every workspace that has geometry; returns how many were drawn.

    The outline is drawn closed at ``z_min``, a fainter one at ``z_max`` shows the band. A
    workspace without geometry (a semantic-only database) has nothing to draw.
    """
    drawn = 0
    for index, ws in enumerate(sorted(workspaces, key=lambda w: w.id)):
        if ws.polygon is None or ws.z is None:
            continue
        z_min, z_max = ws.z
        bottom = [[x, y, z_min + OUTLINE_LIFT] for x, y in ws.polygon]
        bottom.append(bottom[0])
        top = [[x, y, z_max] for x, y in ws.polygon]
        top.append(top[0])
        r, g, b, _ = workspace_color(index)
        label = ws.name or ws.id
        rec.log(
            entities.workspace(ws.id),
            rr.LineStrips3D(
                [bottom, top],
                colors=[(r, g, b, 255), (r, g, b, 70)],
                radii=[OUTLINE_RADIUS, OUTLINE_RADIUS / 2],
                labels=[label, ""],
                show_labels=True,
            ),
            static=True,
        )
        drawn += 1
    return drawn
