"""The wheel works anywhere: built from the source tree, installed into a fresh virtual
environment outside the repository, run from another directory."""

from __future__ import annotations

import os
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow

STATES = ("--start", "e1:g3:w3", "--target", "e1:g1:w1")


def _run(argv: list[str], cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run(
        argv, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout, check=False
    )


def _ok(done: subprocess.CompletedProcess[str]) -> str:
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv with Baton's wheel (and its dependencies) installed; its bin folder."""
    dist = tmp_path_factory.mktemp("dist")
    _ok(_run([sys.executable, "-m", "build", "--sdist", "--wheel", "--outdir", str(dist)], ROOT))
    wheels = sorted(dist.glob("baton-*.whl"))
    assert len(wheels) == 1 and sorted(dist.glob("baton-*.tar.gz")), sorted(dist.iterdir())
    env_dir = tmp_path_factory.mktemp("venv")
    venv.create(env_dir, with_pip=True)
    bin_dir = env_dir / "bin"
    _ok(_run([str(bin_dir / "python"), "-m", "pip", "install", "-q", str(wheels[0])], env_dir))
    return bin_dir


@pytest.fixture
def elsewhere(tmp_path: Path) -> Path:
    folder = tmp_path / "elsewhere"
    folder.mkdir()
    return folder


def test_version_is_the_package_metadata(installed: Path, elsewhere: Path) -> None:
    out = _ok(_run([str(installed / "baton"), "--version"], elsewhere))
    from importlib.metadata import version

    assert out.strip() == f"baton {version('baton')}"


def test_shipped_database_checks_and_plans_by_name(installed: Path, elsewhere: Path) -> None:
    baton = str(installed / "baton")
    assert "paper_fig4: ok" in _ok(_run([baton, "db", "check", "paper_fig4"], elsewhere))
    plan = _run(
        [baton, "plan", "--db", "paper_fig4", "--object", "cylinder", *STATES, "--json"],
        elsewhere,
    )
    assert '"ok":true' in _ok(plan).replace(" ", "")
    missing = _run([baton, "db", "check", "no_such_db"], elsewhere)
    assert missing.returncode == 2
    assert "Traceback" not in missing.stderr and "paper_fig4" in missing.stderr
    assert not any(elsewhere.iterdir()), "a command wrote into the working directory"


def test_demo_runs_from_another_directory(installed: Path, elsewhere: Path) -> None:
    done = _run([str(installed / "baton"), "demo", "--no-record"], elsewhere, timeout=900)
    out = _ok(done)
    assert "experiment-1" in out and "experiment-2" in out and "2/2 succeeded" in out


def test_only_the_baton_package_is_installed(installed: Path) -> None:
    shown = _ok(_run([str(installed / "python"), "-m", "pip", "show", "-f", "baton"], ROOT))
    files = shown.split("Files:", 1)[1].split()
    tops = {f.split("/", 1)[0] for f in files if not f.startswith("..")}
    tops = {t for t in tops if not t.endswith(".dist-info")}
    assert tops == {"baton"}, tops


def test_the_package_is_typed(installed: Path) -> None:
    """``py.typed`` ships, so a user's type checker reads Baton's annotations (PEP 561)."""
    shown = _ok(_run([str(installed / "python"), "-m", "pip", "show", "-f", "baton"], ROOT))
    assert "baton/py.typed" in shown.split("Files:", 1)[1].split()
