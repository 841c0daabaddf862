"""Where the recording goes: a spawned viewer, an .rrd file, a served web viewer, or an
existing viewer.

A served viewer is Rerun's own server (``rerun --serve-web``, a child process) on the bind
address given, 127.0.0.1 by default: the Python SDK's ``serve_grpc`` listens on every
interface with no way to choose, and whoever reaches its ports reads the cell's recording
and logs into it, around the router's TLS and access control (operator trial). On Linux the
server is told to stop when the viewer dies, however it dies (a SIGKILLed viewer left it
holding the ports)."""

from __future__ import annotations

import ctypes
import logging
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import rerun as rr

from baton.schemas.errors import BatonError
from baton.viewer.blueprint import default_blueprint

log = logging.getLogger(__name__)

APPLICATION_ID = "baton"

OutputKind = Literal["spawn", "save", "serve", "connect"]


@dataclass(frozen=True)
class Output:
    kind: OutputKind
    path: Path | None = None
    """``save``: the .rrd file."""
    url: str | None = None
    """``connect``: the viewer's gRPC URL, e.g. rerun+http://127.0.0.1:9876/proxy."""
    web_port: int | None = None
    grpc_port: int | None = None
    memory_limit: str = "1GiB"
    """``serve``: how much of the recording the server keeps for viewers (oldest dropped)."""
    bind: str = "127.0.0.1"
    """``serve``: the address the ports listen on (``0.0.0.0``: every interface)."""


SERVER_START_S = 20.0
"""How long a served viewer's Rerun server may take to listen."""


@dataclass(frozen=True)
class OpenedRecording:
    rec: rr.RecordingStream
    description: str
    """What a user needs to know to look at it (a path or URLs)."""
    server: subprocess.Popen[bytes] | None = None
    """``serve``: Rerun's server process, stopped by :func:`close_recording`."""


def open_recording(output: Output, *, recording_id: str | None = None) -> OpenedRecording:
    """A recording stream sending to ``output``, with the default blueprint."""
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id)
    blueprint = default_blueprint()
    if output.kind == "save":
        assert output.path is not None
        rec.save(output.path, default_blueprint=blueprint)
        return OpenedRecording(
            rec, f"recording to {output.path} (open it with: rerun {output.path})"
        )
    if output.kind == "spawn":
        _spawnable()
        rec.spawn(default_blueprint=blueprint)
        return OpenedRecording(rec, "logging to a spawned Rerun viewer")
    if output.kind == "connect":
        rec.connect_grpc(output.url, default_blueprint=blueprint)
        return OpenedRecording(rec, f"logging to the Rerun viewer at {output.url}")
    grpc_port, web_port = output.grpc_port or 9876, output.web_port or 9090
    host = _reachable(output.bind)
    server = _start_server(output.bind, grpc_port, web_port, output.memory_limit)
    grpc_url = f"rerun+http://{host}:{grpc_port}/proxy"
    rec.connect_grpc(grpc_url, default_blueprint=blueprint)
    web = f"http://{host}:{web_port}/?url={urllib.parse.quote(grpc_url, safe='')}"
    return OpenedRecording(
        rec,
        f"serving: web viewer {web} ; native viewer: rerun --connect {grpc_url}"
        + (f" (listening on {output.bind})" if output.bind != "127.0.0.1" else ""),
        server,
    )


def _spawnable() -> None:
    """Rerun's ``spawn`` runs the ``rerun`` found on ``PATH``: with none there (a virtual
    environment not activated: outside trial), the one the SDK ships, as ``--serve`` runs."""
    import shutil

    if shutil.which("rerun") is None:
        folder = str(Path(_rerun_binary()).parent)
        os.environ["PATH"] = folder + os.pathsep + os.environ.get("PATH", "")


def _reachable(bind: str) -> str:
    """The address this machine reaches a server bound to ``bind`` at."""
    return "127.0.0.1" if bind == "0.0.0.0" else bind


def _rerun_binary() -> str:
    """The ``rerun`` executable the SDK ships (``RERUN_CLI_PATH`` overrides it, as for
    ``python -m rerun``, which would run it as its own child: stopping the wrapper would leave
    the server running)."""
    import rerun_cli

    return os.environ.get("RERUN_CLI_PATH") or str(Path(rerun_cli.__file__).parent / "rerun")


def _check_free(bind: str, port: int) -> None:
    with socket.socket() as probe:
        try:
            probe.bind((bind, port))
        except OSError as exc:
            raise BatonError(
                f"Rerun's server did not start on {bind} port {port}: {exc.strerror}"
            ) from None


def _start_server(
    bind: str, grpc_port: int, web_port: int, memory_limit: str
) -> subprocess.Popen[bytes]:
    """Rerun's gRPC and web viewer server on ``bind``, once it listens; a BatonError when it
    does not (a port taken, an address not of this machine), with its last words."""
    argv = [
        _rerun_binary(), "--serve-web", "--bind", bind, "--port", str(grpc_port),
        "--web-viewer-port", str(web_port), "--server-memory-limit", memory_limit,
    ]  # fmt: skip
    for port in (grpc_port, web_port):  # a port taken would look like the server listening
        _check_free(bind, port)
    with tempfile.TemporaryFile() as said:  # its log, read if it stops (a pipe could fill)
        env = {**os.environ, "RUST_LOG": os.environ.get("RUST_LOG", "warn")}
        server = subprocess.Popen(
            argv,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=said,
            env=env,
            preexec_fn=_stop_with_parent(),  # prctl alone: safe after fork with threads
        )
        probe = _reachable(bind)
        end = time.monotonic() + SERVER_START_S
        while time.monotonic() < end:
            if server.poll() is not None:
                said.seek(0)
                lines = [x for x in said.read().decode(errors="replace").splitlines() if x.strip()]
                raise BatonError(
                    f"Rerun's server did not start on {bind} ports {grpc_port} and {web_port} "
                    f"(exit {server.returncode}): {(lines or ['(nothing)'])[-1][-300:]}"
                )
            try:
                with socket.create_connection((probe, grpc_port), 0.2):
                    return server
            except OSError:
                time.sleep(0.05)
    server.kill()
    server.wait()
    raise BatonError(f"Rerun's server did not listen on port {grpc_port} in {SERVER_START_S:g} s")


PR_SET_PDEATHSIG = 1
"""prctl(2): the signal a process gets when its parent dies."""


def _stop_with_parent() -> Callable[[], None] | None:
    """What a Linux child runs before it starts: SIGTERM when this process dies, even by
    SIGKILL (strictly, when the thread that starts it ends: the recording is opened and
    closed on one thread). None elsewhere (the server then outlives a killed viewer)."""
    if not sys.platform.startswith("linux"):
        return None
    prctl = ctypes.CDLL(None, use_errno=True).prctl  # looked up here, not in the child
    parent = os.getpid()

    def set_death_signal() -> None:
        prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM))
        if os.getppid() != parent:  # the viewer died before the signal was asked for
            os._exit(1)

    return set_death_signal


def close_recording(opened: OpenedRecording) -> str | None:
    """Flush everything and close the sink (an .rrd file gets its footer); stop a served
    viewer's server. Returns why the recording ended early, if it did: a file writer that
    failed (a full disk) stopped recording for good, and the flush raised a traceback at
    shutdown (outside trial); the file keeps what was written before."""
    failure = None
    try:
        opened.rec.flush()
    except RuntimeError as exc:  # Rerun's sink thread is gone (its own log said why)
        failure = (
            f"the recording ({opened.description}) stopped early: Rerun's writer failed "
            f"({exc}; a full disk?), and what came after was not recorded"
        )
    opened.rec.disconnect()
    if opened.server is not None:
        opened.server.terminate()
        try:
            opened.server.wait(5.0)
        except subprocess.TimeoutExpired:
            opened.server.kill()
            opened.server.wait()
    return failure
