"""Benchmark: ``baton demo --trials N`` (random feasible start/target pairs, executed in MuJoCo).

Run: ``python -m tests.benchmarks.bench_demo [--trials 50] [--seed 0]``. Runs the demo as a
user does (a subprocess, ``--json --no-record``) and prints: the success rate over the pairs
the planner found feasible (and how many were infeasible), the final pose error of the
successful runs (median, max), planning time (median, p90), execution simulated time and wall
time per run (median) and the real-time factor (total simulated / total wall time of
execution). Floors: success >= 90 % of feasible pairs, real-time factor >= 3x.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time

import numpy as np

SUCCESS_FLOOR = 0.90
RTF_FLOOR = 3.0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    cmd = [
        sys.executable,
        "-m",
        "baton.cli",
        "demo",
        "--json",
        "--no-record",
        "--trials",
        str(args.trials),
        "--seed",
        str(args.seed),
    ]
    started = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - started
    try:
        doc = json.loads(done.stdout)
    except json.JSONDecodeError:
        print(f"baton demo exited {done.returncode} without JSON:\n{done.stderr[-3000:]}")
        return 2
    runs = doc["experiments"]
    feasible = [r for r in runs if r["feasible"]]
    ok = [r for r in feasible if r["success"]]
    rate = len(ok) / len(feasible) if feasible else 0.0
    print(f"baton demo --trials {args.trials} --seed {args.seed}: {wall:.1f} s wall in total")
    print(
        f"success: {len(ok)}/{len(feasible)} feasible pairs = {rate * 100:.1f} % "
        f"(floor {SUCCESS_FLOOR * 100:.0f} %); {len(runs) - len(feasible)} infeasible pair(s) skipped"
    )
    if ok:
        pos = np.array([r["position_error_m"] for r in ok]) * 1000
        ang = np.degrees([r["orientation_error_rad"] for r in ok])
        print(
            f"final pose error: position median {np.median(pos):.2f} mm, max {pos.max():.2f} mm; "
            f"orientation median {np.median(ang):.2f} deg, max {ang.max():.2f} deg"
        )
    if feasible:
        plan = np.array([r["planning_s"] for r in feasible])
        sim = np.array([r["execution_sim_s"] for r in feasible])
        ew = np.array([r["execution_wall_s"] for r in feasible])
        print(
            f"planning: median {np.median(plan):.2f} s, p90 {np.percentile(plan, 90):.2f} s, "
            f"max {plan.max():.2f} s"
        )
        print(
            f"execution per run: median {np.median(sim):.1f} s simulated, "
            f"{np.median(ew):.2f} s wall"
        )
        rtf = sim.sum() / ew.sum() if ew.sum() > 0 else math.inf
        print(f"real-time factor: {rtf:.1f}x (floor {RTF_FLOOR:g}x)")
        replans = sum(r["replans"] for r in feasible)
        print(f"replans: {replans} in {len(feasible)} runs")
    for r in feasible:
        if not r["success"]:
            print(
                f"  failed {r['name']} ({r['description']}): {r['outcome']}: {r['message'][:300]}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
