"""A table turned about the vertical: its top face is the turned rectangle, its default
frame runs along its edges, and the workspace cells lie on it.

An outside tester's table was yawed 30 degrees: its top face was taken as the world bounding
box of the box (0.80 x 0.98 m for a 0.40 x 0.90 m top), the workspace grid ran along the
world's axes, and 13 cells centred off the table were kept: the demo put objects there and
they fell to the floor, and the planner accepted placements in mid-air beside the table."""

from __future__ import annotations

import math
import shutil
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from baton.derive.context import WorkspaceParams
from baton.derive.workspaces import _on_top, surface_grid
from baton.scenes.loader import load_scene, scenes_dir

YAW = math.radians(30)


def _turned(tmp_path: Path, polygon: bool) -> Path:
    """Vito's scene, its table turned 30 degrees about its centre, with no frame site."""
    folder = shutil.copytree(scenes_dir() / "vito", tmp_path / "turned")
    xml = folder / "scene.xml"
    text = xml.read_text()
    assert text.count('<body name="table" pos="0.60 0 0">') == 1
    xml.write_text(
        text.replace(
            '<body name="table" pos="0.60 0 0">',
            '<body name="table" pos="0.60 0 0" euler="0 0 0.5235987755982988">',
        )
    )
    binding = folder / "binding.yaml"
    text = binding.read_text()
    assert "    frame_site: table_surface\n" in text
    extra = ""
    if polygon:
        corners = _corners()
        extra = (
            f"    polygon: {[[round(x, 6), round(y, 6)] for x, y in corners]}\n    height: 0.7\n"
        )
    binding.write_text(text.replace("    frame_site: table_surface\n", extra))
    return folder


def _corners() -> list[tuple[float, float]]:
    c, s = math.cos(YAW), math.sin(YAW)
    return [
        (0.6 + c * x - s * y, s * x + c * y)
        for x, y in ((-0.35, -0.65), (0.35, -0.65), (0.35, 0.65), (-0.35, 0.65))
    ]


def test_a_turned_box_tops_the_surface_with_its_own_face_and_frame(tmp_path: Path) -> None:
    scene = load_scene(_turned(tmp_path, polygon=False))
    top = scene.tops["table"]
    assert top.height == pytest.approx(0.7)
    assert np.array(sorted(top.outline)) == pytest.approx(np.array(sorted(_corners())), abs=1e-6)
    grid = surface_grid(SimpleNamespace(scene=scene, workspace=WorkspaceParams()), "table")  # type: ignore[arg-type]
    T = grid.T_world_surface
    assert math.atan2(T[1, 0], T[0, 0]) == pytest.approx(YAW, abs=1e-9)
    assert T[:3, 3] == pytest.approx([0.6, 0.0, 0.7], abs=1e-9)
    cells = [(i, j) for i in range(grid.shape[0]) for j in range(grid.shape[1])]
    size = 2 * np.array([0.35, 0.65]) / WorkspaceParams().cell
    assert grid.shape == tuple(int(n) for n in np.floor(size + 1e-9))
    assert all(_on_top(cell, grid, top.outline) for cell in cells)


def test_a_grid_over_a_turned_polygon_keeps_only_the_cells_on_it(tmp_path: Path) -> None:
    """With a polygon the frame stays along the world's axes: the grid covers the polygon's
    bounding box, and the cells past its edges are left out."""
    scene = load_scene(_turned(tmp_path, polygon=True))
    top = scene.tops["table"]
    grid = surface_grid(SimpleNamespace(scene=scene, workspace=WorkspaceParams()), "table")  # type: ignore[arg-type]
    assert grid.T_world_surface[:3, :3] == pytest.approx(np.eye(3))
    cells = [(i, j) for i in range(grid.shape[0]) for j in range(grid.shape[1])]
    kept = [cell for cell in cells if _on_top(cell, grid, top.outline)]
    assert 0 < len(kept) < len(cells)
    area = len(kept) * WorkspaceParams().cell ** 2
    assert 0.6 * 0.7 * 1.3 < area <= 0.7 * 1.3  # most of the table, none of the floor
