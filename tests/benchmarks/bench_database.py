"""Database benchmark: YAML parse+validate, SQLite write, SQLite read (with validation).

    python -m tests.benchmarks.bench_database [--repeat 5]

For the paper's Fig. 4 database and the large synthetic one (4 arms + 2 tables, 8x8
workspaces, 100 grasps per end-effector, 5 % transition density). Each figure is the best
and the median of ``--repeat`` runs, in milliseconds. "SQLite read" is what the planner
pays at start-up: open, check the header, read every table, validate with pydantic and
check the content hash. The issues set no floor for these figures (exit code 0).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from baton.cli.progress import progress
from baton.schemas.database import Database
from baton.service.database import dump_yaml, read_sqlite, read_yaml, write_sqlite
from baton.service.database.stats import graph_counts
from baton.service.database.synth import synthesize

ROOT = Path(__file__).resolve().parents[2]


def _time(fn: Callable[[], object], repeat: int) -> tuple[float, float]:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) * 1000.0)
    return min(times), statistics.median(times)


def bench(name: str, db: Database, folder: Path, repeat: int) -> None:
    yaml_path, db_path = folder / f"{name}.yaml", folder / f"{name}.db"
    yaml_path.write_text(dump_yaml(db))
    write_sqlite(db, db_path)
    counts = [graph_counts(db, o.id) for o in db.objects]
    transitions = sum(len(g.transitions) for g in db.grasps)
    print(
        f"{name}: {len(db.grasps)} grasps, {transitions} transitions, "
        f"{sum(c.states for c in counts)} states, {sum(c.arcs for c in counts)} arcs; "
        f"YAML {yaml_path.stat().st_size / 1e6:.2f} MB, SQLite {db_path.stat().st_size / 1e6:.2f} MB"
    )
    for label, fn in (
        ("YAML parse+validate", lambda: read_yaml(yaml_path)),
        ("SQLite write", lambda: write_sqlite(db, db_path)),
        ("SQLite read", lambda: read_sqlite(db_path)),
    ):
        best, median = _time(fn, repeat)
        print(f"  {label:<20} best {best:8.1f} ms   median {median:8.1f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder, progress("bench_database", 2) as bar:
        bench(
            "fig4",
            read_yaml(ROOT / "baton" / "databases" / "paper_fig4.yaml"),
            Path(folder),
            args.repeat,
        )
        bar.advance(1, "fig4")
        large = synthesize(4, 2, (8, 8), 100, 0.05, seed=0)
        bench("large", large, Path(folder), args.repeat)
        bar.advance(1, "large")


if __name__ == "__main__":
    main()
