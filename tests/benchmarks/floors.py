"""Floors of the benchmarks (the numbers of issues 2-4, 12, 14 and 15): each benchmark prints
its figures, then one line per floor, and its exit code says whether every floor held."""

from __future__ import annotations

import operator
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

_OPS = {"<=": operator.le, ">=": operator.ge}


@dataclass(frozen=True)
class Floor:
    name: str
    value: float
    op: Literal["<=", ">="]
    bound: float
    fmt: str = "{:g}"

    @property
    def held(self) -> bool:
        return bool(_OPS[self.op](self.value, self.bound))

    def line(self) -> str:
        verdict = "ok  " if self.held else "MISS"
        return (
            f"floor {verdict} {self.name}: {self.fmt.format(self.value)} "
            f"(floor {self.op} {self.fmt.format(self.bound)})"
        )


def report_floors(floors: Sequence[Floor]) -> int:
    """Print every floor; 0 when all held, 1 otherwise."""
    for f in floors:
        print(f.line())
    missed = [f.name for f in floors if not f.held]
    print(
        f"floors: {len(floors) - len(missed)}/{len(floors)} held"
        + (f"; missed: {', '.join(missed)}" if missed else "")
    )
    return 1 if missed else 0
