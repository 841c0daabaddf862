"""Random start/target pairs on any scene: resting poses from the database's placements and
the scene's surface frames, never from one robot's numbers."""

from __future__ import annotations

import numpy as np
import pytest

from baton.databases import shipped_database
from baton.demo.experiments import random_pair
from baton.demo.resting import CLEARANCE, RestingPlaces
from baton.scenes.loader import load_scene
from baton.schemas.database import Database
from baton.schemas.errors import DemoError
from baton.service.database import load_database
from baton.service.semantic.localize import localize
from baton.transforms import from_pose


def _places(scene: str, db: str, obj: str = "cylinder") -> RestingPlaces:
    return RestingPlaces(load_database(shipped_database(db)).db, load_scene(scene), obj)


@pytest.mark.parametrize(("scene", "db"), [("vito", "vito_cylinder"), ("vito_pair", "vito_pair")])
def test_random_pairs_rest_on_the_table_in_two_workspaces(scene: str, db: str) -> None:
    places = _places(scene, db)
    database = load_database(shipped_database(db)).db
    heights = {"table_upright": 0.80, "table_lying": 0.735}
    rng = np.random.default_rng(3)
    for i in range(30):
        pair = random_pair(rng, places, index=i)
        kind = pair.description.split()[1]
        for pose in (pair.start_pose, pair.target_pose):
            assert pose.position[2] == pytest.approx(heights[kind], abs=1e-9)
            # the object's axis: up when upright, level when lying
            axis_z = from_pose(pose)[2, 2]
            assert abs(axis_z) == pytest.approx(1.0 if kind == "table_upright" else 0.0, abs=1e-9)
        a = localize(database, "cylinder", pair.start_pose)
        b = localize(database, "cylinder", pair.target_pose)
        assert a.workspace != b.workspace
        assert a.end_effector == b.end_effector == "table"


def test_pairs_of_any_face_draw_each_end_on_its_own() -> None:
    """``--faces any`` (the demo's default): the two ends may rest on different faces, and
    in one workspace; a trial found the demo never turned an object over."""
    places = _places("vito", "vito_cylinder")
    database = load_database(shipped_database("vito_cylinder")).db
    rng = np.random.default_rng(3)
    grasps, same_workspace = set(), 0
    for i in range(40):
        pair = random_pair(rng, places, index=i, same_face=False)
        a = localize(database, "cylinder", pair.start_pose)
        b = localize(database, "cylinder", pair.target_pose)
        grasps.add((a.grasp, b.grasp))
        same_workspace += a.workspace == b.workspace
    assert ("table_upright", "table_lying") in grasps and ("table_lying", "table_upright") in grasps
    assert ("table_upright", "table_upright") in grasps
    assert same_workspace > 0


def test_pairs_are_seeded() -> None:
    places = _places("vito_pair", "vito_pair")
    one = [random_pair(np.random.default_rng(5), places, index=i) for i in range(3)]
    two = [random_pair(np.random.default_rng(5), places, index=i) for i in range(3)]
    assert one == two


def test_an_unknown_object_lists_the_databases_objects() -> None:
    with pytest.raises(DemoError, match="no object 'teapot'; its objects: cylinder"):
        _places("vito", "vito_cylinder", "teapot")


def _with_strip(db: str, polygon: list[tuple[float, float]]) -> Database:
    """The shipped database ``db`` with a workspace 'strip' of ``polygon`` on its table."""
    database = load_database(shipped_database(db)).db
    strip = {
        "id": "strip",
        "name": "Strip",
        "polygon": polygon,
        "z": (0.70, 1.30),
        "adjacent": ["middle"],
    }
    records = [w.model_dump() for w in database.workspaces] + [strip]
    for w in records:
        if w["id"] == "middle":
            w["adjacent"] = [*w["adjacent"], "strip"]
    ees = [
        {**e.model_dump(), "workspaces": [*e.workspaces, "strip"]}
        if e.id == "table"
        else e.model_dump()
        for e in database.end_effectors
    ]
    return database.model_validate(
        {**database.model_dump(), "workspaces": records, "end_effectors": ees}
    )


def test_a_workspace_too_narrow_for_the_margin_is_left_out_and_said(
    caplog: pytest.LogCaptureFixture,
) -> None:
    """A derived workspace one 8 cm grid cell wide has no position 4 cm inside its edges:
    ``baton demo --trials`` stopped at the first pair drawn there ('too small for a margin',
    exit 2; outside tester). It is not drawn from, and a warning says so."""
    narrow = _with_strip(
        "vito_cylinder", [(0.72, -0.04), (0.79, -0.04), (0.79, 0.04), (0.72, 0.04)]
    )
    with caplog.at_level("WARNING", logger="baton.demo.resting"):
        places = RestingPlaces(narrow, load_scene("vito"), "cylinder")
    assert "workspace(s) strip: no position 0.04 m inside the edges" in caplog.text
    assert all("strip" not in {w.id for w in p.workspaces} for p in places.placements)
    rng = np.random.default_rng(0)
    for i in range(20):  # drew 'strip' before: the demo stopped
        pair = random_pair(rng, places, index=i, same_face=False)
        assert "strip" not in pair.description


def test_a_workspace_crowded_by_another_object_is_left_out_for_the_placements_it_crowds(
    caplog: pytest.LogCaptureFixture,
) -> None:
    """A 9 cm strip beside vito_objects' box at (0.55, 0.25) has room for the cylinder
    upright (3.5 cm across) but not lying (13.5 cm from its origin to an end): ``baton demo
    --trials`` stopped at the first lying pair drawn there, though the docs say such a
    workspace is left out with a warning (ceiling-cell trial, where an object's 3-D bounding
    sphere was taken for its footprint as well)."""
    crowded = _with_strip("vito_objects", [(0.51, 0.37), (0.60, 0.37), (0.60, 0.46), (0.51, 0.46)])
    with caplog.at_level("WARNING", logger="baton.demo.resting"):
        places = RestingPlaces(crowded, load_scene("vito_objects"), "cylinder")
    assert "workspace(s) strip: no position 0.04 m inside the edges and 0.03 m clear" in caplog.text
    assert "for cylinder resting as cylinder.table_lying (0.135 m across" in caplog.text
    kept = {p.grasp: {w.id for w in p.workspaces} for p in places.placements}
    assert "strip" in kept["cylinder.table_upright"]
    assert "strip" not in kept["cylinder.table_lying"]
    rng = np.random.default_rng(0)
    drawn = 0
    for i in range(60):
        pair = random_pair(rng, places, index=i, same_face=False)
        drawn += "in strip" in pair.description
    assert drawn > 0  # the upright cylinder is still drawn there


def test_pairs_keep_clear_of_the_other_objects_where_the_scene_has_them() -> None:
    """vito_objects: the cylinder's random ends keep clear of the box and the sphere at
    home (a tester's pairs drawn on top of another object failed as the planner's)."""
    import math

    scene = load_scene("vito_objects")
    places = _places("vito_objects", "vito_objects")
    data = scene.make_data()
    others = {o: data.xpos[scene.index.object(o).body][:2] for o in ("box", "sphere")}
    # across, seen from above: the box upright 5 x 5 cm, the sphere; the cylinder (radius
    # 3.5 cm, 20 cm long) upright or lying
    reach = {"box": math.hypot(0.025, 0.025), "sphere": 0.04}
    own = {"cylinder.table_upright": 0.035, "cylinder.table_lying": 0.135}
    assert {p.grasp: p.radius for p in places.placements} == pytest.approx(own)
    rng = np.random.default_rng(5)
    nearest = math.inf
    for i in range(60):
        pair = random_pair(rng, places, index=i, same_face=False)
        for pose in (pair.start_pose, pair.target_pose):
            lying = abs(from_pose(pose)[2, 2]) < 0.5
            radius = own["cylinder.table_lying" if lying else "cylinder.table_upright"]
            for o, xy in others.items():
                gap = math.dist(pose.position[:2], xy) - radius - reach[o]
                nearest = min(nearest, gap)
    assert nearest >= CLEARANCE - 1e-9, nearest
