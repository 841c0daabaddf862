"""A typed Python client of Baton planners: ``PlannerClient(...).plan(request) -> PlanReply``.

Replicas. Several ``baton serve`` may serve one prefix. Each holds a liveliness token
``PREFIX/alive/planner/<id>`` and serves, besides the shared ``PREFIX/plan``, its own copy
``PREFIX/planner/<id>/plan`` (likewise ``info`` and ``graph``). The client follows the tokens
(a liveliness subscriber with history) and sends each request to ONE live replica, chosen
round-robin, on that replica's own key: exactly one planner works on a request and exactly
one reply comes back, while the load spreads over the replicas. (A query on the shared key
with ``QueryTarget.BEST_MATCHING`` always reaches the same replica, and ``QueryTarget.ALL``
would make every replica plan every request.)

Fail-over, all within the caller's overall ``timeout``:

- a replica whose token disappears while it holds our request (killed, crashed, shut down)
  has that query cancelled at once, and the request is sent to another replica;
- a query that ends with no reply (the replica vanished before its token did), and a reply
  ``unavailable`` (overloaded, or shutting down), also move the request to another replica;
  the replica is avoided for a short while;
- with no live replica known, the client tries the shared key (planners without tokens
  still answer there) and waits for a token to appear, with a short backoff.

So when a replica is killed, no request is lost: the one in flight is retried elsewhere. A
request that finds no planner raises :class:`~baton.schemas.errors.Unavailable` when the timeout
runs out (never a hang); one that a planner holds beyond the timeout raises
:class:`~baton.schemas.errors.PlanningTimeout`. The request's ``timeout_s`` is set to what is left
of the timeout when the request does not give its own, so the planner stops working on a
request its client has given up on.
"""

from __future__ import annotations

import itertools
import logging
import math
import numbers
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Literal, TypeVar

import zenoh
from pydantic import BaseModel, ValidationError

from baton.schemas.codec import JSON_ENCODING
from baton.schemas.errors import BatonError, PlanningTimeout, Unavailable, error_class
from baton.schemas.graph import GraphInfo, GraphQuery
from baton.schemas.keys import Keys, Service
from baton.schemas.wire import ErrorInfo, PlanPublication, PlanReply, PlanRequest, ServiceInfo
from baton.zenoh_config import has_connection, open_session

log = logging.getLogger(__name__)

AVOID_S = 2.0
"""How long a replica that failed a request is avoided (unless it is the only one)."""
SEMANTIC_ATTEMPT_S = 1.0
"""Seconds a semantic plan request (not executed) waits for one replica while another is
live, before asking the next: such a plan takes milliseconds, so a replica silent for a
second is wedged or swamped (the first replica may still answer; its reply is dropped)."""
AVOID_SILENT_S = 30.0
"""How long a replica that took a request and never answered is avoided: a wedged process
keeps its liveliness token (Zenoh's own threads still run), so only the client can tell."""
BACKOFF_S = (0.02, 0.05, 0.1, 0.2, 0.5)
MAX_TIMEOUT_S = 1e9
"""A longer ``timeout`` (``math.inf`` included) waits this long, about 31 years: "no limit"."""
PLAN_LEVELS = ("semantic", "cartesian", "all")


def checked_timeout(timeout: float) -> float:
    """``timeout`` in seconds as the client uses it: > 0, at most :data:`MAX_TIMEOUT_S`;
    ValueError for anything else (NaN, 0, negative, not a number).
    Any real number will do (a numpy float too), not a bool."""
    if isinstance(timeout, bool) or not isinstance(timeout, numbers.Real):
        raise ValueError(f"timeout must be a number of seconds, got {timeout!r}")
    if math.isnan(timeout) or timeout <= 0:
        raise ValueError(f"timeout must be > 0 seconds (math.inf: no limit), got {timeout!r}")
    return min(float(timeout), MAX_TIMEOUT_S)


M = TypeVar("M", bound=BaseModel)


def error_from_info(info: ErrorInfo) -> BatonError:
    """The BatonError subclass of a wire error (each error class carries its code)."""
    return error_class(info.code)(info.message)


@dataclass(frozen=True)
class _Outcome:
    kind: Literal["reply", "error", "no_reply", "timeout", "vanished"]
    payload: bytes = b""
    replica: str | None = None


class PlannerClient:
    """Talks to the planner replicas of one prefix over a Zenoh session (thread-safe)."""

    def __init__(
        self, session: zenoh.Session, *, prefix: str = "baton", owns_session: bool = False
    ) -> None:
        self._session = session
        self._owns_session = owns_session
        self.keys = Keys(prefix)
        self._lock = threading.Condition()
        self._live: dict[str, None] = {}  # insertion-ordered set of replica ids
        self._avoid_until: dict[str, float] = {}
        self._inflight: dict[str, set[zenoh.CancellationToken]] = {}
        self._turn = itertools.count()
        self._closed = False
        self._liveliness = session.liveliness().declare_subscriber(
            self.keys.alive_planners, self._on_token, history=True
        )

    @classmethod
    def open(cls, config: zenoh.Config, *, prefix: str = "baton") -> PlannerClient:
        """Open a session of its own (closed with the client); Unavailable if Zenoh cannot
        reach the endpoints (e.g. client mode and no router)."""
        return cls(open_session(config), prefix=prefix, owns_session=True)

    def close(self) -> None:
        with self._lock:
            if self._closed:
                return
            self._closed = True
            self._lock.notify_all()  # a wait_for_planner in another thread ends now
        try:
            self._liveliness.undeclare()
        except zenoh.ZError as exc:
            log.debug("undeclaring the liveliness subscriber failed: %s", exc)
        if self._owns_session:
            self._session.close()

    def _check_open(self) -> None:
        if self._closed:
            raise BatonError("this PlannerClient is closed; open another to send requests")

    def __enter__(self) -> PlannerClient:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # ------------------------------------------------------------ replicas
    def _on_token(self, sample: zenoh.Sample) -> None:
        replica = self.keys.planner_id_of(str(sample.key_expr))
        if replica is None:
            log.debug("ignoring planner token %s: not a replica id", sample.key_expr)
            return
        with self._lock:
            if sample.kind == zenoh.SampleKind.PUT:
                self._live[replica] = None
                self._avoid_until.pop(replica, None)
                self._lock.notify_all()
                tokens: set[zenoh.CancellationToken] = set()
            else:
                self._live.pop(replica, None)
                tokens = self._inflight.pop(replica, set())
        if sample.kind != zenoh.SampleKind.PUT:
            log.info("planner %s left; %d request(s) in flight move on", replica, len(tokens))
            for token in tokens:
                token.cancel()

    def planners(self) -> list[str]:
        """Ids of the live planner replicas (by liveliness token)."""
        with self._lock:
            return list(self._live)

    def wait_for_planner(self, timeout: float = 10.0) -> list[str]:
        """Block until at least one planner holds a token; raises Unavailable after ``timeout``."""
        self._check_open()
        timeout = checked_timeout(timeout)
        end = time.monotonic() + timeout
        with self._lock:
            while not self._live:
                if self._closed:
                    raise BatonError("this PlannerClient was closed while waiting for a planner")
                remaining = end - time.monotonic()
                if remaining <= 0:
                    raise Unavailable(self._nobody(timeout))
                self._lock.wait(remaining)
            return list(self._live)

    def _nobody(self, timeout: float) -> str:
        live = self.planners()
        seen = (
            f"planner token(s) {', '.join(live)} are up but none answered"
            if live
            else f"no token under {self.keys.alive_planners}"
        )
        if not has_connection(self._session):
            seen += "; this process has no Zenoh connection at all (no router, no peer)"
        return (
            f"no planner answered on prefix {self.keys.prefix!r} within {timeout:g} s "
            f"({seen}); is `baton serve --prefix {self.keys.prefix}` running, and reachable "
            "through --connect?"
        )

    def _candidates(self, tried: set[str]) -> list[str]:
        """Live replicas not yet tried for this request, round-robin, avoided ones last."""
        with self._lock:
            live = [r for r in self._live if r not in tried] if tried else list(self._live)
            avoid = None
            if self._avoid_until:
                now = time.monotonic()
                for r in [r for r, t in self._avoid_until.items() if t <= now]:
                    del self._avoid_until[r]
                avoid = dict(self._avoid_until)
        if len(live) <= 1:
            return live
        k = next(self._turn) % len(live)
        rotated = live[k:] + live[:k]
        if not avoid:
            return rotated
        return sorted(rotated, key=lambda r: r in avoid)

    def _avoid(self, replica: str, seconds: float = AVOID_S) -> None:
        with self._lock:
            self._avoid_until[replica] = time.monotonic() + seconds

    # ------------------------------------------------------------ one query
    def _query(
        self, key: str, payload: bytes | None, timeout: float, replica: str | None
    ) -> _Outcome:
        token = zenoh.CancellationToken()
        if replica is not None:
            with self._lock:
                if replica not in self._live:
                    return _Outcome("vanished", replica=replica)
                self._inflight.setdefault(replica, set()).add(token)
        try:
            replies = self._session.get(
                key,
                payload=payload,
                encoding=JSON_ENCODING,
                timeout=timeout,
                consolidation=zenoh.ConsolidationMode.NONE,
                cancellation_token=token,
            )
            for reply in replies:
                if reply.ok is not None:
                    return _Outcome("reply", reply.ok.payload.to_bytes(), replica)
                if reply.err is None:  # neither ok nor err: nothing to read
                    continue
                data = reply.err.payload.to_bytes()
                if data.startswith(b"{"):
                    return _Outcome("error", data, replica)
                if b"timeout" in data.lower():
                    return _Outcome("timeout", data, replica)
                log.warning("transport error from %s: %r", key, data[:200])
                return _Outcome("no_reply", data, replica)
        finally:
            if replica is not None:
                with self._lock:
                    self._inflight.get(replica, set()).discard(token)
        if token.is_cancelled:
            return _Outcome("vanished", replica=replica)
        return _Outcome("no_reply", replica=replica)

    def _request(
        self,
        service: Service,
        make_payload: Callable[[float], bytes | None],
        timeout: float,
        *,
        retry_reply: Callable[[bytes], bool] = lambda _data: False,
        attempt_s: float | None = None,
    ) -> _Outcome:
        """Send to one replica after another until a usable answer or the timeout;
        ``attempt_s``: wait at most that long for one replica while another is live."""
        self._check_open()
        timeout = checked_timeout(timeout)
        end = time.monotonic() + timeout
        tried: set[str] = set()
        backoff = iter(BACKOFF_S)
        refused: _Outcome | None = None  # the last reply asking to retry ('unavailable')
        while True:
            remaining = end - time.monotonic()
            if remaining <= 0:
                break
            candidates = self._candidates(tried)
            if candidates:
                replica: str | None = candidates[0]
                key = self.keys.replica(candidates[0], service)
            else:
                replica, key = None, self.keys.shared(service)
            wait = remaining
            if attempt_s is not None and len(candidates) > 1:
                wait = min(remaining, attempt_s)
            outcome = self._query(key, make_payload(remaining), wait, replica)
            if outcome.kind in ("reply", "error") and not (
                outcome.kind == "reply" and retry_reply(outcome.payload)
            ):
                return outcome
            if outcome.kind == "reply":
                refused = outcome
            if outcome.kind == "timeout":
                if replica is not None:  # the next requests go to the others first
                    self._avoid(replica, AVOID_SILENT_S)
                if replica is not None and wait < remaining:
                    tried.add(replica)
                    log.info(
                        "planner %s: silent for %.1f s on %s, trying another", replica, wait, key
                    )
                    continue
                raise PlanningTimeout(
                    f"planner {replica or '(shared key)'} gave no reply on {key} within "
                    f"{timeout:g} s"
                )
            if replica is not None:
                tried.add(replica)
                if outcome.kind != "vanished":
                    self._avoid(replica)
                log.info("planner %s: %s on %s, trying another", replica, outcome.kind, key)
                if self._candidates(tried):
                    continue
                tried.clear()  # every replica tried once: start over after a pause
            pause = min(next(backoff, BACKOFF_S[-1]), max(0.0, end - time.monotonic()))
            with self._lock:
                self._lock.wait(pause)  # woken early when a token appears
        if refused is not None:
            return refused  # the last 'unavailable' reply, the planner's own reason
        raise Unavailable(self._nobody(timeout))

    # ------------------------------------------------------------ services
    def plan(self, request: PlanRequest, *, timeout: float = 10.0) -> PlanReply:
        """Plan on one replica; a PlanReply for every answer (``ok`` or not).

        Raises Unavailable if no planner answered within ``timeout``, PlanningTimeout if one
        took the request but did not reply in time; ValueError for a ``timeout`` that is not
        > 0 (``math.inf`` waits as long as it takes), BatonError once the client is closed.
        """
        body = request.model_dump_json(exclude_none=True).encode()

        def payload(remaining: float) -> bytes:
            if request.timeout_s is not None:
                return body
            # A little less than what is left, so that the planner's 'timeout' reply arrives
            # before our own query times out. Spliced into the JSON object: no second dump.
            budget = max(remaining - min(0.1, 0.1 * remaining), 1e-3)
            return b'{"timeout_s":%.6f,%s' % (budget, body[1:])

        quick = request.level == "semantic" and not request.execute
        outcome = self._request(
            "plan",
            payload,
            timeout,
            retry_reply=_is_unavailable,
            attempt_s=SEMANTIC_ATTEMPT_S if quick else None,
        )
        try:
            if outcome.kind == "error":  # not our service's way, but never leave it unexplained
                info = ErrorInfo.model_validate_json(outcome.payload)
                return PlanReply(ok=False, request_id=request.request_id, error=info)
            return PlanReply.model_validate_json(outcome.payload)
        except ValidationError as exc:
            raise BatonError(
                f"planner {outcome.replica or '(shared key)'} sent a reply that is not a "
                f"PlanReply: {exc.errors()[0]['msg'] if exc.errors() else exc}"
            ) from exc

    def info(self, *, timeout: float = 5.0) -> ServiceInfo:
        """What one planner serves. Raises Unavailable if no planner answered within
        ``timeout``, PlanningTimeout if one took the query but did not answer in time (as
        :meth:`plan`)."""
        return self._typed("info", None, timeout, ServiceInfo)

    def graph(self, object_id: str, *, timeout: float = 30.0) -> GraphInfo:
        """The semantic graph of an object (raises UnknownObject for an unknown id;
        Unavailable and PlanningTimeout as :meth:`info`)."""
        body = GraphQuery(object=object_id).model_dump_json().encode()
        return self._typed("graph", body, timeout, GraphInfo)

    def _typed(self, service: Service, body: bytes | None, timeout: float, model: type[M]) -> M:
        outcome = self._request(service, lambda _remaining: body, timeout)
        try:
            if outcome.kind == "error":
                raise error_from_info(ErrorInfo.model_validate_json(outcome.payload))
            return model.model_validate_json(outcome.payload)
        except ValidationError as exc:
            raise BatonError(
                f"planner {outcome.replica or '(shared key)'} sent an invalid "
                f"{model.__name__} on {self.keys.shared(service)}: {exc}"
            ) from exc

    def infos(self, *, timeout: float = 2.0) -> list[ServiceInfo]:
        """Every replica's ServiceInfo (waits up to ``timeout`` for all to answer)."""
        self._check_open()
        timeout = checked_timeout(timeout)
        found: list[ServiceInfo] = []
        replies = self._session.get(
            f"{self.keys.prefix}/planner/*/info",
            target=zenoh.QueryTarget.ALL,
            consolidation=zenoh.ConsolidationMode.NONE,
            timeout=timeout,
        )
        for reply in replies:
            if reply.ok is not None:
                try:
                    found.append(ServiceInfo.model_validate_json(reply.ok.payload.to_bytes()))
                except ValidationError as exc:
                    log.warning("ignoring an invalid ServiceInfo: %s", exc)
        return sorted(found, key=lambda i: i.planner_id or "")

    # ------------------------------------------------------------ publications
    def subscribe_plans(
        self,
        callback: Callable[[PlanPublication], None],
        *,
        level: Literal["semantic", "cartesian", "all"] = "semantic",
    ) -> zenoh.Subscriber:
        """Call ``callback`` with every plan published on ``PREFIX/plans/<level>``.

        ``all`` subscribes to both keys (a cartesian plan then arrives twice: without and with
        its cartesian part). Undeclare the returned subscriber to stop.
        """
        self._check_open()
        if level not in PLAN_LEVELS:
            raise ValueError(f"level must be one of {', '.join(PLAN_LEVELS)}; got {level!r}")
        key = {
            "semantic": self.keys.plans_semantic,
            "cartesian": self.keys.plans_cartesian,
            "all": f"{self.keys.prefix}/plans/*",
        }[level]

        def on_sample(sample: zenoh.Sample) -> None:
            try:
                publication = PlanPublication.model_validate_json(sample.payload.to_bytes())
            except ValidationError as exc:
                log.warning("ignoring an invalid plan publication on %s: %s", sample.key_expr, exc)
                return
            callback(publication)

        return self._session.declare_subscriber(key, on_sample)

    def plans(
        self, *, level: Literal["semantic", "cartesian", "all"] = "semantic", timeout: float = 1.0
    ) -> Iterator[PlanPublication]:
        """Iterate over published plans until none arrives for ``timeout`` seconds."""
        import queue

        timeout = checked_timeout(timeout)

        inbox: queue.SimpleQueue[PlanPublication] = queue.SimpleQueue()
        subscriber = self.subscribe_plans(inbox.put, level=level)
        try:
            while True:
                try:
                    yield inbox.get(timeout=timeout)
                except queue.Empty:
                    return
        finally:
            subscriber.undeclare()


def _is_unavailable(payload: bytes) -> bool:
    """A PlanReply whose error says the replica could not take the request (not one that
    planned and found no executor to run it: another replica would find none either)."""
    if b'"unavailable"' not in payload:  # cheap filter: almost every reply stops here
        return False
    try:
        reply = PlanReply.model_validate_json(payload)
    except ValidationError:
        return False
    return reply.error is not None and reply.error.code == "unavailable" and reply.plan is None


def plan_remote(
    config: zenoh.Config, request: PlanRequest, *, prefix: str, timeout: float
) -> PlanReply:
    """One request to a running service (the remote branch of ``baton plan``)."""
    with PlannerClient.open(config, prefix=prefix) as client:
        return client.plan(request, timeout=timeout)
