"""Collision-free joint-space motions: the planner interface and the joint path it returns.

A motion planner connects two configurations of the moving joints (one arm, 7-D, or both
arms, 14-D) inside joint limits, with a validity function (the collision checker) that it
calls on single configurations. A returned :class:`JointPath` is piecewise linear in joint
space and has been checked densely: every segment, split into ``ceil(length / resolution)``
equal steps, is valid at every step end. The length is Euclidean in joint space (radians),
each joint's difference scaled by its ``weights`` entry when the caller gives them: the
conversion gives each joint's sweep radius (how far from its axis the geometry it moves can
reach) over the largest one, so the steps are as fine as today's for the joint that sweeps
the most and coarser, in radians, for a wrist that moves a hand and little else (a
resolution chosen per link, not one fixed step).

Order of the checks. The points of a segment (or of a path) are checked in bisection
order (:func:`bisection_order`: both ends, then the middle, then the quarters, breadth
first; OMPL's ``DiscreteMotionValidator`` checks its own motions so): a valid segment costs
the same checks in any order, but a blocked one is found after a few checks instead of after
every point before the obstacle, and the answer (valid or not) is the same.

Failures are typed (``baton.schemas.errors``): :class:`~baton.schemas.errors.InvalidEndpoint` names the
start or the goal, :class:`~baton.schemas.errors.NoPathFound` carries ``reason`` ``no_path`` or
``timeout``, :class:`~baton.schemas.errors.MotionCancelled` reports a cancel.
"""

from __future__ import annotations

import functools
import itertools
import math
import threading
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from baton.schemas.errors import InvalidEndpoint

__all__ = [
    "DEFAULT_RESOLUTION",
    "CountingValidity",
    "JointPath",
    "MotionPlanner",
    "MotionStats",
    "ValidityFn",
    "bisection_order",
    "check_endpoints",
    "check_problem",
    "check_weights",
    "densify",
    "first_invalid",
    "segment_steps",
    "straight_line",
    "sweep_weights",
]

Vector = NDArray[np.float64]
ValidityFn = Callable[[Vector], bool]
Endpoint = Literal["start", "goal"]

DEFAULT_RESOLUTION = 0.01
"""Longest joint-space step (radians, Euclidean) between two checked configurations."""

BOUNDS_TOLERANCE = 1e-9
"""Start/goal values this close outside the joint limits are clipped onto them."""


@dataclass(frozen=True)
class MotionStats:
    """How a path was found (for logs and benchmarks, not part of the path's identity)."""

    method: Literal["straight_line", "rrt_connect"]
    validity_checks: int
    planning_time_s: float
    raw_waypoints: int
    """Waypoints before simplification (2 for a straight line)."""


@dataclass(frozen=True, eq=False)
class JointPath:
    """A piecewise-linear joint-space path; ``waypoints[k]`` is a configuration (read-only)."""

    waypoints: Vector
    stats: MotionStats | None = None

    def __post_init__(self) -> None:
        points = np.array(self.waypoints, dtype=np.float64)
        if points.ndim != 2 or points.shape[0] < 1 or points.shape[1] < 1:
            raise ValueError(f"waypoints must be an (n >= 1, dof >= 1) array, got {points.shape}")
        if not np.all(np.isfinite(points)):
            raise ValueError("waypoints must be finite")
        points.setflags(write=False)
        object.__setattr__(self, "waypoints", points)

    @property
    def dof(self) -> int:
        return int(self.waypoints.shape[1])

    @property
    def start(self) -> Vector:
        return self.waypoints[0]

    @property
    def goal(self) -> Vector:
        return self.waypoints[-1]

    @property
    def length(self) -> float:
        """Sum of the segments' Euclidean lengths in joint space (radians)."""
        return float(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1).sum())

    def densify(self, resolution: float = DEFAULT_RESOLUTION) -> Vector:
        """The configurations a dense check visits, waypoints included, in order."""
        return densify(self.waypoints, resolution)


class MotionPlanner(Protocol):
    """Plans a collision-free joint path; raises a ``MotionFailure`` when there is none."""

    def plan(
        self,
        start: Vector,
        goal: Vector,
        *,
        lower: Vector,
        upper: Vector,
        is_valid: ValidityFn,
        seed: int,
        time_budget_s: float,
        cancel: threading.Event | None = None,
        resolution: float = DEFAULT_RESOLUTION,
        check_budget: int | None = None,
        weights: Vector | None = None,
    ) -> JointPath:
        """``check_budget``: validity checks the search may spend before it gives up with
        reason ``no_path`` (None: the planner's own limit). It is the budget that decides
        the outcome; ``time_budget_s`` is a wall-clock cap of last resort, so a plan that
        succeeds on an idle machine does not fail on a busy one. ``weights``: each joint's
        scale in the length that ``resolution`` divides (None: all 1)."""
        ...


class CountingValidity:
    """Wraps a validity function and counts its calls (benchmarks report the count)."""

    def __init__(self, is_valid: ValidityFn) -> None:
        self._is_valid = is_valid
        self.calls = 0

    def __call__(self, q: Vector) -> bool:
        self.calls += 1
        return bool(self._is_valid(q))


def check_weights(weights: Vector | None, dof: int) -> Vector | None:
    """``weights`` as a float vector of ``dof`` entries in (0, 1], or ValueError."""
    if weights is None:
        return None
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if w.size != dof or not np.all(np.isfinite(w)) or np.any(w <= 0.0) or np.any(w > 1.0):
        raise ValueError(f"weights must be {dof} numbers in (0, 1], got {w.tolist()}")
    return w


def sweep_weights(radii: Vector) -> Vector:
    """Check-spacing weights from sweep radii: each over the largest (that joint keeps the
    step ``resolution``; the others get coarser ones in radians)."""
    return radii / float(radii.max())


def segment_steps(a: Vector, b: Vector, resolution: float, weights: Vector | None) -> int:
    """Steps a dense check splits the segment ``a -> b`` into: ``ceil(length / resolution)``,
    at least 1 (length: Euclidean, each joint scaled by ``weights`` if given)."""
    d = b - a if weights is None else weights * (b - a)
    return max(1, math.ceil(float(np.linalg.norm(d)) / resolution))


def densify(waypoints: Vector, resolution: float, weights: Vector | None = None) -> Vector:
    """Split every segment into ``ceil(length / resolution)`` equal steps (length: Euclidean,
    each joint scaled by ``weights`` if given); keep the waypoints."""
    if resolution <= 0.0:
        raise ValueError(f"resolution must be > 0, got {resolution}")
    points = np.asarray(waypoints, dtype=np.float64)
    w = check_weights(weights, points.shape[1])
    pieces = [points[:1]]
    for a, b in itertools.pairwise(points):
        steps = segment_steps(a, b, resolution, w)
        fractions = np.arange(1, steps + 1, dtype=np.float64)[:, None] / steps
        pieces.append(a + fractions * (b - a))
    dense = np.concatenate(pieces)
    dense[-1] = points[-1]
    return dense


@functools.lru_cache(maxsize=1024)
def bisection_order(n: int) -> tuple[int, ...]:
    """The indices ``0 .. n-1`` (each once): ``0`` and ``n-1``, then the middle of each
    interval between indices already taken, breadth first (``0, 8, 4, 2, 6, 1, 3, 5, 7``)."""
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n}")
    order = [0] if n == 1 else [0, n - 1]
    intervals = deque([(0, n - 1)])
    while intervals:
        lo, hi = intervals.popleft()
        if hi - lo < 2:
            continue
        mid = (lo + hi) // 2
        order.append(mid)
        intervals.append((lo, mid))
        intervals.append((mid, hi))
    return tuple(order)


def first_invalid(
    waypoints: Vector, is_valid: ValidityFn, resolution: float, weights: Vector | None = None
) -> Vector | None:
    """An invalid configuration of the densely interpolated path, or None if every one is
    valid; the configurations are checked in :func:`bisection_order`."""
    dense = densify(waypoints, resolution, weights)
    for i in bisection_order(len(dense)):
        if not is_valid(dense[i]):
            return dense[i]
    return None


def check_problem(
    start: Vector, goal: Vector, lower: Vector, upper: Vector
) -> tuple[Vector, Vector, Vector, Vector]:
    """Float copies of the inputs, start and goal clipped by at most ``BOUNDS_TOLERANCE``.

    Raises ValueError for inconsistent shapes or limits and InvalidEndpoint for a start or
    goal outside the joint limits.
    """
    arrays = [np.array(x, dtype=np.float64).reshape(-1) for x in (start, goal, lower, upper)]
    q_start, q_goal, lo, hi = arrays
    if len({a.shape for a in arrays}) != 1 or q_start.size == 0:
        raise ValueError(
            "start, goal, lower and upper must be vectors of one length, got sizes "
            f"{[a.size for a in arrays]}"
        )
    if not all(np.all(np.isfinite(a)) for a in arrays) or np.any(lo >= hi):
        raise ValueError(f"joint limits must be finite with lower < upper: {lo} / {hi}")
    clipped = []
    endpoints: tuple[tuple[Endpoint, Vector], ...] = (("start", q_start), ("goal", q_goal))
    for which, q in endpoints:
        outside = np.flatnonzero((q < lo - BOUNDS_TOLERANCE) | (q > hi + BOUNDS_TOLERANCE))
        if outside.size:
            j = int(outside[0])
            raise InvalidEndpoint(
                f"{which} configuration is outside the joint limits: joint {j} = {q[j]:.6g} "
                f"not in [{lo[j]:.6g}, {hi[j]:.6g}]",
                which=which,
                details={"joint_index": j, "value": float(q[j])},
            )
        clipped.append(np.clip(q, lo, hi))
    return clipped[0], clipped[1], lo, hi


def check_endpoints(start: Vector, goal: Vector, is_valid: ValidityFn) -> None:
    """Raise InvalidEndpoint naming the start or goal if it is not a valid configuration."""
    endpoints: tuple[tuple[Endpoint, Vector], ...] = (("start", start), ("goal", goal))
    for which, q in endpoints:
        if not is_valid(q):
            raise InvalidEndpoint(
                f"{which} configuration is invalid (in collision): {np.round(q, 4).tolist()}",
                which=which,
            )


def straight_line(
    start: Vector,
    goal: Vector,
    is_valid: ValidityFn,
    resolution: float,
    weights: Vector | None = None,
) -> Vector | None:
    """The two-waypoint path if the direct segment is valid at ``resolution``, else None.

    Assumes both endpoints were checked already; only the interior points are checked, in
    :func:`bisection_order`.
    """
    segment = np.stack([start, goal])
    dense = densify(segment, resolution, weights)
    interior = bisection_order(len(dense))[2:]  # the ends come first
    if all(is_valid(dense[i]) for i in interior):
        return segment
    return None
