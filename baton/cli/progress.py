"""Progress of long runs (``baton demo --trials``, ``baton reach``, ``baton db synth``, the
benchmarks), always on stderr so that stdout stays the command's output (one JSON document
with ``--json``).

On a terminal it is a tqdm bar; otherwise (a pipe, a log file, CI) plain lines
``DESCRIPTION: DONE/TOTAL NOTE``, at most one every ``min_interval_s`` plus the last one.
"""

from __future__ import annotations

import contextlib
import sys
import time
from collections.abc import Iterator
from typing import Protocol, TextIO

from tqdm import tqdm

__all__ = ["Progress", "progress"]


class Progress(Protocol):
    def advance(self, n: int = 1, note: str = "") -> None:
        """``n`` more units done; ``note`` says what the last one was (or how it went)."""
        ...

    def echo(self, line: str) -> None:
        """One line of the command's own output, on stdout, without breaking a bar."""
        ...


def _print(line: str) -> None:
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


class _Silent:
    def advance(self, n: int = 1, note: str = "") -> None:
        return None

    def echo(self, line: str) -> None:
        _print(line)


class _Bar:
    def __init__(self, bar: tqdm) -> None:  # type: ignore[type-arg]
        self._bar = bar

    def echo(self, line: str) -> None:
        with self._bar.external_write_mode():
            _print(line)

    def advance(self, n: int = 1, note: str = "") -> None:
        if note:
            self._bar.set_postfix_str(note, refresh=False)
        self._bar.update(n)


class _Lines:
    def __init__(
        self, description: str, total: int | None, stream: TextIO, min_interval_s: float
    ) -> None:
        self._description = description
        self._total = total
        self._stream = stream
        self._min_interval_s = min_interval_s
        self._done = 0
        self._last = -float("inf")
        self._started = time.monotonic()

    def echo(self, line: str) -> None:
        _print(line)

    def advance(self, n: int = 1, note: str = "") -> None:
        self._done += n
        now = time.monotonic()
        last = self._total is not None and self._done >= self._total
        if not last and now - self._last < self._min_interval_s:
            return
        self._last = now
        of = f"/{self._total}" if self._total is not None else ""
        tail = f" {note}" if note else ""
        self._stream.write(
            f"{self._description}: {self._done}{of} ({now - self._started:.1f} s){tail}\n"
        )
        self._stream.flush()


@contextlib.contextmanager
def progress(
    description: str,
    total: int | None,
    *,
    enabled: bool = True,
    stream: TextIO | None = None,
    min_interval_s: float = 2.0,
) -> Iterator[Progress]:
    """A progress reporter for ``total`` units (``None``: unknown) on ``stream`` (stderr)."""
    out = stream if stream is not None else sys.stderr
    if not enabled:
        yield _Silent()
        return
    if out.isatty():
        with tqdm(total=total, desc=description, file=out, leave=False, dynamic_ncols=True) as bar:
            yield _Bar(bar)
        return
    yield _Lines(description, total, out, min_interval_s)
