"""Cartesian planning benchmark (issue 4).

    python -m tests.benchmarks.bench_cartesian [--runs 10] [--pairs 20]

Plans the paper's experiments 1 and 2 (``--runs`` seeds each, the feasibility cache cleared
before every run so each is a cold plan, then once more warm) and ``--pairs`` random
feasible start/target pairs on the Vito scene, and prints planning time p50/p90, the share
of time in IK, collision checking and motion planning, and the success rate.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict
from collections.abc import Callable
from typing import Any

import numpy as np

from baton.demo.experiments import default_database, paper_experiments, random_pair
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric import ompl_motion, scene_robot
from baton.service.planner import Planner

TIMERS: dict[str, float] = defaultdict(float)


def _timed(name: str, fn: Callable[..., Any]) -> Callable[..., Any]:
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            TIMERS[name] += time.perf_counter() - t0

    return wrapper


def _instrument() -> None:
    """Accumulate time in IK, in collision checks and in motion planning."""
    robot = scene_robot.SceneRobot
    robot.solve_ik = _timed("ik", robot.solve_ik)  # type: ignore[method-assign]
    original_validity = robot.validity

    def validity(self: Any, *args: Any, **kwargs: Any) -> Callable[[Any], bool]:
        return _timed("collision", original_validity(self, *args, **kwargs))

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
    return (
        reply.ok,
        elapsed,
        dict(TIMERS),
        "" if reply.ok else f"{reply.error.code}: {reply.error.message}",
    )  # type: ignore[union-attr]


def _report(name: str, rows: list[tuple[bool, float, dict[str, float], str]]) -> None:
    times = [r[1] for r in rows]
    ok = sum(r[0] for r in rows)
    total = sum(times) or 1.0
    shares = {k: sum(r[2].get(k, 0.0) for r in rows) / total for k in ("ik", "collision", "motion")}
    print(
        f"{name:<22} runs {len(rows):>3}  success {ok:>3}/{len(rows):<3} ({100 * ok / len(rows):5.1f}%)  "
        f"p50 {statistics.median(times):6.3f} s  p90 {_percentile(times, 0.9):6.3f} s  "
        f"IK {100 * shares['ik']:4.1f}%  collision {100 * shares['collision']:4.1f}%  "
        f"motion planning (incl. its checks) {100 * shares['motion']:4.1f}%"
    )
    for r in rows:
        if not r[0]:
            print(f"    failure: {r[3][:160]}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--pairs", type=int, default=20)
    args = parser.parse_args()
    _instrument()
    t0 = time.perf_counter()
    planner = build_planner(default_database(), "vito")
    print(f"planner with the vito scene loaded in {time.perf_counter() - t0:.2f} s")
    for exp in paper_experiments():
        cold = [
            _run(planner, exp.start_pose, exp.target_pose, seed, cold=True)
            for seed in range(args.runs)
        ]
        _report(f"{exp.name} (cold)", cold)
        warm = [
            _run(planner, exp.start_pose, exp.target_pose, seed, cold=False)
            for seed in range(args.runs)
        ]
        _report(f"{exp.name} (warm)", warm)
    rng = np.random.default_rng(2026)
    workspaces = [w for w in planner.database.workspaces if w.polygon is not None]
    rows = []
    for i in range(args.pairs):
        pair = random_pair(rng, workspaces, index=i)
        rows.append(_run(planner, pair.start_pose, pair.target_pose, i, cold=False))
    _report("random feasible pairs", rows)
    print("floors: experiment 1 and 2 p50 <= 2 s each; success >= 95% on feasible random pairs")


if __name__ == "__main__":
    main()
