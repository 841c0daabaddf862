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


def construct(cls: type[M], fields: dict[str, Any]) -> M:
    """An instance of ``cls`` holding ``fields`` (every field of ``cls``, valid values).

    Only for models without private attributes or ``model_post_init`` and with
    ``extra="forbid"``/``"ignore"`` (the schema models of :mod:`baton.schemas`).
    """
    model = cls.__new__(cls)
    _set(model, "__dict__", fields)
    _set(model, "__pydantic_fields_set__", set(fields))
    _set(model, "__pydantic_extra__", None)
    _set(model, "__pydantic_private__", None)
    return model
