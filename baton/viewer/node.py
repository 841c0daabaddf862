"""The viewer's Zenoh side: subscribe to everything, log it from one thread, never push back.

Zenoh callbacks only copy the payload into a queue and return, so publishers are never
slowed. Plans, events and presence changes go into an unbounded queue and are all logged;
robot-state frames go into a bounded one that drops the oldest frame when full (Rerun
fell behind) and the drops are reported. The logging thread asks the planner for what it
needs (``PREFIX/graph`` for a new object, ``PREFIX/info`` when a planner appears); a
malformed message is logged as a warning and skipped.
"""

from __future__ import annotations

import dataclasses
import heapq
import logging
import threading
import time
import uuid
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import zenoh
from pydantic import BaseModel, ValidationError

from baton.schemas import codec
from baton.schemas.errors import SceneError
from baton.schemas.execution import ExecutionEvent, ExecutionState
from baton.schemas.graph import GraphInfo, GraphQuery
from baton.schemas.keys import Keys
from baton.schemas.viewer import ViewerStatus
from baton.schemas.wire import PlanPublication, ServiceInfo
from baton.viewer.kinematics import SceneModel
from baton.viewer.recorder import Recorder

log = logging.getLogger(__name__)


MALFORMED_NOTE_INTERVAL_S = 1.0
"""At most one note in the recording per key and interval about malformed messages."""

InboundKind = Literal["plan", "event", "state", "joined", "left", "other"]


@dataclass(frozen=True)
class ViewerSettings:
    prefix: str = "baton"
    state_queue_size: int = 512
    """Robot-state frames held while Rerun is busy; older ones are dropped beyond this."""
    query_timeout_s: float = 5.0
    drop_report_interval_s: float = 2.0
    state_batch_interval_s: float = 0.1
    """Robot-state frames are gathered this long and logged together: few large chunks are
    much cheaper for Rerun (and a browser viewer) than one small chunk per frame."""


@dataclass(frozen=True)
class Inbound:
    kind: InboundKind
    key: str
    payload: bytes
    received: float
    seq: int = 0
    """Arrival order across both queues (set when queued)."""


@dataclass
class NodeStats:
    received: int = 0
    states_received: int = 0
    states_dropped: int = 0
    malformed: int = 0
    errors: int = 0


class ZenohQueries:
    """The planner queries the viewer makes, on the logging thread."""

    def __init__(self, session: zenoh.Session, keys: Keys, timeout_s: float) -> None:
        self._session = session
        self._keys = keys
        self._timeout = timeout_s

    def _get(self, key: str, payload: bytes | None, model: type[BaseModel]) -> list[BaseModel]:
        out: list[BaseModel] = []
        for reply in self._session.get(key, payload=payload, timeout=self._timeout):
            if reply.ok is None:
                err = reply.err.payload.to_string() if reply.err is not None else "?"
                log.warning("query %s failed: %s", key, err)
                continue
            try:
                out.append(model.model_validate_json(reply.ok.payload.to_bytes()))
            except ValidationError as exc:
                log.warning("malformed reply on %s: %s", key, exc.errors()[:3])
        return out

    def graph(self, object_id: str) -> GraphInfo | None:
        query = GraphQuery(object=object_id).model_dump_json().encode()
        replies = self._get(self._keys.graph, query, GraphInfo)
        return replies[0] if replies else None  # type: ignore[return-value]

    def infos(self) -> list[ServiceInfo]:
        return self._get(self._keys.info, None, ServiceInfo)  # type: ignore[return-value]


class ViewerNode:
    """Subscribes on ``session`` and logs through ``recorder``; use as a context manager."""

    def __init__(
        self,
        session: zenoh.Session,
        recorder: Recorder,
        settings: ViewerSettings = ViewerSettings(),
        *,
        query_planner: bool = True,
        scene_loader: Callable[[str], SceneModel] | None = None,
    ) -> None:
        self.session = session
        self.recorder = recorder
        self.settings = settings
        self.keys = Keys(settings.prefix)
        self.viewer_id = uuid.uuid4().hex[:12]
        self.stats = NodeStats()
        self.queries = ZenohQueries(session, self.keys, settings.query_timeout_s)
        if query_planner and recorder.graph_source is None:
            recorder.graph_source = self.queries.graph
        self._query_planner = query_planner
        self._scene_loader = scene_loader
        self._cond = threading.Condition()
        self._important: deque[Inbound] = deque()
        self._states: deque[Inbound] = deque(maxlen=settings.state_queue_size)
        self._dropped_unreported = 0
        self._last_drop_report = 0.0
        self._stopping = False
        self._thread = threading.Thread(target=self._run, name="baton-viewer-log", daemon=True)
        self._declared: list[zenoh.Subscriber | zenoh.Queryable] = []
        self._token: zenoh.LivelinessToken | None = None
        self._own_token_key = self.keys.alive_viewer(self.viewer_id)
        self._last_malformed_note: dict[str, float] = {}
        self._states_since = 0.0
        """When the state queue last became non-empty (monotonic)."""
        self._in_hand = 0
        """Messages taken from the queues and being logged (for ``pending``)."""

    # ------------------------------------------------------------------ lifecycle
    def __enter__(self) -> ViewerNode:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> None:
        self.recorder.start()
        self._thread.start()
        s = self.session
        self._declared.append(s.declare_subscriber(self.keys.plans, self._on_plan_sample))
        self._declared.append(s.declare_subscriber(self.keys.execution, self._on_execution_sample))
        self._declared.append(
            s.liveliness().declare_subscriber(self.keys.alive, self._on_alive_sample, history=True)
        )
        self._declared.append(
            s.declare_queryable(self.keys.viewer_status(self.viewer_id), self._on_status_query)
        )
        self._token = s.liveliness().declare_token(self._own_token_key)
        log.info("viewer %s subscribed under %r", self.viewer_id, self.settings.prefix)

    def close(self) -> None:
        """Stop receiving, log everything still queued, stop the logging thread."""
        for sub in self._declared:
            sub.undeclare()
        self._declared.clear()
        if self._token is not None:
            self._token.undeclare()
            self._token = None
        with self._cond:
            self._stopping = True
            self._cond.notify()
        if self._thread.is_alive():
            self._thread.join()
        with self._cond:
            report = self._take_drop_report(force=True)
        if report:
            self._note_drops(report)

    # ------------------------------------------------------------------ zenoh callbacks
    def _enqueue(self, item: Inbound) -> None:
        with self._cond:
            self.stats.received += 1
            item = dataclasses.replace(item, seq=self.stats.received)
            if item.kind == "state":
                self.stats.states_received += 1
                if not self._states:
                    self._states_since = time.monotonic()
                if len(self._states) == self._states.maxlen:
                    self.stats.states_dropped += 1
                    self._dropped_unreported += 1
                self._states.append(item)
            else:
                self._important.append(item)
            self._cond.notify()

    def _on_plan_sample(self, sample: zenoh.Sample) -> None:
        self._enqueue(Inbound("plan", str(sample.key_expr), sample.payload.to_bytes(), time.time()))

    def _on_execution_sample(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if key == self.keys.execution_state:
            kind: InboundKind = "state"
        elif key == self.keys.execution_events:
            kind = "event"
        else:
            kind = "other"
        self._enqueue(Inbound(kind, key, sample.payload.to_bytes(), time.time()))

    def status(self) -> ViewerStatus:
        with self._cond:
            pending = len(self._important) + len(self._states) + self._in_hand
            stats = self.recorder.stats
            return ViewerStatus(
                viewer_id=self.viewer_id,
                received=self.stats.received,
                pending=pending,
                malformed=self.stats.malformed,
                errors=self.stats.errors,
                states_received=self.stats.states_received,
                states_dropped=self.stats.states_dropped,
                state_frames=stats.state_frames,
                state_frames_unchanged=stats.state_frames_unchanged,
                plans=stats.plans,
                events=stats.events,
                graphs=dict(stats.graphs),
            )

    def _on_status_query(self, query: zenoh.Query) -> None:
        # on its own key, as wire.md lists it: a wildcard query's key named no viewer
        query.reply(
            self.keys.viewer_status(self.viewer_id),
            self.status().model_dump_json(),
            encoding=codec.JSON_ENCODING,
        )

    def _on_alive_sample(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        if key == self._own_token_key:
            return
        kind: InboundKind = "joined" if sample.kind == zenoh.SampleKind.PUT else "left"
        self._enqueue(Inbound(kind, key, b"", time.time()))

    # ------------------------------------------------------------------ logging thread
    def _run(self) -> None:
        while True:
            with self._cond:
                self._wait_for_work()
                important = list(self._important)
                self._important.clear()
                states = list(self._states)
                self._states.clear()
                stopping = self._stopping
                report = self._take_drop_report()
                self._in_hand = len(important) + len(states)
            if report:
                self._note_drops(report)
            # In arrival order (the executor's clock restarts on a reset; states and events
            # must be seen in the order they came), consecutive state frames as one batch.
            batch: list[Inbound] = []
            for item in heapq.merge(important, states, key=lambda i: i.seq):
                if item.kind == "state":
                    batch.append(item)
                    continue
                self._log_states(batch)
                batch = []
                try:
                    self._handle(item)
                except ValidationError as exc:
                    self._malformed(item, exc)
                except Exception:  # the viewer must outlive any one message; the bug is logged
                    self.stats.errors += 1
                    log.exception("viewer failed to log the message on %s", item.key)
            self._log_states(batch)
            with self._cond:
                self._in_hand = 0
                if stopping and not self._important and not self._states:
                    return

    def _wait_for_work(self) -> None:
        """Wait (lock held) until something is to be logged: at once for plans, events and
        presence, after ``state_batch_interval_s`` for state frames (sooner when their queue
        is half full), or at the latest after ``drop_report_interval_s``."""
        idle_until = time.monotonic() + self.settings.drop_report_interval_s
        while not self._stopping and not self._important:
            now = time.monotonic()
            if self._states:
                half_full = len(self._states) * 2 >= self.settings.state_queue_size
                remaining = self._states_since + self.settings.state_batch_interval_s - now
                if half_full or remaining <= 0:
                    return
            else:
                remaining = idle_until - now
                if remaining <= 0:
                    return
            self._cond.wait(remaining)

    def _log_states(self, batch: list[Inbound]) -> None:
        if not batch:
            return
        try:
            self._handle_states(batch)
        except Exception:  # the viewer must outlive any one batch; the bug is logged
            self.stats.errors += 1
            log.exception("viewer failed to log %d robot-state frames", len(batch))

    def _malformed(self, item: Inbound, exc: ValidationError) -> None:
        self.stats.malformed += 1
        text = f"skipped a malformed message on {item.key}: {codec.describe(exc)}"
        log.warning(text)
        now = time.monotonic()
        if now - self._last_malformed_note.get(item.key, -1e9) >= MALFORMED_NOTE_INTERVAL_S:
            self._last_malformed_note[item.key] = now
            self.recorder.note(text, level="WARN")

    def _handle(self, item: Inbound) -> None:
        if item.kind == "plan":
            publication = PlanPublication.model_validate_json(item.payload)
            self.recorder.on_plan(publication, wall_time=item.received)
        elif item.kind == "event":
            event = ExecutionEvent.model_validate_json(item.payload)
            self.recorder.on_event(event, wall_time=item.received)
        elif item.kind in ("joined", "left"):
            self.recorder.on_presence(item.key, item.kind == "joined", wall_time=item.received)
            if item.kind == "joined" and self._query_planner and "/alive/planner/" in item.key:
                for info in self.queries.infos():
                    self.recorder.on_service_info(info, wall_time=time.time())
                    self._adopt_scene(info)
        else:
            log.debug("ignoring message on %s", item.key)

    def _adopt_scene(self, info: ServiceInfo) -> None:
        """Draw the planner's scene when the viewer was started without one."""
        if self.recorder.scene is not None or info.scene is None or self._scene_loader is None:
            return
        try:
            scene = self._scene_loader(info.scene)
        except SceneError as exc:
            self.recorder.note(f"cannot draw the planner's scene: {exc.message}", level="WARN")
            return
        self.recorder.set_scene(scene)
        self.recorder.note(f"drawing scene {info.scene!r}, the planner's")

    def _handle_states(self, items: list[Inbound]) -> None:
        states: list[ExecutionState] = []
        for item in items:
            try:
                states.append(ExecutionState.model_validate_json(item.payload))
            except ValidationError as exc:
                self._malformed(item, exc)
        self.recorder.on_states(states)

    def _take_drop_report(self, *, force: bool = False) -> tuple[int, int] | None:
        """(newly dropped, dropped in all) when a report is due; call with the lock held."""
        now = time.monotonic()
        due = force or now - self._last_drop_report >= self.settings.drop_report_interval_s
        if not self._dropped_unreported or not due:
            return None
        n, self._dropped_unreported = self._dropped_unreported, 0
        self._last_drop_report = now
        return n, self.stats.states_dropped

    def _note_drops(self, report: tuple[int, int]) -> None:
        n, total = report
        text = f"dropped {n} robot-state frames (Rerun could not keep up); {total} dropped in all"
        log.warning(text)
        self.recorder.note(text, level="WARN")
