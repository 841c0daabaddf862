"""Read one YAML file into a schema model, with errors that name the file, the line or the
fields at fault, and never the file's contents (scene bindings, demo files)."""

from __future__ import annotations

from pathlib import Path
from typing import TypeVar

import pydantic
import yaml
from pydantic_core import ErrorDetails

from baton.schemas.errors import BatonError
from baton.schemas.fields import fields_at, without_tags

M = TypeVar("M", bound=pydantic.BaseModel)

_SHOWN_FAULTS = 5

MAX_ALIAS_VALUES = 1_000_000
"""Values a YAML file's aliases may add to the values it writes out. A few lines of nested
anchors (an "alias bomb") expand to billions of values, which validation would walk for
ever; real files that reuse an anchor add a few."""


def alias_overflow(root: yaml.Node, limit: int = MAX_ALIAS_VALUES) -> str | None:
    """Why a composed document's aliases expand too far, or None. Each node counts once for
    every place it appears once aliases are expanded (computed without expanding them)."""
    sizes: dict[int, int] = {}
    cap = 10**15  # past any limit: counts stay small integers however deep the nesting
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        if children_done:
            sizes[id(node)] = min(cap, 1 + sum(sizes[id(c)] for c in _children(node)))
        elif id(node) not in sizes:  # else built already, or an ancestor of itself (once)
            sizes[id(node)] = 1
            stack.append((node, True))
            stack.extend((c, False) for c in _children(node) if id(c) not in sizes)
    written, expanded = len(sizes), sizes[id(root)]
    if expanded - written <= limit:
        return None
    return (
        f"its aliases expand to {expanded:,} values ({written:,} written out), more than the "
        f"{limit:,} aliases may add: write the values out instead of nesting anchors"
    )


def _located(loc: tuple[str | int, ...] | list[str | int], document: yaml.Node | None) -> str:
    """``loc`` dotted, with the line of the deepest node of ``document`` it reaches first
    (``line 23, experiments.1 (name 'a-c').start``): 0-based list indices alone left a
    user counting experiments (outside trial)."""
    parts: list[str] = []
    node, line = document, None
    for key in loc:
        part = str(key)
        child = _child(node, key) if node is not None else None
        if isinstance(key, int) and isinstance(child, yaml.MappingNode):
            for field in ("name", "id"):
                named = _child(child, field)
                if isinstance(named, yaml.ScalarNode):
                    part += f" ({field} {named.value!r})"
                    break
        parts.append(part)
        node = child
        if child is not None:
            line = child.start_mark.line + 1
    dotted = ".".join(parts)
    return f"line {line}, {dotted}" if line is not None and dotted else dotted


def _child(node: yaml.Node, key: str | int) -> yaml.Node | None:
    """The value node of ``key`` in a mapping node, or of index ``key`` in a sequence."""
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode) and k.value == str(key):
                return v
    elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
        return node.value[key]
    return None


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def load_model_file(
    path: Path, cls: type[M], *, what: str, error: type[BatonError], root: str
) -> M:
    """``cls`` validated from the YAML file at ``path``; ``error`` (a BatonError class) for
    an unreadable file, invalid YAML (with its line) or invalid fields (the first few, by
    their dotted location; ``root`` names the whole document)."""
    try:
        loader = yaml.SafeLoader(path.read_text(encoding="utf-8"))
        try:
            document = loader.get_single_node()
            overflow = alias_overflow(document) if document is not None else None
            if overflow is not None:
                raise error(f"{what} {path}: {overflow}")
            raw = loader.construct_document(document) if document is not None else None
        finally:
            loader.dispose()
        return cls.model_validate(raw)
    except OSError as exc:
        raise error(f"cannot read {what} {path}: {exc.strerror}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise error(f"{what} {path} is not valid YAML{where}") from exc
    except pydantic.ValidationError as exc:
        faults = "; ".join(
            _fault(cls, e, root, document) for e in exc.errors(include_input=False)[:_SHOWN_FAULTS]
        )
        raise error(f"invalid {what} {path}: {faults}") from exc
    except ValueError as exc:  # a plain integer past Python's 4300 digits
        raise error(f"{what} {path} holds a number too long to read") from exc


def _fault(
    cls: type[pydantic.BaseModel], err: ErrorDetails, root: str, document: yaml.Node | None
) -> str:
    """One validation error: its line, where (as the file spells it, a list item with a
    ``name`` or ``id`` called by it too) and what; an unknown key with the keys allowed
    there."""
    loc = without_tags(cls, err["loc"])
    where = _located(loc, document) or root
    if err["type"] == "extra_forbidden":
        allowed = fields_at(cls, err["loc"][:-1])
        return f"{where}: unknown key" + (
            f"; allowed keys: {', '.join(allowed)}" if allowed else ""
        )
    return f"{where}: {err['msg']}"
