"""Backtracking benchmark (issue 12: reuse of feasible sub-motions across rounds).

    python -m tests.benchmarks.bench_backtracking [--pairs 40] [--check]

For shipped worlds whose plans backtrack (a grasp or placement the semantic graph allows is
ruled out geometrically, the arc filtered and the next plan converted), ``--pairs`` random
start/target pairs, COLD (pose memory and failed-arc cache cleared before each), each planned
twice side by side in one run: resuming a round after the actions its plan shares with an
earlier round's (``geometric.resume_rounds``, the default), and converting every round from
the start. Printed per world: the rounds that failed, the conversions that resumed, the
validity checks (independent of machine load) and the planning time of each way, and how
many replies were identical. Floors (the exit code): every reply identical either way, and
no more checks resuming than not.
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from typing import Any

import numpy as np

from baton.cli.progress import progress
from baton.databases import shipped_database
from baton.demo.experiments import random_pair
from baton.demo.resting import RestingPlaces
from baton.scenes.loader import load_scene
from baton.schemas.errors import ArcInfeasible
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric import stage
from baton.service.geometric.settings import GeometricSettings
from baton.service.planner import Planner
from tests.benchmarks import bench_cartesian
from tests.benchmarks.floors import Floor, report_floors

WORLDS = (("vito_objects", "vito_objects", "box"), ("vito_pair", "vito_pair", "cylinder"))
COUNTS: dict[str, int] = {"failed rounds": 0, "resumed": 0}


def _instrument() -> None:
    """Count validity checks (``bench_cartesian``'s counter), failed rounds and resumed
    conversions."""
    bench_cartesian._instrument()
    convert = stage.GeometricStage.convert

    def counted_convert(self: Any, job: Any) -> Any:
        try:
            return convert(self, job)
        except ArcInfeasible:
            COUNTS["failed rounds"] += 1
            raise

    stage.GeometricStage.convert = counted_convert  # type: ignore[method-assign]

    class Resumed(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            if record.getMessage().startswith("conversion resumed"):
                COUNTS["resumed"] += 1

    log = logging.getLogger("baton.service.geometric.conversion")
    log.setLevel(logging.DEBUG)
    log.addHandler(Resumed())
    log.propagate = False


def _plan(planner: Planner, request: PlanRequest) -> tuple[object, float, dict[str, int]]:
    planner.cartesian.cache.poses.poses.clear()  # type: ignore[union-attr]
    planner.cartesian.cache.failed_arcs.clear()  # type: ignore[union-attr]
    before = dict(COUNTS)
    checks = bench_cartesian.TIMERS[bench_cartesian.CHECKS]
    t0 = time.perf_counter()
    reply = planner.plan(request)
    elapsed = time.perf_counter() - t0
    counts = {k: COUNTS[k] - before[k] for k in COUNTS}
    counts["checks"] = int(bench_cartesian.TIMERS[bench_cartesian.CHECKS] - checks)
    if reply.ok and reply.plan is not None:
        outcome: object = reply.plan.model_dump(exclude={"timing_ms"})
    else:
        outcome = (reply.error.code, reply.error.message) if reply.error else None
    return outcome, elapsed, counts


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--pairs", type=int, default=40)
    parser.add_argument("--check", action="store_true", help="8 pairs per world; floors")
    args = parser.parse_args(argv)
    n = 8 if args.check else args.pairs
    _instrument()
    floors: list[Floor] = []
    with progress("bench_backtracking pairs", n * len(WORLDS)) as bar:
        for db_name, scene, obj in WORLDS:
            db = shipped_database(db_name)
            ways = {
                "resuming": build_planner(db, scene),
                "from the start": build_planner(db, scene, GeometricSettings(resume_rounds=False)),
            }
            places = RestingPlaces(ways["resuming"].database, load_scene(scene), obj)
            rng = np.random.default_rng(2026)
            totals = {w: {"time": 0.0, "checks": 0, "failed rounds": 0, "resumed": 0} for w in ways}
            same = ok = 0
            for i in range(n):
                pair = random_pair(rng, places, index=i)
                request = PlanRequest(
                    object=obj,
                    start=Endpoint(pose=pair.start_pose),
                    target=Endpoint(pose=pair.target_pose),
                    level="cartesian",
                    seed=i,
                )
                order = list(ways) if i % 2 == 0 else list(reversed(ways))
                outcomes = {}
                for way in order:
                    outcome, elapsed, counts = _plan(ways[way], request)
                    outcomes[way] = outcome
                    totals[way]["time"] += elapsed
                    for k, v in counts.items():
                        totals[way][k] += v
                same += outcomes["resuming"] == outcomes["from the start"]
                ok += isinstance(outcomes["resuming"], dict)
                bar.advance(1, db_name)
            r, s = totals["resuming"], totals["from the start"]
            print(
                f"{db_name}/{obj}: {n} pairs, {ok} planned, failed rounds {s['failed rounds']}, "
                f"conversions resumed {r['resumed']}, identical replies {same}/{n}"
            )
            for way, t in totals.items():
                print(f"  {way:<15} checks {t['checks']:>8}  time {t['time']:7.3f} s")
            print(
                f"  resuming / from the start: checks x{r['checks'] / max(s['checks'], 1):.3f}, "
                f"time x{r['time'] / max(s['time'], 1e-9):.3f}"
            )
            floors.append(Floor(f"{db_name} identical replies", same, ">=", n, "{:.0f}"))
            floors.append(
                Floor(
                    f"{db_name} checks resuming / from the start",
                    r["checks"] / max(s["checks"], 1),
                    "<=",
                    1.0,
                    "{:.3f}",
                )
            )
    return report_floors(floors)


if __name__ == "__main__":
    sys.exit(main())
