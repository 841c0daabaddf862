"""Pacing the simulation: as fast as possible (default), or to the wall clock.

``Pacer(speed=1.0)`` makes simulated time pass no faster than ``speed`` times the wall
clock (``--realtime``); ``Pacer(None)`` never waits. :class:`Meter` measures the real-time
factor actually achieved (simulated seconds per wall second).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field


@dataclass
class Pacer:
    speed: float | None = None
    _origin: tuple[float, float] | None = field(default=None, repr=False)

    def restart(self, sim_time: float) -> None:
        self._origin = (sim_time, time.monotonic())

    def wait(self, sim_time: float) -> None:
        if self.speed is None:
            return
        if self._origin is None:
            self.restart(sim_time)
            return
        sim0, wall0 = self._origin
        ahead = (sim_time - sim0) / self.speed - (time.monotonic() - wall0)
        if ahead > 0:
            time.sleep(ahead)
        elif ahead < -0.5:
            self.restart(sim_time)  # fell behind (slow machine): do not rush to catch up


@dataclass
class Meter:
    sim_s: float = 0.0
    wall_s: float = 0.0

    def add(self, sim_s: float, wall_s: float) -> None:
        self.sim_s += sim_s
        self.wall_s += wall_s

    @property
    def factor(self) -> float:
        return self.sim_s / self.wall_s if self.wall_s > 0 else float("inf")
