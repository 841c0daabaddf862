"""Mesh geoms in the collision model: the convex hull of the vertices (as MuJoCo collides
them), inflated so every face moves out by at least the margin; both backends see a mesh
table (``tests/scenes/data/byo``)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
from scipy.spatial import ConvexHull

from baton.scenes.loader import Scene, load_scene
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.service.geometric.collision_geometry import colliding_geoms
from baton.transforms import Transform

BYO = Path(__file__).resolve().parents[2] / "scenes" / "data" / "byo"


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(BYO)


def test_a_mesh_becomes_its_hull(scene: Scene) -> None:
    table = next(s for s in colliding_geoms(scene.model) if s.name == "table")
    assert table.kind == "mesh" and table.hull is not None
    assert len(table.hull) == 8  # the slab's corners
    box, axis, radius, _ = table.bound_terms()
    # about the mesh MuJoCo recentred (and turned to its principal axes)
    np.testing.assert_allclose(sorted(box), [0.02, 0.3, 0.4], atol=1e-6)
    assert axis == 0.0 and radius == 0.0


def test_inflation_moves_every_face_out_by_at_least_the_margin(scene: Scene) -> None:
    table = next(s for s in colliding_geoms(scene.model) if s.name == "table")
    assert table.hull is not None
    inflated = table._hull(0.01)
    for normal_offset in ConvexHull(table.hull).equations:
        n, b = normal_offset[:3], normal_offset[3]
        original = np.max(table.hull @ n)
        grown = np.max(inflated @ n)
        assert grown - original >= 0.01 - 1e-9, (n, b)


@pytest.mark.parametrize("backend", ["fcl", "mujoco"])
@pytest.mark.parametrize(("z", "collides"), [(0.45, True), (0.47, False)])
def test_an_object_sunk_into_the_mesh_table_collides(
    scene: Scene, backend: str, z: float, collides: bool
) -> None:
    """The can's bottom 5 mm into the table top (z 0.45: bottom 0.39) collides; 1 cm above
    (bottom 0.41, margin 0.01 not reached with the margin halved per side) does not."""
    world = CollisionWorld(scene, margin=0.005, backend=backend)  # type: ignore[arg-type]
    can = ObjectState.free("can", Transform((0.6, 0.0, z)))
    query = world.query(scene.home_qpos(), list(scene.index.hand("arm").arm_joints), [can])
    assert query.is_valid(scene.home_qpos()) is not collides
    report = query.check(scene.home_qpos())
    assert bool(report.colliding) is collides
    if collides:
        names = {n for pair in report.colliding for n in pair}
        assert "table" in names and "can" in names
    m = scene.model
    assert int(m.geom_type[m.geom("table").id]) == int(mujoco.mjtGeom.mjGEOM_MESH)
