"""Waiting on Zenoh in the viewer tests (sessions and ports: ``tests/zenoh_util``)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import zenoh

from baton.service.node import NodeSettings, PlannerNode
from baton.zenoh_config import loopback_config as config
from tests.zenoh_util import endpoint, free_port

__all__ = ["config", "endpoint", "free_port", "planner_node", "wait_for_token", "wait_until"]


@contextmanager
def planner_node(
    session: zenoh.Session, db: Path, prefix: str, planner_id: str = "p1"
) -> Iterator[PlannerNode]:
    """The real planner node (``baton serve``'s) on ``session``: its graph and info
    queryables and its liveliness token ``PREFIX/alive/planner/PLANNER_ID``."""
    settings = NodeSettings.model_validate(
        {"db": db, "prefix": prefix, "planner_id": planner_id, "reload": False}
    )
    node = PlannerNode(session, settings)
    node.start()
    try:
        yield node
    finally:
        node.stop()


def wait_for_token(session: zenoh.Session, key_expr: str, timeout_s: float = 10.0) -> str:
    """Wait until a liveliness token matching ``key_expr`` is visible; returns its key."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for reply in session.liveliness().get(key_expr, timeout=1.0):
            if reply.ok is not None:
                return str(reply.ok.key_expr)
        time.sleep(0.05)
    raise TimeoutError(f"no liveliness token on {key_expr} within {timeout_s} s")


def wait_until(predicate, timeout_s: float = 10.0, what: str = "condition") -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.02)
    raise TimeoutError(f"{what} not reached within {timeout_s} s")
