"""Benchmark: ``baton demo --trials N`` (random start/target pairs, planned and executed in
MuJoCo), end to end.

Run: ``python -m tests.benchmarks.bench_demo [--scene vito] [--db DB] [--trials 50] [--seed 0]
[--faces any|same] [--servo-ab] [--check]`` (``--scene S``: the scene's own database, from its
``demo.yaml``, unless ``--db``; random pairs rest on its surfaces as the database's placements
say). ``--servo-ab``: the same pairs again with the executor's servo off (``--no-servo``), the
final pose errors of both runs side by side; the floors are read from the first run (servo on). Runs the
demo as a user does (a subprocess, ``--json --no-record``; its progress goes to stderr) and
prints, over ALL drawn pairs (a pair is skipped only when no semantic path exists between its
states, decided by the semantic planner alone):
- planning success: pairs the planner returned a plan for / counted pairs (every planner
  error code, client error and reset failure counts as a failure);
- execution success: pairs executed within tolerance / planned pairs;
- end-to-end success: their product (successes / counted pairs);
- every failure with its stage and reason; the final pose error of the successes; planning
  time over all counted pairs (one planner process for the whole run: warm, its caches fill
as pairs run; the first pair is cold); the real-time factor
  of execution (total simulated / total wall time of every executed plan).
Floors (issue 14: >= 98 % of pairs; real-time factor >= 3x) set the exit code: 0 when all
hold, 1 otherwise, 2 when the demo produced no JSON. ``--check``: 5 trials, the same floors.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from typing import Any

import numpy as np

from tests.benchmarks.floors import Floor, report_floors

SUCCESS_FLOOR = 0.98
RTF_FLOOR = 3.0
CHECK_TRIALS = 5


def _pct(rate: float | None) -> str:
    return "n/a" if rate is None else f"{rate * 100:.1f} %"


def report(doc: dict[str, Any], trials: int, seed: int, wall: float) -> list[Floor]:
    s = doc["summary"]
    print(
        f"baton demo --scene {doc['scene']} --trials {trials} --seed {seed} (database "
        f"{doc['database']}): {wall:.1f} s wall in total"
    )
    print(
        f"pairs: {s['pairs_drawn']} drawn, {s['skipped_no_semantic_path']} skipped (no semantic "
        f"path), {s['counted']} counted"
    )
    print(f"planning success:   {s['planned']}/{s['counted']} = {_pct(s['planning_success_rate'])}")
    print(
        f"execution success:  {s['succeeded']}/{s['planned']} = "
        f"{_pct(s['execution_success_rate'])} (of planned pairs)"
    )
    print(
        f"end-to-end success: {s['succeeded']}/{s['counted']} = {_pct(s['success_rate'])} "
        f"(planning x execution)"
    )
    runs = [r for r in doc["experiments"] if not r["skipped"]]
    ok = [r for r in runs if r["success"]]
    if ok:
        pos = np.array([r["position_error_m"] for r in ok]) * 1000
        ang = np.degrees([r["orientation_error_rad"] for r in ok])
        print(
            f"final pose error (successes): position median {np.median(pos):.2f} mm, max "
            f"{pos.max():.2f} mm; orientation median {np.median(ang):.2f} deg, max "
            f"{ang.max():.2f} deg"
        )
    if runs:
        plan = np.array([r["planning_s"] for r in runs])
        print(
            f"planning time, all {len(runs)} counted pairs, warm (one planner): median {np.median(plan):.2f} s, "
            f"p90 {np.percentile(plan, 90):.2f} s, max {plan.max():.2f} s"
        )
    planned = [r for r in runs if r["planned"]]
    if planned:
        sim = np.array([r["execution_sim_s"] for r in planned])
        ew = np.array([r["execution_wall_s"] for r in planned])
        print(
            f"execution per planned pair: median {np.median(sim):.1f} s simulated, "
            f"{np.median(ew):.2f} s wall"
        )
        print(f"replans: {sum(r['replans'] for r in planned)} in {len(planned)} planned pairs")
    for f in s["failures"]:
        print(
            f"  {f['stage']} failure {f['name']} ({f['description']}): {f['outcome']}: "
            f"{f['message'][:300]}"
        )
    rtf = s["real_time_factor"]
    return [
        Floor("end-to-end success", s["success_rate"], ">=", SUCCESS_FLOOR, "{:.3f}"),
        Floor("real-time factor", rtf if rtf is not None else 0.0, ">=", RTF_FLOOR, "{:.1f}x"),
    ]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=None, help="scene (default: baton demo's, vito)")
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--db", default=None, help="database (default: the scene's)")
    parser.add_argument("--faces", choices=("any", "same"), default="any")
    parser.add_argument(
        "--servo-ab", action="store_true", help="also run the same pairs with --no-servo"
    )
    parser.add_argument("--check", action="store_true", help=f"{CHECK_TRIALS} trials, floors")
    args = parser.parse_args(argv)
    trials = CHECK_TRIALS if args.check else args.trials
    cmd = [sys.executable, "-m", "baton.cli", "demo", "--json", "--no-record"]
    cmd += ["--trials", str(trials), "--seed", str(args.seed), "--faces", args.faces]
    if args.scene is not None:
        cmd += ["--scene", args.scene]
    if args.db is not None:
        cmd += ["--db", args.db]
    ran = _demo(cmd)
    if ran is None:
        return 2
    doc, wall = ran
    floors = report(doc, trials, args.seed, wall)
    if args.servo_ab:
        off = _demo([*cmd, "--no-servo"])
        if off is None:
            return 2
        print("the same pairs, the servo on and off, side by side:")
        for name, run in (("servo on ", doc), ("servo off", off[0])):
            print(f"  {name}: {_errors(run)}")
    return report_floors(floors)


def _demo(cmd: list[str]) -> tuple[dict[str, Any], float] | None:
    """The demo's JSON document and its wall time; None (said) when it printed none."""
    started = time.perf_counter()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, text=True, check=False)
    wall = time.perf_counter() - started
    try:
        return json.loads(done.stdout), wall
    except json.JSONDecodeError:
        print(f"baton demo exited {done.returncode} without JSON (its stderr is above)")
        return None


def _errors(doc: dict[str, Any]) -> str:
    """Success and the final position errors of one run, in a line."""
    s = doc["summary"]
    ok = [r for r in doc["experiments"] if not r["skipped"] and r["success"]]
    if not ok:
        return f"{s['succeeded']}/{s['counted']} succeeded"
    pos = np.array([r["position_error_m"] for r in ok]) * 1000
    return (
        f"{s['succeeded']}/{s['counted']} succeeded; final position error median "
        f"{np.median(pos):.2f} mm, p90 {np.percentile(pos, 90):.2f} mm, max {pos.max():.2f} mm"
    )


if __name__ == "__main__":
    sys.exit(main())
