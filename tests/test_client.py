"""PlannerClient against real planner nodes on loopback: no planner, replicas, fail-over."""

from __future__ import annotations

import collections
import math
import threading
import time

import numpy as np
import pytest
import zenoh

from baton.client import PlannerClient
from baton.schemas.common import State
from baton.schemas.errors import BatonError, PlanningTimeout, Unavailable
from baton.schemas.wire import Endpoint, PlanRequest
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import endpoint, free_port, node_on_port

FIG4 = DATABASES / "paper_fig4.yaml"
REQUEST = PlanRequest(
    object="cylinder",
    start=Endpoint(state=State(end_effector="e1", grasp="g3", workspace="w3")),
    target=Endpoint(state=State(end_effector="e1", grasp="g1", workspace="w1")),
)


def test_no_planner_is_a_clear_unavailable_error_within_the_timeout():
    port = free_port()
    # a live Zenoh peer without any planner
    with zenoh.open(loopback_config(listen=[endpoint(port)])):
        with PlannerClient.open(loopback_config(connect=[endpoint(port)])) as client:
            for call in (
                lambda: client.plan(REQUEST, timeout=0.8),
                lambda: client.info(timeout=0.8),
                lambda: client.wait_for_planner(0.8),
            ):
                started = time.monotonic()
                with pytest.raises(Unavailable, match="no planner answered on prefix 'baton'"):
                    call()
                assert 0.7 < time.monotonic() - started < 2.0


def test_a_planner_appearing_during_the_wait_answers_the_request():
    port = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(port)], mode="router")):
        client = PlannerClient.open(loopback_config(connect=[endpoint(port)]))
        with client:
            result: list = []
            waiter = threading.Thread(
                target=lambda: result.append(client.plan(REQUEST, timeout=10))
            )
            waiter.start()
            time.sleep(0.5)
            with node_on_port(FIG4, connect=[endpoint(port)]) as (node, _):
                waiter.join(10)
            assert result and result[0].ok and result[0].planner_id == node.planner_id


def test_replicas_share_the_load_and_a_stopped_one_is_skipped(make_client):
    router = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(router)], mode="router")):
        with (
            node_on_port(FIG4, connect=[endpoint(router)], planner_id="alpha") as (a, _),
            node_on_port(FIG4, connect=[endpoint(router)], planner_id="beta") as (b, _),
        ):
            client = make_client(endpoint(router))
            end = time.monotonic() + 5
            while len(client.planners()) < 2 and time.monotonic() < end:
                time.sleep(0.02)
            assert sorted(client.planners()) == ["alpha", "beta"]
            served = collections.Counter(
                client.plan(REQUEST, timeout=5).planner_id for _ in range(40)
            )
            assert served["alpha"] >= 10 and served["beta"] >= 10, served
            assert sorted(i.planner_id for i in client.infos(timeout=1)) == ["alpha", "beta"]
            a.stop()
            replies = [client.plan(REQUEST, timeout=5) for _ in range(20)]
            assert all(r.ok for r in replies)
            assert {r.planner_id for r in replies} == {"beta"}
            assert client.planners() == ["beta"]


def test_two_prefixes_are_independent(make_client):
    router = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(router)], mode="router")):
        with (
            node_on_port(FIG4, connect=[endpoint(router)], prefix="cell1/baton", planner_id="one"),
            node_on_port(FIG4, connect=[endpoint(router)], prefix="cell2/baton", planner_id="two"),
        ):
            c1 = make_client(endpoint(router), prefix="cell1/baton")
            c2 = make_client(endpoint(router), prefix="cell2/baton")
            assert c1.wait_for_planner(5) == ["one"] and c2.wait_for_planner(5) == ["two"]
            assert {c1.plan(REQUEST).planner_id for _ in range(5)} == {"one"}
            assert {c2.plan(REQUEST).planner_id for _ in range(5)} == {"two"}
            c3 = make_client(endpoint(router), prefix="cell3/baton")
            with pytest.raises(Unavailable):
                c3.plan(REQUEST, timeout=0.5)


def test_plans_iterates_over_published_plans(make_client):
    with node_on_port(FIG4) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        watcher = make_client(connect)
        seen: list = []
        reader = threading.Thread(target=lambda: seen.extend(watcher.plans(timeout=1.5)))
        reader.start()
        time.sleep(0.5)  # the subscription reaches the planner
        ids = [f"p{i}" for i in range(5)]
        for rid in ids:
            assert client.plan(REQUEST.model_copy(update={"request_id": rid})).ok
        reader.join(10)
    assert [p.request_id for p in seen] == ids
    assert all(p.planner_id == node.planner_id and p.plan.cost == 8.0 for p in seen)


def test_timeouts_are_checked_and_no_limit_is_math_inf(make_client):
    """A timeout that is not > 0 is a ValueError naming it (before anything is sent);
    ``math.inf`` (or anything past MAX_TIMEOUT_S) waits as long as it takes. It was Zenoh's
    raw 'negative timeout' for inf and 1e300, and 'no planner answered within -1 s' for -1."""
    router = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(router)], mode="router")):
        with node_on_port(FIG4, connect=[endpoint(router)]):
            client = make_client(endpoint(router))
            client.wait_for_planner(5)
            for bad in (0, -1, math.nan, "5", True):
                for call in (
                    lambda t: client.plan(REQUEST, timeout=t),
                    lambda t: client.info(timeout=t),
                    lambda t: client.infos(timeout=t),
                    client.wait_for_planner,
                    lambda t: next(client.plans(timeout=t)),
                ):
                    with pytest.raises(ValueError, match=r"^timeout must be "):
                        call(bad)
            for endless in (math.inf, 1e300, 1e19, np.float32(5.0), np.int64(5)):
                assert client.plan(REQUEST, timeout=endless).ok
                assert client.info(timeout=endless).planner_id is not None
            with pytest.raises(ValueError, match="level must be one of semantic, cartesian, all"):
                client.subscribe_plans(lambda _p: None, level="bogus")  # type: ignore[arg-type]
            client.close()
            with pytest.raises(BatonError, match="this PlannerClient is closed"):
                client.plan(REQUEST, timeout=1)


def test_close_ends_a_wait_for_planner_in_another_thread():
    """``wait_for_planner(math.inf)`` is legal; ``close()`` from another thread ends it."""
    port = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(port)])):
        client = PlannerClient.open(loopback_config(connect=[endpoint(port)]))
        raised: list[BaseException] = []

        def wait() -> None:
            try:
                client.wait_for_planner(math.inf)
            except BaseException as exc:
                raised.append(exc)

        waiter = threading.Thread(target=wait)
        waiter.start()
        time.sleep(0.3)
        client.close()
        waiter.join(5.0)
        assert not waiter.is_alive(), "close() did not end the wait"
        assert raised and isinstance(raised[0], BatonError), raised
        assert "closed while waiting" in str(raised[0])


def test_a_replica_that_took_a_request_and_never_answered_is_avoided(make_client):
    """A wedged replica keeps its liveliness token until its lease runs out (here: a real
    `baton serve` stopped with SIGSTOP), and one whose Python is stuck keeps it for ever. A
    semantic request it took waits a second for it, then goes to the other replica; the
    next requests go there first, instead of every other one waiting out its timeout."""
    import signal

    from tests.zenoh_util import running, serve_argv

    router = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(router)], mode="router")):
        wedged_argv = serve_argv(FIG4, connect=router, mode="client", planner_id="wedged")
        with (
            node_on_port(FIG4, connect=[endpoint(router)], planner_id="healthy"),
            running([*wedged_argv, "--no-reload"], ready=r"serving database") as wedged,
        ):
            client = make_client(endpoint(router))
            end = time.monotonic() + 10
            while len(client.planners()) < 2 and time.monotonic() < end:
                time.sleep(0.02)
            assert sorted(client.planners()) == ["healthy", "wedged"]
            assert {client.plan(REQUEST, timeout=5).planner_id for _ in range(6)} == {
                "healthy",
                "wedged",
            }
            wedged.popen.send_signal(signal.SIGSTOP)
            try:
                started = time.monotonic()
                outcomes = []
                for _ in range(8):  # well within the wedged one's 10 s lease
                    try:
                        outcomes.append(client.plan(REQUEST, timeout=5.0).planner_id)
                    except PlanningTimeout:
                        outcomes.append("timeout")
                assert "wedged" in client.planners()  # its token is still up
                assert outcomes == ["healthy"] * 8, outcomes
                assert time.monotonic() - started < 4.0  # one second lost at most
            finally:
                wedged.popen.send_signal(signal.SIGCONT)


def test_the_last_planner_s_refusal_is_the_answer_when_it_then_goes_away(make_client):
    """The only planner answers 'unavailable' (shutting down) and then leaves: the client,
    which retries for its whole timeout, ends with the planner's own reason, not with 'no
    planner answered'."""
    with node_on_port(FIG4, planner_id="leaving") as (node, ep):
        client = make_client(ep)
        client.wait_for_planner(5)
        node._turn_away = True  # as past its shutdown grace: every plan 'unavailable'
        replies: list = []
        waiter = threading.Thread(target=lambda: replies.append(client.plan(REQUEST, timeout=2)))
        waiter.start()
        time.sleep(0.4)
        node.stop()
        waiter.join(5)
    assert replies, "plan() raised instead of returning the planner's reply"
    reply = replies[0]
    assert not reply.ok and reply.error.code == "unavailable"
    assert "leaving is shutting down" in reply.error.message


def test_a_planner_token_whose_id_is_not_an_id_is_never_asked():
    """A token whose last chunk is not a Baton id (peer mode has no access control; with
    ``$*`` in it, ``PREFIX/planner/<id>/plan`` would be a wildcard key) is ignored: the
    client keeps to the real replica (security trial)."""
    from baton.schemas.keys import Keys

    assert Keys("baton").planner_id_of("baton/alive/planner/$*") is None
    assert Keys("baton").planner_id_of("baton/alive/planner/p-1.a_b") == "p-1.a_b"
    with node_on_port(FIG4, planner_id="real") as (_node, ep):
        with zenoh.open(loopback_config(connect=[ep])) as forger:
            forged = forger.liveliness().declare_token("baton/alive/planner/évil id")
            client = PlannerClient.open(loopback_config(connect=[ep]))
            with client:
                client.wait_for_planner(5)
                time.sleep(0.3)
                assert client.planners() == ["real"]
                assert {client.plan(REQUEST, timeout=5).planner_id for _ in range(4)} == {"real"}
            forged.undeclare()
