"""Benchmark: OMPL RRTConnect (+ simplification + dense re-check) on joint-space problems.

Run: ``python -m tests.benchmarks.bench_motion [--runs 30]``. Prints, per problem, the
median and p90 wall time of ``OmplRRTConnect.plan`` and of the validity checks it made,
the mean cost of one check, the waypoints after simplification and the time
parametrisation's duration (vmax 1.5 rad/s, amax 3 rad/s^2).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from baton.service.geometric.ompl_motion import OmplRRTConnect
from baton.service.geometric.timing import time_parametrize
from tests.service.geometric.toy_problems import ToyProblem, wall, zigzag

Vector = np.ndarray


@dataclass(frozen=True)
class Case:
    name: str
    start: Vector
    goal: Vector
    lower: Vector
    upper: Vector
    is_valid: Callable[[Vector], bool]


def toy_case(problem: ToyProblem) -> Case:
    return Case(
        problem.name, problem.start, problem.goal, problem.lower, problem.upper, problem.is_valid
    )


def run_case(case: Case, runs: int, budget: float) -> None:
    planner = OmplRRTConnect()
    times, checks, waypoints, durations = [], [], [], []
    failures = 0
    for seed in range(runs):
        started = time.perf_counter()
        try:
            path = planner.plan(
                case.start,
                case.goal,
                lower=case.lower,
                upper=case.upper,
                is_valid=case.is_valid,
                seed=seed,
                time_budget_s=budget,
            )
        except Exception:  # a failed run is counted, not fatal, in a benchmark
            failures += 1
            continue
        times.append(time.perf_counter() - started)
        assert path.stats is not None
        checks.append(path.stats.validity_checks)
        waypoints.append(path.waypoints.shape[0])
        durations.append(time_parametrize(path, 1.5, 3.0).duration)
    q = np.tile(case.start, (2000, 1))
    started = time.perf_counter()
    for row in q:
        case.is_valid(row)
    per_check_us = (time.perf_counter() - started) / len(q) * 1e6
    if not times:
        print(f"{case.name:<16} all {runs} runs failed")
        return
    t = np.array(times) * 1e3
    c = np.array(checks)
    print(
        f"{case.name:<16} runs {runs:3d} fail {failures:2d} | plan ms median {np.median(t):8.1f}"
        f" p90 {np.percentile(t, 90):8.1f} | checks median {np.median(c):8.0f}"
        f" p90 {np.percentile(c, 90):8.0f} | check {per_check_us:5.1f} us"
        f" | waypoints median {np.median(waypoints):3.0f} | motion s median {np.median(durations):5.2f}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--budget", type=float, default=10.0)
    args = parser.parse_args()
    cases = [toy_case(p) for p in (wall(7), zigzag(7), wall(14), zigzag(14))]
    print(f"OmplRRTConnect, resolution 0.01 rad, seeds 0..{args.runs - 1}")
    for case in cases:
        run_case(case, args.runs, args.budget)


if __name__ == "__main__":
    main()
