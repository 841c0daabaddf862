"""Read a ``baton-db/1`` YAML database (every problem located by file, line and record)."""

from __future__ import annotations

import logging
from pathlib import Path

from baton.databases import resolve_database_path, shipped_databases
from baton.schemas.database import Database
from baton.schemas.errors import DatabaseError
from baton.service.database.canonical import canonical
from baton.service.database.problems import DatabaseProblems, Problem, field_text
from baton.service.database.validate import validate_data
from baton.service.database.yaml_loader import YamlSyntaxError, parse_yaml

log = logging.getLogger(__name__)


def read_yaml(path: Path | str) -> Database:
    """Load, validate and canonicalise the YAML database at ``path``.

    Raises :class:`~baton.service.database.problems.DatabaseProblems` (a ``DatabaseError``)
    listing every problem as ``FILE:LINE: record TABLE[i] id=ID: message``.
    """
    path = resolve_database_path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise DatabaseError(
            f"{path}: no such database file (shipped databases, usable by name: "
            f"{', '.join(shipped_databases())})"
        ) from None
    except OSError as exc:
        raise DatabaseError(f"{path}: cannot read: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DatabaseProblems(
            [Problem(str(path), 0, f"not UTF-8 text (byte {exc.start}): is this a YAML file?")]
        ) from None
    return parse_database(text, file=str(path), base_dir=path.parent)


def parse_database(text: str, *, file: str = "<string>", base_dir: Path | None = None) -> Database:
    """Validate the YAML ``text``; ``base_dir`` is where mesh paths live (``None``: unchecked)."""
    try:
        parsed = parse_yaml(text)
    except YamlSyntaxError as exc:
        raise DatabaseProblems([Problem(file, exc.line, exc.message)]) from None
    syntax = [
        Problem(file, p.line, p.message, *_record(parsed.data, p.path)) for p in parsed.problems
    ]
    db, found = validate_data(parsed.data, parsed.lines, file, base_dir)
    problems = syntax + [p for p in found if not _masked(p, syntax)]
    if problems or db is None:
        problems.sort(key=lambda p: p.line)
        raise DatabaseProblems(problems)
    log.debug("validated %s: %d grasps", file, len(db.grasps))
    return canonical(db)


def _record(
    data: object, path: tuple[str | int, ...]
) -> tuple[str | None, int | None, str | None, str]:
    """The record a YAML problem at ``path`` is in (table, index, id) and the field's path
    inside it (``transitions[1].cost``); outside any record, the path from the document."""
    if (
        len(path) >= 2
        and isinstance(data, dict)
        and isinstance(path[0], str)
        and isinstance(path[1], int)
        and isinstance(data.get(path[0]), list)
    ):
        record = data[path[0]][path[1]]
        rid = record.get("id") if isinstance(record, dict) else None
        return path[0], path[1], rid if isinstance(rid, str) else None, field_text(path[2:])
    return None, None, None, field_text(path)


def _masked(problem: Problem, yaml_problems: list[Problem]) -> bool:
    """A validation error on a value the YAML layer already reported (a NaN, say)."""
    return any(p.line == problem.line and p.table == problem.table for p in yaml_problems)
