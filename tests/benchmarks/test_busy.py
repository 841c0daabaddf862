"""``busy_processes``: the load ``bench_cartesian --busy`` runs under is real and goes away."""

from __future__ import annotations

import os
import time
from pathlib import Path

from tests.benchmarks.busy import _cpu_seconds, busy_processes


def _children() -> set[int]:
    pid = os.getpid()
    found = set()
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.add(int(entry))
    return found


def test_busy_processes_spin_for_the_block_and_are_gone_after(capsys):
    before = _children()
    with busy_processes(1):
        spinning = _children() - before
        assert len(spinning) == 1
        (child,) = spinning
        time.sleep(0.6)
        assert _cpu_seconds(child) > 0.2  # it burns CPU, not sleeps
    assert not os.path.exists(f"/proc/{child}") or child not in _children()
    assert "% of one core" in capsys.readouterr().out


def test_no_busy_processes_for_zero(capsys):
    before = _children()
    with busy_processes(0):
        assert _children() == before
    assert capsys.readouterr().out == ""
