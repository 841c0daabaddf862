"""Time parametrisation of a joint path under per-joint velocity and acceleration limits.

The profile: every segment of the piecewise-linear path is travelled rest to rest with a
trapezoidal profile of the path parameter ``s`` in [0, 1] (accelerate, cruise, decelerate;
a triangle if the segment is too short to reach the cruise speed), synchronised across the
joints, since all of them move along the one straight line. The scalar limits of ``s`` are
the tightest over the joints, ``ds/dt <= min_j vmax_j / |dq_j|`` and
``d2s/dt2 <= min_j amax_j / |dq_j|``, so every joint keeps its own limits exactly.

Why rest to rest: the trajectory then follows the path exactly, so the dense collision
check of the path carries over to the trajectory without another check. A smooth blend
through the corners would leave the checked segments. The motion planner's simplifier
leaves few corners, and consecutive collinear segments are merged (no stop between them).

Sampling: each segment's duration is rounded up to a whole number of ``dt`` (a uniform
time stretch, which only lowers velocity and acceleration), so the samples fall on
``k * dt`` exactly, every waypoint is a sample and the last sample is the goal exactly.
Since velocity and acceleration are bounded, the finite differences of the samples are
too: ``|q[k+1] - q[k]| / dt <= vmax`` and ``|q[k+1] - 2 q[k] + q[k-1]| / dt**2 <= amax``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from baton.schemas.cartesian import JointTrajectory
from baton.service.geometric.motion import JointPath

__all__ = ["DEFAULT_DT", "TimedTrajectory", "time_parametrize"]

Vector = NDArray[np.float64]

DEFAULT_DT = 0.02
"""Sample period (s) of trajectories sent to position actuators."""

_COLLINEAR_COS = 1.0 - 1e-12
_TIME_EPS = 1e-9


@dataclass(frozen=True, eq=False)
class TimedTrajectory:
    """Samples at ``times[k] = k * dt``: ``positions[k]`` and ``velocities[k]`` (read-only)."""

    times: Vector
    positions: Vector
    velocities: Vector

    def __post_init__(self) -> None:
        n = self.times.shape[0]
        if self.positions.ndim != 2 or self.positions.shape[0] != n:
            raise ValueError(f"{n} times but positions of shape {self.positions.shape}")
        if self.velocities.shape != self.positions.shape:
            raise ValueError("velocities and positions must have one shape")
        for array in (self.times, self.positions, self.velocities):
            array.setflags(write=False)

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def to_joint_trajectory(self, joint_names: Sequence[str]) -> JointTrajectory:
        """The wire form, for the MJCF joints ``joint_names`` (one per column)."""
        if len(joint_names) != self.positions.shape[1]:
            raise ValueError(
                f"{len(joint_names)} joint names for {self.positions.shape[1]} joint columns"
            )
        return JointTrajectory(
            joint_names=list(joint_names),
            times=self.times.tolist(),
            positions=self.positions.tolist(),
        )


def time_parametrize(
    path: JointPath | ArrayLike,
    vmax: ArrayLike,
    amax: ArrayLike,
    dt: float = DEFAULT_DT,
) -> TimedTrajectory:
    """Sample ``path`` at period ``dt`` keeping ``|dq_j/dt| <= vmax_j``, ``|d2q_j/dt2| <= amax_j``.

    ``vmax`` and ``amax`` are per joint (or one value for all), positive and finite.
    """
    waypoints = path.waypoints if isinstance(path, JointPath) else np.asarray(path, np.float64)
    if waypoints.ndim != 2 or waypoints.shape[0] < 1:
        raise ValueError(f"path must be an (n >= 1, dof) array, got shape {waypoints.shape}")
    dof = waypoints.shape[1]
    v_limit = _limit(vmax, dof, "vmax")
    a_limit = _limit(amax, dof, "amax")
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ValueError(f"dt must be finite and > 0, got {dt}")
    corners = _corners(waypoints)
    positions = [corners[:1]]
    velocities = [np.zeros((1, dof))]
    for a, b in itertools.pairwise(corners):
        q, qd = _segment(a, b, v_limit, a_limit, dt)
        positions.append(q)
        velocities.append(qd)
    q_all = np.concatenate(positions)
    qd_all = np.concatenate(velocities)
    times = np.arange(q_all.shape[0], dtype=np.float64) * dt
    return TimedTrajectory(times, q_all, qd_all)


def _limit(value: ArrayLike, dof: int, name: str) -> Vector:
    limit = np.broadcast_to(np.asarray(value, dtype=np.float64), (dof,)).copy()
    if not np.all(np.isfinite(limit)) or np.any(limit <= 0.0):
        raise ValueError(f"{name} must be finite and > 0 for every joint, got {limit}")
    return limit


def _corners(waypoints: Vector) -> Vector:
    """Waypoints without repeats and without interior points where the path runs straight on."""
    kept = [waypoints[0]]
    for q in waypoints[1:]:
        if not np.array_equal(q, kept[-1]):
            kept.append(q)
    corners = [kept[0]]
    for k in range(1, len(kept) - 1):
        before = kept[k] - corners[-1]
        after = kept[k + 1] - kept[k]
        cos = float(before @ after) / (np.linalg.norm(before) * np.linalg.norm(after))
        if cos < _COLLINEAR_COS:
            corners.append(kept[k])
    if len(kept) > 1:
        corners.append(kept[-1])
    return np.stack(corners)


def _segment(
    a: Vector, b: Vector, v_limit: Vector, a_limit: Vector, dt: float
) -> tuple[Vector, Vector]:
    """Samples at dt, 2 dt, ..., T (T a whole number of dt) of the rest-to-rest motion a -> b."""
    delta = b - a
    moving = np.abs(delta) > 0.0
    v_s = float(np.min(v_limit[moving] / np.abs(delta[moving])))
    a_s = float(np.min(a_limit[moving] / np.abs(delta[moving])))
    if v_s * v_s / a_s >= 1.0:  # triangle: the peak speed sqrt(a_s) stays below v_s
        v_s = math.sqrt(a_s)
    t_ramp = v_s / a_s
    duration = 1.0 / v_s + t_ramp
    steps = max(1, math.ceil(duration / dt - _TIME_EPS))
    stretch = steps * dt / duration
    t = np.arange(1, steps + 1, dtype=np.float64) * dt / stretch
    s, sd = _trapezoid(t, v_s, a_s, t_ramp, duration)
    s[-1], sd[-1] = 1.0, 0.0
    positions = a + s[:, None] * delta
    positions[-1] = b
    return positions, (sd / stretch)[:, None] * delta


def _trapezoid(
    t: Vector, v_s: float, a_s: float, t_ramp: float, duration: float
) -> tuple[Vector, Vector]:
    """Path parameter and its rate at times ``t`` in [0, duration] (rest to rest, 0 -> 1)."""
    t = np.clip(t, 0.0, duration)
    to_end = duration - t
    s = np.where(
        t < t_ramp,
        0.5 * a_s * t * t,
        np.where(to_end < t_ramp, 1.0 - 0.5 * a_s * to_end * to_end, v_s * (t - 0.5 * t_ramp)),
    )
    sd = np.where(t < t_ramp, a_s * t, np.where(to_end < t_ramp, a_s * to_end, v_s))
    return s, sd
