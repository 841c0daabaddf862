"""Log lines stay one line each, whatever a client put in an id (trial: a request id with a
newline forged a CRITICAL line in the planner's log, and an ANSI escape and a NUL with it)."""

from __future__ import annotations

import logging
import subprocess
import sys

from baton.cli.log_format import SafeFormatter, escape_controls

FORGED = "x\n2026-01-01 00:00:00,000 CRITICAL baton.fake: FORGED\x1b[31mred\x00\u2028end"


def test_control_characters_in_a_message_are_escaped() -> None:
    assert escape_controls(FORGED) == (
        "x\\n2026-01-01 00:00:00,000 CRITICAL baton.fake: FORGED\\x1b[31mred\\x00\\u2028end"
    )
    assert escape_controls("plan request_id=r-7 ok=True ünïcode") == (
        "plan request_id=r-7 ok=True ünïcode"
    )


def test_a_record_with_a_forged_line_is_one_line_and_a_traceback_keeps_its_lines() -> None:
    formatter = SafeFormatter("%(levelname)s %(name)s: %(message)s")
    record = logging.LogRecord(
        "baton.t", logging.INFO, __file__, 1, "plan request_id=%s", (FORGED,), None
    )
    line = formatter.format(record)
    assert "\n" not in line and "\x1b" not in line and "\x00" not in line
    assert line.startswith("INFO baton.t: plan request_id=x\\n2026")
    try:
        raise ValueError("boom")
    except ValueError:
        failed = logging.LogRecord(
            "baton.t", logging.ERROR, __file__, 1, "id=%s", ("a\nb",), sys.exc_info()
        )
    text = formatter.format(failed)
    assert text.splitlines()[0] == "ERROR baton.t: id=a\\nb" and "Traceback" in text


def test_the_baton_command_writes_escaped_log_lines() -> None:
    """The command's own logging set-up (``baton.cli.main``) uses the formatter."""
    code = (
        "import logging\n"
        "from baton.cli.main import main\n"
        "main(['--log-level', 'INFO', 'info', '--timeout', '0.01', '--connect', 'tcp/127.0.0.1:9'])\n"
        f"logging.getLogger('baton.t').warning('id=%s', {FORGED!r})\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    forged = [line for line in done.stderr.splitlines() if "baton.t" in line]
    assert forged and "FORGED\\x1b[31mred\\x00" in forged[0], done.stderr
    assert not any(line.startswith("2026-01-01") for line in done.stderr.splitlines())
