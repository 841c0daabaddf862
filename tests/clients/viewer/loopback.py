"""Zenoh on loopback for tests: explicit tcp/127.0.0.1 endpoints, multicast scouting off."""

from __future__ import annotations

import json
import socket
import time

import zenoh


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def endpoint(port: int) -> str:
    return f"tcp/127.0.0.1:{port}"


def config(*, listen: list[str] | None = None, connect: list[str] | None = None) -> zenoh.Config:
    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps("peer"))
    conf.insert_json5("scouting/multicast/enabled", "false")
    conf.insert_json5("listen/endpoints", json.dumps(listen or []))
    conf.insert_json5("connect/endpoints", json.dumps(connect or []))
    return conf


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
