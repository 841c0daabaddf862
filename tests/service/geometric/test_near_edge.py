"""A pick or a place of a pose the user gave, failing for want of IK near its workspace's
edge, says how near (outside trial: a pose 1 cm inside a derived workspace failed IK with
no word of why)."""

from __future__ import annotations

import numpy as np

from baton.databases import shipped_database
from baton.scenes.loader import load_scene
from baton.service.database import load_database
from baton.service.geometric.conversion import NEAR_EDGE_M, Converter, PoseMemory
from baton.service.geometric.scene_robot import SceneRobot
from baton.service.semantic.localize import signed_depth
from baton.transforms import make
from tests.service.geometric.test_straight_steps import _builder


def _converter() -> Converter:
    db = load_database(shipped_database("vito_cylinder")).db
    build = _builder(SceneRobot(load_scene("vito")))
    return Converter(db, build, memory=PoseMemory(), initial_joints={})


def _inside(converter: Converter, workspace: str, by: float) -> np.ndarray:
    """A pose ``by`` metres from the middle of the workspace's first edge, towards its
    centre."""
    polygon = np.array(converter.workspaces[workspace].polygon, dtype=float)
    middle = (polygon[0] + polygon[1]) / 2
    inward = polygon.mean(axis=0) - middle
    x, y = middle + by * inward / np.linalg.norm(inward)
    return make(np.eye(3), (x, y, 0.8))


def test_an_ik_failure_near_the_edge_says_how_near() -> None:
    converter = _converter()
    near = _inside(converter, "right", 0.01)
    said = converter._near_edge("right", near, ["ik", "ik", "collision"])
    depth = signed_depth(
        [tuple(p) for p in converter.workspaces["right"].polygon or []], near[0, 3], near[1, 3]
    )
    assert 0 < depth <= 0.01
    assert said == (
        f"; the object is {1e3 * depth:.0f} mm inside the edge of workspace 'right', where its "
        "grasps stop reaching (a derived workspace ends where most of them fail): a pose "
        "further inside is likelier to be reached"
    )


def test_no_hint_far_inside_or_for_a_collision() -> None:
    converter = _converter()
    far = _inside(converter, "right", 2 * NEAR_EDGE_M)
    assert converter._near_edge("right", far, ["ik"]) == ""
    near = _inside(converter, "right", 0.01)
    assert converter._near_edge("right", near, ["collision", "collision", "ik"]) == ""
