"""Reply models built from values the service computed itself, without validation.

``pydantic``'s ``model_construct`` skips validation but still walks every field's aliases and
defaults (~2 us per model here), which is most of a small-graph semantic plan's time: one
plan builds a ``Plan``, a ``PlanReply`` and an ``Action`` per step. :func:`construct` does
only what ``model_construct`` ends with, for callers that give every field, already valid.
``tests/service/semantic/test_construct.py`` checks that it builds the same models as
``model_construct`` for every model it is used on, so a pydantic upgrade that changes the
instance layout fails there.
"""

from __future__ import annotations

from typing import Any, TypeVar

from pydantic import BaseModel

M = TypeVar("M", bound=BaseModel)

_set = object.__setattr__
# BaseModel's own slots, set through their descriptors (a third faster than by name)
_set_fields_set = BaseModel.__dict__["__pydantic_fields_set__"].__set__
_set_extra = BaseModel.__dict__["__pydantic_extra__"].__set__
_set_private = BaseModel.__dict__["__pydantic_private__"].__set__


def construct(cls: type[M], fields: dict[str, Any]) -> M:
    """An instance of ``cls`` holding ``fields`` (every field of ``cls``, valid values).

    Only for models without private attributes or ``model_post_init`` and with
    ``extra="forbid"``/``"ignore"`` (the schema models of :mod:`baton.schemas`).
    """
    model = cls.__new__(cls)
    _set(model, "__dict__", fields)
    _set_fields_set(model, set(fields))
    _set_extra(model, None)
    _set_private(model, None)
    return model
