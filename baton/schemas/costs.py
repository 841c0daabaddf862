"""The semantic graph's cost model and how its layers combine.

A plan's arc costs come from up to four layers, each overriding only the fields it sets:
the contract's defaults (:class:`CostModel`'s own), a database's ``costs:`` section, the
service's ``--costs`` (``baton serve``), and a request's ``costs``. :func:`layered` merges
them field by field; :func:`parse_costs` reads the command line's ``NAME=VALUE,...`` form.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import ValidationError

from baton.schemas.common import Cost, Strict
from baton.schemas.errors import CostsError

__all__ = [
    "COST_ALIASES",
    "CostModel",
    "CostsError",
    "costs_from_mapping",
    "layered",
    "parse_costs",
]


class CostModel(Strict):
    """Arc costs; the defaults are the contract's (and the paper's reference implementation)."""

    move: Cost = 1.0
    """A change of workspace with the same grasp (a movable end-effector)."""
    transition: Cost = 2.0
    """A grasp transition inside one workspace (plus the transition's own ``cost``)."""
    quality_weight: Cost = 0.0
    """Adds ``quality_weight * (1 - quality)`` of the receiving grasp to a transition."""


COST_ALIASES = {"quality": "quality_weight"}
"""Short names the command line accepts for :class:`CostModel` fields."""


def layered(*layers: CostModel | None) -> CostModel | None:
    """Merge cost models, later layers winning, field by field (only the fields a layer
    set count: ``CostModel(quality_weight=1)`` keeps an earlier layer's ``move``).
    None when no layer is given, so a plan without any costs keeps the graph's default."""
    given = [c for c in layers if c is not None]
    if not given:
        return None
    merged: dict[str, Any] = {}
    for c in given:
        merged.update(c.model_dump(exclude_unset=True))
    return CostModel.model_validate(merged)


def _known() -> str:
    names = [*CostModel.model_fields, *(f"{a} (= {f})" for a, f in COST_ALIASES.items())]
    return ", ".join(names)


def costs_from_mapping(
    data: Mapping[str, Any], *, where: str, text_values: bool = False
) -> CostModel:
    """A :class:`CostModel` from a mapping of field names (or aliases) to numbers
    (``text_values``: or to the text of numbers, as ``NAME=VALUE`` gives them; a file's
    quoted ``"1"`` is a string, refused as the database's ``costs:`` refuses it)."""
    fields: dict[str, Any] = {}
    for key, value in data.items():
        name = COST_ALIASES.get(str(key), str(key))
        if name not in CostModel.model_fields:
            raise CostsError(f"{where}: unknown cost {key!r}; known: {_known()}")
        if name in fields:
            raise CostsError(f"{where}: cost {name!r} given twice")
        if isinstance(value, bool) or not isinstance(
            value, int | float | str if text_values else int | float
        ):
            raise CostsError(f"{where}: cost {key!r} must be a number, got {value!r}")
        try:
            fields[name] = float(value)
        except ValueError:
            raise CostsError(f"{where}: cost {key!r} must be a number, got {value!r}") from None
    try:
        return CostModel.model_validate(fields)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise CostsError(
            f"{where}: cost {err['loc'][0]!s}={err['input']!r}: {err['msg']} "
            "(each cost is a finite number in [0, 1e9])"
        ) from None


def parse_costs(text: str, *, where: str = "--costs") -> CostModel:
    """``NAME=VALUE[,NAME=VALUE...]`` (e.g. ``quality=0.5,move=1``) as a :class:`CostModel`
    holding exactly the fields given; raises :class:`CostsError` naming what was wrong."""
    pairs: dict[str, str] = {}
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        name, sep, value = part.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise CostsError(
                f"{where}: {part!r} is not NAME=VALUE; give e.g. quality=0.5,move=1 "
                f"(known: {_known()})"
            )
        name = name.strip()
        canonical = COST_ALIASES.get(name, name)
        if canonical in {COST_ALIASES.get(k, k) for k in pairs}:
            raise CostsError(f"{where}: cost {canonical!r} given twice")
        pairs[name] = value.strip()
    if not pairs:
        raise CostsError(f"{where}: no costs given; give e.g. quality=0.5 (known: {_known()})")
    return costs_from_mapping(pairs, where=where, text_values=True)
