"""`baton info`'s reload line: one line whatever the error, and every state it can be in."""

from __future__ import annotations

from baton.cli.commands.info import render_reload
from baton.schemas.wire import ReloadStatus

T0 = 1_797_300_000.0


def test_reload_off():
    assert render_reload(ReloadStatus(enabled=False, settle_s=0, loaded_at=T0)).startswith(
        "reload off; database loaded 2026-12-15 "
    )


def test_a_failed_attempt_and_a_pending_change_on_one_line():
    status = ReloadStatus(
        enabled=True,
        settle_s=2.0,
        loaded_at=T0,
        reloads=3,
        failures=1,
        pending_since=T0 + 20,
        last_attempt_at=T0 + 10,
        last_result="failed",
        last_error="1 problem in the database:\n  fig4.yaml:3: invalid YAML",
    )
    line = render_reload(status)
    assert "\n" not in line
    assert line.startswith("reload on (settle 2 s): database loaded ")
    assert "3 reload(s), 1 failed; last attempt " in line
    assert "failed: 1 problem in the database: fig4.yaml:3: invalid YAML" in line
    assert line.endswith("is settling")
