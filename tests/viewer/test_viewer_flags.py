"""Bad ``baton viewer`` options are one-line usage errors, before anything starts (an
outside trial got five tracebacks: a --save folder that does not exist, a port past 65535,
a negative queue, a URL that is none, and --spawn without rerun on PATH), and options of
--serve alone are refused with another output (they were ignored without a word)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from baton.viewer.output import _spawnable
from tests.zenoh_util import baton_argv


@pytest.mark.parametrize(
    ("args", "said"),
    [
        (["--save", "/nonexistent/dir/x.rrd"], "folder '/nonexistent/dir' does not exist"),
        (["--serve", "--web-port", "99999"], "argument --web-port: port 99999 is not in 1..65535"),
        (["--serve", "--grpc-port", "0"], "argument --grpc-port: port 0 is not in 1..65535"),
        (["--save", "{tmp}/q.rrd", "--state-queue", "-5"], "a queue of -5 is not in 1..1000000"),
        (["--connect-rerun", "notaurl"], "'notaurl' is not a Rerun viewer URL"),
        (["--save", "{tmp}/q.rrd", "--web-port", "9000"], "--web-port only apply with --serve"),
        (
            ["--spawn", "--bind", "0.0.0.0", "--memory-limit", "1GiB"],
            "--bind, --memory-limit only apply with --serve",
        ),
    ],
)
def test_a_bad_option_is_a_usage_error(tmp_path: Path, args: list[str], said: str) -> None:
    argv = [a.replace("{tmp}", str(tmp_path)) for a in args]
    done = subprocess.run(
        baton_argv("viewer", *argv, "--connect", "tcp/127.0.0.1:1"),
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 2, done.stderr
    assert said in done.stderr
    assert "Traceback" not in done.stderr
    assert list(tmp_path.iterdir()) == []  # no recording begun


def test_spawn_finds_the_sdks_rerun_without_path(monkeypatch: pytest.MonkeyPatch) -> None:
    import shutil

    monkeypatch.setenv("PATH", "/nonexistent")
    _spawnable()
    found = shutil.which("rerun")
    assert found is not None and os.access(found, os.X_OK)
