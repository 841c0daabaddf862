"""Who is there: liveliness tokens coming and going, and what the planner says it serves."""

from __future__ import annotations

import rerun as rr

from baton.schemas.wire import ServiceInfo
from baton.viewer import entities
from baton.viewer.timelines import at_wall


def log_presence(rec: rr.RecordingStream, key: str, alive: bool, *, wall_time: float) -> None:
    at_wall(rec, wall_time)
    text = f"{key} {'joined' if alive else 'left'}"
    rec.log(entities.LOG_PRESENCE, rr.TextLog(text, level="INFO" if alive else "WARN"))


def log_service_info(rec: rr.RecordingStream, info: ServiceInfo, *, wall_time: float) -> None:
    at_wall(rec, wall_time)
    lines = [
        f"# Planner {info.planner_id or ''}".rstrip(),
        "",
        f"- database: **{info.database}** (version `{info.database_version[:12]}`)",
        f"- scene: {info.scene or '-'}",
        f"- service version: {info.version}",
        "- counts: " + ", ".join(f"{k} {v}" for k, v in sorted(info.counts.items())),
        "",
        "| object | grasps | states | arcs |",
        "|---|---|---|---|",
    ]
    lines += [f"| {o.id} | {o.grasps} | {o.states} | {o.arcs} |" for o in info.objects]
    rec.log(entities.INFO, rr.TextDocument("\n".join(lines), media_type="text/markdown"))
    rec.log(
        entities.LOG_PRESENCE,
        rr.TextLog(
            f"planner{' ' + info.planner_id if info.planner_id else ''} serves database {info.database!r} "
            f"({', '.join(o.id for o in info.objects)})",
            level="INFO",
        ),
    )
