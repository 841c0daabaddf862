"""Lanes: a bounded FIFO of jobs drained by its own pool of worker threads.

The node keeps one lane per kind of work (semantic plans, cartesian plans), so a slow
cartesian request only ever occupies cartesian workers and never delays a semantic one.
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from collections.abc import Callable
from typing import NamedTuple

log = logging.getLogger(__name__)


class Job(NamedTuple):
    run: Callable[[], None]
    """Does the work and replies; must not raise (the lane logs it if it does)."""
    reject: Callable[[str], None]
    """Replies with an error instead, when the lane cannot run the job (shutting down)."""


class Lane:
    """A bounded job queue served by ``workers`` threads, with a drain for clean shutdown."""

    def __init__(self, name: str, *, workers: int, capacity: int) -> None:
        self.name = name
        self._capacity = capacity
        self._jobs: collections.deque[Job] = collections.deque()
        self._cond = threading.Condition()
        self._running = 0
        self._closed = False
        self._threads = [
            threading.Thread(target=self._work, name=f"baton-{name}-{i}", daemon=True)
            for i in range(workers)
        ]

    def start(self) -> None:
        for thread in self._threads:
            thread.start()

    @property
    def pending(self) -> int:
        """Jobs queued or running."""
        with self._cond:
            return len(self._jobs) + self._running

    def submit(self, job: Job) -> bool:
        """Queue ``job``; False when the lane is full or closed (the caller answers then)."""
        with self._cond:
            if self._closed or len(self._jobs) >= self._capacity:
                return False
            self._jobs.append(job)
            self._cond.notify()
            return True

    def _work(self) -> None:
        while True:
            with self._cond:
                while not self._jobs and not self._closed:
                    self._cond.wait()
                if not self._jobs:
                    return  # closed and drained
                job = self._jobs.popleft()
                self._running += 1
            try:
                job.run()
            except Exception:
                log.exception("lane %s: job raised", self.name)
            finally:
                with self._cond:
                    self._running -= 1
                    self._cond.notify_all()

    def close(self) -> None:
        """Refuse new jobs; queued ones still run."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    def drain(self, timeout: float) -> bool:
        """Wait until no job is queued or running; False if ``timeout`` passed first."""
        end = time.monotonic() + timeout
        with self._cond:
            while self._jobs or self._running:
                remaining = end - time.monotonic()
                if remaining <= 0:
                    return False
                self._cond.wait(remaining)
            return True

    def abort(self, reason: str) -> int:
        """Reject every job still queued; returns how many."""
        with self._cond:
            jobs = list(self._jobs)
            self._jobs.clear()
            self._cond.notify_all()
        for job in jobs:
            try:
                job.reject(reason)
            except Exception:
                log.exception("lane %s: reject raised", self.name)
        return len(jobs)

    def join(self, timeout: float) -> bool:
        """Wait for the workers to exit (after :meth:`close`); False if some are still busy."""
        end = time.monotonic() + timeout
        for thread in self._threads:
            thread.join(max(0.0, end - time.monotonic()))
        return not any(t.is_alive() for t in self._threads)
