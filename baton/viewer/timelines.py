"""The two timelines: ``wall_time`` (when things happened) and ``sim_time`` (simulation clock).

Plans, graphs and log lines carry ``wall_time``; robot and object state carries both, so the
execution can be replayed on simulation time and lined up with plans on wall time.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import rerun as rr

WALL_TIME = "wall_time"
SIM_TIME = "sim_time"


def at_wall(rec: rr.RecordingStream, wall_time: float, sim_time: float | None = None) -> None:
    """Log what follows at ``wall_time`` (seconds since the epoch), with no simulation time,
    or at ``sim_time`` too (a plan: at the simulation time it arrived at, so that a replay
    on ``sim_time`` shows it; outside trial: plans were on ``wall_time`` only)."""
    if sim_time is None:
        rec.disable_timeline(SIM_TIME)
    else:
        rec.set_time(SIM_TIME, duration=sim_time)
    rec.set_time(WALL_TIME, timestamp=wall_time)


def at_sim(rec: rr.RecordingStream, sim_time: float, wall_time: float) -> None:
    """Log what follows at ``sim_time`` (seconds) and ``wall_time`` (seconds since the epoch)."""
    rec.set_time(WALL_TIME, timestamp=wall_time)
    rec.set_time(SIM_TIME, duration=sim_time)


def columns(sim_times: Sequence[float], wall_times: Sequence[float]) -> list[rr.TimeColumn]:
    """Time columns for :meth:`rerun.RecordingStream.send_columns`."""
    return [
        rr.TimeColumn(SIM_TIME, duration=np.asarray(sim_times, dtype=np.float64)),
        rr.TimeColumn(WALL_TIME, timestamp=np.asarray(wall_times, dtype=np.float64)),
    ]


RESTART_TOLERANCE_S = 0.25
"""A simulation time this far behind the latest one means the executor's clock restarted."""
EPISODE_GAP_S = 1.0
"""Gap left on ``sim_time`` between the end of one episode and the start of the next."""


class SimClock:
    """The executor's simulation time on the ``sim_time`` timeline, continuous across resets.

    A reset of the simulation restarts its clock at 0; plotted as is, the new episode would
    land on top of the previous one. Times are mapped in arrival order: when one falls back
    by more than ``RESTART_TOLERANCE_S``, a new episode starts ``EPISODE_GAP_S`` after the
    latest time shown so far.
    """

    def __init__(self) -> None:
        self.offset = 0.0
        self.latest: float | None = None
        self.episode = 1

    def map(self, sim_time: float) -> tuple[float, bool]:
        """(time on the timeline, whether this time started a new episode)."""
        restarted = False
        if self.latest is not None and sim_time + self.offset < self.latest - RESTART_TOLERANCE_S:
            self.offset = self.latest + EPISODE_GAP_S - sim_time
            self.episode += 1
            restarted = True
        shown = sim_time + self.offset
        self.latest = shown if self.latest is None else max(self.latest, shown)
        return shown, restarted

    def now(self) -> float:
        """The latest time shown (0 before any): for messages that carry no time of their own."""
        return 0.0 if self.latest is None else self.latest
