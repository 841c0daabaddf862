"""The OMPL motion planner: straight line if possible, else RRTConnect, simplified, re-checked.

Reproducibility. OMPL draws every random number from per-object generators (the state
sampler, the nearest-neighbour structure, the path simplifier) whose seeds come from one
process-wide seed generator. ``RNG.setSeed`` reseeds that generator; after the first random
number it also logs "Random number generation already started" but still reseeds it, so
the objects created afterwards get the same seeds again. Each plan therefore reseeds it
from ``seed`` (the message silenced) and builds all its OMPL objects afterwards, under one
process-wide lock so that concurrent plans cannot interleave their seeds. Plans in one
process run one at a time (``solve`` holds the GIL while it calls the Python validity
function anyway, so little concurrency is lost). Same seed, same problem -> same path, in
one process and across processes, provided the simplifier converges before its share of
the budget runs out (it takes milliseconds; under a time cut it may stop earlier).

Termination. RRTConnect cannot prove a problem infeasible: it stops when it has spent its
check budget (``check_budget``, at most ``max_checks``) without connecting start and goal
(reason ``no_path``: the search effort is exhausted, the problem is most likely
infeasible), when ``cancel`` is set (:class:`MotionCancelled`), or, as a last resort, when
the wall-clock cap ``time_budget_s`` runs out (reason ``timeout``). Budgets are counted in
validity checks, not seconds, so the outcome of a plan does not depend on machine load: the
same seed gives the same path on an idle and on a busy machine (unless the cap cuts it).
The path is then shortened by OMPL's rope shortcut (``ropeShortcutPath``: deterministic, it
pulls the path taut like a rope, vertex by vertex), within ``simplify_share`` of the check
budget. Measured on the paper's experiment 1 against OMPL's full ``simplify`` (random
vertex reduction, shortcuts, B-spline smoothing): a third of its checks for plans that take
as long to execute (``tests/benchmarks/bench_cartesian.py``).
Approximate solutions are never returned.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from baton.schemas.errors import MotionCancelled, NoPathFound
from baton.service.geometric.motion import (
    DEFAULT_RESOLUTION,
    CountingValidity,
    JointPath,
    MotionStats,
    ValidityFn,
    Vector,
    check_endpoints,
    check_problem,
    check_weights,
    first_invalid,
    straight_line,
)

__all__ = ["OmplRRTConnect"]

log = logging.getLogger(__name__)

_OMPL_SEED_LOCK = threading.Lock()
"""Held from reseeding OMPL's seed generator until the plan's OMPL objects are done with."""

_LOCK_POLL_S = 0.05


def ompl_seed(seed: int) -> int:
    """Map any integer seed onto OMPL's valid seeds 1 .. 2**32 - 1 (0 is not allowed)."""
    return seed % (2**32 - 1) + 1


@dataclass(frozen=True)
class OmplRRTConnect:
    """:class:`~baton.service.geometric.motion.MotionPlanner` backed by OMPL's RRTConnect."""

    range: float | None = None
    """RRTConnect's extension length (radians, Euclidean); None: OMPL's default (20% of the
    joint-space diagonal)."""
    simplify_share: float = 0.25
    """Share of the check budget (and of the time cap) the rope shortcut may take once a
    solution is found; 0: RRTConnect's path as it is."""
    max_checks: int = 200_000
    """Validity checks after which RRTConnect gives up with reason ``no_path``."""

    def __post_init__(self) -> None:
        if self.range is not None and self.range <= 0.0:
            raise ValueError(f"range must be > 0 or None, got {self.range}")
        if not 0.0 <= self.simplify_share <= 1.0:
            raise ValueError(f"simplify_share must be in [0, 1], got {self.simplify_share}")
        if self.max_checks < 1:
            raise ValueError(f"max_checks must be >= 1, got {self.max_checks}")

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
        started = time.monotonic()
        if check_budget is not None and check_budget < 1:
            raise ValueError(f"check_budget must be >= 1 or None, got {check_budget}")
        budget = self.max_checks if check_budget is None else min(check_budget, self.max_checks)
        if time_budget_s <= 0.0 or not math.isfinite(time_budget_s):
            raise ValueError(f"time_budget_s must be finite and > 0, got {time_budget_s}")
        if resolution <= 0.0:
            raise ValueError(f"resolution must be > 0, got {resolution}")
        q_start, q_goal, lower, upper = check_problem(start, goal, lower, upper)
        w = check_weights(weights, q_start.size)
        counter = CountingValidity(is_valid)
        check_endpoints(q_start, q_goal, counter)
        direct = straight_line(q_start, q_goal, counter, resolution, w)
        if direct is not None:
            stats = MotionStats("straight_line", counter.calls, time.monotonic() - started, 2)
            return JointPath(direct, stats)
        deadline = started + time_budget_s
        if not _acquire(_OMPL_SEED_LOCK, deadline, cancel):
            _raise_stopped(cancel, "waiting for another plan to finish", counter.calls)
        try:
            raw, simplified = _solve(
                self,
                q_start,
                q_goal,
                lower,
                upper,
                counter,
                seed,
                deadline,
                cancel,
                resolution,
                budget,
                w,
            )
        finally:
            _OMPL_SEED_LOCK.release()
        waypoints = simplified
        if first_invalid(waypoints, counter, resolution, w) is not None:
            log.warning("simplified path failed the dense check; using the raw RRTConnect path")
            waypoints = raw
            if first_invalid(waypoints, counter, resolution, w) is not None:
                raise NoPathFound(
                    f"RRTConnect's path failed the dense validity check at resolution {resolution}",
                    reason="no_path",
                    details={"validity_checks": counter.calls},
                )
        stats = MotionStats("rrt_connect", counter.calls, time.monotonic() - started, len(raw))
        return JointPath(waypoints, stats)


def _acquire(lock: threading.Lock, deadline: float, cancel: threading.Event | None) -> bool:
    while True:
        if cancel is not None and cancel.is_set():
            return False
        remaining = deadline - time.monotonic()
        if remaining <= 0.0:
            return False
        if lock.acquire(timeout=min(remaining, _LOCK_POLL_S)):
            return True


def _raise_stopped(cancel: threading.Event | None, doing: str, checks: int) -> None:
    details = {"validity_checks": checks}
    if cancel is not None and cancel.is_set():
        raise MotionCancelled(f"motion planning cancelled while {doing}", details=details)
    raise NoPathFound(
        f"motion planning ran out of its time budget while {doing}",
        reason="timeout",
        details=details,
    )


def _solve(
    config: OmplRRTConnect,
    start: Vector,
    goal: Vector,
    lower: Vector,
    upper: Vector,
    counter: CountingValidity,
    seed: int,
    deadline: float,
    cancel: threading.Event | None,
    resolution: float,
    budget: int,
    weights: Vector | None = None,
) -> tuple[Vector, Vector]:
    """Run RRTConnect then the simplifier; return (raw, simplified) waypoints.

    With ``weights`` OMPL works in scaled coordinates ``u = weights * q``, so that its
    Euclidean distance, hence the check spacing of its motion validator, is the weighted
    length ``densify`` uses; states are scaled back before each check and on the path."""
    dof = start.size
    scale = np.ones(dof) if weights is None else weights
    ends = (start, goal)  # the path's first and last waypoints, exactly
    start, goal, lower, upper = start * scale, goal * scale, lower * scale, upper * scale
    _reseed(seed)
    space = ob.RealVectorStateSpace(dof)
    bounds = ob.RealVectorBounds(dof)
    for j in range(dof):
        bounds.setLow(j, float(lower[j]))
        bounds.setHigh(j, float(upper[j]))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    failure: list[BaseException] = []
    stopping: list[Callable[[], bool]] = []

    def valid(state: ob.State) -> bool:
        if failure or (stopping and stopping[0]()):
            # Past the budget, the deadline (or cancelled) every state is invalid:
            # RRTConnect's connect loop does not consult the termination condition (it ran
            # on for a second past it) and the rope shortcut takes none, this traps both
            # at once. Conservative: no invalid state is ever reported valid.
            return False
        q = np.empty(dof)
        for j in range(dof):
            q[j] = state[j]
        try:
            return counter(q / scale)
        except Exception as exc:  # re-raised after solve; OMPL must not unwind through it
            failure.append(exc)
            return False

    setup.setStateValidityChecker(valid)
    info = setup.getSpaceInformation()
    info.setStateValidityCheckingResolution(min(1.0, resolution / space.getMaximumExtent()))
    planner = og.RRTConnect(info)
    if config.range is not None:
        planner.setRange(config.range)
    setup.setPlanner(planner)
    setup.setStartAndGoalStates(_state(space, start), _state(space, goal))
    checks_limit = budget  # the whole plan's checks: straight line and endpoints included

    def stop() -> bool:
        return (
            bool(failure)
            or (cancel is not None and cancel.is_set())
            or time.monotonic() >= deadline
            or counter.calls >= checks_limit
        )

    stopping.append(stop)
    setup.solve(ob.PlannerTerminationCondition(stop))
    stopping.clear()
    if failure:
        raise failure[0]
    if not setup.haveExactSolutionPath():
        if cancel is not None and cancel.is_set():
            raise MotionCancelled(
                "motion planning cancelled", details={"validity_checks": counter.calls}
            )
        if counter.calls >= checks_limit:
            raise NoPathFound(
                f"RRTConnect found no path within {budget} validity checks "
                "(the problem is likely infeasible)",
                reason="no_path",
                details={"validity_checks": counter.calls},
            )
        if time.monotonic() >= deadline:
            _raise_stopped(None, "searching with RRTConnect", counter.calls)
        raise NoPathFound(
            f"RRTConnect stopped without a path ({setup.getLastPlannerStatus().asString()})",
            reason="no_path",
            details={"validity_checks": counter.calls},
        )
    path = setup.getSolutionPath()
    raw = _unscaled(path, dof, scale, ends)
    simplify_deadline = min(
        deadline, time.monotonic() + config.simplify_share * (deadline - time.monotonic())
    )
    simplify_checks = counter.calls + max(1, int(config.simplify_share * budget))
    if config.simplify_share > 0.0:

        def simplify_stop() -> bool:
            return (
                bool(failure)
                or (cancel is not None and cancel.is_set())
                or counter.calls >= simplify_checks
                or time.monotonic() >= simplify_deadline
            )

        stopping.append(simplify_stop)
        og.PathSimplifier(info).ropeShortcutPath(path)
        stopping.clear()
        if failure:
            raise failure[0]
    return raw, _drop_collinear(_unscaled(path, dof, scale, ends))


_COLLINEAR_TOLERANCE = 1e-9
"""Radians a dropped vertex may lie off the segment between its neighbours."""


def _drop_collinear(points: Vector) -> Vector:
    """The path without the vertices that lie on the segment between their neighbours (the
    rope shortcut leaves its interpolation points on straight stretches)."""
    kept = [points[0]]
    for k in range(1, points.shape[0] - 1):
        a, b, c = kept[-1], points[k], points[k + 1]
        ac = c - a
        length2 = float(ac @ ac)
        t = 0.0 if length2 == 0.0 else float((b - a) @ ac) / length2
        if 0.0 <= t <= 1.0 and np.linalg.norm(a + t * ac - b) <= _COLLINEAR_TOLERANCE:
            continue
        kept.append(b)
    kept.append(points[-1])
    return np.array(kept)


def _reseed(seed: int) -> None:
    """Reseed OMPL's seed generator without its 'already started' error message; leave
    OMPL's log level at warnings or quieter (its info output is per plan)."""
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(ompl_seed(seed))
    finally:
        ou.setLogLevel(level if level.value >= ou.LOG_WARN.value else ou.LOG_WARN)


def _state(space: ob.RealVectorStateSpace, q: Vector) -> ob.State:
    state = space.allocState()
    for j in range(q.size):
        state[j] = float(q[j])
    return state


def _unscaled(
    path: og.PathGeometric, dof: int, scale: Vector, ends: tuple[Vector, Vector]
) -> Vector:
    """The path's waypoints in joint coordinates, its ends exactly the start and the goal."""
    points = _waypoints(path, dof) / scale
    points[0], points[-1] = ends
    return points


def _waypoints(path: og.PathGeometric, dof: int) -> Vector:
    points = np.empty((path.getStateCount(), dof))
    for k in range(points.shape[0]):
        state = path.getState(k)
        for j in range(dof):
            points[k, j] = state[j]
    return points
