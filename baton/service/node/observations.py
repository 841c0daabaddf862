"""The latest object poses and robot joints the executor publishes on
``PREFIX/execution/state`` ("vision"), taken only from executors the planner knows.

A plan request without ``start`` starts from the pose observed last for its object; a
cartesian plan without ``start_joints`` starts from the joints observed last.

Everything on ``execution/state`` is untrusted input:

- a message is used only when its ``executor_id`` is an executor that is alive (its token
  ``PREFIX/alive/executor/<id>`` is declared) and, when the planner was given a list of
  executors (``executors`` setting), one of them; an executor that leaves takes its
  observations with it;
- a message over ``max_bytes`` is refused before it is copied out of Zenoh;
- messages are validated on this module's own thread, never on Zenoh's callback thread: the
  callback only queues the bytes (a bounded queue; when it is full the message is dropped,
  the next one is on its way at the executor's rate);
- observations expire ``max_age_s`` after they arrived, and at most ``max_objects`` object
  poses are kept (the oldest go first).
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from pydantic import ValidationError

from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionState
from baton.schemas.keys import token_id

if TYPE_CHECKING:
    import zenoh

    from baton.schemas.keys import Keys

log = logging.getLogger(__name__)

WARN_EVERY_S = 10.0
QUEUE_LIMIT = 64


class _Sized(Protocol):
    def __len__(self) -> int: ...
    def to_bytes(self) -> bytes: ...


@dataclass(frozen=True)
class ObservationLimits:
    max_bytes: int = 256 * 1024
    """Largest ``ExecutionState`` message taken (bytes)."""
    max_age_s: float = 10.0
    """Observations older than this are forgotten (seconds since they arrived)."""
    max_objects: int = 256
    """Object poses kept at most."""
    executors: frozenset[str] = frozenset()
    """Executor ids whose messages are taken; empty: any executor that is alive."""


@dataclass(frozen=True)
class _Entry:
    value: Pose
    executor_id: str
    received_at: float


@dataclass(frozen=True)
class _Joints:
    value: dict[str, float]
    executor_id: str
    received_at: float


@dataclass
class ObservationStats:
    accepted: int = 0
    invalid: int = 0
    oversize: int = 0
    unknown_executor: int = 0
    dropped: int = 0

    @property
    def rejected(self) -> int:
        return self.invalid + self.oversize + self.unknown_executor


class Observations:
    """Latest pose per object id, from known executors; queued by Zenoh's callback, validated
    by one worker thread (:meth:`start`), read by the planner's workers."""

    def __init__(self, limits: ObservationLimits | None = None) -> None:
        self.limits = limits or ObservationLimits()
        self._lock = threading.Lock()
        self._poses: dict[str, _Entry] = {}
        self._joints: _Joints | None = None
        self._alive: set[str] = set()
        self._inbox: queue.Queue[bytes | None] = queue.Queue(QUEUE_LIMIT)
        self._worker: threading.Thread | None = None
        self._last_warning = 0.0
        self.stats = ObservationStats()

    # ------------------------------------------------------------ lifecycle
    def start(self) -> None:
        if self._worker is None:
            self._worker = threading.Thread(
                target=self._drain, name="baton-observations", daemon=True
            )
            self._worker.start()

    def stop(self) -> None:
        if self._worker is not None:
            try:
                self._inbox.put(None, timeout=1.0)
            except queue.Full:
                log.debug("observation queue full at shutdown")
            self._worker.join(2.0)
            self._worker = None

    # ------------------------------------------------------------ executors
    def executor_alive(self, executor_id: str, alive: bool) -> None:
        """An executor's liveliness token appeared (``alive``) or went away."""
        with self._lock:
            if alive:
                self._alive.add(executor_id)
                return
            self._alive.discard(executor_id)
            self._poses = {k: e for k, e in self._poses.items() if e.executor_id != executor_id}
            if self._joints is not None and self._joints.executor_id == executor_id:
                self._joints = None

    def known(self, executor_id: str | None) -> bool:
        if executor_id is None:
            return False
        allowed = self.limits.executors
        with self._lock:
            return executor_id in self._alive and (not allowed or executor_id in allowed)

    # ------------------------------------------------------------ input
    def offer(self, payload: _Sized) -> None:
        """Zenoh's callback: size check and queue, nothing else."""
        if len(payload) > self.limits.max_bytes:
            self.stats.oversize += 1
            self._warn(f"{len(payload)}-byte state message over {self.limits.max_bytes} bytes")
            return
        try:
            self._inbox.put_nowait(payload.to_bytes())
        except queue.Full:
            self.stats.dropped += 1

    def _drain(self) -> None:
        while True:
            payload = self._inbox.get()
            if payload is None:
                self._inbox.task_done()
                return
            try:
                self.update_from_json(payload)
            except Exception:  # a bug must not end vision for good
                log.exception("handling a state message failed")
            finally:
                self._inbox.task_done()

    def settle(self, timeout_s: float) -> bool:
        """Wait (at most ``timeout_s``) until every state message received so far has been
        taken, so that a plan request sent after the executor published (e.g. right after a
        reset) sees that state; False if the queue did not empty in time."""
        end = time.monotonic() + timeout_s
        done = self._inbox.all_tasks_done
        with done:
            while self._inbox.unfinished_tasks:
                remaining = end - time.monotonic()
                if remaining <= 0 or self._worker is None:
                    return False
                done.wait(remaining)
        return True

    def update_from_json(self, payload: bytes) -> bool:
        """Take one ``ExecutionState`` message; False if it is invalid or from an unknown
        executor (counted in :attr:`stats`)."""
        state = self.validated(payload)
        if state is None:
            return False
        assert state.executor_id is not None
        self._take(state, state.executor_id)
        return True

    def validated(self, payload: bytes | _Sized) -> ExecutionState | None:
        """One ``ExecutionState`` message (a publication, or an executor's answer to a
        query), or None if it is too big, invalid or from an unknown executor (counted in
        :attr:`stats`). The size is checked before a Zenoh payload is copied."""
        if len(payload) > self.limits.max_bytes:
            self.stats.oversize += 1
            self._warn(f"{len(payload)}-byte state message over {self.limits.max_bytes} bytes")
            return None
        raw = payload if isinstance(payload, bytes) else payload.to_bytes()
        try:
            state = ExecutionState.model_validate_json(raw)
        except ValidationError as exc:
            self.stats.invalid += 1
            errors = exc.errors()
            where = ".".join(str(p) for p in errors[0]["loc"]) if errors else "?"
            self._warn(f"invalid state message at {where or 'payload'}")
            return None
        if not self.known(state.executor_id):
            self.stats.unknown_executor += 1
            self._warn(f"state message from executor {state.executor_id!r}, not a known one")
            return None
        self.stats.accepted += 1
        return state

    def _take(self, state: ExecutionState, executor_id: str) -> None:
        now = time.monotonic()
        joints = dict(zip(state.joint_names, state.joint_positions, strict=False))
        with self._lock:
            merged = self._fresh(self._poses.items(), now)
            for object_id, pose in state.objects.items():
                merged.pop(object_id, None)  # re-inserted last: the newest
                merged[object_id] = _Entry(pose, executor_id, now)
            while len(merged) > self.limits.max_objects:
                merged.pop(next(iter(merged)))
            self._poses = merged
            self._joints = _Joints(joints, executor_id, now)

    def _fresh(self, entries: Iterable[tuple[str, _Entry]], now: float) -> dict[str, _Entry]:
        return {k: e for k, e in entries if now - e.received_at <= self.limits.max_age_s}

    def _warn(self, text: str) -> None:
        now = time.monotonic()
        if now - self._last_warning > WARN_EVERY_S:
            self._last_warning = now
            log.warning(
                "ignoring %s (%d state messages rejected so far)", text, self.stats.rejected
            )

    # ------------------------------------------------------------ reading
    @property
    def rejected(self) -> int:
        return self.stats.rejected

    def pose_of(self, object_id: str) -> Pose | None:
        entry = self._poses.get(object_id)
        if entry is None or time.monotonic() - entry.received_at > self.limits.max_age_s:
            return None
        return entry.value

    def poses(self) -> dict[str, Pose]:
        """Every fresh object pose published by the executor observed last (one cell's
        view: objects another executor published are not in it)."""
        joints = self._joints
        if joints is None:
            return {}
        now = time.monotonic()
        return {
            k: e.value
            for k, e in self._poses.items()
            if e.executor_id == joints.executor_id and now - e.received_at <= self.limits.max_age_s
        }

    @property
    def joints(self) -> dict[str, float] | None:
        """The robot's joint positions last observed (MJCF names), or None (none, or stale)."""
        joints = self._joints
        if joints is None or time.monotonic() - joints.received_at > self.limits.max_age_s:
            return None
        return joints.value

    @property
    def age_s(self) -> float | None:
        """Seconds since the last accepted observation, or None if there was none."""
        joints = self._joints
        return None if joints is None else time.monotonic() - joints.received_at

    def __len__(self) -> int:
        return len(self._poses)


def watch_executors(
    session: zenoh.Session, keys: Keys, observations: Observations
) -> zenoh.Subscriber:
    """Follow the executors' liveliness tokens (history included) into ``observations``."""
    import zenoh

    def on_token(sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        executor_id = token_id(key)
        if executor_id is None:
            return
        alive = sample.kind == zenoh.SampleKind.PUT
        # in the operator's log: an executor that goes away mid-plan is otherwise silent here
        if alive:
            log.info("executor %s is alive (its token %s)", executor_id, key)
        else:
            log.warning("executor %s left (its token %s is gone)", executor_id, key)
        observations.executor_alive(executor_id, alive)

    return session.liveliness().declare_subscriber(keys.alive_executors, on_token, history=True)


@dataclass(frozen=True)
class Seen:
    """What a plan starts from when its request leaves it out: one view of the cell."""

    joints: dict[str, float] | None
    """The robot's joints (MJCF names), or None if none is known."""
    objects: dict[str, Pose]
    """Object poses of the executor the joints are from (obstacles of a cartesian plan)."""
    start_poses: dict[str, Pose]
    """Object poses a request without ``start`` may start from."""

    @classmethod
    def of(cls, state: ExecutionState) -> Seen:
        joints = dict(zip(state.joint_names, state.joint_positions, strict=False))
        return cls(joints, dict(state.objects), dict(state.objects))


def ask_executor(
    session: zenoh.Session, keys: Keys, observations: Observations, timeout_s: float
) -> ExecutionState | None:
    """The state now of an executor the planner knows, asked on its queryable
    ``PREFIX/execution/state``; None if none answers in ``timeout_s`` (an executor without
    that queryable: the planner then plans from the states published).

    Blocks until the answer: call it from a worker's thread, never from Zenoh's callback (on
    the service's one Zenoh thread the answer could not arrive). The answer is untrusted as a
    publication is: its key must be exactly the state key, and it is size-checked, validated
    and taken only from a known executor (:meth:`Observations.validated`)."""
    import zenoh

    key = keys.execution_state
    try:
        replies = session.get(key, timeout=timeout_s)
        for reply in replies:
            sample = reply.ok
            if sample is None or str(sample.key_expr) != key:
                continue
            state = observations.validated(sample.payload)
            if state is not None:
                return state
    except zenoh.ZError as exc:
        log.warning("asking the executor's state on %s failed: %s", key, exc)
    return None
