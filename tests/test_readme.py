"""The README's two commands are the truth: CI runs the test command verbatim, and the
main-job command runs here."""

from __future__ import annotations

import os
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


def test_ci_runs_the_readme_main_job_command_verbatim():
    main, _ = _commands()
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert main in ci.splitlines(), f"{main!r} is not a line of .ci/run"


def _skeleton(tmp_path: Path) -> tuple[Path, Path, dict[str, str]]:
    """A copy of scripts/ in a repository whose .venv is already installed, and a PATH whose
    `cargo` records its calls (and 'builds' a zenohd that prints its version)."""
    repo = tmp_path / "repo"
    (repo / "scripts").mkdir(parents=True)
    for name in ("bootstrap.sh", "build-zenohd.sh"):
        target = repo / "scripts" / name
        target.write_text((ROOT / "scripts" / name).read_text(encoding="utf-8"))
        target.chmod(0o755)
    (repo / "pyproject.toml").write_text("[project]\nname = 'x'\n")
    (repo / ".venv" / "bin").mkdir(parents=True)
    (repo / ".venv" / "bin" / "python").symlink_to(Path(sys.executable))
    (repo / ".venv" / ".baton-installed").touch()
    tools = tmp_path / "bin"
    tools.mkdir()
    calls = tmp_path / "cargo-calls"
    for name, body in {
        "cargo": (
            f'echo "$@" >> {calls}\n'
            'root=$(echo "$@" | sed -n "s/.*--root \\([^ ]*\\).*/\\1/p")\n'
            'mkdir -p "$root/bin"\n'
            'printf "#!/bin/sh\\necho zenohd v1.10.2\\n" > "$root/bin/zenohd"\n'
            'chmod +x "$root/bin/zenohd"\n'
        ),
        "dot": "exit 0\n",
        "docker-compose": "exit 0\n",
    }.items():
        (tools / name).write_text("#!/usr/bin/env bash\n" + body)
        (tools / name).chmod(0o755)
    env = {
        **os.environ,
        "PATH": f"{tools}:{os.environ['PATH']}",
        "BATON_CACHE": str(tmp_path / "cache"),
    }
    return repo, calls, env


def test_bootstrap_builds_the_router_only_with_the_flag(tmp_path: Path):
    repo, calls, env = _skeleton(tmp_path)
    plain = subprocess.run(
        ["bash", "scripts/bootstrap.sh"], cwd=repo, env=env, capture_output=True, text=True
    )
    assert plain.returncode == 0, plain.stderr
    assert not calls.exists(), "bootstrap without --with-router ran cargo"
    routed = subprocess.run(
        ["bash", "scripts/bootstrap.sh", "--with-router"],
        cwd=repo,
        env=env,
        capture_output=True,
        text=True,
    )
    assert routed.returncode == 0, routed.stderr
    assert "install zenohd --version 1.10.2" in calls.read_text()
    assert "building zenohd 1.10.2" in routed.stderr  # the line before the long step
    again = subprocess.run(
        ["bash", "scripts/bootstrap.sh", "--with-router"], cwd=repo, env=env, capture_output=True
    )
    assert again.returncode == 0 and len(calls.read_text().splitlines()) == 1  # cached


def test_bootstrap_rejects_an_unknown_option(tmp_path: Path):
    repo, _, env = _skeleton(tmp_path)
    done = subprocess.run(
        ["bash", "scripts/bootstrap.sh", "--with-routr"],
        cwd=repo,
        env=env,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "--with-router" in done.stderr
