"""A reader that goes away (``baton ... | head``): the command stops quietly with 141, as a
piped tool does, with no traceback and no 'Broken pipe' error on stderr."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIG4 = ROOT / "baton" / "databases" / "paper_fig4.yaml"


PLAN = ["plan", "--db", str(FIG4), "--object", "cylinder", "--json"]


@pytest.mark.parametrize(
    "args",
    [
        ["db", "export", str(FIG4)],
        ["db", "check", str(FIG4)],
        [*PLAN, "--start", "e1:g3:w3", "--target", "e1:g1:w1"],
    ],
    ids=["db-export", "db-check", "plan"],
)
def test_a_closed_pipe_ends_the_command_quietly(args: list[str]) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # before the command (still importing) writes anything
    err = proc.stderr.read().decode()
    assert proc.wait(60) == 141, err
    assert "Traceback" not in err and "Broken pipe" not in err, err
