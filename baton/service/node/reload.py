"""Hot reload: the loaded planner behind an atomic reference, and a thread watching its file.

A :class:`PlannerSlot` holds the current :class:`LoadedPlanner`. Workers read the slot once
per request and keep that planner until they reply, so a swap never disturbs a request in
flight; later requests see the new planner. The :class:`DatabaseWatcher` polls the file's
identity (inode, size, mtime, ctime) every ``interval`` seconds and its SHA-256 when the
identity changed or the file is small. A new digest is loaded only once the file is whole:

- replaced by a rename (a new inode since the last poll, as ``os.replace`` and
  ``write_sqlite`` do): the new file is complete, so it loads at the next poll;
- rewritten in place: it loads once its identity and digest have stayed the same for
  ``settle_s`` seconds, so a writer that pauses mid-write (a prefix of a valid YAML is often
  itself valid) is not served.

A new planner is loaded off to the side (its graphs warmed up by ``info()``) and swapped in.
A file that does not load is logged and ignored: the old planner keeps serving, and the
watcher retries once the file changes again. :meth:`DatabaseWatcher.status` reports all of
it for ``PREFIX/info`` (:class:`~baton.schemas.wire.ReloadStatus`).
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from baton.schemas.errors import BatonError
from baton.schemas.wire import MAX_RELOAD_ERROR, ReloadStatus, ServiceInfo, TimeoutInfo

if TYPE_CHECKING:
    from baton.service.planner import Planner

log = logging.getLogger(__name__)

ALWAYS_HASH_BELOW = 8 * 1024 * 1024
"""Files up to this size are hashed on every poll, so even a same-size, same-mtime rewrite
(possible within the file system's timestamp granularity) is noticed."""

FileSignature = tuple[int, int, int, int]


@dataclass(frozen=True)
class LoadedPlanner:
    planner: Planner
    info: ServiceInfo
    info_json: bytes
    objects: frozenset[str]
    file_digest: str
    signature: FileSignature | None
    loaded_at: float

    @property
    def database_version(self) -> str:
        return self.info.database_version


PlannerFactory = Callable[[Path, str | None], "Planner"]


def file_signature(path: Path) -> FileSignature | None:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)


def file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def load_planner(
    path: Path,
    scene: str | None,
    factory: PlannerFactory,
    planner_id: str | None,
    *,
    localize_tolerance_m: float | None = None,
) -> LoadedPlanner:
    """Load and warm up a planner (raises what the factory raises); ``localize_tolerance_m``
    overrides the planner's workspace localisation tolerance (``Tolerances.workspace``)."""
    signature = file_signature(path)
    digest = file_digest(path)
    planner = factory(path, scene)
    if localize_tolerance_m is not None:  # before it serves anything
        planner.tolerances = replace(planner.tolerances, workspace=localize_tolerance_m)
    info = planner.info().model_copy(update={"planner_id": planner_id})
    return LoadedPlanner(
        planner=planner,
        info=info,
        info_json=info.model_dump_json().encode(),
        objects=frozenset(o.id for o in info.objects),
        file_digest=digest,
        signature=signature,
        loaded_at=time.time(),
    )


class PlannerSlot:
    """The current planner; reading and swapping are atomic (one reference assignment)."""

    def __init__(self, loaded: LoadedPlanner) -> None:
        self._current = loaded

    @property
    def current(self) -> LoadedPlanner:
        return self._current

    def swap(self, loaded: LoadedPlanner) -> LoadedPlanner:
        old, self._current = self._current, loaded
        return old


def public_error(exc: BaseException, path: Path) -> str:
    """What ``PREFIX/info`` may say about a failed load: a domain error's message with the
    file's location left out (host data), anything else only by kind."""
    if not isinstance(exc, BatonError):
        return "the database did not load (internal error; see the planner's log)"
    message = exc.message
    for shown in {str(path.resolve()), str(path)}:
        message = message.replace(shown, path.name)
    return message[:MAX_RELOAD_ERROR]


@dataclass(frozen=True)
class _Pending:
    signature: FileSignature
    digest: str
    since: float
    """On the watcher's clock."""
    since_wall: float


class DatabaseWatcher:
    """Polls the database file and swaps a freshly loaded planner into ``slot`` once a
    change is whole (renamed into place, or stable for ``settle_s``)."""

    def __init__(
        self,
        slot: PlannerSlot,
        path: Path,
        *,
        interval: float,
        load: Callable[[], LoadedPlanner],
        settle_s: float = 0.0,
        on_swap: Callable[[LoadedPlanner, LoadedPlanner], None] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self._slot = slot
        self._path = path
        self._interval = interval
        self._settle_s = settle_s
        self._load = load
        self._on_swap = on_swap
        self._clock = clock
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="baton-db-watch", daemon=True)
        self._seen_signature = slot.current.signature
        self._seen_digest = slot.current.file_digest
        self._pending: _Pending | None = None
        self._status = ReloadStatus(
            enabled=True, settle_s=settle_s, loaded_at=slot.current.loaded_at
        )

    def status(self) -> ReloadStatus:
        """The reload status now (an immutable snapshot; safe from any thread)."""
        return self._status

    def start(self) -> None:
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout)

    def _run(self) -> None:
        while not self._stop.wait(self._interval):
            try:
                self.poll()
            except Exception:
                log.exception("database watch of %s failed; retrying", self._path)

    def _set_pending(self, pending: _Pending | None) -> None:
        self._pending = pending
        since = None if pending is None else pending.since_wall
        if self._status.pending_since != since:
            self._status = self._status.model_copy(update={"pending_since": since})

    def poll(self) -> bool:
        """Check the file once; True when a new planner was swapped in."""
        signature = file_signature(self._path)
        if signature is None:
            if self._seen_signature is not None:
                log.warning("database %s is missing; still serving the loaded one", self._path)
            self._seen_signature = None
            self._set_pending(None)
            if self._status.missing_since is None:
                self._status = self._status.model_copy(update={"missing_since": time.time()})
            return False
        if self._status.missing_since is not None:
            log.warning("database %s is back", self._path)
            self._status = self._status.model_copy(update={"missing_since": None})
        previous = self._seen_signature
        if signature == previous and signature[1] > ALWAYS_HASH_BELOW and self._pending is None:
            return False
        try:
            digest = file_digest(self._path)
        except OSError as exc:
            log.warning(
                "database %s unreadable (%s); still serving the loaded one", self._path, exc
            )
            return False
        self._seen_signature = signature
        if digest == self._seen_digest:
            self._set_pending(None)  # back to what was last loaded (or tried)
            return False
        renamed = previous is not None and signature[0] != previous[0]
        if not renamed and self._settle_s > 0:
            pending = self._pending
            now = self._clock()
            if pending is None or (pending.signature, pending.digest) != (signature, digest):
                self._set_pending(_Pending(signature, digest, now, time.time()))
                log.debug(
                    "database %s changed; waiting %.2f s for it to settle",
                    self._path,
                    self._settle_s,
                )
                return False
            if now - pending.since < self._settle_s:
                return False
        self._set_pending(None)
        self._seen_digest = digest
        return self._reload(signature)

    def _reload(self, signature: FileSignature) -> bool:
        started = time.perf_counter()
        attempt_at = time.time()
        try:
            loaded = self._load()
        except Exception as exc:
            log.error(
                "reload of %s failed, still serving database_version=%s: %s",
                self._path,
                self._slot.current.database_version,
                exc,
            )
            self._status = self._status.model_copy(
                update={
                    "last_attempt_at": attempt_at,
                    "last_result": "failed",
                    "last_error": public_error(exc, self._path),
                    "failures": self._status.failures + 1,
                }
            )
            return False
        if file_signature(self._path) != signature:
            # Changed again while loading: accept what loaded, and look again next poll.
            self._seen_signature = None
        if loaded.database_version == self._slot.current.database_version:
            log.info(  # rewritten with the same content (another formatting, a touch)
                "database %s was rewritten with the content served already "
                "(database_version=%s): nothing to reload",
                self._path,
                loaded.database_version,
            )
            return False
        old = self._slot.swap(loaded)
        self._status = self._status.model_copy(
            update={
                "last_attempt_at": attempt_at,
                "last_result": "loaded",
                "last_error": None,
                "loaded_at": loaded.loaded_at,
                "reloads": self._status.reloads + 1,
            }
        )
        log.info(
            "reloaded %s database_version=%s (was %s) in %.1f ms",
            self._path,
            loaded.database_version,
            old.database_version,
            (time.perf_counter() - started) * 1e3,
        )
        if self._on_swap is not None:
            self._on_swap(old, loaded)
        return True


def info_reply(
    loaded: LoadedPlanner, watcher: DatabaseWatcher | None, timeouts: TimeoutInfo | None = None
) -> bytes:
    """The ``PREFIX/info`` payload: the served database's info, the reload status and the
    service's deadlines."""
    status = (
        watcher.status()
        if watcher is not None
        else ReloadStatus(enabled=False, settle_s=0.0, loaded_at=loaded.loaded_at)
    )
    update = {"reload": status, "timeouts": timeouts}
    return loaded.info.model_copy(update=update).model_dump_json().encode()
