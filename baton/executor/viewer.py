"""MuJoCo's interactive viewer for ``baton execute --viewer`` (needs a display).

The passive viewer renders in its own thread; the executor calls :meth:`MujocoViewer.frame`
between physics chunks, which copies the state to the viewer at most ``fps`` times per
second of wall time.
"""

from __future__ import annotations

import os
import time

from baton.executor.sim import Simulation
from baton.schemas.errors import BatonError


class NoDisplay(BatonError):
    code = "unavailable"


def display_available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class MujocoViewer:
    def __init__(self, sim: Simulation, fps: float = 60.0) -> None:
        if not display_available():
            raise NoDisplay(
                "--viewer needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set; "
                "run headless (without --viewer) and watch with `baton viewer` (Rerun) instead"
            )
        import mujoco.viewer

        self._handle = mujoco.viewer.launch_passive(sim.model, sim.data)
        self._period = 1.0 / fps
        self._last = 0.0

    def frame(self, sim: Simulation) -> None:
        now = time.monotonic()
        if now - self._last < self._period or not self._handle.is_running():
            return
        self._last = now
        self._handle.sync()

    def close(self) -> None:
        self._handle.close()
