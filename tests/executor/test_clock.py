"""Pacing to the wall clock (``--realtime`` / ``--speed``)."""

from __future__ import annotations

import time

from baton.executor.clock import Meter, Pacer

SIM_S = 0.8
STEP_S = 0.01


def _paced_wall(speed: float) -> float:
    """Wall seconds to step ``SIM_S`` of simulated time at ``speed``."""
    pacer = Pacer(speed=speed)
    pacer.restart(0.0)
    started = time.monotonic()
    for k in range(1, round(SIM_S / STEP_S) + 1):
        pacer.wait(k * STEP_S)
    return time.monotonic() - started


def test_pacer_never_runs_faster_than_the_asked_speed():
    # sleeping never returns early: the lower bounds are exact whatever the load
    for speed in (2.0, 8.0):
        assert _paced_wall(speed) >= SIM_S / speed * 0.99, speed


def test_pacer_speed_scales_the_wall_time():
    """Four times the speed, a quarter of the wall time (0.4 s against 0.1 s): a pacer that
    ignored ``speed`` would give a ratio of 1; up to 0.1 s of scheduling delay on a loaded
    machine still leaves the ratio above 2."""
    slow, fast = _paced_wall(2.0), _paced_wall(8.0)
    assert fast >= SIM_S / 8.0 * 0.99
    assert slow / fast > 2.0, (slow, fast)


def test_an_unpaced_run_never_waits():
    pacer = Pacer(speed=None)
    started = time.monotonic()
    for k in range(1000):
        pacer.wait(k * 1.0)
    assert time.monotonic() - started < 0.05


def test_meter_reports_simulated_over_wall_time():
    meter = Meter()
    meter.add(10.0, 0.5)
    meter.add(2.0, 0.5)
    assert meter.factor == 12.0
