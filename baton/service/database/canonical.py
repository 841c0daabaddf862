"""The canonical form of a database, and its content version.

Adjacency is undirected: authors may list a pair on one side or both. The canonical form
lists every neighbour on both sides, once, in the order of the ``workspaces`` table, so
the YAML and the SQLite form of one database compare equal and hash the same.
"""

from __future__ import annotations

import hashlib

from baton.schemas.database import Database


def canonical(db: Database) -> Database:
    """``db`` with symmetric, de-duplicated adjacency lists in workspace order."""
    order = {w.id: i for i, w in enumerate(db.workspaces)}
    neighbours: dict[str, set[str]] = {w.id: set() for w in db.workspaces}
    for ws in db.workspaces:
        for other in ws.adjacent:
            if other in neighbours and other != ws.id:
                neighbours[ws.id].add(other)
                neighbours[other].add(ws.id)
    changed = False
    workspaces = []
    for ws in db.workspaces:
        adjacent = sorted(neighbours[ws.id], key=order.__getitem__)
        if adjacent != ws.adjacent:
            changed = True
            ws = ws.model_copy(update={"adjacent": adjacent})
        workspaces.append(ws)
    return db.model_copy(update={"workspaces": workspaces}) if changed else db


def content_version(db: Database) -> str:
    """sha256 (hex) of the canonical JSON of ``db``: equal content, equal version.

    The JSON is pydantic's (fields in schema order, shortest round-trip floats), so the
    version also changes when the schema of the records does.
    """
    # A database without a derivation header or costs hashes as it did before they existed.
    exclude = {name for name in ("costs", "derived") if getattr(db, name) is None} or None
    text = canonical(db).model_dump_json(exclude=exclude)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
