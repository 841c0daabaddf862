"""Settings of the executor node (``baton execute``), validated at start-up.

Every field can come from a flag, a ``BATON_<NAME>`` environment variable or the settings
file (``baton/settings.py``); flags win.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

from baton.schemas.keys import KeyChunk
from baton.settings import DEFAULT_SCENE


class ExecutorSettings(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    scene: str = DEFAULT_SCENE
    """Scene to simulate (``baton/scenes/<scene>/scene.xml``), the one the planner plans for."""
    executor_id: KeyChunk | None = None
    """Id in ``PREFIX/alive/executor/<id>``; unset: the Zenoh session id."""
    realtime: bool = False
    """Pace the simulation to the wall clock (default: as fast as it runs)."""
    speed: Annotated[float, Field(gt=0)] | None = None
    """Pace to this many times real time (``--realtime`` is 1)."""
    viewer: bool = False
    """Open MuJoCo's interactive viewer (needs a display); implies real-time pacing."""
    max_replans: Annotated[int, Field(ge=0, le=100)] = 3
    servo: bool = True
    """Shift each placement and grasp to the object's measured pose (``servo.py``); off: run
    the plans' trajectories as they are."""
    rate_hz: Annotated[float, Field(gt=0, le=1000)] = 30.0
    """ExecutionState publications per second (of simulated time while running)."""
    test_hooks: bool = False
    """Serve ``PREFIX/execution/inject`` (failure injection for tests)."""
    replan_timeout_s: Annotated[float, Field(gt=0)] = 60.0
    max_payload_bytes: Annotated[int, Field(ge=1024)] = 16 * 1024 * 1024

    @property
    def pace(self) -> float | None:
        if self.speed is not None:
            return self.speed
        if self.realtime or self.viewer:
            return 1.0
        return None
