"""Joint trajectories sampled at the physics timestep.

A :class:`baton.schemas.cartesian.JointTrajectory` gives waypoints at (usually 20 ms) sample
times; position actuators are fed a target at every physics step, linearly interpolated
between the waypoints and held at the last one after the end. Times are relative to the
trajectory's first sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from baton.schemas.cartesian import JointTrajectory

Vector = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class SampledTrajectory:
    """``positions[k, j]`` of joint ``joint_names[j]`` at ``times[k]`` (starting at 0)."""

    joint_names: tuple[str, ...]
    times: Vector
    positions: Vector

    @classmethod
    def from_wire(cls, trajectory: JointTrajectory) -> SampledTrajectory:
        times = np.asarray(trajectory.times, dtype=float)
        positions = np.asarray(trajectory.positions, dtype=float).reshape(
            len(trajectory.times), len(trajectory.joint_names)
        )
        return cls(tuple(trajectory.joint_names), times - times[0], positions)

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    @property
    def start(self) -> Vector:
        return self.positions[0]

    @property
    def end(self) -> Vector:
        return self.positions[-1]

    def at(self, t: float) -> Vector:
        """Positions at time ``t`` (clamped to the trajectory's span)."""
        if t <= 0.0 or len(self.times) == 1:
            return self.positions[0].copy()
        if t >= self.times[-1]:
            return self.positions[-1].copy()
        k = int(np.searchsorted(self.times, t, side="right")) - 1
        t0, t1 = self.times[k], self.times[k + 1]
        if t1 <= t0:
            return self.positions[k + 1].copy()
        a = (t - t0) / (t1 - t0)
        return (1.0 - a) * self.positions[k] + a * self.positions[k + 1]

    def sample(self, ts: Vector) -> Vector:
        """Positions at each time of ``ts``, one row per time."""
        out = np.empty((len(ts), len(self.joint_names)))
        for j in range(len(self.joint_names)):
            out[:, j] = np.interp(ts, self.times, self.positions[:, j])
        return out
