"""Lanes: a bounded FIFO of jobs drained by its own pool of worker threads.

The node keeps one lane per kind of work (semantic plans, cartesian plans), so a slow
cartesian request only ever occupies cartesian workers and never delays a semantic one.

A job may carry a deadline (``time.monotonic()`` seconds): one still queued when it passes
is taken out of the queue at once by the lane's expiry thread and its ``expire`` callback
answers it (``timeout``), so abandoned work neither holds a queue slot nor keeps its client
waiting for a worker.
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
    deadline: float | None = None
    """``time.monotonic()`` after which the job, if still queued, expires instead of running."""
    expire: Callable[[], None] | None = None
    """Replies that the deadline passed while queued (called on the expiry thread); None: the
    job is rejected with a 'deadline passed' reason."""


class Lane:
    """A bounded job queue served by ``workers`` threads, with a drain for clean shutdown."""

    def __init__(self, name: str, *, workers: int, capacity: int) -> None:
        self.name = name
        self._capacity = capacity
        self._jobs: collections.deque[Job] = collections.deque()
        lock = threading.Lock()
        self._cond = threading.Condition(lock)
        """Workers and drain wait on it: a job was queued, or the queue or running set shrank."""
        self._expiry_cond = threading.Condition(lock)
        """The expiry thread waits on it: a job with a deadline was queued, or the lane closed."""
        self._running = 0
        self._closed = False
        self.expired = 0
        """Jobs expired while queued (since start)."""
        self._threads = [
            threading.Thread(target=self._work, name=f"baton-{name}-{i}", daemon=True)
            for i in range(workers)
        ]
        self._expiry = threading.Thread(
            target=self._expire_loop, name=f"baton-{name}-expiry", daemon=True
        )

    def start(self) -> None:
        for thread in self._threads:
            thread.start()
        self._expiry.start()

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
            if job.deadline is not None:
                self._expiry_cond.notify()
            return True

    def _take_expired(self, now: float) -> tuple[list[Job], float | None]:
        """(Under the lock.) Remove the queued jobs whose deadline passed; also return the
        earliest deadline still queued."""
        expired: list[Job] = []
        kept: collections.deque[Job] = collections.deque()
        earliest: float | None = None
        for job in self._jobs:
            if job.deadline is not None and job.deadline <= now:
                expired.append(job)
            else:
                kept.append(job)
                if job.deadline is not None and (earliest is None or job.deadline < earliest):
                    earliest = job.deadline
        if expired:
            self._jobs = kept
            self.expired += len(expired)
            self._cond.notify_all()  # drain() may be waiting for the queue to empty
        return expired, earliest

    def _expire_loop(self) -> None:
        while True:
            with self._expiry_cond:
                if self._closed and not self._jobs:
                    return
                now = time.monotonic()
                expired, earliest = self._take_expired(now)
                if not expired:
                    timeout = None if earliest is None else earliest - now
                    if self._closed:  # workers drain what is left; look again soon to exit
                        timeout = 0.05 if timeout is None else min(timeout, 0.05)
                    self._expiry_cond.wait(timeout)
                    continue
            for job in expired:
                try:
                    if job.expire is not None:
                        job.expire()
                    else:
                        job.reject(f"its deadline passed while queued in lane {self.name}")
                except Exception:
                    log.exception("lane %s: expiring a job raised", self.name)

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
        """Refuse new jobs; queued ones still run (or expire)."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()
            self._expiry_cond.notify_all()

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
        for thread in [*self._threads, self._expiry]:
            if thread.ident is not None:
                thread.join(max(0.0, end - time.monotonic()))
        return not any(t.is_alive() for t in [*self._threads, self._expiry])
