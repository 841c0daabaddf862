"""Database derivation (issue 11): time per stage and in total, what was kept, IK solves/s.

Derives a database from a scene with the pipeline of ``baton db derive`` (default: the
Vito cylinder, every default parameter) and prints, per stage, the wall time, the cells
run and the items kept and dropped; then the grasps and transitions kept, the IK solves
and the IK solves per second of the sampling stages, and the machine's load average
(the derivation shares the cores with whatever else runs). Run:
``python -m tests.benchmarks.bench_derive [--scene vito] [--jobs 2] [--seed 0] [--check]``.
With ``--check`` the exit code is 1 when the whole derivation misses the floor (<= 60 s,
issue 11).
"""

from __future__ import annotations

import argparse
import os
import sys
import time

FLOOR_S = 60.0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="vito")
    parser.add_argument("--objects", nargs="+")
    parser.add_argument("--jobs", type=int, help="default: as baton db derive (idle cores)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--check", action="store_true", help="exit 1 when the floor is missed")
    args = parser.parse_args(argv)

    from baton.cli.derive_cli import default_jobs, single_threaded_blas

    single_threaded_blas()  # as the command does, before numpy loads
    if args.jobs is None:
        args.jobs = default_jobs()

    from baton.derive.cells import CellPool
    from baton.derive.context import DERIVE_IK, Context
    from baton.derive.pipeline import STAGES, start
    from baton.derive.report import Report
    from baton.scenes.loader import load_scene

    load_before = os.getloadavg()
    started = time.perf_counter()
    scene = load_scene(args.scene)
    cells: dict[str, int] = {}

    def progress(stage: str, done: int, total: int) -> None:
        cells[stage] = total

    report = Report()
    ik_before: dict[str, int] = {}
    with CellPool(scene, DERIVE_IK, args.seed, args.jobs) as pool:
        ctx = Context(scene=scene, seed=args.seed, pool=pool, report=report, progress=progress)
        db = start(ctx, args.objects, "bench")
        wall: dict[str, float] = {}
        solves: dict[str, int] = {}
        for name, stage in STAGES.items():
            ik_before[name] = report.counters.get("IK solves", 0)
            t0 = time.perf_counter()
            db = stage(ctx, db)
            wall[name] = time.perf_counter() - t0
            solves[name] = report.counters.get("IK solves", 0) - ik_before[name]
    total = time.perf_counter() - started
    load_after = os.getloadavg()

    summary = report.summary()
    print(
        f"scene {scene.name}, objects {', '.join(o.id for o in db.objects)}, "
        f"jobs {args.jobs}, seed {args.seed}"
    )
    print(
        f"{'stage':13} {'wall s':>8} {'cells':>6} {'kept':>6} {'dropped':>8} {'IK':>7} {'IK/s':>7}"
    )
    for name in STAGES:
        counts = summary.get(name, {"kept": 0, "dropped": 0})
        rate = solves[name] / wall[name] if solves[name] and wall[name] > 0 else 0.0
        print(
            f"{name:13} {wall[name]:8.2f} {cells.get(name, 0):6d} {counts['kept']:6d} "
            f"{counts['dropped']:8d} {solves[name]:7d} {rate:7.0f}"
        )
    hand_grasps = [g for g in db.grasps if g.approach is not None]
    transitions = sum(len(g.transitions) for g in db.grasps)
    ik_total = report.counters.get("IK solves", 0)
    ik_wall = sum(wall[s] for s in ("workspaces", "reachability", "transitions"))
    print(
        f"kept: {len(db.workspaces)} workspaces, {len(hand_grasps)} hand grasps, "
        f"{len(db.grasps) - len(hand_grasps)} placements, {transitions} transitions"
    )
    print(f"IK solves {ik_total}, {ik_total / ik_wall:.0f} per second over the sampling stages")
    print(
        f"total {total:.1f} s (scene load and worker start included); load average "
        f"{load_before[0]:.2f} before, {load_after[0]:.2f} after, on {os.cpu_count()} cores"
    )
    met = total <= FLOOR_S
    print(f"floor: the whole derivation <= {FLOOR_S:g} s: {'met' if met else 'MISSED'}")
    return 0 if met or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
