"""The names an error lists when it is given one it does not know: the closest ones first
("did you mean"), then the known ones, cut at a dozen (a derived database has hundreds)."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

SHOWN = 12
"""Known names an error lists at most."""


def listed(names: Iterable[str], limit: int = SHOWN) -> str:
    """``names`` joined, the first ``limit`` of them, and how many there are when cut."""
    names = list(names)
    if len(names) <= limit:
        return ", ".join(names)
    return ", ".join(names[:limit]) + f", ... ({len(names)} in all)"


def did_you_mean(given: str, names: Iterable[str]) -> str:
    """``"did you mean 'x'? "`` for the known names closest to ``given`` (at most three, the
    closest first), or ``""`` when none is close."""
    close = difflib.get_close_matches(given, list(names), n=3, cutoff=0.75)
    if not close:
        return ""
    return "did you mean " + " or ".join(repr(c) for c in close) + "? "
