"""The planner's Zenoh node: queryables, publications and a liveliness token around a ``Planner``.

Keys (``baton/schemas/keys.py``, prefix ``P``):

- ``P/plan`` (PlanRequest -> PlanReply), ``P/info`` (-> ServiceInfo), ``P/graph``
  (GraphQuery -> GraphInfo), and the same three under ``P/planner/<id>/`` so a client can
  address one replica;
- publications ``P/plans/semantic`` and ``P/plans/cartesian`` (``PlanPublication``) for every
  plan produced, sent before the reply (so a client's consecutive requests are published in
  order); a publication is only built when a subscriber matches;
- the liveliness token ``P/alive/planner/<id>``;
- a subscription to ``P/execution/state``: the latest observed object poses, used as the start
  of a request that gives none.

Serving. Each plan queryable has a FIFO channel drained by a pool of ``workers`` threads.
A worker decodes the request (strict JSON, size limit) and plans a semantic request itself;
a cartesian request goes to the cartesian lane, a bounded queue with its own pool of
``cartesian_workers`` threads, so a slow cartesian request never occupies a semantic worker
and never delays a semantic request. Info and graph queryables have one thread each. Each
request has a deadline (``timeout_s`` or the default, counted from its arrival) passed to
the planner; one still in the cartesian queue when it passes is answered ``timeout`` then,
without planning (``lanes.py``), and planning stops at it. Every plan query gets exactly one reply, a PlanReply (errors too, with the
contract's codes), and is dropped after it so the querier is released at once. Info and graph
errors are Zenoh error replies carrying an ``ErrorInfo``.

Execution. When a request has ``execute: true`` and its plan has a cartesian part, the node,
after replying, sends an ``ExecuteRequest`` (``plan_id`` = the request id, or a fresh id) as a
query on ``P/execution/run``: whichever executor serves that key runs it, and its answers are
logged. The PlanReply does not wait for the executor; follow ``P/execution/events`` for the
plan's progress. ``execute: true`` with ``level: semantic`` is an ``invalid_request``
(a semantic plan has nothing to execute).

Hot reload: see ``baton/service/node/reload.py``. Shutdown (:meth:`PlannerNode.stop`): undeclare
the queryables (no new queries), let queued and running requests finish for up to
``shutdown_grace_s``, answer what is left ``unavailable`` and cancel what still runs, then
withdraw the token; the caller closes the session.
"""

from __future__ import annotations

import logging
import sys
import threading
import time
import uuid
from collections.abc import Callable
from contextlib import nullcontext
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

import zenoh

from baton.schemas import codec
from baton.schemas.errors import BatonError, ErrorCode
from baton.schemas.execution import ExecuteRequest
from baton.schemas.graph import GraphQuery
from baton.schemas.keys import Keys, Service
from baton.schemas.wire import ErrorInfo, PlanPublication, PlanReply, PlanRequest, TimeoutInfo
from baton.service.node import cpu_latency
from baton.service.node.lanes import Job, Lane
from baton.service.node.observations import (
    ObservationLimits,
    Observations,
    Seen,
    ask_executor,
    watch_executors,
)
from baton.service.node.reload import (
    DatabaseWatcher,
    LoadedPlanner,
    PlannerFactory,
    PlannerSlot,
    info_reply,
    load_planner,
)
from baton.service.node.settings import NodeSettings
from baton.service.planner import Timeouts
from baton.zenoh_config import json_publisher, open_waiting, open_with_runtime
from baton.zenoh_watch import watch_routers

if TYPE_CHECKING:
    from baton.service.planner import Planner

log = logging.getLogger(__name__)

OBSERVATION_SETTLE_S = 0.05
"""Longest a plan request that uses the executor's observations waits for the state
messages already received to be validated (they are, off Zenoh's thread)."""

STATE_QUERY_TIMEOUT_S = 1.0
"""Longest a cartesian plan request waits for the executor's answer to "your state now"
(``PREFIX/execution/state``); without one it plans from the states published."""

NOTHING_SEEN = Seen(None, {}, {})

SIDE_QUEUE_LIMIT = 64
"""Queries waiting per info or graph queryable (at most ``queue_limit``)."""
GRAPH_CACHE = 8
LARGE_REQUEST_BYTES = 16 * 1024
"""A plan request larger than this (long ``exclude_arcs``, many obstacles) is decoded and
planned on the ``large`` lane, not on the thread that took it: a flood of them at the
payload limit (25 ms each) held every receiving thread, and a small request behind them
waited 8 s past its deadline (security trial). A request of the paper's kind is 0.3-2 kB."""
LARGE_LANE_CAPACITY = 16
"""Large requests queued at most; beyond, one is answered ``unavailable`` (overloaded) at once."""


def default_planner_factory(path: Path, scene: str | None) -> Planner:
    """A planner with the default geometric settings (``baton.service.factory``)."""
    from baton.service.factory import build_planner

    return build_planner(path, scene)


class PlannerNode:
    """One planner replica on a Zenoh session (the caller owns and closes the session)."""

    def __init__(
        self,
        session: zenoh.Session,
        settings: NodeSettings,
        *,
        planner_factory: PlannerFactory | None = None,
    ) -> None:
        self._session = session
        self._settings = settings
        self._keys = Keys(settings.prefix)
        self.planner_id: str = settings.planner_id or str(session.zid())
        if planner_factory is None:
            from baton.service.factory import planner_factory as factory_for

            planner_factory = factory_for(settings.geometric, settings.costs)
        self._factory = planner_factory
        self._timeouts = Timeouts(
            default_s=settings.default_timeout_s, max_s=settings.max_timeout_s
        )
        self._observations = Observations(
            ObservationLimits(
                max_bytes=settings.max_state_bytes,
                max_age_s=settings.observation_max_age_s,
                executors=frozenset(settings.executors),
            )
        )
        self._executor_watch: zenoh.Subscriber | None = None
        self._cancel = threading.Event()
        self._cartesian = Lane(
            "cartesian", workers=settings.cartesian_workers, capacity=settings.queue_limit
        )
        self._large = Lane("large", workers=1, capacity=LARGE_LANE_CAPACITY)
        self._queryables: list[zenoh.Queryable] = []
        self._receivers: list[threading.Thread] = []
        self._in_flight = 0
        self._in_flight_lock = threading.Lock()
        self._turn_away = False
        self._graph_cache: dict[tuple[str, str], bytes] = {}
        self._graph_lock = threading.Lock()
        self._slot: PlannerSlot | None = None
        self._watcher: DatabaseWatcher | None = None
        self._token: zenoh.LivelinessToken | None = None
        self._subscriber: zenoh.Subscriber | None = None
        self._pub_semantic: zenoh.Publisher | None = None
        self._pub_cartesian: zenoh.Publisher | None = None
        self._state = "new"

    # ------------------------------------------------------------ lifecycle
    @property
    def keys(self) -> Keys:
        return self._keys

    @property
    def loaded(self) -> LoadedPlanner:
        if self._slot is None:
            raise RuntimeError("PlannerNode.start() has not run")
        return self._slot.current

    def pending(self) -> dict[str, int]:
        """Plan requests being planned by the semantic workers, and queued or running in the
        cartesian lane."""
        with self._in_flight_lock:
            semantic = self._in_flight
        return {
            "semantic": semantic,
            "cartesian": self._cartesian.pending,
            "large": self._large.pending,
        }

    @property
    def observations(self) -> Observations:
        return self._observations

    def _load(self) -> LoadedPlanner:
        return load_planner(
            self._settings.db_path,
            self._settings.scene,
            self._factory,
            self.planner_id,
            localize_tolerance_m=self._settings.localize_tolerance_m,
        )

    def start(self) -> None:
        """Load the database and declare everything; raises if the database does not load."""
        if self._state != "new":
            raise RuntimeError(f"PlannerNode already {self._state}")
        started = time.perf_counter()
        self._slot = PlannerSlot(self._load())
        session, keys = self._session, self._keys
        self._pub_semantic = json_publisher(session, keys.plans_semantic)
        self._pub_cartesian = json_publisher(session, keys.plans_cartesian)
        self._observations.start()
        self._executor_watch = watch_executors(session, keys, self._observations)
        self._subscriber = session.declare_subscriber(keys.execution_state, self._on_state)
        self._cartesian.start()
        self._large.start()
        limit = self._settings.queue_limit
        side = min(limit, SIDE_QUEUE_LIMIT)
        routes: dict[Service, tuple[Callable[[zenoh.Query, str], None], int, int]] = {
            "plan": (self._route_plan, self._settings.workers, limit),
            "info": (self._route_info, 1, side),
            "graph": (self._route_graph, 1, side),
        }
        for service, (route, threads, waiting) in routes.items():
            for key in (keys.shared(service), keys.replica(self.planner_id, service)):
                self._declare_queryable(key, route, threads, waiting)
        if self._settings.reload:
            self._watcher = DatabaseWatcher(
                self._slot,
                self._settings.db_path,
                interval=self._settings.reload_interval_s,
                settle_s=self._settings.reload_settle_s,
                load=self._load,
                on_swap=self._on_swap,
            )
            self._watcher.start()
        self._token = session.liveliness().declare_token(keys.alive_planner(self.planner_id))
        self._state = "running"
        loaded = self._slot.current
        log.info(
            "planner_id=%s serving prefix=%s db=%s database=%s database_version=%s "
            "workers=%d cartesian_workers=%d started_ms=%.1f",
            self.planner_id,
            keys.prefix,
            self._settings.db_path,
            loaded.info.database,
            loaded.database_version,
            self._settings.workers,
            self._settings.cartesian_workers,
            (time.perf_counter() - started) * 1e3,
        )

    def stop(self) -> None:
        """Stop taking queries, finish those in flight (bounded), withdraw the token."""
        if self._state != "running":
            self._state = "stopped"
            return
        self._state = "stopping"
        started = time.monotonic()
        end = started + self._settings.shutdown_grace_s
        if self._watcher is not None:
            self._watcher.stop()
        for queryable in self._queryables:
            try:
                queryable.undeclare()
            except zenoh.ZError as exc:
                log.warning("undeclaring queryable failed: %s", exc)
        # The receivers drain what their channels still hold, then exit.
        for thread in self._receivers:
            thread.join(max(0.0, end - time.monotonic()))
        if any(t.is_alive() for t in self._receivers):
            self._turn_away = True  # past the grace: answer the rest 'unavailable'
            self._cancel.set()
            for thread in self._receivers:
                thread.join(2.0)
        self._large.close()
        if not self._large.drain(max(0.0, end - time.monotonic())):
            self._large.abort(f"planner {self.planner_id} is shutting down")
        self._large.join(2.0)
        self._cartesian.close()
        aborted = cancelled = 0
        if not self._cartesian.drain(max(0.0, end - time.monotonic())):
            busy = self._cartesian.pending
            aborted = self._cartesian.abort(f"planner {self.planner_id} is shutting down")
            cancelled = max(0, busy - aborted)  # running: told to stop, answered by their job
            self._cancel.set()
        if not self._cartesian.join(2.0):
            log.warning("cartesian lane still busy after the shutdown grace")
        for entity in (
            self._token,
            self._subscriber,
            self._executor_watch,
            self._pub_semantic,
            self._pub_cartesian,
        ):
            if entity is not None:
                try:
                    entity.undeclare()
                except zenoh.ZError as exc:
                    log.warning("undeclare failed: %s", exc)
        self._observations.stop()
        self._state = "stopped"
        log.info(
            "planner_id=%s stopped in %.1f ms (%d queued cartesian requests answered "
            "unavailable, %d running ones cancelled)",
            self.planner_id,
            (time.monotonic() - started) * 1e3,
            aborted,
            cancelled,
        )

    def __enter__(self) -> PlannerNode:
        self.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self.stop()

    def _on_swap(self, old: LoadedPlanner, new: LoadedPlanner) -> None:
        with self._graph_lock:
            self._graph_cache.clear()

    # ------------------------------------------------------------ dispatch
    def _declare_queryable(
        self, key: str, route: Callable[[zenoh.Query, str], None], threads: int, waiting: int
    ) -> None:
        """Serve ``key`` from ``threads`` threads; at most ``waiting`` queries wait for them.

        The queries wait in a ring, not a FIFO: a full FIFO blocks the Zenoh thread that
        pushes into it, which receives every message of the session (other clients'
        requests, the executor's states), and the router, its queue to this planner full,
        closes the planner's transport (a flood of small requests did both). A full ring
        drops its oldest query instead, whose querier gets the end of the replies at once,
        with no reply (``PlannerClient`` sends it again after a pause).
        """
        queryable = self._session.declare_queryable(
            key, zenoh.handlers.RingChannel(waiting), complete=True
        )
        self._queryables.append(queryable)
        name = key.removeprefix(self._keys.prefix + "/").replace("/", "-")
        for i in range(threads):
            thread = threading.Thread(
                target=self._receive,
                args=(queryable.handler, key, route),
                name=f"baton-{name}-{i}",
                daemon=True,
            )
            self._receivers.append(thread)
            thread.start()

    def _receive(
        self, handler: zenoh.Handler, key: str, route: Callable[[zenoh.Query, str], None]
    ) -> None:
        while True:
            try:
                query = handler.recv()
            except zenoh.ZError:
                return  # queryable undeclared and channel drained
            self._guarded(route, query, key)

    def _guarded(
        self, route: Callable[[zenoh.Query, str], None], query: zenoh.Query, key: str
    ) -> None:
        """``route(query, key)``; a bug in it is logged and answered ``internal``."""
        try:
            route(query, key)
        except Exception:
            log.exception("serving a query on %s failed", key)
            message = codec.INTERNAL_MESSAGE
            try:
                if key.endswith("/plan"):
                    self._reply_plan(query, key, codec.error_reply("internal", message))
                else:
                    self._reply_error(query, "internal", message)
            except Exception:  # the query may already be answered and dropped
                log.debug("no fallback reply possible on %s", key)

    def _on_state(self, sample: zenoh.Sample) -> None:
        self._observations.offer(sample.payload)  # size check and queue; validated off-thread

    # ------------------------------------------------------------ replies
    def _reply_plan(self, query: zenoh.Query, key: str, reply: PlanReply) -> None:
        """Stamp a refusal with the replica's id and send it."""
        self._reply_bytes(query, key, codec.encode(self._stamp(reply)))

    def _stamp(
        self,
        reply: PlanReply,
        request_id: str | None = None,
        timing_ms: dict[str, float] | None = None,
    ) -> PlanReply:
        """The reply as sent: the replica's id, the request's id, the node's timings (every
        reply is stamped here, once)."""
        update: dict[str, object] = {"planner_id": self.planner_id}
        if request_id is not None:
            update["request_id"] = request_id
        if timing_ms:
            update["timing_ms"] = reply.timing_ms | timing_ms
        return reply.model_copy(update=update)

    def _reply_bytes(self, query: zenoh.Query, key: str, payload: bytes) -> None:
        try:
            query.reply(key, payload, encoding=codec.JSON_ENCODING)
        except zenoh.ZError as exc:
            log.warning("reply on %s failed: %s", key, exc)
        finally:
            query.drop()

    def _reply_error(self, query: zenoh.Query, code: ErrorCode, message: str) -> None:
        try:
            query.reply_err(codec.error_info_bytes(code, message), encoding=codec.JSON_ENCODING)
        except zenoh.ZError as exc:
            log.warning("error reply failed: %s", exc)
        finally:
            query.drop()

    # ------------------------------------------------------------ plan
    def _route_plan(self, query: zenoh.Query, key: str) -> None:
        received = time.monotonic()
        if str(query.key_expr) != key:
            # A wildcard (PREFIX/**, **, PREFIX/planner/*/plan) reaches every plan queryable
            # it matches: planning, publishing and executing once per match. Never acted on.
            log.info("plan query on %s ignored: not exactly %s", query.key_expr, key)
            query.drop()
            return
        payload = query.payload
        if payload is not None and len(payload) > LARGE_REQUEST_BYTES:
            handle = partial(self._handle_plan, received=received, payload=payload)
            job = Job(
                run=partial(self._guarded, handle, query, key),
                reject=partial(self._refuse_large, query, key),
            )
            if not self._large.submit(job):
                self._refuse_large(query, key)
            return
        self._handle_plan(query, key, received, payload)

    def _refuse_large(self, query: zenoh.Query, key: str, reason: str | None = None) -> None:
        """Answer a large request not decoded (so without its id) ``unavailable``: the lane
        is full, or (``reason``) shutting down."""
        message = reason or (
            f"planner {self.planner_id} is overloaded with large requests (over "
            f"{LARGE_REQUEST_BYTES} bytes: {self._large.pending} queued or running); retry "
            "later or on another replica"
        )
        log.info("large plan request refused: %s", message)
        self._reply_plan(query, key, codec.error_reply("unavailable", message))

    def _handle_plan(
        self, query: zenoh.Query, key: str, received: float, payload: zenoh.ZBytes | None
    ) -> None:
        """Decode ``payload`` (the query's) as a plan request and plan it (semantic: here) or
        queue it (cartesian)."""
        try:
            request = codec.decode(payload, PlanRequest, max_bytes=self._settings.max_payload_bytes)
        except codec.RejectedRequest as exc:
            log.info(
                "plan request_id=%s rejected code=%s: %s", exc.request_id, exc.code, exc.message
            )
            self._reply_plan(query, key, codec.reply_for_exception(exc))
            return
        if request.execute and request.request_id is None:
            # the id that ties the reply and the publications to the execution's events
            request = request.model_copy(update={"request_id": f"plan-{uuid.uuid4().hex[:12]}"})
        if self._turn_away:
            self._reject_plan(query, key, request, f"planner {self.planner_id} is shutting down")
        elif request.level == "semantic":
            with self._in_flight_lock:
                self._in_flight += 1
            try:
                self._run_plan(query, key, request, received)
            finally:
                with self._in_flight_lock:
                    self._in_flight -= 1
        else:
            job = Job(
                run=partial(self._run_plan, query, key, request, received),
                reject=partial(self._reject_plan, query, key, request),
                deadline=self._timeouts.deadline(request, received)[1],
                # past its deadline _run_plan only answers 'timeout' (on the lane's expiry thread)
                expire=partial(self._run_plan, query, key, request, received),
            )
            if not self._cartesian.submit(job):
                self._reject_plan(
                    query,
                    key,
                    request,
                    f"planner {self.planner_id} is overloaded ({self._cartesian.pending} "
                    "cartesian requests queued or running) or shutting down; retry later or "
                    "on another replica",
                )

    def _reject_plan(self, query: zenoh.Query, key: str, request: PlanRequest, reason: str) -> None:
        log.info("plan request_id=%s unavailable: %s", request.request_id, reason)
        self._reply_plan(
            query, key, codec.error_reply("unavailable", reason, request_id=request.request_id)
        )

    def _run_plan(
        self, query: zenoh.Query, key: str, request: PlanRequest, received: float
    ) -> None:
        started = time.monotonic()
        loaded = self.loaded
        seen = self._seen(request)
        reply = loaded.planner.plan(
            request,
            received=received,
            timeouts=self._timeouts,
            observed_object_pose=(
                seen.start_poses.get(request.object) if request.start is None else None
            ),
            observed_joints=seen.joints,
            observed_objects=seen.objects if request.level == "cartesian" else None,
            cancel=self._cancel,
        )
        reply = self._stamp(
            reply,
            request.request_id,
            {"queue": (started - received) * 1e3, "service": (time.monotonic() - received) * 1e3},
        )
        if reply.ok:
            # Publish before replying: a client that got its reply and sends the next request
            # never sees the next plan published before this one.
            self._publish(loaded, request, reply)
        to_run = reply.ok and request.execute and reply.plan is not None and reply.plan.cartesian
        if to_run and not self._execute(request, reply):  # 'unavailable': no executor answered
            reply = reply.model_copy(
                update={
                    "ok": False,
                    "error": ErrorInfo(
                        code="unavailable",
                        message=(
                            f"the plan was made (it is in this reply) but no executor "
                            f"answered on {self._keys.execution_run}: nothing runs"
                        ),
                    ),
                }
            )
        self._reply_bytes(query, key, codec.encode(reply))
        log.info(
            "plan request_id=%s object=%s level=%s ok=%s code=%s queue_ms=%.2f service_ms=%.2f "
            "database_version=%.12s",
            request.request_id,
            request.object,
            request.level,
            reply.ok,
            reply.error.code if reply.error else "-",
            reply.timing_ms["queue"],
            reply.timing_ms["service"],
            loaded.database_version,
        )

    def _seen(self, request: PlanRequest) -> Seen:
        """What the executor sees, for what ``request`` leaves out (nothing read if it leaves
        nothing out). A cartesian request runs on a lane's thread and asks the executor its
        state now: after a reset the last state published may not have arrived yet (it is
        sent with congestion control DROP, on another path than the client's request). A
        semantic one runs on Zenoh's thread, which must not wait for an answer: it waits
        (briefly) for the states already received to be validated."""
        cartesian = request.level == "cartesian"
        if request.start is not None and not (
            cartesian and (not request.start_joints or request.obstacles is None)
        ):
            return NOTHING_SEEN
        if cartesian:
            state = ask_executor(
                self._session, self._keys, self._observations, STATE_QUERY_TIMEOUT_S
            )
            if state is not None:
                return Seen.of(state)
        observations = self._observations
        observations.settle(OBSERVATION_SETTLE_S)
        pose = observations.pose_of(request.object) if request.start is None else None
        return Seen(
            observations.joints,
            observations.poses() if cartesian else {},
            {} if pose is None else {request.object: pose},
        )

    def _publish(self, loaded: LoadedPlanner, request: PlanRequest, reply: PlanReply) -> None:
        plan = reply.plan
        if plan is None or self._pub_semantic is None or self._pub_cartesian is None:
            return  # an error reply, or a node stopped meanwhile: nothing to publish
        try:
            # Nobody subscribed: skip building the publication (matching_status is local).
            to_semantic = _has_subscribers(self._pub_semantic)
            to_cartesian = plan.cartesian is not None and _has_subscribers(self._pub_cartesian)
            if to_semantic or to_cartesian:
                publication = PlanPublication.model_construct(
                    request_id=request.request_id,
                    planner_id=self.planner_id,
                    object=request.object,
                    level=request.level,
                    database_version=loaded.database_version,
                    plan=plan,
                    execute=request.execute,
                )
                if to_semantic:
                    semantic = publication
                    if plan.cartesian is not None:
                        semantic = publication.model_copy(
                            update={"plan": plan.model_copy(update={"cartesian": None})}
                        )
                    self._pub_semantic.put(semantic.model_dump_json())
                if to_cartesian:
                    self._pub_cartesian.put(publication.model_dump_json())
        except zenoh.ZError as exc:
            log.warning("publishing plan request_id=%s failed: %s", request.request_id, exc)

    # ------------------------------------------------------------ execution
    def _execute(self, request: PlanRequest, reply: PlanReply) -> bool:
        """Send the plan to the executor and wait for its acknowledgement (an executor acks at
        once, before it runs anything); whether one answered (its answer, acceptance or
        refusal, is in its execution events)."""
        if reply.plan is None:
            return False
        plan_id = request.request_id or f"plan-{uuid.uuid4().hex[:12]}"  # set on arrival
        body = ExecuteRequest(
            plan_id=plan_id,
            object=request.object,
            plan=reply.plan,
            target_pose=request.target.pose,
        )
        replies = self._session.get(
            self._keys.execution_run,
            payload=body.model_dump_json(),
            encoding=codec.JSON_ENCODING,
            timeout=self._settings.execute_timeout_s,
        )
        for r in replies:
            if r.ok is not None:
                log.info(
                    "executor answered plan_id=%s: %s", plan_id, r.ok.payload.to_string()[:200]
                )
                return True
            if r.err is not None:  # Zenoh's own (a timeout): no executor's answer
                log.warning("run of plan_id=%s: %s", plan_id, r.err.payload.to_string()[:200])
        log.warning("no executor answered on %s for plan_id=%s", self._keys.execution_run, plan_id)
        return False

    # ------------------------------------------------------------ info and graph
    def _route_info(self, query: zenoh.Query, key: str) -> None:
        timeouts = TimeoutInfo(default_s=self._timeouts.default_s, max_s=self._timeouts.max_s)
        self._reply_bytes(query, key, info_reply(self.loaded, self._watcher, timeouts))

    def _route_graph(self, query: zenoh.Query, key: str) -> None:
        try:
            request = codec.decode(
                query.payload, GraphQuery, max_bytes=self._settings.max_payload_bytes
            )
        except codec.RejectedRequest as exc:
            self._reply_error(query, exc.code, exc.message)
            return
        self._run_graph(query, key, request.object)

    def _run_graph(self, query: zenoh.Query, key: str, object_id: str) -> None:
        loaded = self.loaded
        cache_key = (loaded.database_version, object_id)
        with self._graph_lock:
            payload = self._graph_cache.get(cache_key)
        if payload is None:
            try:
                payload = loaded.planner.graph(object_id).model_dump_json().encode()
            except Exception as exc:
                if not isinstance(exc, BatonError):
                    log.exception("graph of %r failed", object_id)
                info = codec.error_info(exc)
                self._reply_error(query, info.code, info.message)
                return
            with self._graph_lock:
                if len(self._graph_cache) >= GRAPH_CACHE:
                    self._graph_cache.pop(next(iter(self._graph_cache)))
                self._graph_cache[cache_key] = payload
        self._reply_bytes(query, key, payload)


def _has_subscribers(publisher: zenoh.Publisher) -> bool:
    """Whether any subscriber matches (``matching_status`` is a MatchingStatus object in
    zenoh-python 1.10, despite its stub saying bool)."""
    status = publisher.matching_status
    return bool(getattr(status, "matching", status))


def serve(
    config: zenoh.Config,
    settings: NodeSettings,
    stop: threading.Event,
    *,
    planner_factory: PlannerFactory | None = None,
    on_ready: Callable[[PlannerNode], None] | None = None,
    router_wait_s: float = 0.0,
) -> None:
    """Run a planner node until ``stop`` is set, then shut it down and close the session
    (``router_wait_s``: :func:`baton.zenoh_config.open_waiting`).

    The process's GIL switch interval drops to 1 ms (from 5): a long cartesian request holds
    the GIL in planning code, and the semantic workers get it back sooner. Zenoh's threads
    are the service's (:func:`baton.zenoh_config.open_with_runtime`) when this opens the
    process's first session. With ``settings.cpu_latency_us`` a CPU latency request is held
    from before the session opens until it is closed (:mod:`.cpu_latency`; raises
    :class:`~.cpu_latency.CpuLatencyError` when it cannot be).
    """
    sys.setswitchinterval(min(sys.getswitchinterval(), 0.001))
    latency = settings.cpu_latency_us
    held = nullcontext() if latency is None else cpu_latency.hold(latency)
    with held, open_waiting(config, router_wait_s, stop, "planner", open_with_runtime) as session:
        _routers = watch_routers(session, "planner")  # held: the log's "lost/connected again"
        node = PlannerNode(session, settings, planner_factory=planner_factory)
        node.start()
        try:
            if on_ready is not None:
                on_ready(node)
            while not stop.wait(0.5):
                pass
        finally:
            node.stop()
