"""The grasp database: YAML authoring format, compiled SQLite store, synthetic databases.

``load_database`` is the one entry point the planner uses; it takes either form.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from baton.databases import resolve_database_path, shipped_databases
from baton.schemas.database import Database
from baton.schemas.errors import DatabaseError
from baton.service.database.canonical import canonical, content_version
from baton.service.database.problems import DatabaseProblems, Problem
from baton.service.database.sqlite_store import read_sqlite, read_sqlite_versioned, write_sqlite
from baton.service.database.yaml_dump import dump_yaml
from baton.service.database.yaml_io import parse_database, read_yaml

__all__ = [
    "SQLITE_SUFFIXES",
    "YAML_SUFFIXES",
    "DatabaseProblems",
    "LoadedDatabase",
    "Problem",
    "canonical",
    "compile_database",
    "content_version",
    "dump_yaml",
    "load_database",
    "parse_database",
    "read_database",
    "read_sqlite",
    "read_yaml",
    "write_sqlite",
]

SQLITE_SUFFIXES = (".db", ".sqlite")
YAML_SUFFIXES = (".yaml", ".yml")


@dataclass(frozen=True)
class LoadedDatabase:
    db: Database
    version: str
    """sha256 of the canonical content: the YAML source and its compiled SQLite agree."""
    path: Path


def read_database(path: Path | str) -> Database:
    """The database at ``path``, SQLite (``.db``/``.sqlite``) or YAML (``.yaml``/``.yml``);
    a bare name such as ``paper_fig4`` that is no file here is a shipped database."""
    path = resolve_database_path(path)
    if not path.suffix and len(path.parts) == 1 and not path.exists():
        raise DatabaseError(
            f"{path}: no such database file, and no shipped database of that name "
            f"(shipped: {', '.join(shipped_databases())})"
        )
    if path.is_dir():
        raise DatabaseError(
            f"{path} is a folder; give a database file "
            f"({', '.join(SQLITE_SUFFIXES + YAML_SUFFIXES)}) or a shipped database's name"
        )
    suffix = path.suffix.lower()
    if suffix in SQLITE_SUFFIXES:
        return read_sqlite(path)
    if suffix in YAML_SUFFIXES:
        return read_yaml(path)
    allowed = ", ".join(SQLITE_SUFFIXES + YAML_SUFFIXES)
    raise DatabaseError(
        f"{path}: unknown database file type {path.suffix or '(no suffix)'!r}; allowed: {allowed}"
    )


def compile_database(source: Path | str, output: Path | str) -> Database:
    """``baton db import``: read and validate ``source``, write it to the SQLite ``output``.

    All or nothing: an invalid source raises ``DatabaseError`` and writes nothing; an
    existing ``output`` is replaced only by a complete new file.
    """
    output = Path(output)
    if output.suffix.lower() not in SQLITE_SUFFIXES:
        raise DatabaseError(
            f"{output}: the output must be an SQLite file ({', '.join(SQLITE_SUFFIXES)})"
        )
    db = read_database(source)
    write_sqlite(db, output)
    return db


def load_database(path: Path | str) -> LoadedDatabase:
    """Read the database at ``path`` with its content version; raises ``DatabaseError``."""
    path = resolve_database_path(path)
    if path.suffix.lower() in SQLITE_SUFFIXES:
        db, version = read_sqlite_versioned(path)
    else:
        db = read_database(path)
        version = content_version(db)
    return LoadedDatabase(db=db, version=version, path=path)
