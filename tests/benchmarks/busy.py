"""Busy processes beside a benchmark: the machine load issue 12's cartesian floors must
hold under ("a load of one other busy process on the machine").

    with busy_processes(1):
        ...  # timed work shares the cores with one process spinning at 100 %

Each is a separate Python process running a tight loop (no I/O, no sleeping), started before
the block and killed after it; its CPU time is printed, so the report shows the load was real.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

SPIN = "while True:\n    pass\n"


def _cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


@contextmanager
def busy_processes(count: int) -> Iterator[None]:
    """Run ``count`` spinning processes for the duration of the block (none for 0)."""
    procs = [subprocess.Popen([sys.executable, "-c", SPIN]) for _ in range(count)]
    started = time.perf_counter()
    try:
        yield
    finally:
        wall = time.perf_counter() - started
        for proc in procs:
            try:
                cpu = _cpu_seconds(proc.pid)
            except OSError:
                cpu = float("nan")
            proc.kill()
            proc.wait()
            print(
                f"busy process {proc.pid}: {cpu:.1f} s CPU over the {wall:.1f} s of the run "
                f"({100 * cpu / max(wall, 1e-9):.0f} % of one core)"
            )
