"""Following an execution from outside: the executor's events of one plan, in order, until
the one that ends it. ``baton plan --execute --wait`` and the demo's experiments use it.

Subscribe (create :class:`ExecutionEvents`) BEFORE the plan is sent with ``execute: true``:
the first events may arrive before the planner's reply does. The plan id of a request's
execution is its ``request_id`` (the planner forwards it as ``ExecuteRequest.plan_id``).

The executor running the plan (its events name it) is watched by its liveliness token: once
it has been gone for :data:`EXECUTOR_GONE_S` while this process is connected (a router
outage hides every token and is not counted), following stops and :attr:`ExecutionEvents.lost`
says so, instead of waiting out the whole timeout for an end that will never come.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Iterator
from typing import TYPE_CHECKING

from pydantic import ValidationError

from baton.schemas.execution import ExecutionEvent
from baton.schemas.keys import Keys, token_id
from baton.zenoh_config import has_connection

if TYPE_CHECKING:
    import zenoh

log = logging.getLogger(__name__)

TERMINAL = frozenset({"plan_done", "plan_failed", "plan_rejected", "stopped"})
"""Event kinds after which a plan's execution has ended."""

EXECUTOR_GONE_S = 3.0
"""Seconds the executor running a plan must be missing (no liveliness token, this process
connected) before following gives up on it."""


class ExecutionEvents:
    """The events on ``PREFIX/execution/events``, queued from creation on (invalid ones are
    logged and dropped: they come from the network)."""

    def __init__(self, session: zenoh.Session, keys: Keys) -> None:
        self._queue: queue.SimpleQueue[ExecutionEvent] = queue.SimpleQueue()
        self._session = session
        self._keys = keys
        self._lock = threading.Lock()
        self._executors: set[str] = set()
        self._departures: dict[str, int] = {}
        """Per executor, how often its token went while this process was connected: a
        count that moved during an execution means the executor restarted (a restarted
        executor starts from home and runs nothing of before)."""
        self.lost: str | None = None
        """Why :meth:`follow` stopped before the end: the executor running it left."""
        self._subscriber = session.declare_subscriber(keys.execution_events, self._on_sample)
        self._tokens = session.liveliness().declare_subscriber(
            keys.alive_executors, self._on_token, history=True
        )

    def _on_token(self, sample: zenoh.Sample) -> None:
        import zenoh

        executor = token_id(str(sample.key_expr))
        if executor is None:
            return
        connected = has_connection(self._session)  # a router outage hides every token
        with self._lock:
            if sample.kind == zenoh.SampleKind.PUT:
                self._executors.add(executor)
            else:
                self._executors.discard(executor)
                if connected:
                    self._departures[executor] = self._departures.get(executor, 0) + 1

    def _departed(self, executor: str) -> int:
        with self._lock:
            return self._departures.get(executor, 0)

    def _executor_here(self, executor: str) -> bool:
        with self._lock:
            return executor in self._executors

    def _on_sample(self, sample: zenoh.Sample) -> None:
        try:
            self._queue.put(ExecutionEvent.model_validate_json(sample.payload.to_bytes()))
        except ValidationError as exc:
            log.warning("ignoring an invalid execution event: %s", exc)

    def clear(self) -> None:
        """Forget the events queued so far (an earlier plan's)."""
        while not self._queue.empty():
            self._queue.get_nowait()

    def follow(
        self, plan_id: str, timeout: float, *, executor_gone_s: float = EXECUTOR_GONE_S
    ) -> Iterator[ExecutionEvent]:
        """The events of ``plan_id`` in order, the terminal one (:data:`TERMINAL`) last; it
        simply stops after ``timeout`` seconds without one (the caller sees the last kind),
        or once the executor running it has been gone for ``executor_gone_s`` (then
        :attr:`lost` says so)."""
        self.lost = None
        end = time.monotonic() + timeout
        executor: str | None = None
        departed = 0
        missing_since: float | None = None
        while (remaining := end - time.monotonic()) > 0:
            try:
                event = self._queue.get(timeout=min(remaining, 0.25))
            except queue.Empty:
                event = None
            if event is not None and event.plan_id == plan_id:
                if executor is None and event.executor_id is not None:
                    departed = self._departed(event.executor_id)
                executor = event.executor_id or executor
                yield event
                if event.kind in TERMINAL:
                    return
            if executor is None:
                continue
            now = time.monotonic()
            if self._executor_here(executor) and self._departed(executor) != departed:
                # gone and back within executor_gone_s (restarted with the same id): it
                # never ends this execution (outside trial: --wait sat out its whole wait)
                self.lost = (
                    f"executor {executor} restarted (its token "
                    f"{self._keys.alive_executor(executor)} went and came back) before the "
                    f"execution of {plan_id} ended: a restarted executor starts from home and "
                    "does not carry on; how far it got is unknown"
                )
                return
            if self._executor_here(executor) or not has_connection(self._session):
                missing_since = None
            elif missing_since is None:
                missing_since = now
            elif now - missing_since >= executor_gone_s:
                self.lost = (
                    f"executor {executor} left (its token {self._keys.alive_executor(executor)} "
                    f"has been gone for {now - missing_since:.1f} s) before the execution of "
                    f"{plan_id} ended: how far it got is unknown"
                )
                return

    def close(self) -> None:
        self._subscriber.undeclare()
        self._tokens.undeclare()
