"""Colours: end-effectors as in the paper's Fig. 5, plan highlights as in Fig. 6, workspaces."""

from __future__ import annotations

from collections.abc import Sequence

Rgba = tuple[int, int, int, int]

START: Rgba = (40, 90, 230, 255)
"""The start object pose and start state (blue, Fig. 3 and Fig. 6)."""
TARGET: Rgba = (220, 40, 40, 255)
"""The target object pose (red, Fig. 3)."""
PATH: Rgba = (235, 60, 60, 255)
"""States of the plan between start and target (red, Fig. 6)."""
FILTERED: Rgba = (255, 150, 0, 255)
"""Arcs that geometric planning found infeasible."""
INTERMEDIATE: Rgba = (160, 160, 170, 140)
"""Object poses of the plan between start and target."""
FAILURE: Rgba = (255, 0, 0, 255)
WARNING: Rgba = (255, 170, 0, 255)

# Fig. 5: table grasps red, left-hand cyan, right-hand green; more hands get more colours.
_SURFACES: Sequence[Rgba] = ((214, 39, 40, 255), (140, 86, 75, 255), (188, 120, 60, 255))
_HANDS: Sequence[Rgba] = (
    (23, 190, 207, 255),
    (44, 160, 44, 255),
    (148, 103, 189, 255),
    (31, 119, 180, 255),
    (227, 119, 194, 255),
    (188, 189, 34, 255),
)
_WORKSPACES: Sequence[Rgba] = (
    (31, 119, 180, 255),
    (255, 127, 14, 255),
    (44, 160, 44, 255),
    (148, 103, 189, 255),
    (140, 86, 75, 255),
    (227, 119, 194, 255),
    (127, 127, 127, 255),
    (188, 189, 34, 255),
    (23, 190, 207, 255),
)


def end_effector_colors(end_effectors: Sequence[tuple[str, bool]]) -> dict[str, Rgba]:
    """A colour per end-effector id from (id, movable) pairs: surfaces warm, hands cool.

    Ids are sorted within each kind, so the same database always gets the same colours.
    """
    surfaces = sorted({e for e, movable in end_effectors if not movable})
    hands = sorted({e for e, movable in end_effectors if movable})
    out = {e: _SURFACES[i % len(_SURFACES)] for i, e in enumerate(surfaces)}
    out.update({e: _HANDS[i % len(_HANDS)] for i, e in enumerate(hands)})
    return out


def workspace_color(index: int) -> Rgba:
    return _WORKSPACES[index % len(_WORKSPACES)]


def from_unit_rgba(rgba: Sequence[float]) -> Rgba:
    """MuJoCo's [0, 1] floats as 8-bit RGBA."""
    r, g, b, a = (max(0, min(255, round(c * 255))) for c in rgba)
    return (r, g, b, a)
