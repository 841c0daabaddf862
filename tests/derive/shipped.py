"""The check that a shipped derived database is what ``baton db derive`` writes today."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from baton.databases import shipped_database
from baton.service.database import read_yaml

ROOT = Path(__file__).resolve().parents[2]


def assert_derive_writes_the_shipped_file(scene: str, database: str, folder: Path) -> None:
    """``baton db derive --scene SCENE --seed 0`` (a subprocess, as a user runs it) writes
    the shipped ``DATABASE`` exactly, but for the tool version in its header."""
    out = folder / f"{database}.yaml"
    cmd = [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", scene, "--seed", "0"]
    result = subprocess.run(
        [*cmd, "-o", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    fresh, shipped = read_yaml(out), read_yaml(shipped_database(database))
    assert fresh.derived is not None and shipped.derived is not None
    assert fresh.model_dump(exclude={"derived": {"version"}}) == shipped.model_dump(
        exclude={"derived": {"version"}}
    )
