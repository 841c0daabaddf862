"""Where the recording goes: a spawned viewer, an .rrd file, a served web viewer, or an
existing viewer."""

from __future__ import annotations

import logging
import urllib.parse
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import rerun as rr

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


@dataclass(frozen=True)
class OpenedRecording:
    rec: rr.RecordingStream
    description: str
    """What a user needs to know to look at it (a path or URLs)."""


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
        rec.spawn(default_blueprint=blueprint)
        return OpenedRecording(rec, "logging to a spawned Rerun viewer")
    if output.kind == "connect":
        rec.connect_grpc(output.url, default_blueprint=blueprint)
        return OpenedRecording(rec, f"logging to the Rerun viewer at {output.url}")
    grpc_url = rec.serve_grpc(
        grpc_port=output.grpc_port,
        default_blueprint=blueprint,
        server_memory_limit=output.memory_limit,
    )
    rr.serve_web_viewer(web_port=output.web_port, open_browser=False, connect_to=grpc_url)
    web = f"http://127.0.0.1:{output.web_port or 9090}/?url={urllib.parse.quote(grpc_url, safe='')}"
    return OpenedRecording(
        rec, f"serving: web viewer {web} ; native viewer: rerun --connect {grpc_url}"
    )


def close_recording(rec: rr.RecordingStream) -> None:
    """Flush everything and close the sink (an .rrd file gets its footer)."""
    rec.flush()
    rec.disconnect()
