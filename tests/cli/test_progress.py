"""Progress on stderr: a tqdm bar on a terminal, plain lines otherwise, nothing on stdout."""

from __future__ import annotations

import io
import subprocess
import sys

from baton.cli.progress import progress
from tests.zenoh_util import ROOT


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_plain_lines_when_not_a_terminal():
    out = io.StringIO()
    with progress("job", 3, stream=out, min_interval_s=0.0) as bar:
        for k in range(3):
            bar.advance(1, f"item {k}")
    lines = out.getvalue().splitlines()
    assert len(lines) == 3
    assert lines[0].startswith("job: 1/3 (") and lines[0].endswith("item 0")
    assert lines[-1].startswith("job: 3/3 (") and "\r" not in out.getvalue()


def test_plain_lines_are_throttled_but_the_last_is_always_printed():
    out = io.StringIO()
    with progress("job", 100, stream=out, min_interval_s=3600.0) as bar:
        for _ in range(100):
            bar.advance()
    lines = out.getvalue().splitlines()
    assert [line.split(" (")[0] for line in lines] == ["job: 1/100", "job: 100/100"]


def test_a_bar_on_a_terminal():
    out = _Terminal()
    with progress("job", 4, stream=out) as bar:
        for _ in range(4):
            bar.advance(1, "busy")
    text = out.getvalue()
    assert "\r" in text and "job:" in text and "/4" in text


def test_disabled_prints_nothing():
    out = io.StringIO()
    with progress("job", 2, stream=out, enabled=False) as bar:
        bar.advance(2)
    assert out.getvalue() == ""


def test_db_synth_reports_progress_on_stderr_only(tmp_path):
    out = tmp_path / "s.db"
    done = subprocess.run(
        [sys.executable, "-m", "baton.cli", "db", "synth", "--grid", "4", "2", "-o", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"wrote {out}")
    assert "baton db synth: 2/2" in done.stderr and "written" in done.stderr
    assert "baton db synth" not in done.stdout


def test_echo_writes_the_commands_output_to_stdout_in_every_mode(capsys):
    for stream, enabled in ((_Terminal(), True), (io.StringIO(), True), (io.StringIO(), False)):
        with progress("job", 1, stream=stream, enabled=enabled) as bar:
            bar.echo("trial-0: ok")
            bar.advance()
        assert "trial-0" not in stream.getvalue()
    assert capsys.readouterr().out == "trial-0: ok\n" * 3
