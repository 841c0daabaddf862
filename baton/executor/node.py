"""The executor's Zenoh node (``baton execute``): MuJoCo on one side, Zenoh on the other.

Keys (``baton/schemas/keys.py``, prefix ``P``):

- liveliness token ``P/alive/executor/<id>``;
- queryable ``P/execution/run``: an ``ExecuteRequest`` -> an ``ExecutorAck`` at once
  (accepted, or rejected with a reason: busy, invalid, mismatch); the plan then runs in the
  background, one at a time. This is how plans arrive both from clients and from the planner:
  a ``PlanRequest`` with ``execute: true`` makes the planner (``baton/service/node/node.py``) send
  the cartesian plan it produced as an ``ExecuteRequest`` query to this key, with ``plan_id``
  the request id (or a fresh id). Plans merely published on ``P/plans/cartesian`` are NOT
  executed: one rule, one path, so a plan never runs twice.
- queryable ``P/execution/stop``: halt the robot (the arms hold where they are, between two
  10 ms chunks of physics) -> ``ExecutorAck``;
- queryable ``P/execution/reset``: ``ResetRequest`` -> ``ExecutorAck``; robot home, objects
  placed (a simulation set-up for demos and tests; refused while a plan runs);
- queryable ``P/execution/inject`` (only with ``--test-hooks``): ``FailureInjection`` ->
  ``ExecutorAck``; pushes the object during a chosen step;
- queryable ``P/execution/state``: -> ``ExecutionState``, the state now (a planner asks it
  before a cartesian plan that starts from what the executor sees: the publications below
  may be dropped or overtaken, the answer to a query sent after a reset cannot be);
- publication ``P/execution/state`` (``ExecutionState``): while a plan runs, every
  ``1/rate_hz`` seconds of SIMULATED time (so a recording replays smoothly whatever the
  speed); while idle, every ``1/rate_hz`` seconds of wall-clock time. It carries the arm
  joints, hand closures and object poses: the planner's "vision" (a request without a start
  plans from the latest object pose seen here);
- publication ``P/execution/events`` (``ExecutionEvent``): every plan and step transition.

Replanning after a failure asks the planner on this session (``baton/client.py``).
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from typing import TypeVar

import zenoh
from pydantic import BaseModel

from baton.client import PlannerClient
from baton.executor.commands import is_command
from baton.executor.engine import Executor, ExecutorConfig, FrameHook
from baton.executor.servo import ServoLimits
from baton.executor.settings import ExecutorSettings
from baton.executor.sim import Simulation, Snapshot
from baton.schemas import codec
from baton.schemas.execution import (
    ExecuteRequest,
    ExecutionEvent,
    ExecutionState,
    ExecutorAck,
    FailureInjection,
    ResetRequest,
    StopRequest,
)
from baton.schemas.keys import Keys
from baton.schemas.wire import PlanReply, PlanRequest
from baton.zenoh_config import json_publisher, open_waiting
from baton.zenoh_watch import watch_routers

log = logging.getLogger(__name__)

M = TypeVar("M", bound=BaseModel)


class ExecutorNode:
    """One executor on a Zenoh session (the caller owns and closes the session)."""

    def __init__(
        self,
        session: zenoh.Session,
        settings: ExecutorSettings,
        sim: Simulation,
        *,
        prefix: str = "baton",
        on_frame: FrameHook | None = None,
    ) -> None:
        self._session = session
        self.settings = settings
        self.keys = Keys(prefix)
        self.executor_id: str = settings.executor_id or str(session.zid())
        self.sim = sim
        self._on_frame = on_frame
        self._entities: list[zenoh.Queryable | zenoh.Publisher | zenoh.LivelinessToken] = []
        self._pub_state: zenoh.Publisher | None = None
        self._pub_events: zenoh.Publisher | None = None
        self._client: PlannerClient | None = None
        self._idle_thread: threading.Thread | None = None
        self._closing = threading.Event()
        self._publish_lock = threading.Lock()
        self.executor: Executor | None = None

    # ------------------------------------------------------------ lifecycle
    def start(self) -> None:
        s, keys = self._session, self.keys
        self._pub_events = json_publisher(s, keys.execution_events)
        self._pub_state = json_publisher(s, keys.execution_state, drop=True)
        self._entities += [self._pub_events, self._pub_state]
        self._client = PlannerClient(s, prefix=keys.prefix)
        self.executor = Executor(
            self.sim,
            ExecutorConfig(
                scene=self.sim.scene_name or self.settings.scene,
                executor_id=self.executor_id,
                max_replans=self.settings.max_replans,
                servo=ServoLimits() if self.settings.servo else None,
                state_rate_hz=self.settings.rate_hz,
                speed=self.settings.pace,
            ),
            events=self._publish_event,
            state=self._publish_state,
            replanner=self._replan,
            on_frame=self._on_frame,
        )
        routes: dict[str, Callable[[zenoh.Query], None]] = {
            keys.execution_run: self._on_run,
            keys.execution_stop: self._on_stop,
            keys.execution_reset: self._on_reset,
            keys.execution_state: self._on_state,
        }
        if self.settings.test_hooks:
            routes[keys.execution_inject] = self._on_inject
        for key, handler in routes.items():
            self._entities.append(s.declare_queryable(key, handler, complete=True))
        self._entities.append(s.liveliness().declare_token(keys.alive_executor(self.executor_id)))
        self._idle_thread = threading.Thread(
            target=self._idle_loop, name="baton-executor-idle", daemon=True
        )
        self._idle_thread.start()
        log.info(
            "executor_id=%s scene=%s prefix=%s pace=%s test_hooks=%s",
            self.executor_id,
            self.settings.scene,
            keys.prefix,
            self.settings.pace,
            self.settings.test_hooks,
        )

    def stop(self) -> None:
        self._closing.set()
        if self.executor is not None:
            self.executor.stop()
            self.executor.close()
        if self._idle_thread is not None:
            self._idle_thread.join(2.0)
        for entity in reversed(self._entities):
            try:
                entity.undeclare()
            except zenoh.ZError as exc:
                log.debug("undeclare failed: %s", exc)
        self._entities.clear()
        if self._client is not None:
            self._client.close()

    def __enter__(self) -> ExecutorNode:
        self.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self.stop()

    # ------------------------------------------------------------ publications
    def _publish_event(self, event: ExecutionEvent) -> None:
        if self._pub_events is not None:
            self._pub_events.put(event.model_dump_json(exclude_none=True))

    def _state_message(
        self, snap: Snapshot, plan_id: str | None = None, step_index: int | None = None
    ) -> str:
        return ExecutionState(
            sim_time=snap.sim_time,
            wall_time=time.time(),
            joint_names=list(snap.joint_names),
            joint_positions=list(snap.joint_positions),
            hands=snap.hands,
            objects=snap.objects,
            plan_id=plan_id,
            step_index=step_index,
            executor_id=self.executor_id,
        ).model_dump_json(exclude_none=True)

    def _publish_state(self, snap: Snapshot, plan_id: str | None, step_index: int | None) -> None:
        if self._pub_state is None:
            return
        message = self._state_message(snap, plan_id, step_index)
        with self._publish_lock:
            self._pub_state.put(message)

    def _idle_loop(self) -> None:
        period = 1.0 / self.settings.rate_hz
        while not self._closing.wait(period):
            ex = self.executor
            if ex is None or ex.busy:
                continue
            try:
                self._publish_state(self.sim.snapshot(), None, None)
            except zenoh.ZError as exc:
                log.debug("state publication failed: %s", exc)

    # ------------------------------------------------------------ replanning
    def _replan(self, request: PlanRequest) -> PlanReply:
        assert self._client is not None
        return self._client.plan(request, timeout=self.settings.replan_timeout_s)

    # ------------------------------------------------------------ queryables
    def _decode(self, query: zenoh.Query, model: type[M]) -> M | str:
        """The request, or why it is refused (``baton.schemas.codec``: size, strict JSON)."""
        try:
            return codec.decode(query.payload, model, max_bytes=self.settings.max_payload_bytes)
        except codec.RejectedRequest as exc:
            return exc.message

    def _reply(self, query: zenoh.Query, ack: ExecutorAck) -> None:
        self._send(query, ack.model_dump_json(exclude_none=True))

    def _send(self, query: zenoh.Query, body: str) -> None:
        try:
            query.reply(query.key_expr, body, encoding=codec.JSON_ENCODING)
        except zenoh.ZError as exc:
            log.warning("reply on %s failed: %s", query.key_expr, exc)
        finally:
            query.drop()

    def _refuse(self, query: zenoh.Query, message: str) -> None:
        log.info("refusing a query on %s: %s", query.key_expr, message)
        self._publish_event(
            ExecutionEvent(
                kind="plan_rejected" if str(query.key_expr).endswith("/run") else "error",
                sim_time=self.sim.time,
                wall_time=time.time(),
                message=message,
                reason="invalid",
                executor_id=self.executor_id,
            )
        )
        self._reply(
            query,
            ExecutorAck(ok=False, message=message, reason="invalid", executor_id=self.executor_id),
        )

    def _guard(self, query: zenoh.Query, handle: Callable[[], ExecutorAck]) -> None:
        try:
            ack = handle()
        except Exception:  # a query must never go unanswered, nor kill the node
            log.exception("handling a query on %s failed", query.key_expr)
            ack = ExecutorAck(
                ok=False,
                message=codec.INTERNAL_MESSAGE,
                executor_id=self.executor_id,
            )
        # every command taken, in the operator's log (a refusal says why)
        log.info("%s on %s: %s", "done" if ack.ok else "refused", query.key_expr, ack.message)
        self._reply(query, ack)

    def _on_run(self, query: zenoh.Query) -> None:
        if not is_command(query, self.keys.execution_run):
            return
        request = self._decode(query, ExecuteRequest)
        if isinstance(request, str):
            self._refuse(query, request)
            return
        assert self.executor is not None
        executor = self.executor
        self._guard(query, lambda: executor.submit(request))

    def _on_stop(self, query: zenoh.Query) -> None:
        if not is_command(query, self.keys.execution_stop):
            return
        if query.payload is not None and len(query.payload) > 0:
            request = self._decode(query, StopRequest)
            if isinstance(request, str):
                self._refuse(query, request)
                return
        assert self.executor is not None
        self._guard(query, self.executor.stop)

    def _on_reset(self, query: zenoh.Query) -> None:
        if not is_command(query, self.keys.execution_reset):
            return
        payload = query.payload
        if payload is None or len(payload) == 0:
            request: ResetRequest | str = ResetRequest()
        else:
            request = self._decode(query, ResetRequest)
        if isinstance(request, str):
            self._refuse(query, request)
            return
        assert self.executor is not None
        executor, objects = self.executor, request.objects
        self._guard(query, lambda: executor.reset(objects))

    def _on_state(self, query: zenoh.Query) -> None:
        """The state now, for a planner about to plan from it: the published states are sent
        with congestion control DROP and on their own path, so right after a reset the last
        one a planner received may still be from before it."""
        if not is_command(query, self.keys.execution_state):
            return
        self._send(query, self._state_message(self.sim.snapshot()))

    def _on_inject(self, query: zenoh.Query) -> None:
        if not is_command(query, self.keys.execution_inject):
            return
        request = self._decode(query, FailureInjection)
        if isinstance(request, str):
            self._refuse(query, request)
            return
        assert self.executor is not None
        executor = self.executor
        self._guard(query, lambda: executor.inject(request))


def serve_executor(
    config: zenoh.Config,
    settings: ExecutorSettings,
    sim: Simulation,
    stop: threading.Event,
    *,
    prefix: str = "baton",
    on_frame: FrameHook | None = None,
    on_ready: Callable[[ExecutorNode], None] | None = None,
    router_wait_s: float = 0.0,
) -> None:
    """Run an executor node until ``stop`` is set, then shut it down and close the session
    (``router_wait_s``: :func:`baton.zenoh_config.open_waiting`)."""
    with open_waiting(config, router_wait_s, stop, "executor") as session:
        _routers = watch_routers(session, "executor")  # held: the log's "lost/connected again"
        node = ExecutorNode(session, settings, sim, prefix=prefix, on_frame=on_frame)
        node.start()
        try:
            if on_ready is not None:
                on_ready(node)
            while not stop.wait(0.2):
                pass
        finally:
            node.stop()
