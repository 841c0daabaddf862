"""A viewer inside another Baton process (``baton demo``): same node, caller's session."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager

import zenoh

from baton.schemas.database import Database
from baton.settings import DEFAULT_SCENE
from baton.viewer.node import ViewerNode, ViewerSettings
from baton.viewer.output import Output, close_recording, open_recording
from baton.viewer.recorder import GraphSource, Recorder
from baton.viewer.scenes import load_scene, load_shipped_scene

log = logging.getLogger(__name__)


@contextmanager
def embedded_viewer(
    session: zenoh.Session,
    output: Output,
    *,
    prefix: str = "baton",
    scene: str | None = DEFAULT_SCENE,
    database: Database | None = None,
    graph_source: GraphSource | None = None,
) -> Iterator[ViewerNode]:
    """Log everything published under ``prefix`` on ``session`` to ``output`` while the block
    runs; on exit every message received is logged and the recording closed (an .rrd file
    is complete then).

    ``graph_source`` (e.g. an in-process ``Planner.graph``) spares the graph query."""
    opened = open_recording(output)
    try:
        recorder = Recorder(
            opened.rec,
            scene=load_scene(scene) if scene else None,
            database=database,
            graph_source=graph_source,
        )
        with ViewerNode(
            session, recorder, ViewerSettings(prefix=prefix), scene_loader=load_shipped_scene
        ) as node:
            yield node
    finally:
        failure = close_recording(opened)
        if failure is not None:
            log.error("%s", failure)
