"""Problems found in a database file, located by file, line and record, and their error."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from baton.schemas.errors import DatabaseError
from baton.schemas.known import shown

TABLES: tuple[str, ...] = ("objects", "end_effectors", "workspaces", "grasps")

Loc = tuple[str | int, ...]


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a database file.

    ``table``/``index``/``record_id`` name the record (``None`` for document-level
    problems); ``field`` is the path inside the record (``transitions[2].to``).
    """

    file: str
    line: int
    message: str
    table: str | None = None
    index: int | None = None
    record_id: str | None = None
    field: str = ""

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line > 0 else self.file
        parts = [where]
        if self.table is not None and self.index is not None:
            rid = f" id={shown(self.record_id)}" if self.record_id is not None else ""
            parts.append(f"record {self.table}[{self.index}]{rid}")
        text = f"{self.field}: {self.message}" if self.field else self.message
        return ": ".join([*parts, text])


class DatabaseProblems(DatabaseError):
    """A database file with one or more problems; ``problems`` lists them all."""

    def __init__(self, problems: Sequence[Problem]) -> None:
        self.problems: list[Problem] = list(problems)
        count = len(self.problems)
        head = f"{count} problem{'s' if count != 1 else ''} in the database"
        super().__init__(
            head + ":\n" + "\n".join(f"  {p}" for p in self.problems),
            details={"problems": [str(p) for p in self.problems]},
        )


def field_text(path: Loc) -> str:
    """``('transitions', 2, 'to')`` -> ``transitions[2].to``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def locate(
    file: Path | str,
    loc: Loc,
    message: str,
    data: Any,
    lines: dict[Loc, int],
) -> Problem:
    """A :class:`Problem` for a value at ``loc`` (a pydantic or ``reference_problems`` loc).

    Parts of ``loc`` that are not in the data (union tags such as ``cylinder``, validator
    names) are skipped; the line is that of the deepest part that is.
    """
    path: list[str | int] = []
    node = data
    for part in loc:
        child = _child(node, part)
        if child is _MISSING:
            continue
        path.append(part)
        node = child
    line = 0
    for depth in range(len(path), -1, -1):
        found = lines.get(tuple(path[:depth]))
        if found is not None:
            line = found
            break
    table: str | None = None
    index: int | None = None
    record_id: str | None = None
    inner: Loc = tuple(path)
    if len(path) >= 2 and path[0] in TABLES and isinstance(path[1], int):
        table, index = str(path[0]), path[1]
        record = data[table][index]
        if isinstance(record, dict) and isinstance(record.get("id"), str):
            record_id = record["id"]
        inner = tuple(path[2:])
        if len(loc) > len(path) and isinstance(loc[-1], str) and loc[-1] not in path:
            inner = (*inner, loc[-1])  # e.g. a missing key: name it
    elif len(loc) > len(path) and isinstance(loc[-1], str):
        inner = (*inner, loc[-1])
    return Problem(
        file=str(file),
        line=line,
        message=message,
        table=table,
        index=index,
        record_id=record_id,
        field=field_text(inner),
    )


class _Missing:
    pass


_MISSING = _Missing()


def _child(node: Any, part: str | int) -> Any:
    if isinstance(node, dict) and part in node:
        return node[part]
    if isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
        return node[part]
    return _MISSING
