"""The README's two commands are the truth: CI runs the test command verbatim, and the
main-job command runs here."""

from __future__ import annotations

import re
import subprocess
import sys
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


def test_readme_python_client_example_runs(vito_path: Path) -> None:
    """README's Python client example, run against a real planner node on loopback."""
    from tests.zenoh_util import node_on_port

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)\n```", text, flags=re.S)
    assert blocks, "README shows no Python example"
    with node_on_port(vito_path) as (_node, endpoint):
        port = endpoint.rsplit(":", 1)[1]
        for block in blocks:
            code = block.replace("tcp/127.0.0.1:7447", f"tcp/127.0.0.1:{port}")
            done = subprocess.run(
                [sys.executable, "-c", code],
                cwd=ROOT,
                capture_output=True,
                text=True,
                timeout=60,
                check=False,
            )
            assert done.returncode == 0, done.stderr[-3000:]
            assert "handoff" in done.stdout, done.stdout
