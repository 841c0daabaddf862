"""Write and read the compiled SQLite form of a grasp database (schema in ``sqlite_schema``).

Writing is atomic: the file is built under a temporary name in the target folder, flushed
to disk and renamed over the target, so a failure leaves no file and never touches an
existing one. Reading checks that the file is a Baton database of this schema version.
"""

from __future__ import annotations

import logging
import sqlite3
from collections.abc import Iterator
from pathlib import Path

from pydantic import ValidationError

from baton.schemas.database import FORMAT, Database, primitive_of
from baton.schemas.errors import DatabaseError
from baton.service.database.atomic import replace_atomically
from baton.service.database.canonical import canonical, content_version
from baton.service.database.sqlite_rows import database_from_rows
from baton.service.database.sqlite_schema import (
    APPLICATION_ID,
    DDL,
    SCHEMA_VERSION,
    TRANSITION_PROBLEMS,
    TRIGGERS,
)

log = logging.getLogger(__name__)


def write_sqlite(db: Database, path: Path | str) -> None:
    """Compile ``db`` into the SQLite file ``path``, atomically (all or nothing)."""
    path = Path(path)
    db = canonical(db)

    def fill(tmp: Path) -> None:
        conn = sqlite3.connect(tmp, isolation_level=None)
        try:
            conn.execute("PRAGMA journal_mode = MEMORY")
            conn.execute("PRAGMA synchronous = OFF")  # durability: replace_atomically fsyncs
            conn.execute("PRAGMA foreign_keys = ON")
            conn.execute("BEGIN")
            _create(conn, DDL)
            _insert(conn, db)
            _check_transitions(conn)
            _create(conn, TRIGGERS)
            conn.execute("COMMIT")
        except sqlite3.Error as exc:
            raise DatabaseError(f"{path}: cannot write the database: {exc}") from exc
        finally:
            conn.close()

    replace_atomically(path, fill)
    log.info("wrote %s (%d grasps)", path, len(db.grasps))


def _create(conn: sqlite3.Connection, script: str) -> None:
    # executescript would COMMIT first; run the statements inside our transaction instead.
    for statement in _statements(script):
        conn.execute(statement)


def _check_transitions(conn: sqlite3.Connection) -> None:
    bad = conn.execute(TRANSITION_PROBLEMS).fetchall()
    if bad:
        raise sqlite3.IntegrityError(
            "; ".join(f"transition {s!r} -> {t!r} {problem}" for s, t, problem in bad)
        )


def _statements(script: str) -> Iterator[str]:
    buffer = ""
    for line in script.splitlines(keepends=True):
        buffer += line
        if sqlite3.complete_statement(buffer):
            if buffer.strip():
                yield buffer
            buffer = ""


def _insert(conn: sqlite3.Connection, db: Database) -> None:
    meta = {"format": db.format, "name": db.name, "sha256": content_version(db)}
    if db.description is not None:
        meta["description"] = db.description
    if db.costs is not None:  # only the fields the file set: defaults stay the contract's
        meta["costs"] = db.costs.model_dump_json(exclude_unset=True)
    if db.derived is not None:
        meta["derived"] = db.derived.model_dump_json()
    conn.executemany("INSERT INTO meta VALUES (?, ?)", meta.items())
    conn.executemany(
        "INSERT INTO objects VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        [(o.id, i, o.name, *_shape_row(o.shape)) for i, o in enumerate(db.objects)],
    )
    conn.executemany(
        "INSERT INTO end_effectors VALUES (?, ?, ?, ?)",
        [(e.id, i, e.name, int(e.movable)) for i, e in enumerate(db.end_effectors)],
    )
    conn.executemany(
        "INSERT INTO workspaces VALUES (?, ?, ?, ?, ?)",
        [
            (w.id, i, w.name, *(w.z if w.z is not None else (None, None)))
            for i, w in enumerate(db.workspaces)
        ],
    )
    conn.executemany(
        "INSERT INTO workspace_vertices VALUES (?, ?, ?, ?)",
        [(w.id, k, x, y) for w in db.workspaces for k, (x, y) in enumerate(w.polygon or [])],
    )
    conn.executemany(
        "INSERT INTO reachability VALUES (?, ?, ?)",
        [(e.id, wid, k) for e in db.end_effectors for k, wid in enumerate(e.workspaces)],
    )
    pairs = {tuple(sorted((w.id, other))) for w in db.workspaces for other in w.adjacent}
    conn.executemany("INSERT INTO adjacency VALUES (?, ?)", sorted(pairs))
    conn.executemany(
        "INSERT INTO grasps VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        [
            (
                g.id,
                i,
                g.object,
                g.end_effector,
                g.name,
                g.quality,
                *(
                    (*g.object_in_end_effector.position, *g.object_in_end_effector.quaternion_wxyz)
                    if g.object_in_end_effector is not None
                    else (None,) * 7
                ),
            )
            for i, g in enumerate(db.grasps)
        ],
    )
    conn.executemany(
        "INSERT INTO approach_poses VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
        [
            (g.id, k, *p.position, *p.quaternion_wxyz)
            for g in db.grasps
            for k, p in enumerate(g.approach or [])
        ],
    )
    conn.executemany(
        "INSERT INTO hand_closures VALUES (?, ?, ?)",
        [(g.id, k, v) for g in db.grasps for k, v in enumerate(g.hand or [])],
    )
    movable = {e.id: e.movable for e in db.end_effectors}
    grasp_ee = {g.id: g.end_effector for g in db.grasps}
    rows = []
    for g in db.grasps:
        for k, t in enumerate(g.transitions):
            giver, receiver = movable.get(g.end_effector), movable.get(grasp_ee.get(t.to, ""))
            if giver is None or receiver is None or not (giver or receiver):
                primitive = "invalid"  # rejected by the CHECK / trigger with a clear message
            else:
                primitive = primitive_of(giver, receiver)
            rows.append((g.id, t.to, k, t.cost, primitive))
    conn.executemany("INSERT INTO transitions VALUES (?, ?, ?, ?, ?)", rows)


def _shape_row(shape: object) -> tuple[object, ...]:
    kind = getattr(shape, "type", None)
    if kind == "cylinder":
        return ("cylinder", shape.radius, shape.height, None, None, None, None)  # type: ignore[attr-defined]
    if kind == "box":
        return ("box", None, None, *shape.size, None)  # type: ignore[attr-defined]
    if kind == "sphere":
        return ("sphere", shape.radius, None, None, None, None, None)  # type: ignore[attr-defined]
    if kind == "mesh":
        return ("mesh", None, None, None, None, None, shape.path)  # type: ignore[attr-defined]
    return (None,) * 7


# ---------------------------------------------------------------- reading
def read_sqlite(path: Path | str) -> Database:
    """The database in the SQLite file ``path``; raises ``DatabaseError`` for anything else."""
    return read_sqlite_versioned(path)[0]


def read_sqlite_versioned(path: Path | str) -> tuple[Database, str]:
    """The database in ``path`` and its content version (checked against the stored one)."""
    path = Path(path)
    if not path.is_file():
        raise DatabaseError(f"{path}: no such database file")
    try:
        # as_uri() percent-escapes '#', '?' and '%', which a URI would otherwise read as its
        # fragment/query (opening a truncated path); mode=ro never creates a file.
        conn = sqlite3.connect(f"{path.resolve().as_uri()}?mode=ro", uri=True)
    except sqlite3.Error as exc:
        raise DatabaseError(f"{path}: cannot open: {exc}") from None
    try:
        _check_header(conn, path)
        meta = dict(conn.execute("SELECT key, value FROM meta"))
        if meta.get("format") != FORMAT:
            raise DatabaseError(
                f"{path}: format {meta.get('format')!r} is not supported; expected {FORMAT!r}"
            )
        db = database_from_rows(conn, meta)
    except ValidationError as exc:
        shown = "; ".join(
            f"{'.'.join(str(p) for p in e['loc'])}: {e['msg'].removeprefix('Value error, ')}"
            for e in exc.errors()[:5]
        )
        raise DatabaseError(f"{path}: invalid content (edited outside Baton?): {shown}") from None
    except sqlite3.Error as exc:
        raise DatabaseError(f"{path}: not a readable Baton database: {exc}") from None
    finally:
        conn.close()
    version = content_version(db)
    if meta.get("sha256") != version:
        raise DatabaseError(
            f"{path}: content does not match its recorded sha256 (edited or damaged); "
            "re-import it from the YAML source"
        )
    return db, version


def _check_header(conn: sqlite3.Connection, path: Path) -> None:
    try:
        app_id = conn.execute("PRAGMA application_id").fetchone()[0]
        version = conn.execute("PRAGMA user_version").fetchone()[0]
    except sqlite3.DatabaseError as exc:
        raise DatabaseError(f"{path}: not an SQLite database ({exc})") from None
    if app_id != APPLICATION_ID:
        raise DatabaseError(
            f"{path}: not a Baton database (SQLite application_id {app_id:#x}, "
            f"expected {APPLICATION_ID:#x}); compile one with 'baton db import DB.yaml -o DB.db'"
        )
    if version > SCHEMA_VERSION:
        raise DatabaseError(
            f"{path}: schema version {version} is newer than this Baton supports "
            f"({SCHEMA_VERSION}); upgrade Baton or re-import the YAML source"
        )
    if version != SCHEMA_VERSION:
        raise DatabaseError(
            f"{path}: schema version {version} is not supported (expected {SCHEMA_VERSION}); "
            "re-import the YAML source"
        )
