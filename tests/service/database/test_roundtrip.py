"""YAML import -> export -> import, and YAML -> SQLite -> read, give back the same database."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from baton.schemas.common import Pose
from baton.schemas.database import BoxShape, CylinderShape, Database, MeshShape, SphereShape
from baton.service.database import (
    canonical,
    content_version,
    dump_yaml,
    load_database,
    parse_database,
    read_sqlite,
    read_yaml,
    write_sqlite,
)
from baton.service.database.synth import synthesize

ROOT = Path(__file__).resolve().parents[3]
SHIPPED = sorted((ROOT / "baton" / "databases").glob("*.yaml"))

finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6)
positive = st.floats(min_value=1e-6, max_value=10.0)
names = st.none() | st.text(max_size=20)
shapes = st.none() | st.one_of(
    st.builds(CylinderShape, type=st.just("cylinder"), radius=positive, height=positive),
    st.builds(BoxShape, type=st.just("box"), size=st.tuples(positive, positive, positive)),
    st.builds(SphereShape, type=st.just("sphere"), radius=positive),
    st.builds(MeshShape, type=st.just("mesh"), path=st.just("meshes/part 1.stl")),
)
quaternions = st.tuples(finite, finite, finite, finite).filter(
    lambda q: sum(c * c for c in q) > 1e-6
)
poses = st.builds(Pose, position=st.tuples(finite, finite, finite), quaternion_wxyz=quaternions)


@st.composite
def databases(draw: st.DrawFn) -> Database:
    """Synthetic databases of random size, with random names, shapes, poses and omissions."""
    db = synthesize(
        arms=draw(st.integers(0, 3)),
        surfaces=draw(st.integers(1, 2)),
        grid=(draw(st.integers(1, 3)), draw(st.integers(1, 2))),
        grasps_per_end_effector=draw(st.integers(0, 3)),
        transition_density=draw(st.floats(0.0, 1.0)),
        seed=draw(st.integers(0, 2**32)),
        objects=draw(st.integers(1, 2)),
    )
    objects = [
        o.model_copy(update={"name": draw(names), "shape": draw(shapes)}) for o in db.objects
    ]
    grasps = []
    for g in db.grasps:
        update: dict[str, object] = {"name": draw(names)}
        if draw(st.booleans()):
            update["object_in_end_effector"] = draw(st.none() | poses)
            update["approach"] = draw(st.none() | st.lists(poses, min_size=1, max_size=3))
            update["quality"] = draw(st.none() | st.floats(min_value=1e-9, max_value=1.0))
            update["hand"] = draw(st.none() | st.lists(st.floats(0.0, 1.0), min_size=1, max_size=4))
        grasps.append(g.model_copy(update=update))
    workspaces = [
        w.model_copy(update={"polygon": None, "z": None}) if draw(st.booleans()) else w
        for w in db.workspaces
    ]
    data = db.model_copy(
        update={
            "description": draw(names),
            "objects": objects,
            "grasps": grasps,
            "workspaces": workspaces,
        }
    ).model_dump()
    return Database.model_validate(data)  # re-validated: poses normalised, -0.0 gone


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(databases())
def test_yaml_export_import_is_lossless(db: Database) -> None:
    again = parse_database(dump_yaml(db))
    assert again == canonical(db)
    assert content_version(again) == content_version(db)
    assert dump_yaml(again) == dump_yaml(canonical(db))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(databases())
def test_sqlite_write_read_is_lossless(db: Database) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "db.db"
        write_sqlite(db, path)
        assert read_sqlite(path) == canonical(db)


@pytest.mark.parametrize("source", SHIPPED, ids=[p.name for p in SHIPPED])
def test_shipped_databases_round_trip(source: Path, tmp_path: Path) -> None:
    from_yaml = read_yaml(source)
    compiled = tmp_path / "db.db"
    write_sqlite(from_yaml, compiled)
    assert read_sqlite(compiled) == from_yaml
    exported = tmp_path / "exported.yaml"
    exported.write_text(dump_yaml(read_sqlite(compiled)))
    assert read_yaml(exported) == from_yaml
    assert load_database(source).version == load_database(compiled).version


def test_large_synthetic_round_trip(tmp_path: Path) -> None:
    db = synthesize(4, 2, (8, 8), 100, 0.05, seed=3)
    compiled = tmp_path / "big.db"
    write_sqlite(db, compiled)
    assert read_sqlite(compiled) == db
    assert parse_database(dump_yaml(db)) == db


def test_adjacency_is_symmetric_and_ordered(fig4: Database) -> None:
    text = dump_yaml(fig4).replace("adjacent: [w1, w3]", "adjacent: [w3]")
    one_sided = parse_database(text)  # w2 - w1 now only listed on w1's side
    assert one_sided == fig4
    assert [w.adjacent for w in one_sided.workspaces] == [["w2"], ["w1", "w3"], ["w2"]]


def test_version_depends_on_content(fig4: Database) -> None:
    renamed = fig4.model_copy(update={"name": "other"})
    assert content_version(renamed) != content_version(fig4)
    assert len(content_version(fig4)) == 64


def test_a_string_ending_in_a_newline_keeps_it() -> None:
    """Found by the property test above: "A\\n" was written plain (a regex's "$" matches before
    a trailing newline) and read back as "A"."""
    described = read_yaml(SHIPPED[0]).model_copy(update={"description": "A\n"})
    assert parse_database(dump_yaml(described)).description == "A\n"
