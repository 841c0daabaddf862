"""The compiled SQLite file: schema, constraints, version checks, atomic writes."""

from __future__ import annotations

import os
import shutil
import sqlite3
from pathlib import Path

import pytest

from baton.schemas.database import Database
from baton.schemas.errors import DatabaseError
from baton.service.database import (
    load_database,
    read_database,
    read_sqlite,
    sqlite_store,
    write_sqlite,
)
from baton.service.database.sqlite_schema import APPLICATION_ID, SCHEMA_VERSION


@pytest.fixture
def fig4_db(fig4: Database, tmp_path: Path) -> Path:
    path = tmp_path / "fig4.db"
    write_sqlite(fig4, path)
    return path


def _rows(path: Path, sql: str) -> list[tuple[object, ...]]:
    with sqlite3.connect(path) as conn:
        return conn.execute(sql).fetchall()


def test_tables_mirror_the_paper(fig4_db: Path) -> None:
    tables = {r[0] for r in _rows(fig4_db, "SELECT name FROM sqlite_master WHERE type = 'table'")}
    assert tables == {
        "meta", "objects", "end_effectors", "workspaces", "workspace_vertices", "reachability",
        "adjacency", "grasps", "approach_poses", "hand_closures", "transitions",
    }  # fmt: skip
    strict = _rows(
        fig4_db,
        "SELECT name, strict FROM pragma_table_list WHERE schema = 'main' AND type = 'table'",
    )
    assert all(flag == 1 for name, flag in strict if not name.startswith("sqlite_")), strict
    assert _rows(fig4_db, "PRAGMA user_version") == [(SCHEMA_VERSION,)]
    assert _rows(fig4_db, "PRAGMA application_id") == [(APPLICATION_ID,)]
    # Adjacency once per unordered pair, both directions in the view.
    assert _rows(fig4_db, "SELECT * FROM adjacency ORDER BY 1, 2") == [("w1", "w2"), ("w2", "w3")]
    assert len(_rows(fig4_db, "SELECT * FROM adjacency_both")) == 4
    # Primitives follow the movable flags.
    primitives = dict(
        ((s, t), p)
        for s, t, p in _rows(fig4_db, "SELECT source, target, primitive FROM transitions")
    )
    assert primitives[("g1", "g5")] == "pick"
    assert primitives[("g5", "g1")] == "place"
    assert primitives[("g5", "g7")] == "handoff"
    assert len(primitives) == 32
    assert _rows(fig4_db, "SELECT count(*) FROM workspace_vertices WHERE workspace = 'w2'") == [
        (4,)
    ]
    assert _rows(fig4_db, "SELECT value FROM hand_closures WHERE grasp = 'g4' ORDER BY step") == [
        (0.0,), (0.6,), (1.0,)
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("sql", "error"),
    [
        ("INSERT INTO transitions VALUES ('g1', 'g2', 9, 0, 'pick')", "within one end-effector"),
        ("INSERT INTO transitions VALUES ('g4', 'g7', 9, 0, 'pick')", "primitive does not follow"),
        ("INSERT INTO transitions VALUES ('g4', 'g99', 9, 0, 'handoff')", "unknown grasp"),
        ("UPDATE grasps SET object = 'pot' WHERE id = 'g1'", "FOREIGN KEY"),
        ("UPDATE grasps SET quality = 2 WHERE id = 'g1'", "CHECK constraint"),
        ("UPDATE workspaces SET z_min = 1 WHERE id = 'w1'", "CHECK constraint"),
        ("UPDATE objects SET radius = NULL", "CHECK constraint"),
        ("INSERT INTO adjacency VALUES ('w3', 'w1')", "CHECK constraint"),
        ("UPDATE end_effectors SET movable = 'yes'", "cannot store TEXT value in INTEGER"),
    ],
)
def test_constraints_guard_direct_edits(fig4_db: Path, sql: str, error: str) -> None:
    with sqlite3.connect(fig4_db) as conn:
        conn.execute("PRAGMA foreign_keys = ON")
        with pytest.raises(sqlite3.Error, match=error):
            conn.execute(sql)


def test_wrong_or_newer_schema_version(fig4_db: Path) -> None:
    for version, message in ((SCHEMA_VERSION + 1, "newer than this Baton"), (0, "not supported")):
        with sqlite3.connect(fig4_db) as conn:
            conn.execute(f"PRAGMA user_version = {version}")
        with pytest.raises(DatabaseError, match=message):
            read_sqlite(fig4_db)


def test_not_a_baton_file(tmp_path: Path) -> None:
    other = tmp_path / "other.db"
    with sqlite3.connect(other) as conn:
        conn.execute("CREATE TABLE t (x)")
    with pytest.raises(DatabaseError, match="not a Baton database"):
        read_sqlite(other)
    text = tmp_path / "text.db"
    text.write_text("format: baton-db/1\n" * 200)
    with pytest.raises(DatabaseError, match="not an SQLite database"):
        read_sqlite(text)
    with pytest.raises(DatabaseError, match="no such database file"):
        read_sqlite(tmp_path / "missing.db")
    assert not (tmp_path / "missing.db").exists()


def test_edited_content_is_detected(fig4_db: Path) -> None:
    with sqlite3.connect(fig4_db) as conn:
        conn.execute("UPDATE grasps SET name = 'Renamed' WHERE id = 'g1'")
    with pytest.raises(DatabaseError, match="does not match its recorded sha256"):
        read_sqlite(fig4_db)


def test_invalid_rows_are_rejected_on_read(fig4_db: Path) -> None:
    with sqlite3.connect(fig4_db) as conn:
        conn.execute("UPDATE approach_poses SET qw = 0, qx = 0, qy = 0, qz = 0 WHERE grasp = 'g4'")
    with pytest.raises(DatabaseError, match="quaternion must not be zero"):
        read_sqlite(fig4_db)


def test_failed_replace_keeps_old_file(
    fig4: Database, fig4_db: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    before = fig4_db.read_bytes()
    other = fig4.model_copy(update={"name": "changed"})

    def failing_replace(src: object, dst: object) -> None:
        raise OSError("disk full (simulated)")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(OSError, match="simulated"):
        write_sqlite(other, fig4_db)
    monkeypatch.undo()
    assert fig4_db.read_bytes() == before
    assert [p.name for p in fig4_db.parent.iterdir()] == ["fig4.db"]  # no temp file left
    assert read_sqlite(fig4_db) == fig4


def test_failure_mid_write_leaves_no_file(
    fig4: Database, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real_insert = sqlite_store._insert

    def insert_then_fail(conn: sqlite3.Connection, db: Database) -> None:
        real_insert(conn, db)
        raise sqlite3.OperationalError("database or disk is full (simulated)")

    monkeypatch.setattr(sqlite_store, "_insert", insert_then_fail)
    with pytest.raises(DatabaseError, match="simulated"):
        write_sqlite(fig4, tmp_path / "new.db")
    assert list(tmp_path.iterdir()) == []


def test_invalid_model_is_not_written(fig4: Database, tmp_path: Path) -> None:
    g1 = fig4.grasps[0].model_copy(update={"transitions": [*fig4.grasps[0].transitions]})
    g1.transitions.append(g1.transitions[0].model_copy(update={"to": "g2"}))  # table -> table
    broken = fig4.model_copy(update={"grasps": [g1, *fig4.grasps[1:]]})
    existing = tmp_path / "db.db"
    existing.write_bytes(b"old")
    with pytest.raises(DatabaseError, match="cannot write the database"):
        write_sqlite(broken, existing)
    assert existing.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["db.db"]


def test_file_permissions_follow_umask(fig4_db: Path) -> None:
    mask = os.umask(0)
    os.umask(mask)
    assert fig4_db.stat().st_mode & 0o777 == 0o666 & ~mask


def test_load_database_dispatch(fig4_path: Path, fig4_db: Path, tmp_path: Path) -> None:
    from_yaml, from_db = load_database(fig4_path), load_database(fig4_db)
    assert from_yaml.db == from_db.db
    assert from_yaml.version == from_db.version
    assert from_db.path == fig4_db
    copy = tmp_path / "fig4.SQLITE"
    shutil.copy(fig4_db, copy)
    assert read_database(copy) == from_db.db
    with pytest.raises(DatabaseError, match=r"allowed: \.db, \.sqlite, \.yaml, \.yml"):
        load_database(tmp_path / "fig4.json")
    with pytest.raises(DatabaseError, match="no suffix"):
        load_database(tmp_path / "fig4")


@pytest.mark.parametrize("name", ["data#1.db", "what?mode=rwc.db", "100%41.db", "sp ace.db"])
def test_path_with_uri_characters_opens_that_file_read_only(
    fig4: Database, tmp_path: Path, name: str
) -> None:
    folder = tmp_path / "dir#x"
    folder.mkdir()
    path = folder / name
    write_sqlite(fig4, path)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    assert read_sqlite(path) == fig4
    assert sorted(p.name for p in tmp_path.rglob("*")) == before  # no truncated path created
    os.chmod(path, 0o444)  # read-only file: a read-write open would fail or create a journal
    try:
        assert read_sqlite(path) == fig4
    finally:
        os.chmod(path, 0o644)


def test_missing_path_with_uri_characters_creates_nothing(tmp_path: Path) -> None:
    with pytest.raises(DatabaseError, match="no such database file"):
        read_sqlite(tmp_path / "gone#1.db")
    assert list(tmp_path.iterdir()) == []
