"""Semantic planning benchmark (issue 2): graph build, plan latency, peak memory.

    python -m tests.benchmarks.bench_semantic [--sizes small,large,huge] [--pairs 300] [--check]

Each size runs in a fresh subprocess so that its peak RSS is its own (the synthetic database
is written by another subprocess before, so the figure is a planner's: load, build, plan). Plan latency is the
in-process ``Planner.plan`` of a validated request (state to state, random pairs drawn with
a fixed seed), the number a service adds its transport to; it is WARM (the graph is built
and cached and one plan made before timing, as in a running service) and over ALL pairs
(a pair without a path is timed like the others and counted in ``found``). Graph build is
the best of 3 cold builds. The whole-process figure runs
``baton plan --db large.db`` end to end (interpreter start-up, imports, loading the
compiled database, building the graph, planning, printing).

Floors set the exit code, for the sizes run (issue 2, tightened by issue 12): small p50 <=
0.015 ms; large build <= 1 s, p50 <= 10 ms, RSS <= 500 MB, whole process <= 1.5 s; huge
p50 <= 30 ms, p99 <= 100 ms, every pair found, RSS <= 800 MB. ``--check``: small only,
200 pairs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from baton.cli.progress import progress
from tests.benchmarks.floors import Floor, report_floors

ROOT = Path(__file__).resolve().parents[2]

SIZES = {
    "small": None,  # the paper's Fig. 4
    "large": dict(
        arms=4, surfaces=2, grid=(8, 8), grasps_per_end_effector=100, transition_density=0.05
    ),
    "huge": dict(
        arms=4, surfaces=2, grid=(8, 8), grasps_per_end_effector=1667, transition_density=0.002
    ),
}


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def child(size: str, pairs: int, workdir: Path) -> dict[str, object]:
    import numpy as np
    from scipy.sparse.csgraph import dijkstra

    from baton.schemas.common import State
    from baton.schemas.wire import Endpoint, PlanRequest
    from baton.service.database import load_database
    from baton.service.planner import Planner
    from baton.service.semantic.graph import SemanticGraph

    if SIZES[size] is None:
        db_path = ROOT / "baton" / "databases" / "paper_fig4.yaml"
    else:
        db_path = workdir / f"{size}.db"

    t0 = time.perf_counter()
    loaded = load_database(db_path)
    load_s = time.perf_counter() - t0
    obj = loaded.db.objects[0].id

    builds = []
    for _ in range(3):
        t0 = time.perf_counter()
        graph = SemanticGraph.build(loaded.db, obj)
        builds.append(time.perf_counter() - t0)

    planner = Planner(loaded.db, version=loaded.version)
    planner.graph_of(obj)
    rng = np.random.default_rng(7)
    requests = []
    for _ in range(pairs):
        s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
        requests.append(
            PlanRequest(
                object=obj,
                start=Endpoint(state=State.model_validate(graph.state(s).model_dump())),
                target=Endpoint(state=State.model_validate(graph.state(t).model_dump())),
            )
        )
    planner.plan(requests[0])  # warm the per-cost-model adjacency once
    latencies, ok, no_plan = [], 0, []
    for i, req in enumerate(requests):
        t0 = time.perf_counter()
        reply = planner.plan(req)
        latencies.append(time.perf_counter() - t0)
        ok += reply.ok
        if not reply.ok and reply.error is not None and reply.error.code == "no_plan":
            no_plan.append(i)
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    # Every "no plan" is checked against scipy's full Dijkstra (after the RSS reading).
    matrix = graph.weighted(None).matrix
    unreachable = 0
    for i in no_plan:
        req = requests[i]
        assert req.start is not None and req.start.state is not None
        assert req.target.state is not None
        s, t = graph.index_of(req.start.state), graph.index_of(req.target.state)
        unreachable += int(not np.isfinite(dijkstra(matrix, indices=s)[t]))
    return {
        "size": size,
        "states": graph.num_states,
        "arcs": graph.num_arcs,
        "grasps": len(loaded.db.grasps),
        "transitions": sum(len(g.transitions) for g in loaded.db.grasps),
        "load_s": load_s,
        "build_s": min(builds),
        "plan_p50_ms": statistics.median(latencies) * 1e3,
        "plan_p99_ms": _percentile(latencies, 0.99) * 1e3,
        "pairs": pairs,
        "plans_found": ok,
        "unreachable": unreachable,
        "peak_rss_mb": rss_mb,
        "db_path": str(db_path),
    }


def synth(size: str, workdir: Path) -> None:
    """Write the size's synthetic database (its own process: its memory is not the planner's)."""
    from baton.service.database import write_sqlite
    from baton.service.database.synth import synthesize

    write_sqlite(synthesize(seed=1, **SIZES[size]), workdir / f"{size}.db")  # type: ignore[arg-type]


def whole_process(db_path: str, runs: int = 5) -> float:
    """Median wall time of one `baton plan --db` process on the first two table states."""
    from baton.service.database import load_database
    from baton.service.semantic.graph import SemanticGraph

    db = load_database(Path(db_path)).db
    graph = SemanticGraph.build(db, db.objects[0].id)
    s, t = graph.state(0), graph.state(graph.num_states - 1)
    cmd = [
        sys.executable,
        "-m",
        "baton.cli",
        "plan",
        "--db",
        db_path,
        "--object",
        db.objects[0].id,
        "--start",
        str(s),
        "--target",
        str(t),
        "--json",
    ]
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
        times.append(time.perf_counter() - t0)
        if done.returncode not in (0, 1):
            raise RuntimeError(f"baton plan failed: {done.stderr}")
    return statistics.median(times)


def floors(rows: list[dict[str, Any]]) -> list[Floor]:
    out: list[Floor] = []
    for r in rows:
        size = r["size"]
        if size == "small":
            out.append(Floor("small p50 ms (issue 12)", r["plan_p50_ms"], "<=", 0.015, "{:.4f}"))
        elif size == "large":
            out += [
                Floor("large build s (issue 2)", r["build_s"], "<=", 1.0, "{:.3f}"),
                Floor("large p50 ms (issue 2)", r["plan_p50_ms"], "<=", 10.0, "{:.3f}"),
                Floor("large RSS MB (issue 2)", r["peak_rss_mb"], "<=", 500.0, "{:.0f}"),
            ]
            if "baton_plan_process_s" in r:
                p = r["baton_plan_process_s"]
                out.append(Floor("large whole process s (issue 2)", p, "<=", 1.5, "{:.3f}"))
        elif size == "huge":
            out += [
                Floor("huge p50 ms (issue 12)", r["plan_p50_ms"], "<=", 30.0, "{:.1f}"),
                Floor("huge p99 ms (issue 12)", r["plan_p99_ms"], "<=", 100.0, "{:.1f}"),
                Floor(
                    "huge reachable pairs not found (issue 12)",
                    r["pairs"] - r["plans_found"] - r["unreachable"],
                    "<=",
                    0,
                ),
                Floor("huge RSS MB (issue 12)", r["peak_rss_mb"], "<=", 800.0, "{:.0f}"),
            ]
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", default="small,large,huge")
    parser.add_argument("--pairs", type=int, default=300)
    parser.add_argument("--check", action="store_true", help="small only, 200 pairs; floors")
    parser.add_argument("--child", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--synth", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--workdir", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.check:
        args.sizes, args.pairs = "small", 200
    if args.child:
        print(json.dumps(child(args.child, args.pairs, Path(args.workdir))))
        return 0
    if args.synth:
        synth(args.synth, Path(args.workdir))
        return 0
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    sizes = args.sizes.split(",")
    with tempfile.TemporaryDirectory() as tmp, progress("bench_semantic sizes", len(sizes)) as bar:
        rows = []
        for size in sizes:
            t0 = time.perf_counter()
            if SIZES[size] is not None:
                command = [sys.executable, "-m", "tests.benchmarks.bench_semantic"]
                subprocess.run(
                    [*command, "--synth", size, "--workdir", tmp],
                    cwd=ROOT,
                    check=True,
                    env=env,
                )
            synth_s = time.perf_counter() - t0
            out = subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "tests.benchmarks.bench_semantic",
                    "--child",
                    size,
                    "--pairs",
                    str(args.pairs),
                    "--workdir",
                    tmp,
                ],
                cwd=ROOT,
                capture_output=True,
                text=True,
                check=True,
                env=env,
            )
            row = json.loads(out.stdout.strip().splitlines()[-1])
            row["synth_and_compile_s"] = synth_s
            if size == "large":
                row["baton_plan_process_s"] = whole_process(row["db_path"])
            rows.append(row)
            bar.advance(1, size)
        print(
            f"{'size':<6} {'grasps':>7} {'trans':>8} {'states':>7} {'arcs':>9} {'load s':>7} "
            f"{'build s':>8} {'p50 ms':>8} {'p99 ms':>8} {'found':>7} {'unreach':>7} {'RSS MB':>7}"
        )
        for r in rows:
            print(
                f"{r['size']:<6} {r['grasps']:>7} {r['transitions']:>8} {r['states']:>7} "
                f"{r['arcs']:>9} {r['load_s']:>7.3f} {r['build_s']:>8.4f} "
                f"{r['plan_p50_ms']:>8.4f} {r['plan_p99_ms']:>8.4f} "
                f"{r['plans_found']:>3}/{r['pairs']:<3} {r['unreachable']:>7} {r['peak_rss_mb']:>7.0f}"
            )
        for r in rows:
            if "baton_plan_process_s" in r:
                print(
                    f"whole `baton plan --db {r['size']}.db` process: "
                    f"{r['baton_plan_process_s']:.3f} s (median of 5)"
                )
        print(
            "found: plans found; unreach: 'no plan' replies confirmed unreachable by scipy's "
            "full Dijkstra; RSS: peak of a process that loads, builds and plans (the database "
            "is synthesised in another process)"
        )
        print("(plan latency: warm, over all pairs; build: best of 3 cold builds)")
    return report_floors(floors(rows))


if __name__ == "__main__":
    sys.exit(main())
