"""Entity paths of everything the viewer logs, in one place.

``world/`` holds the 3D scene (views of it start there), ``graph/`` the semantic graphs,
``log/`` the text logs, ``joints/`` and ``hands/`` the plotted scalars.
"""

from __future__ import annotations

import rerun as rr

WORLD = "world"
SCENE = "world/scene"
WORKSPACES = "world/workspaces"
PLANS_3D = "world/plans"
EVENTS_3D = "world/events"
GRAPH = "graph"
LOG = "log"
LOG_PLANS = "log/plans"
LOG_EVENTS = "log/events"
LOG_PRESENCE = "log/presence"
LOG_VIEWER = "log/viewer"
JOINTS = "joints"
HANDS = "hands"
INFO = "info/service"


def part(name: str) -> str:
    """One path component from an arbitrary name (MJCF names, record ids)."""
    return rr.escape_entity_path_part(name)


def scene_body(body: str) -> str:
    return f"{SCENE}/{part(body)}"


def scene_geom(body: str, geom: str) -> str:
    return f"{SCENE}/{part(body)}/{part(geom)}"


def workspace(workspace_id: str) -> str:
    return f"{WORKSPACES}/{part(workspace_id)}"


def graph_layer(object_id: str, layer: str) -> str:
    return f"{GRAPH}/{part(object_id)}/{layer}"


def plan_3d(object_id: str) -> str:
    return f"{PLANS_3D}/{part(object_id)}"


def joint(name: str) -> str:
    return f"{JOINTS}/{part(name)}"


def hand(end_effector: str) -> str:
    return f"{HANDS}/{part(end_effector)}"
