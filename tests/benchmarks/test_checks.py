"""The benchmarks' ``--check`` mode, as CI calls it: small sizes, every floor printed, and the
exit code set by the floors (0 when every floor held, 1 when one was missed). Whether a speed
floor holds is the benchmark's report, not this test's verdict: this test checks that the
figures are printed and that the exit code tells the truth about them."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from tests.zenoh_util import ROOT

pytestmark = pytest.mark.slow

FLOOR = re.compile(r"^floor (ok  |MISS) (.+): ", re.M)
SUMMARY = re.compile(r"^floors: (\d+)/(\d+) held", re.M)
PROGRESS = re.compile(r"^[\w ]+: \d+(/\d+)? \(\d+\.\d s\)", re.M)


@pytest.mark.parametrize(
    "benchmark",
    [
        "bench_semantic",
        "bench_service",
        "scene_step",
        "ik_collision",
        "bench_demo",
        "bench_schedule",
        "bench_backtracking",
    ],
)
def test_check_mode_prints_its_floors_and_its_exit_code_follows_them(benchmark):
    done = subprocess.run(
        [sys.executable, "-m", f"tests.benchmarks.{benchmark}", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert done.returncode in (0, 1), done.stdout[-2000:] + done.stderr[-2000:]
    verdicts = [m.group(1) for m in FLOOR.finditer(done.stdout)]
    assert verdicts, done.stdout
    held = verdicts.count("ok  ")
    summary = SUMMARY.search(done.stdout)
    assert summary is not None and summary.groups() == (str(held), str(len(verdicts)))
    assert done.returncode == (0 if held == len(verdicts) else 1), done.stdout
    assert PROGRESS.search(done.stderr), done.stderr[-2000:]  # progress: on stderr ...
    assert not PROGRESS.search(done.stdout), done.stdout  # ... never on stdout
