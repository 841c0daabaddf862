"""The names an error lists when it is given one it does not know: the closest ones first
("did you mean"), then the known ones, cut at a dozen (a derived database has hundreds)."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

SHOWN = 12
"""Known names an error lists at most."""


def shown(name: str) -> str:
    """``name`` as an error prints it: as given when printable, else escaped as a Python
    string literal would be (a name with a line break in it must not start a line of its
    own: an outside trial's id forged a ``FILE:LINE:`` problem line)."""
    return name if name.isprintable() else repr(name)


def listed(names: Iterable[str], limit: int = SHOWN) -> str:
    """``names`` joined, the first ``limit`` of them, and how many there are when cut."""
    names = [shown(n) for n in names]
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
