"""Benchmark: OMPL RRTConnect (+ simplification + dense re-check) on joint-space problems.

Run: ``python -m tests.benchmarks.bench_motion [--runs 30] [--check]``. Prints, per problem,
over ALL runs (seeds 0..runs-1; a failed run counts with the time it took to fail): the
success count, the median and p90 wall time of ``OmplRRTConnect.plan``; over the successful
runs: the validity checks made, the waypoints after simplification and the time
parametrisation's duration (vmax 1.5 rad/s, amax 3 rad/s^2); the mean cost of one check; and
every failure's reason. The issues set no speed floor for these toy problems; they are all
solvable, so the exit code is 1 when any run failed, 0 otherwise. ``--check``: 5 runs.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from baton.cli.progress import Progress, progress
from baton.schemas.errors import BatonError
from baton.service.geometric.ompl_motion import OmplRRTConnect
from baton.service.geometric.timing import time_parametrize
from tests.benchmarks.floors import Floor, report_floors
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


def run_case(case: Case, runs: int, budget: float, bar: Progress) -> int:
    """Print the case's figures; returns the number of failed runs."""
    planner = OmplRRTConnect()
    times, checks, waypoints, durations = [], [], [], []
    failures: list[str] = []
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
        except BatonError as exc:  # a failed run is counted (time and reason), not fatal
            times.append(time.perf_counter() - started)
            failures.append(f"seed {seed}: {exc.code}: {exc.message[:120]}")
            bar.advance(1, case.name)
            continue
        times.append(time.perf_counter() - started)
        bar.advance(1, case.name)
        assert path.stats is not None
        checks.append(path.stats.validity_checks)
        waypoints.append(path.waypoints.shape[0])
        durations.append(time_parametrize(path, 1.5, 3.0).duration)
    q = np.tile(case.start, (2000, 1))
    started = time.perf_counter()
    for row in q:
        case.is_valid(row)
    per_check_us = (time.perf_counter() - started) / len(q) * 1e6
    t = np.array(times) * 1e3
    ok = runs - len(failures)
    line = (
        f"{case.name:<16} runs {runs:3d} ok {ok:3d} failed {len(failures):2d} | all runs: plan ms "
        f"median {np.median(t):8.1f} p90 {np.percentile(t, 90):8.1f} | check {per_check_us:5.1f} us"
    )
    if checks:
        c = np.array(checks)
        line += (
            f" | successes: checks median {np.median(c):8.0f} p90 {np.percentile(c, 90):8.0f}"
            f" waypoints median {np.median(waypoints):3.0f} motion s median "
            f"{np.median(durations):5.2f}"
        )
    print(line)
    for f in failures:
        print(f"    failed {f}")
    return len(failures)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--budget", type=float, default=10.0)
    parser.add_argument("--check", action="store_true", help="5 runs; exit 1 on any failure")
    args = parser.parse_args(argv)
    runs = 5 if args.check else args.runs
    cases = [toy_case(p) for p in (wall(7), zigzag(7), wall(14), zigzag(14))]
    print(f"OmplRRTConnect, resolution 0.01 rad, seeds 0..{runs - 1}")
    failed = 0
    with progress("bench_motion runs", runs * len(cases)) as bar:
        for case in cases:
            failed += run_case(case, runs, args.budget, bar)
    total = runs * len(cases)
    print(f"success: {total - failed}/{total} runs (every toy problem is solvable)")
    return report_floors([Floor("failed runs (all solvable)", failed, "<=", 0, "{:.0f}")])


if __name__ == "__main__":
    sys.exit(main())
