"""Pacing to the wall clock (``--realtime`` / ``--speed``)."""

from __future__ import annotations

import time

from baton.executor.clock import Meter, Pacer


def test_pacer_keeps_simulated_time_at_the_asked_speed():
    pacer = Pacer(speed=4.0)
    pacer.restart(0.0)
    started = time.monotonic()
    for k in range(1, 41):
        pacer.wait(k * 0.01)  # 0.4 s of simulated time
    wall = time.monotonic() - started
    assert 0.09 <= wall < 0.5  # 0.4 / 4 = 0.1 s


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
