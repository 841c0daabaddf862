"""Helpers of the Zenoh tests: free ports, the real zenohd, `baton` subprocesses.

Every session in the tests uses explicit tcp/127.0.0.1 endpoints and no multicast.
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest
import zenoh

from baton.ports import free_loopback_port

if TYPE_CHECKING:
    from baton.client import PlannerClient
    from baton.service.node import PlannerNode
    from baton.service.node.reload import PlannerFactory

ROOT = Path(__file__).resolve().parents[1]
ZENOHD_VERSION = "1.10.2"


def free_port() -> int:
    """A loopback port free now, outside the ephemeral range (``baton.ports``)."""
    return free_loopback_port()


def endpoint(port: int) -> str:
    return f"tcp/127.0.0.1:{port}"


def wait_for_port(port: int, timeout: float = 10.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.02)
    raise TimeoutError(f"nothing listens on 127.0.0.1:{port} after {timeout} s")


def zenohd_binary() -> Path | None:
    """The cached zenohd of scripts/build-zenohd.sh (``ZENOHD`` overrides), or None."""
    if os.environ.get("ZENOHD"):
        return Path(os.environ["ZENOHD"])
    cache = Path(os.environ.get("BATON_CACHE", Path.home() / ".cache" / "baton"))
    path = cache / f"zenohd-{ZENOHD_VERSION}" / "bin" / "zenohd"
    return path if path.is_file() and os.access(path, os.X_OK) else None


def require_zenohd() -> Path:
    path = zenohd_binary()
    if path is None:
        pytest.skip(f"zenohd {ZENOHD_VERSION} is not built; run scripts/build-zenohd.sh (CI does)")
    return path


class Proc:
    """A subprocess whose stdout is read line by line in the background."""

    def __init__(self, argv: list[str], *, env: dict[str, str] | None = None, cwd: Path = ROOT):
        self.argv = argv
        self.lines: list[str] = []
        self._cond = threading.Condition()
        self.popen = subprocess.Popen(
            argv,
            cwd=cwd,
            env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})},
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.popen.stdout is not None
        for line in self.popen.stdout:
            with self._cond:
                self.lines.append(line.rstrip("\n"))
                self._cond.notify_all()

    def wait_for(self, pattern: str, timeout: float = 30.0) -> re.Match[str]:
        """The first output line matching ``pattern``; fails with the output on timeout."""
        rx = re.compile(pattern)
        end = time.monotonic() + timeout
        seen = 0
        with self._cond:
            while True:
                for line in self.lines[seen:]:
                    m = rx.search(line)
                    if m:
                        return m
                seen = len(self.lines)
                remaining = end - time.monotonic()
                if remaining <= 0 or (self.popen.poll() is not None and seen == len(self.lines)):
                    break
                self._cond.wait(min(remaining, 0.1))
        raise AssertionError(
            f"{' '.join(self.argv)}: no line matching {pattern!r} within {timeout} s "
            f"(exit code {self.popen.poll()}); output:\n" + self.output
        )

    @property
    def output(self) -> str:
        with self._cond:
            return "\n".join(self.lines)

    def stop(self, sig: int = signal.SIGTERM, timeout: float = 15.0) -> int:
        """Send ``sig`` and wait; kills after ``timeout`` and fails the test then."""
        if self.popen.poll() is None:
            self.popen.send_signal(sig)
            try:
                self.popen.wait(timeout)
            except subprocess.TimeoutExpired:
                self.popen.kill()
                self.popen.wait(5)
                raise AssertionError(
                    f"{' '.join(self.argv)} did not exit {timeout} s after signal {sig}; "
                    "output:\n" + self.output
                ) from None
        self._reader.join(5)
        return int(self.popen.returncode)

    def kill(self) -> None:
        if self.popen.poll() is None:
            self.popen.kill()
            self.popen.wait(10)
        self._reader.join(5)


def baton_argv(*args: str) -> list[str]:
    return [sys.executable, "-m", "baton.cli", *args]


def run_baton(*args: str, timeout: float = 600.0) -> subprocess.CompletedProcess[str]:
    """``baton ARGS`` run from the repository root, as a user runs it; whatever it exits."""
    return subprocess.run(
        baton_argv(*args), cwd=ROOT, capture_output=True, text=True, timeout=timeout, check=False
    )


def baton_json(*args: str, timeout: float = 900.0) -> Any:
    """``baton ARGS`` run from the repository root, which must exit 0; its JSON output."""
    done = subprocess.run(
        baton_argv(*args), cwd=ROOT, capture_output=True, text=True, timeout=timeout, check=False
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return json.loads(done.stdout)


@contextmanager
def running(
    argv: list[str], *, ready: str | None = None, timeout: float = 30.0, **kw: object
) -> Iterator[Proc]:
    """Run a process for the duration of the block; always terminated (killed if stuck)."""
    proc = Proc(argv, **kw)  # type: ignore[arg-type]
    try:
        if ready is not None:
            proc.wait_for(ready, timeout)
        yield proc
    finally:
        try:
            proc.stop(signal.SIGTERM, timeout=10)
        except AssertionError:
            proc.kill()


def serve_argv(
    db: Path | str, *, port: int | None = None, connect: int | None = None, **flags: object
) -> list[str]:
    """``baton serve`` with loopback endpoints."""
    args = ["serve", "--db", str(db)]
    if port is not None:
        args += ["--listen", endpoint(port)]
    if connect is not None:
        args += ["--connect", endpoint(connect)]
    for name, value in flags.items():
        args += [f"--{name.replace('_', '-')}", str(value)]
    return baton_argv(*args)


SERVE_READY = r"planner (\S+) serving database"


@contextmanager
def zenohd(port: int, *, config: Path | None = None, runtime: str | None = None) -> Iterator[Proc]:
    """The real router on 127.0.0.1:``port`` (no multicast), with the threads it has in
    ``compose.yaml`` (``ROUTER_RUNTIME``) unless ``runtime`` says otherwise."""
    from baton.zenoh_config import ROUTER_RUNTIME, RUNTIME_ENV

    binary = require_zenohd()
    argv = [str(binary)]
    if config is not None:
        argv += ["--config", str(config)]
    else:
        argv += ["--listen", endpoint(port), "--no-multicast-scouting"]
    proc = Proc(argv, env={"RUST_LOG": "warn", RUNTIME_ENV: runtime or ROUTER_RUNTIME})
    try:
        wait_for_port(port)
        yield proc
    finally:
        try:
            proc.stop(signal.SIGTERM, timeout=10)
        except AssertionError:
            proc.kill()


# ---------------------------------------------------------------- in-process nodes and clients
@contextmanager
def node_on_port(
    db: Path,
    *,
    port: int | None = None,
    connect: list[str] | None = None,
    mode: str | None = None,
    planner_factory: PlannerFactory | None = None,
    **settings: Any,
) -> Iterator[tuple[PlannerNode, str]]:
    """A started PlannerNode on its own session, listening on a free loopback port, or only
    connecting to ``connect`` (as a Zenoh client: peers without listeners are not routed to
    each other by a router); stopped and closed after. Yields (node, its endpoint)."""
    if port is None and connect is None:
        port = free_port()
    listen = [endpoint(port)] if port is not None else []
    settings.setdefault("reload", False)
    from baton.service.node import NodeSettings, PlannerNode
    from baton.zenoh_config import loopback_config

    node_settings = NodeSettings.model_validate({"db": db, **settings})
    mode = mode or ("peer" if listen else "client")
    with zenoh.open(loopback_config(listen=listen, connect=connect, mode=mode)) as session:
        node = PlannerNode(session, node_settings, planner_factory=planner_factory)
        node.start()
        try:
            yield node, listen[0] if listen else ""
        finally:
            node.stop()


@pytest.fixture
def make_client() -> Iterator[Callable[..., PlannerClient]]:
    from baton.client import PlannerClient
    from baton.zenoh_config import loopback_config

    clients: list[PlannerClient] = []

    def make(connect: str, prefix: str = "baton", mode: str = "client") -> PlannerClient:
        client = PlannerClient.open(loopback_config(connect=[connect], mode=mode), prefix=prefix)
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.close()
