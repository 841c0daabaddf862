"""The fields of the model at a validation error's location (``loc``), to name the allowed
ones when a key is unknown: walks a model's field types through ``Annotated``, optional and
tagged unions (the ``type`` of a discriminated union: pydantic puts the tag in ``loc``),
list and tuple items and dict values. Used by the database import and the wire codec."""

from __future__ import annotations

import types
import typing
from collections.abc import Sequence
from typing import Any

from pydantic import BaseModel


def fields_at(model: type[BaseModel], loc: Sequence[str | int]) -> list[str]:
    """Field names of the model at ``loc`` inside ``model``; [] when no one model is there."""
    current: Any = model
    for part in loc:
        current = _step(current, part)
        if current is None:
            return []
    current = _step(current, None)
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return []


def _step(tp: Any, part: str | int | None) -> Any:
    """Step from type ``tp`` into ``part`` (field name, item index, dict key, union tag);
    ``None``: only look through ``Annotated`` and unions."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
        elif origin in (typing.Union, types.UnionType):
            args = [a for a in typing.get_args(tp) if a is not type(None)]
            tagged = [a for a in args if _tag(a) == part]
            if tagged:
                return tagged[0]
            if len(args) != 1:
                return None
            tp = args[0]
        else:
            break
    if part is None:
        return tp
    origin = typing.get_origin(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel) and isinstance(part, str):
        field = tp.model_fields.get(part)
        return field.annotation if field is not None else None
    if origin in (list, tuple) and isinstance(part, int):
        return typing.get_args(tp)[0]
    if origin is dict and isinstance(part, str):
        return typing.get_args(tp)[1]
    return None


def without_tags(model: type[BaseModel], loc: Sequence[str | int]) -> list[str | int]:
    """``loc`` as the file spells it: without the union tags pydantic adds to it (the
    ``surface`` of ``end_effectors.table.surface.height``, which the file does not have)."""
    out: list[str | int] = []
    current: Any = model
    for i, part in enumerate(loc):
        if current is None:
            return out + list(loc[i:])
        if not _is_tag(current, part):
            out.append(part)
        current = _step(current, part)
    return out


def _is_tag(tp: Any, part: str | int) -> bool:
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    if typing.get_origin(tp) not in (typing.Union, types.UnionType):
        return False
    return any(_tag(a) == part for a in typing.get_args(tp))


_TAGS = ("type", "kind")
"""The fields Baton's discriminated unions are tagged by."""


def _tag(tp: Any) -> str | None:
    """The tag of a discriminated union's member (its ``type`` or ``kind`` literal), or None."""
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        for name in _TAGS:
            field = tp.model_fields.get(name)
            if field is not None and typing.get_origin(field.annotation) is typing.Literal:
                return str(typing.get_args(field.annotation)[0])
    return None
