"""A database object whose shape is not its scene geom is said when a planner binds the
two: plans rest and grasp the database's shape, the executor simulates the geom (outside
trial: a capsule planned as a cylinder stood on its round end, and the demo said success)."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from baton.databases import shipped_database
from baton.scenes.loader import load_scene
from baton.service.database import load_database
from baton.service.factory import build_planner
from tests.derive.test_cli import CYLINDER_GEOM, _scene_copy


@pytest.mark.parametrize(
    ("geom", "said"),
    [
        (
            '<geom name="cylinder" type="capsule" size="0.035 0.10"',
            "object 'cylinder' is a cylinder (35, 200 mm) in database 'vito_cylinder' but a "
            "capsule geom in scene",
        ),
        (
            '<geom name="cylinder" type="cylinder" size="0.045 0.10"',
            "object 'cylinder' is a cylinder (35, 200 mm) in database 'vito_cylinder' but a "
            "cylinder geom (45, 200 mm) in scene",
        ),
    ],
)
def test_a_shape_unlike_the_scenes_geom_is_a_warning(
    tmp_path: Path, caplog: pytest.LogCaptureFixture, geom: str, said: str
) -> None:
    folder = _scene_copy(tmp_path, CYLINDER_GEOM, geom)
    with caplog.at_level(logging.WARNING):
        build_planner(shipped_database("vito_cylinder"), str(folder), warm=False)
    assert any(said in r.getMessage() for r in caplog.records), caplog.text


def test_the_shipped_scenes_agree_with_their_databases() -> None:
    db = load_database(shipped_database("vito_cylinder")).db
    assert load_scene("vito").shape_mismatches(db) == []
    objects = load_database(shipped_database("vito_objects")).db
    assert load_scene("vito_objects").shape_mismatches(objects) == []
