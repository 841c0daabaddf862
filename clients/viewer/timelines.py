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


def at_wall(rec: rr.RecordingStream, wall_time: float) -> None:
    """Log what follows at ``wall_time`` (seconds since the epoch), with no simulation time."""
    rec.disable_timeline(SIM_TIME)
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
