"""Cartesian planning benchmark (issues 4, 12, 15).

    python -m tests.benchmarks.bench_cartesian [--runs 10] [--pairs 20] [--busy 1] [--check]

Plans, in one process on the Vito scene:
- the paper's experiments 1 and 2, ``--runs`` seeds each, COLD (the pose memory and the
  failed-arc cache cleared before every run), then the same seeds WARM (caches kept);
- ``--pairs`` random start/target pairs (both upright or both lying, two different
  workspaces), COLD (caches cleared before each pair), then the same pairs WARM (after every
  run above has filled the pose memory: what a long-running service sees).
Every row is over ALL its runs: success = plans returned / runs, p50/p90 of every run's
planning time (failed runs included); "checks p50": the median number of validity checks per
plan (independent of machine load, unlike the times). Time shares do not overlap: each is the time spent in
that kind of work and not in a nested one (collision checks made inside OMPL or inside IK
count as collision only); "other" is the rest (semantic search, steps, bookkeeping).
The cold experiments run once more with one check step in radians for every joint
(``geometric.per_link_resolution: false``), and the checks of both are printed side by side.
Floors (issue 12, which tightens issue 4's 2 s / 95 %) set the exit code: experiment 1 cold
p50 <= 0.30 s and p90 <= 0.6 s, experiment 2 cold p50 <= 0.05 s, random pairs (cold)
success >= 99 % (issue 12 asks for >= 100 pairs). ``--check``: 2 runs, 5 pairs, same floors.
``--busy N``: N other processes spin at 100 % for the whole run (``busy.py``), the load under
which issue 12 asks the floors to hold too; their CPU time is printed at the end.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import threading
import time
from collections import defaultdict
from collections.abc import Callable
from typing import Any

import numpy as np

from baton.cli.progress import progress
from baton.demo.experiments import default_database, paper_experiments, random_pair
from baton.demo.resting import RestingPlaces
from baton.scenes.loader import load_scene
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric import ompl_motion, scene_robot
from baton.service.geometric.settings import GeometricSettings
from baton.service.planner import Planner
from tests.benchmarks.busy import busy_processes
from tests.benchmarks.floors import Floor, report_floors

SHARES = ("ik", "collision", "motion")
TIMERS: dict[str, float] = defaultdict(float)
CHECKS = "validity checks"
"""Key in ``TIMERS`` of the validity checks counted (not timed) during one plan."""
_STACK = threading.local()


def _timed(name: str, fn: Callable[..., Any]) -> Callable[..., Any]:
    """``fn`` timed into ``TIMERS[name]``, exclusive of timed calls nested inside it."""

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        stack: list[float] = _STACK.__dict__.setdefault("frames", [])
        stack.append(0.0)  # time of nested timed calls
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            elapsed = time.perf_counter() - t0
            nested = stack.pop()
            TIMERS[name] += elapsed - nested
            if stack:
                stack[-1] += elapsed

    return wrapper


def _instrument() -> None:
    """Accumulate exclusive time in IK, in collision checks and in motion planning."""
    robot = scene_robot.SceneRobot
    robot.solve_ik = _timed("ik", robot.solve_ik)  # type: ignore[method-assign]
    original_validity = robot.validity

    def validity(self: Any, *args: Any, **kwargs: Any) -> Callable[[Any], bool]:
        timed = _timed("collision", original_validity(self, *args, **kwargs))

        def counted(q: Any) -> bool:
            TIMERS[CHECKS] += 1
            return bool(timed(q))

        return counted

    robot.validity = validity  # type: ignore[method-assign]
    ompl_motion.OmplRRTConnect.plan = _timed("motion", ompl_motion.OmplRRTConnect.plan)  # type: ignore[method-assign]


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def _run(
    planner: Planner, start: Pose, target: Pose, seed: int, cold: bool
) -> tuple[bool, float, dict[str, float], str]:
    if cold:
        planner.cartesian.cache.poses.poses.clear()  # type: ignore[union-attr]
        planner.cartesian.cache.failed_arcs.clear()  # type: ignore[union-attr]
    TIMERS.clear()
    request = PlanRequest(
        object="cylinder",
        start=Endpoint(pose=start),
        target=Endpoint(pose=target),
        level="cartesian",
        seed=seed,
    )
    t0 = time.perf_counter()
    reply = planner.plan(request)
    elapsed = time.perf_counter() - t0
    why = "" if reply.error is None else f"{reply.error.code}: {reply.error.message}"
    return reply.ok, elapsed, dict(TIMERS), why


Row = tuple[bool, float, dict[str, float], str]


def _report(name: str, rows: list[Row]) -> dict[str, float]:
    times = [r[1] for r in rows]
    ok = sum(r[0] for r in rows)
    total = sum(times) or 1.0
    shares = {k: sum(r[2].get(k, 0.0) for r in rows) / total for k in SHARES}
    other = max(0.0, 1.0 - sum(shares.values()))
    p50, p90 = statistics.median(times), _percentile(times, 0.9)
    checks = statistics.median(r[2].get(CHECKS, 0.0) for r in rows)
    print(
        f"{name:<38} runs {len(rows):>3}  success {ok:>3}/{len(rows):<3} "
        f"({100 * ok / len(rows):5.1f}%)  p50 {p50:6.3f} s  p90 {p90:6.3f} s  "
        f"checks p50 {checks:7.0f}  "
        f"IK {100 * shares['ik']:4.1f}%  collision {100 * shares['collision']:4.1f}%  "
        f"OMPL (without its checks) {100 * shares['motion']:4.1f}%  other {100 * other:4.1f}%"
    )
    for r in rows:
        if not r[0]:
            print(f"    failure: {r[3][:160]}")
    return {"p50": p50, "p90": p90, "success": ok / len(rows), "checks": checks}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--pairs", type=int, default=20)
    parser.add_argument("--check", action="store_true", help="2 runs, 5 pairs; floors")
    parser.add_argument(
        "--busy", type=int, default=0, help="other processes spinning during the run"
    )
    args = parser.parse_args(argv)
    if args.busy < 0:
        parser.error("--busy: a count of processes, 0 or more")
    with busy_processes(args.busy):
        return _main(args)


def _main(args: argparse.Namespace) -> int:
    runs, n_pairs = (2, 5) if args.check else (args.runs, args.pairs)
    if args.busy:
        print(f"with {args.busy} other busy process(es) spinning for the whole run")
    _instrument()
    t0 = time.perf_counter()
    planner = build_planner(default_database(), "vito")
    print(f"planner with the vito scene loaded in {time.perf_counter() - t0:.2f} s")
    rng = np.random.default_rng(2026)
    places = RestingPlaces(planner.database, load_scene("vito"), "cylinder")
    pairs = [random_pair(rng, places, index=i) for i in range(n_pairs)]
    rows: dict[str, dict[str, float]] = {}
    with progress("bench_cartesian plans", 6 * runs + 2 * n_pairs) as bar:

        def run_all(
            name: str, jobs: list[tuple[Pose, Pose, int]], cold: bool, on: Planner = planner
        ) -> None:
            results = []
            for start, target, seed in jobs:
                results.append(_run(on, start, target, seed, cold=cold))
                bar.advance(1, name)
            rows[name] = _report(name, results)

        for exp in paper_experiments():
            jobs = [(exp.start_pose, exp.target_pose, seed) for seed in range(runs)]
            run_all(f"{exp.name} (cold)", jobs, cold=True)
            run_all(f"{exp.name} (warm)", jobs, cold=False)
        jobs = [(p.start_pose, p.target_pose, i) for i, p in enumerate(pairs)]
        run_all("random pairs (cold)", jobs, cold=True)
        run_all(f"random pairs (warm, after {4 * runs + n_pairs} runs)", jobs, cold=False)
        # the same cold experiments with one step in radians for every joint, side by side
        fixed = build_planner(
            default_database(), "vito", GeometricSettings(per_link_resolution=False)
        )
        for exp in paper_experiments():
            jobs = [(exp.start_pose, exp.target_pose, seed) for seed in range(runs)]
            run_all(f"{exp.name} (cold, fixed resolution)", jobs, cold=True, on=fixed)
    for exp in paper_experiments():
        per_link = rows[f"{exp.name} (cold)"]["checks"]
        fixed_checks = rows[f"{exp.name} (cold, fixed resolution)"]["checks"]
        print(
            f"{exp.name} cold checks p50, per-link / fixed resolution: {per_link:.0f} / "
            f"{fixed_checks:.0f} = x{per_link / max(fixed_checks, 1.0):.3f}"
        )
    e1, e2, rp = (
        rows["experiment-1 (cold)"],
        rows["experiment-2 (cold)"],
        rows["random pairs (cold)"],
    )
    return report_floors(
        [
            Floor("experiment 1 cold p50 s (issue 12)", e1["p50"], "<=", 0.30, "{:.3f}"),
            Floor("experiment 1 cold p90 s (issue 12)", e1["p90"], "<=", 0.60, "{:.3f}"),
            Floor("experiment 2 cold p50 s (issue 12)", e2["p50"], "<=", 0.05, "{:.3f}"),
            Floor(
                f"random pairs cold success, {n_pairs} pairs (issue 12)",
                rp["success"],
                ">=",
                0.99,
                "{:.3f}",
            ),
        ]
    )


if __name__ == "__main__":
    sys.exit(main())
