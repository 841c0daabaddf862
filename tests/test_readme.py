"""The README's two commands are the truth: CI runs the test command verbatim, and the
main-job command runs here."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _commands() -> tuple[str, str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```sh\n(.*?)\n```", text, flags=re.S)
    main = next(b for b in blocks if "baton demo" in b)
    tests = next(b for b in blocks if "pytest" in b)
    return main.strip(), tests.strip()


def test_ci_runs_the_readme_test_command_verbatim():
    _, tests = _commands()
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert tests in ci.splitlines(), f"{tests!r} is not a line of .ci/run"


@pytest.mark.slow
def test_readme_main_job_command_runs():
    main, _ = _commands()
    if not (ROOT / ".venv" / "bin" / "baton").exists():
        pytest.skip("no .venv here (run scripts/bootstrap.sh); CI always has one")
    done = subprocess.run(
        ["bash", "-c", main], cwd=ROOT, capture_output=True, text=True, timeout=900, check=False
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "experiment-1" in done.stdout and "experiment-2" in done.stdout
