from __future__ import annotations

import pytest

from baton.viewer.timelines import EPISODE_GAP_S, SimClock


def test_sim_clock_keeps_time_and_continues_after_a_restart() -> None:
    clock = SimClock()
    assert [clock.map(t)[0] for t in (0.0, 0.5, 1.0, 0.9)] == [0.0, 0.5, 1.0, 0.9]  # jitter
    shown, restarted = clock.map(0.0)
    assert restarted and shown == pytest.approx(1.0 + EPISODE_GAP_S)
    assert clock.map(0.5) == (pytest.approx(1.5 + EPISODE_GAP_S), False)
    assert clock.episode == 2 and clock.now() == pytest.approx(1.5 + EPISODE_GAP_S)
