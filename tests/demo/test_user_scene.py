"""A scene the team did not write, the way README's "Add a robot" says: a robot folder
outside the package (here the 6-joint robot copied and renamed, its demo file removed), a
database derived for it, random pairs planned and executed in MuJoCo. Real subprocesses of
the CLI, as a user runs them."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from baton.scenes.loader import scenes_dir

ROOT = Path(__file__).resolve().parents[2]


def _baton(*args: str, cwd: Path, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


@pytest.mark.slow
def test_a_users_robot_folder_is_derived_planned_and_executed(tmp_path: Path) -> None:
    cell = tmp_path / "my_cell"
    shutil.copytree(scenes_dir() / "twin6", cell)
    (cell / "demo.yaml").unlink()
    binding = cell / "binding.yaml"
    binding.write_text(binding.read_text().replace("scene: twin6", "scene: my_cell"))

    check = _baton("scene", "check", "my_cell/", "--json", cwd=tmp_path)
    assert check.returncode == 0, check.stderr
    assert json.loads(check.stdout)["scene"] == "my_cell"

    derived = _baton("db", "derive", "--scene", "my_cell/", "-o", "my_cell.yaml", cwd=tmp_path)
    assert derived.returncode == 0, derived.stderr
    assert (tmp_path / "my_cell.yaml").is_file()

    no_demo = _baton("demo", "--scene", "my_cell/", "--db", "my_cell.yaml", cwd=tmp_path)
    assert no_demo.returncode == 2 and "has no demo.yaml" in no_demo.stderr

    demo = _baton(
        "demo",
        "--scene",
        "my_cell/",
        "--db",
        "my_cell.yaml",
        "--trials",
        "3",
        "--json",
        "--no-record",
        cwd=tmp_path,
    )
    assert demo.returncode == 0, demo.stderr[-2000:]
    summary = json.loads(demo.stdout)["summary"]
    assert summary["counted"] >= 2 and summary["succeeded"] == summary["counted"], summary


def test_slow_arms_are_servoed_where_they_are_not_where_they_are_commanded() -> None:
    """tests/scenes/data/mixed's arms have soft position servos (kv/kp 0.1-0.2 s): they end
    a carry up to 14 mm behind their targets, and a merged lower is measured mid-motion. The
    servo measured the object in the commanded hand, took that lag for a slip and moved the
    placements by as much: 7.6 and 22.7 mm from the target, the second a failure (outside
    trial). Measured in the hand where it is while the arm moves, each ends within 5 mm."""
    done = _baton("demo", "--scene", "tests/scenes/data/mixed", "--no-record", "--json", cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout)
    errors = {e["name"]: e["position_error_m"] for e in report["experiments"]}
    assert len(errors) == 3 and all(e["success"] for e in report["experiments"]), errors
    assert max(errors.values()) < 0.005, errors
