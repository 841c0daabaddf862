"""OMPL motion planner on joint-space toy problems (real OMPL, numpy validity functions)."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import get_args

import numpy as np
import pytest

from baton.schemas.cartesian import FailureReason
from baton.schemas.errors import (
    GeometricFailure,
    InvalidEndpoint,
    MotionCancelled,
    MotionFailureReason,
    NoPathFound,
)
from baton.service.geometric.motion import (
    DEFAULT_RESOLUTION,
    CountingValidity,
    JointPath,
    bisection_order,
    densify,
    first_invalid,
    straight_line,
)
from baton.service.geometric.ompl_motion import OmplRRTConnect, ompl_seed
from tests.service.geometric.toy_problems import ToyProblem, enclosed_goal, free, wall, zigzag

REPO = Path(__file__).resolve().parents[3]


def plan(
    problem: ToyProblem,
    seed: int = 7,
    budget: float = 10.0,
    weights: np.ndarray | None = None,
    **kwargs: object,
) -> JointPath:
    planner = OmplRRTConnect(**kwargs)  # type: ignore[arg-type]
    return planner.plan(
        problem.start,
        problem.goal,
        lower=problem.lower,
        upper=problem.upper,
        is_valid=problem.is_valid,
        seed=seed,
        time_budget_s=budget,
        weights=weights,
    )


@pytest.mark.parametrize("problem", [wall(2), zigzag(7), zigzag(14)], ids=lambda p: p.name)
def test_finds_exact_valid_path(problem: ToyProblem) -> None:
    path = plan(problem)
    assert path.stats is not None and path.stats.method == "rrt_connect"
    np.testing.assert_array_equal(path.start, problem.start)
    np.testing.assert_array_equal(path.goal, problem.goal)
    assert first_invalid(path.waypoints, problem.is_valid, DEFAULT_RESOLUTION) is None
    assert all(problem.is_valid(q) for q in path.densify(DEFAULT_RESOLUTION / 4))
    assert np.all(path.waypoints >= problem.lower) and np.all(path.waypoints <= problem.upper)
    # the straight line is blocked, so the path must bend
    assert path.waypoints.shape[0] >= 3
    assert path.stats.raw_waypoints >= path.waypoints.shape[0]


def test_straight_line_fast_path() -> None:
    problem = free(7)
    path = plan(problem)
    assert path.stats is not None and path.stats.method == "straight_line"
    np.testing.assert_array_equal(path.waypoints, np.stack([problem.start, problem.goal]))
    steps = int(np.ceil(np.linalg.norm(problem.goal - problem.start) / DEFAULT_RESOLUTION))
    assert path.stats.validity_checks == steps + 1  # start, goal and the interior points


@pytest.mark.parametrize("n", [1, 2, 3, 4, 9, 10, 17, 100, 257])
def test_bisection_order_takes_every_index_once_ends_first_then_middles(n: int) -> None:
    order = bisection_order(n)
    assert sorted(order) == list(range(n))
    assert order[: min(n, 2)] == ((0,) if n == 1 else (0, n - 1))
    if n >= 3:
        assert order[2] == (n - 1) // 2
    assert bisection_order(9) == (0, 8, 4, 2, 6, 1, 3, 5, 7)
    # breadth first: after the first k points, no gap between taken indices is more than
    # twice as wide as any other (sequential order leaves one gap of nearly n)
    if n >= 17:
        taken = sorted(order[:9])
        gaps = np.diff(taken)
        assert gaps.max() <= 2 * gaps.min() + 1


def _blocked_at(fraction: float, width: float = 0.05):
    """A 2-D validity function blocked where x (0 -> 1 along the test segment) is within
    ``width`` of ``fraction``."""
    return lambda q: not abs(q[0] - fraction) < width


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.8, 0.97])
def test_a_blocked_segment_is_found_in_a_few_checks_with_the_same_answer(fraction: float) -> None:
    start, goal = np.zeros(2), np.array([1.0, 0.0])
    is_valid = _blocked_at(fraction)
    dense = densify(np.stack([start, goal]), DEFAULT_RESOLUTION)
    sequential = next(k for k, q in enumerate(dense) if not is_valid(q))  # checks to find it
    counted = CountingValidity(is_valid)
    assert straight_line(start, goal, counted, DEFAULT_RESOLUTION) is None
    assert counted.calls <= 16
    if fraction >= 0.2:
        assert sequential > 16  # a scan from the start would have taken more
    counted = CountingValidity(is_valid)
    found = first_invalid(np.stack([start, goal]), counted, DEFAULT_RESOLUTION)
    assert found is not None and not is_valid(found)
    assert counted.calls <= 16


def test_a_valid_path_costs_every_point_once_in_any_order() -> None:
    waypoints = np.array([[0.0, 0.0], [0.5, 0.2], [1.0, 0.0]])
    counted = CountingValidity(lambda q: True)
    assert first_invalid(waypoints, counted, DEFAULT_RESOLUTION) is None
    assert counted.calls == len(densify(waypoints, DEFAULT_RESOLUTION))
    counted = CountingValidity(lambda q: True)
    straight = straight_line(waypoints[0], waypoints[2], counted, DEFAULT_RESOLUTION)
    assert straight is not None
    assert counted.calls == len(densify(waypoints[[0, 2]], DEFAULT_RESOLUTION)) - 2


def test_same_start_and_goal_is_a_trivial_path() -> None:
    problem = wall(7)
    path = OmplRRTConnect().plan(
        problem.start,
        problem.start,
        lower=problem.lower,
        upper=problem.upper,
        is_valid=problem.is_valid,
        seed=1,
        time_budget_s=1.0,
    )
    assert path.length == 0.0


def test_enclosed_goal_is_no_path() -> None:
    started = time.monotonic()
    with pytest.raises(NoPathFound) as caught:
        plan(enclosed_goal(7), budget=60.0, max_checks=50_000)
    assert caught.value.reason == "no_path"
    assert caught.value.code == "geometric_failure"
    assert time.monotonic() - started < 30.0


@pytest.mark.parametrize("problem", [zigzag(14), enclosed_goal(14)], ids=lambda p: p.name)
def test_tiny_budget_is_timeout(problem: ToyProblem) -> None:
    with pytest.raises(NoPathFound) as caught:
        plan(problem, budget=0.002)
    assert caught.value.reason == "timeout"
    assert not isinstance(caught.value, MotionCancelled)


def test_cancel_event_stops_planning() -> None:
    problem = enclosed_goal(14)
    cancel = threading.Event()
    timer = threading.Timer(0.2, cancel.set)
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(MotionCancelled) as caught:
            OmplRRTConnect(max_checks=10**9).plan(
                problem.start,
                problem.goal,
                lower=problem.lower,
                upper=problem.upper,
                is_valid=problem.is_valid,
                seed=3,
                time_budget_s=60.0,
                cancel=cancel,
            )
    finally:
        timer.cancel()
    assert caught.value.reason == "timeout"
    assert time.monotonic() - started < 5.0


def test_cancel_already_set_stops_before_searching() -> None:
    problem = zigzag(7)
    cancel = threading.Event()
    cancel.set()
    with pytest.raises(MotionCancelled):
        OmplRRTConnect().plan(
            problem.start,
            problem.goal,
            lower=problem.lower,
            upper=problem.upper,
            is_valid=problem.is_valid,
            seed=3,
            time_budget_s=10.0,
            cancel=cancel,
        )


@pytest.mark.parametrize("which", ["start", "goal"])
def test_invalid_endpoint_is_named(which: str) -> None:
    problem = wall(7)
    blocked = np.zeros(7)  # inside the wall
    start, goal = (blocked, problem.goal) if which == "start" else (problem.start, blocked)
    with pytest.raises(InvalidEndpoint) as caught:
        OmplRRTConnect().plan(
            start,
            goal,
            lower=problem.lower,
            upper=problem.upper,
            is_valid=problem.is_valid,
            seed=1,
            time_budget_s=1.0,
        )
    assert caught.value.which == which
    assert which in caught.value.message
    assert caught.value.reason == "collision"


def test_endpoint_outside_limits_is_named() -> None:
    problem = wall(7)
    goal = problem.goal.copy()
    goal[3] = 4.0
    with pytest.raises(InvalidEndpoint, match="joint 3") as caught:
        OmplRRTConnect().plan(
            problem.start,
            goal,
            lower=problem.lower,
            upper=problem.upper,
            is_valid=problem.is_valid,
            seed=1,
            time_budget_s=1.0,
        )
    assert caught.value.which == "goal"


def test_validity_error_propagates() -> None:
    problem = zigzag(7)
    calls = 0

    def flaky(q: np.ndarray) -> bool:
        nonlocal calls
        calls += 1
        if calls > 500:
            raise RuntimeError("checker broke")
        return problem.is_valid(q)

    with pytest.raises(RuntimeError, match="checker broke"):
        OmplRRTConnect().plan(
            problem.start,
            problem.goal,
            lower=problem.lower,
            upper=problem.upper,
            is_valid=flaky,
            seed=1,
            time_budget_s=10.0,
        )


def test_same_seed_same_path_in_one_process() -> None:
    problem = zigzag(7)
    first = plan(problem, seed=11)
    plan(problem, seed=12)  # other OMPL objects created in between change nothing
    again = plan(problem, seed=11)
    np.testing.assert_array_equal(first.waypoints, again.waypoints)
    other = plan(problem, seed=12)
    assert not np.array_equal(first.waypoints, other.waypoints)


def test_concurrent_plans_stay_reproducible() -> None:
    problem = zigzag(7)
    expected = plan(problem, seed=5).waypoints
    results: list[np.ndarray] = []

    def worker() -> None:
        results.append(plan(problem, seed=5).waypoints)

    threads = [threading.Thread(target=worker) for _ in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert len(results) == 3
    for waypoints in results:
        np.testing.assert_array_equal(waypoints, expected)


_CHILD = """
import json, sys
from baton.service.geometric.ompl_motion import OmplRRTConnect
from tests.service.geometric.toy_problems import zigzag
p = zigzag(7)
def run(seed):
    return OmplRRTConnect().plan(p.start, p.goal, lower=p.lower, upper=p.upper,
        is_valid=p.is_valid, seed=seed, time_budget_s=10.0).waypoints
run(int(sys.argv[1]))  # an unrelated plan first
print(json.dumps([[float(x).hex() for x in row] for row in run(11)]))
"""


def test_same_seed_same_path_across_processes() -> None:
    expected = [[float(x).hex() for x in row] for row in plan(zigzag(7), seed=11).waypoints]
    for warmup_seed in ("1", "2"):
        out = subprocess.run(
            [sys.executable, "-c", _CHILD, warmup_seed],
            cwd=REPO,
            capture_output=True,
            text=True,
            timeout=120,
            check=True,
        )
        assert json.loads(out.stdout) == expected


def test_failure_reasons_are_cartesian_reasons() -> None:
    assert set(get_args(MotionFailureReason)) <= set(get_args(FailureReason))
    assert issubclass(NoPathFound, GeometricFailure)


def test_ompl_seed_is_valid_for_any_int() -> None:
    for seed in (0, 1, -1, 2**32 - 2, 2**32 - 1, 2**70):
        assert 1 <= ompl_seed(seed) <= 2**32 - 1


def test_densify_steps_are_at_most_resolution() -> None:
    points = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.35]])
    dense = densify(points, 0.1)
    steps = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    assert np.all(steps <= 0.1 + 1e-12)
    assert dense.shape[0] == 1 + 10 + 4
    np.testing.assert_array_equal(dense[[0, 10, -1]], points)


def test_the_deadline_holds_inside_rrtconnects_connect_loop() -> None:
    # RRTConnect's connect loop ("extend until trapped") does not consult the termination
    # condition; with a short range in a wide free region and a slow validity check it ran on
    # far past the budget. Past the deadline every state is invalid, which traps it at once.
    problem = free(2)  # but a small box on the straight line, near the start

    def slow(q: np.ndarray) -> bool:
        time.sleep(0.001)  # a slow collision check: one connect loop takes ~0.2-0.5 s
        return not (abs(q[0] + 1.35) < 0.05 and abs(q[1]) < 0.05)

    worst = 0.0
    for seed in range(3):
        started = time.monotonic()
        with pytest.raises(NoPathFound) as caught:
            OmplRRTConnect(range=0.01).plan(
                problem.start,
                problem.goal,
                lower=problem.lower,
                upper=problem.upper,
                is_valid=slow,
                seed=seed,
                time_budget_s=0.05,
            )
        assert caught.value.reason == "timeout"
        worst = max(worst, time.monotonic() - started)
    assert worst < 0.05 + 0.1, f"a 0.05 s budget took {worst:.3f} s"


def _plan_with(problem: ToyProblem, is_valid: object, check_budget: int | None) -> JointPath:
    return OmplRRTConnect().plan(
        problem.start,
        problem.goal,
        lower=problem.lower,
        upper=problem.upper,
        is_valid=is_valid,  # type: ignore[arg-type]
        seed=11,
        time_budget_s=60.0,
        check_budget=check_budget,
    )


def test_check_budget_exhausted_is_no_path_naming_the_budget() -> None:
    with pytest.raises(NoPathFound) as caught:
        _plan_with(enclosed_goal(7), enclosed_goal(7).is_valid, 3_000)
    assert caught.value.reason == "no_path"
    assert "3000 validity checks" in caught.value.message
    assert caught.value.details["validity_checks"] <= 3_000 + 20  # one extension past it


def test_a_slow_machine_plans_the_same_path() -> None:
    """Budgets are counted in checks: a validity check made 20x slower (a busy machine)
    yields the very same path for the same seed."""
    problem = zigzag(7)

    def slow(q: np.ndarray) -> bool:
        until = time.perf_counter() + 20e-6
        while time.perf_counter() < until:
            pass
        return problem.is_valid(q)

    fast_path = _plan_with(problem, problem.is_valid, 20_000)
    slow_path = _plan_with(problem, slow, 20_000)
    np.testing.assert_array_equal(fast_path.waypoints, slow_path.waypoints)
    assert fast_path.stats is not None and slow_path.stats is not None
    assert fast_path.stats.validity_checks == slow_path.stats.validity_checks


def test_check_budget_must_be_positive() -> None:
    with pytest.raises(ValueError, match="check_budget"):
        _plan_with(wall(2), wall(2).is_valid, 0)


def test_weighted_densify_spaces_steps_by_the_weighted_length() -> None:
    weights = np.array([1.0, 0.25])
    dense = densify(np.array([[0.0, 0.0], [0.1, 1.0]]), 0.1, weights)
    steps = np.linalg.norm(np.diff(dense, axis=0) * weights, axis=1)
    assert len(dense) == 1 + int(np.ceil(np.hypot(0.1, 0.25) / 0.1))  # 3 steps, not 11
    assert np.all(steps <= 0.1 + 1e-12)
    np.testing.assert_array_equal(dense[-1], [0.1, 1.0])


@pytest.mark.parametrize("weights", [[1.0], [1.0, 0.0], [1.0, 1.5], [1.0, float("nan")]])
def test_weights_out_of_range_are_refused(weights: list[float]) -> None:
    with pytest.raises(ValueError, match=r"weights must be 2 numbers in \(0, 1\]"):
        densify(np.zeros((2, 2)), 0.1, np.array(weights))


@pytest.mark.parametrize("problem", [wall(2), zigzag(7)], ids=lambda p: p.name)
def test_a_weighted_plan_is_exact_and_valid_at_its_weighted_resolution(
    problem: ToyProblem,
) -> None:
    weights = np.linspace(1.0, 0.2, problem.start.size)
    path = plan(problem, weights=weights)
    assert path.stats is not None and path.stats.method == "rrt_connect"
    np.testing.assert_array_equal(path.start, problem.start)
    np.testing.assert_array_equal(path.goal, problem.goal)
    assert first_invalid(path.waypoints, problem.is_valid, DEFAULT_RESOLUTION, weights) is None
    assert np.all(path.waypoints >= problem.lower) and np.all(path.waypoints <= problem.upper)
