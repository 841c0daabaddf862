"""Following an execution from outside: the executor's events of one plan, in order, until
the one that ends it. ``baton plan --execute --wait`` and the demo's experiments use it.

Subscribe (create :class:`ExecutionEvents`) BEFORE the plan is sent with ``execute: true``:
the first events may arrive before the planner's reply does. The plan id of a request's
execution is its ``request_id`` (the planner forwards it as ``ExecuteRequest.plan_id``).
"""

from __future__ import annotations

import logging
import queue
import time
from collections.abc import Iterator
from typing import TYPE_CHECKING

from pydantic import ValidationError

from baton.schemas.execution import ExecutionEvent
from baton.schemas.keys import Keys

if TYPE_CHECKING:
    import zenoh

log = logging.getLogger(__name__)

TERMINAL = frozenset({"plan_done", "plan_failed", "plan_rejected", "stopped"})
"""Event kinds after which a plan's execution has ended."""


class ExecutionEvents:
    """The events on ``PREFIX/execution/events``, queued from creation on (invalid ones are
    logged and dropped: they come from the network)."""

    def __init__(self, session: zenoh.Session, keys: Keys) -> None:
        self._queue: queue.SimpleQueue[ExecutionEvent] = queue.SimpleQueue()
        self._subscriber = session.declare_subscriber(keys.execution_events, self._on_sample)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        try:
            self._queue.put(ExecutionEvent.model_validate_json(sample.payload.to_bytes()))
        except ValidationError as exc:
            log.warning("ignoring an invalid execution event: %s", exc)

    def clear(self) -> None:
        """Forget the events queued so far (an earlier plan's)."""
        while not self._queue.empty():
            self._queue.get_nowait()

    def follow(self, plan_id: str, timeout: float) -> Iterator[ExecutionEvent]:
        """The events of ``plan_id`` in order, the terminal one (:data:`TERMINAL`) last; it
        simply stops after ``timeout`` seconds without one (the caller sees the last kind)."""
        end = time.monotonic() + timeout
        while (remaining := end - time.monotonic()) > 0:
            try:
                event = self._queue.get(timeout=min(remaining, 1.0))
            except queue.Empty:
                continue
            if event.plan_id != plan_id:
                continue
            yield event
            if event.kind in TERMINAL:
                return

    def close(self) -> None:
        self._subscriber.undeclare()
