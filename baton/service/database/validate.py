"""Validate parsed YAML data as a :class:`~baton.schemas.database.Database`, collecting every problem.

Record-level rules are the pydantic models'; cross-record rules are
:func:`baton.schemas.database.reference_problems`. When some records are invalid, the
cross-record rules still run on the valid ones (invalid records stand in by id only), so
one run reports as much as it can.
"""

from __future__ import annotations

import dataclasses
import json
import re
import typing
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from baton.schemas import database as schema
from baton.schemas.common import ID_PATTERN
from baton.schemas.database import Database, reference_problems
from baton.schemas.fields import fields_at
from baton.service.database.problems import Loc, Problem, locate

ID_MAX_LENGTH = 64
"""The longest id ``ID_PATTERN`` allows (a letter and up to 63 more characters)."""

_RECORD_MODELS: dict[str, type[BaseModel]] = {
    "objects": schema.ObjectRecord,
    "end_effectors": schema.EndEffectorRecord,
    "workspaces": schema.WorkspaceRecord,
    "grasps": schema.GraspRecord,
}
_CONTEXT = {"skip_references": True}


def validate_data(
    data: Any, lines: dict[Loc, int], file: Path | str, base_dir: Path | None
) -> tuple[Database | None, list[Problem]]:
    """The database in ``data`` (``None`` if invalid) and every problem found.

    ``base_dir`` is the folder mesh paths are relative to (``None``: do not check files).
    """
    if not isinstance(data, dict):
        kind = "empty" if data is None else f"a {type(data).__name__}"
        return None, [
            Problem(str(file), lines.get((), 1), f"the document must be a mapping, got {kind}")
        ]
    problems: list[Problem] = []
    try:
        db: Database | None = _validate_strictly(data)
    except ValidationError as exc:
        db = None
        problems.extend(
            _merge_union_branches(
                [locate(file, err["loc"], _message(err), data, lines) for err in exc.errors()]
            )
        )
    partial = _Partial(db, set(), set()) if db is not None else _partial(data, problems)
    if partial is not None:
        for loc, message in reference_problems(partial.db):
            if not _involves_stub(partial, loc):
                problems.append(locate(file, loc, message, data, lines))
    if db is not None and base_dir is not None:
        problems.extend(_mesh_problems(db, base_dir, file, data, lines))
    problems.sort(key=lambda p: p.line)
    return (db if not problems else None), problems


def _validate_strictly(data: dict[str, Any]) -> Database:
    """Validate with no type coercion: a quoted ``"1"`` or a ``true`` is no number, and
    ``"yes"`` or ``1`` no boolean (an integer still is a number). Strict JSON validation does
    that while taking lists for tuples; the data is plain YAML (mappings, lists, strings,
    numbers, booleans, null), so it goes through JSON as it is."""
    text = json.dumps(data, allow_nan=True)
    return Database.model_validate_json(text, strict=True, context=_CONTEXT)


def _merge_union_branches(problems: list[Problem]) -> list[Problem]:
    """One problem per value: a value that fits no member of a union (a derived parameter,
    say) gets one error per member at the same place; say them as one."""
    grouped: dict[tuple[int, str | None, int | None, str], list[Problem]] = {}
    for p in problems:
        field = _UNION_MEMBER.sub("", p.field)
        grouped.setdefault((p.line, p.table, p.index, field), []).append(p)
    out = []
    prefix = "Input should be "
    for (_line, _table, _index, field), same in grouped.items():
        if len(same) > 1 and all(p.message.startswith(prefix) for p in same):
            kinds = dict.fromkeys(p.message.removeprefix(prefix) for p in same)
            message = prefix + " or ".join(kinds)
            out.append(dataclasses.replace(same[0], field=field, message=message))
        else:
            out.extend(same)
    return out


_UNION_MEMBER = re.compile(r"\.(float|int|str|bool|list\[[a-z]+\])$")
"""The member of a plain union pydantic puts last in an error's location."""


# ---------------------------------------------------------------- messages
_SHOWN_CHARACTERS = 40
"""Longest value quoted whole in a message; a longer one is cut, its length given."""


def _shown(value: object) -> str:
    text = repr(value)
    if len(text) <= _SHOWN_CHARACTERS:
        return text
    return f"{text[:_SHOWN_CHARACTERS]}... ({len(text):,} characters)"


def _message(err: ErrorDetails) -> str:
    kind, msg, value = err["type"], err["msg"], err.get("input")
    if kind == "extra_forbidden":
        key = err["loc"][-1] if err["loc"] else "?"
        allowed = fields_at(Database, err["loc"][:-1])
        tail = f"; allowed keys: {', '.join(allowed)}" if allowed else ""
        return f"unknown key {key!r}{tail}"
    if kind == "missing":
        key = err["loc"][-1] if err["loc"] else "?"
        if isinstance(key, int):  # an item of a fixed-length list (a position, a size, ...)
            return f"has {key} value(s), value {key + 1} is missing"
        return f"missing required key {key!r}"
    if (
        kind == "string_pattern_mismatch"
        and isinstance(value, str)
        and (err.get("ctx") or {}).get("pattern") == ID_PATTERN
        and len(value) > ID_MAX_LENGTH
    ):
        return f"{msg} (got {value[:20]!r}..., {len(value)} characters: an id has at most {ID_MAX_LENGTH})"
    if kind == "value_error":
        msg = msg.removeprefix("Value error, ")
    elif isinstance(value, (str, int, float, bool)) or value is None:
        msg = f"{msg} (got {_shown(value)})"
        if kind == "float_type" and isinstance(value, int) and not isinstance(value, bool):
            msg += "; it is too large for a number here (a float holds at most about 1.8e308)"
        if kind == "string_type" and isinstance(value, bool):
            msg += "; YAML reads unquoted true/false as a boolean: quote it"
        elif kind == "bool_type":
            msg += "; a boolean is true or false (YAML 1.2: yes, no, on and off are words)"
        elif kind in ("float_type", "int_type", "float_parsing") and isinstance(value, str):
            msg += "; a number is written as in YAML 1.2 (1000, 1e3, 0.5, 0x1F; no _ or :)"
    return msg


# ---------------------------------------------------------------- partial checks
def _bad_records(problems: list[Problem]) -> set[tuple[str, int]]:
    return {(p.table, p.index) for p in problems if p.table is not None and p.index is not None}


class _Partial(typing.NamedTuple):
    db: Database
    stubs: set[int]
    """``id()`` of the stand-in records."""
    stub_grasps: set[str]


def _partial(data: dict[str, Any], problems: list[Problem]) -> _Partial | None:
    """A Database of the valid records, invalid ones standing in by id (``None`` if hopeless)."""
    bad = _bad_records(problems)
    stubs: set[int] = set()
    stub_grasps: set[str] = set()
    tables: dict[str, list[Any]] = {}
    for table, model in _RECORD_MODELS.items():
        records = data.get(table, [])
        if not isinstance(records, list):
            return None
        rows: list[Any] = []
        for i, raw in enumerate(records):
            if (table, i) not in bad:
                try:
                    rows.append(model.model_validate(raw, context=_CONTEXT))
                    continue
                except ValidationError:
                    pass
            # A stand-in keeps the indices aligned with the data, and its id known.
            rid = raw.get("id") if isinstance(raw, dict) else None
            stub = _stub(table, rid if isinstance(rid, str) else f"\0invalid-{i}")
            stubs.add(id(stub))
            if table == "grasps":
                stub_grasps.add(stub.id)  # type: ignore[attr-defined]
            rows.append(stub)
        tables[table] = rows
    fields: dict[str, Any] = {"format": schema.FORMAT, "name": "partial", **tables}
    db = Database.model_construct(**fields)
    return _Partial(db, stubs, stub_grasps)


def _stub(table: str, rid: str) -> BaseModel:
    if table == "objects":
        return schema.ObjectRecord.model_construct(id=rid)
    if table == "end_effectors":
        return schema.EndEffectorRecord.model_construct(id=rid, movable=True, workspaces=[])
    if table == "workspaces":
        return schema.WorkspaceRecord.model_construct(id=rid, adjacent=[])
    return schema.GraspRecord.model_construct(id=rid, object="", end_effector="", transitions=[])


def _involves_stub(partial: _Partial, loc: Loc) -> bool:
    """True for a problem located in a stand-in record or about a transition to one."""
    if len(loc) < 2 or not isinstance(loc[1], int):
        return False
    record = getattr(partial.db, str(loc[0]))[loc[1]]
    if id(record) in partial.stubs:
        return True
    if loc[0] == "grasps" and len(loc) >= 4 and loc[2] == "transitions":
        return record.transitions[int(loc[3])].to in partial.stub_grasps
    return False


# ---------------------------------------------------------------- files
def _mesh_problems(
    db: Database, base_dir: Path, file: Path | str, data: Any, lines: dict[Loc, int]
) -> list[Problem]:
    problems: list[Problem] = []
    root = base_dir.resolve()
    for i, obj in enumerate(db.objects):
        if not isinstance(obj.shape, schema.MeshShape):
            continue
        loc: Loc = ("objects", i, "shape", "path")
        target = (base_dir / obj.shape.path).resolve()
        # no absolute path in the message: it is also a service's reload error, on the wire
        if not target.is_relative_to(root):
            message = (
                f"mesh path {obj.shape.path!r} resolves outside the YAML file's folder (a "
                "symlink may point out of it)"
            )
        elif target.is_dir():
            message = f"mesh path {obj.shape.path!r} is a folder, not a file"
        elif not target.is_file():
            message = (
                f"mesh file {obj.shape.path!r} does not exist (it is relative to the YAML "
                "file's folder)"
            )
        else:
            continue
        problems.append(locate(file, loc, message, data, lines))
    return problems
