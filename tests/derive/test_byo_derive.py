"""``baton db derive`` on a scene written the way published models are
(``tests/scenes/data/byo``: an included robot, unnamed actuators, a tool frame from a body and
an offset, a mesh table): the workspaces come from the mesh's top face."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from baton.service.database import read_yaml

ROOT = Path(__file__).resolve().parents[2]
BYO = ROOT / "tests" / "scenes" / "data" / "byo"


@pytest.mark.slow  # ~20 s on 2 cores
def test_derive_runs_on_a_mesh_table_scene(tmp_path: Path) -> None:
    out = tmp_path / "byo.yaml"
    done = subprocess.run(
        [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", str(BYO), "-o", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    db = read_yaml(out)
    assert {e.id for e in db.end_effectors} == {"arm", "table"}
    assert db.workspaces, "no workspace derived on the mesh table"
    for ws in db.workspaces:  # inside the mesh's top face, x [0.3, 0.9], y [-0.4, 0.4]
        assert ws.polygon is not None and ws.z is not None
        assert all(
            0.3 - 1e-6 <= x <= 0.9 + 1e-6 and -0.4 - 1e-6 <= y <= 0.4 + 1e-6 for x, y in ws.polygon
        )
        assert ws.z[0] == pytest.approx(0.4, abs=1e-6)
    assert any(g.end_effector == "arm" for g in db.grasps)
    assert any(g.transitions for g in db.grasps)
