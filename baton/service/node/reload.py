"""Hot reload: the loaded planner behind an atomic reference, and a thread watching its file.

A :class:`PlannerSlot` holds the current :class:`LoadedPlanner`. Workers read the slot once
per request and keep that planner until they reply, so a swap never disturbs a request in
flight; later requests see the new planner. The :class:`DatabaseWatcher` polls the file's
identity (inode, size, mtime, ctime) every ``interval`` seconds and its SHA-256 when the
identity changed or the file is small; a new digest loads a new planner off to the side
(its graphs warmed up by ``info()``) and swaps it in. A file that does not load is logged
and ignored: the old planner keeps serving, and the watcher retries once the file changes
again.
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from baton.schemas.wire import ServiceInfo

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
    path: Path, scene: str | None, factory: PlannerFactory, planner_id: str | None
) -> LoadedPlanner:
    """Load and warm up a planner (raises what the factory raises)."""
    signature = file_signature(path)
    digest = file_digest(path)
    planner = factory(path, scene)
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


class DatabaseWatcher:
    """Polls the database file and swaps a freshly loaded planner into ``slot`` on change."""

    def __init__(
        self,
        slot: PlannerSlot,
        path: Path,
        *,
        interval: float,
        load: Callable[[], LoadedPlanner],
        on_swap: Callable[[LoadedPlanner, LoadedPlanner], None] | None = None,
    ) -> None:
        self._slot = slot
        self._path = path
        self._interval = interval
        self._load = load
        self._on_swap = on_swap
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="baton-db-watch", daemon=True)
        self._seen_signature = slot.current.signature
        self._seen_digest = slot.current.file_digest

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

    def poll(self) -> bool:
        """Check the file once; True when a new planner was swapped in."""
        signature = file_signature(self._path)
        if signature is None:
            if self._seen_signature is not None:
                log.warning("database %s is missing; still serving the loaded one", self._path)
            self._seen_signature = None
            return False
        if signature == self._seen_signature and signature[1] > ALWAYS_HASH_BELOW:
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
            return False
        self._seen_digest = digest
        started = time.perf_counter()
        try:
            loaded = self._load()
        except Exception as exc:
            log.error(
                "reload of %s failed, still serving database_version=%s: %s",
                self._path,
                self._slot.current.database_version,
                exc,
            )
            return False
        if file_signature(self._path) != signature:
            # Changed again while loading: accept what loaded, and look again next poll.
            self._seen_signature = None
        old = self._slot.swap(loaded)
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
