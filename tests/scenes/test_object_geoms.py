"""An object bound to fewer geoms than collide on its body, or declared more symmetric than
they are, is said when the scene loads for planning and by ``baton scene check`` (outside
trial: a mug bound to its body alone had a finger planned through its handle, and a target
reached turned 45 degrees about z, with no word of either)."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from baton.cli.scene_check import scene_report
from baton.databases import shipped_database
from baton.scenes.loader import load_scene
from baton.service.factory import build_planner
from tests.derive.test_cli import CYLINDER_GEOM, _scene_copy

HANDLE = '<geom name="handle" type="box" size="0.01 0.006 0.03" pos="0.045 0 0" mass="0.02"/>'
LEFT_OUT = (
    "object 'cylinder': geoms handle of its body collide in the simulation but are not in "
    "the binding's geoms [cylinder]: the planner does not see them"
)
TOO_SYMMETRIC = (
    "object 'cylinder': the binding declares symmetry cylinder but its colliding geoms "
    "(handle, cylinder) have symmetry none"
)


def _with_handle(tmp_path: Path, *, symmetry: bool) -> Path:
    folder = _scene_copy(tmp_path, CYLINDER_GEOM, HANDLE + CYLINDER_GEOM)
    if symmetry:
        binding = folder / "binding.yaml"
        text = binding.read_text()
        assert text.count("    geoms: [cylinder]\n") == 1
        binding.write_text(
            text.replace(
                "    geoms: [cylinder]\n", "    geoms: [cylinder]\n    symmetry: cylinder\n"
            )
        )
    return folder


def test_a_colliding_geom_left_out_and_a_declared_symmetry_are_said(tmp_path: Path) -> None:
    warnings = load_scene(_with_handle(tmp_path, symmetry=True)).object_geom_warnings()
    assert len(warnings) == 2
    assert warnings[0].startswith(LEFT_OUT), warnings
    assert warnings[1].startswith(TOO_SYMMETRIC), warnings
    assert "declare symmetry none (or leave it out)" in warnings[1]


def test_the_planner_logs_them_when_it_binds_the_scene(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    folder = _with_handle(tmp_path, symmetry=True)
    with caplog.at_level(logging.WARNING):
        build_planner(shipped_database("vito_cylinder"), str(folder), warm=False)
    messages = [r.getMessage() for r in caplog.records]
    assert any(m.startswith(LEFT_OUT) for m in messages), caplog.text
    assert any(m.startswith(TOO_SYMMETRIC) for m in messages), caplog.text


def test_scene_check_says_them(tmp_path: Path) -> None:
    report = scene_report(load_scene(_with_handle(tmp_path, symmetry=False)), samples=20, seed=0)
    assert any(w.startswith(LEFT_OUT) for w in report["warnings"]), report["warnings"]
    # no symmetry declared: the object's own (none, with the handle) is not a claim
    assert not any("declares symmetry" in w for w in report["warnings"])


@pytest.mark.parametrize("scene", ["vito", "vito_objects", "vito_pair", "twin6"])
def test_the_shipped_scenes_bind_every_colliding_geom(scene: str) -> None:
    assert load_scene(scene).object_geom_warnings() == []


def test_declaring_less_symmetry_than_the_geoms_have_is_no_warning() -> None:
    from baton.scenes.loader import _within

    assert _within("none", "cylinder") and _within("box", "cylinder")
    assert _within("cylinder", "sphere") and _within("box", "box")
    assert not _within("cylinder", "box") and not _within("sphere", "cylinder")
    assert not _within("box", "none")
