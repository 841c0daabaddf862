"""The workspaces of databases/vito_cylinder.yaml fit the Vito robot (IK sampling)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from baton.scenes.loader import Scene, load_scene
from baton.schemas.database import Database
from baton.service.database import load_database
from baton.service.geometric.reachability import Reachability, sample_polygon
from baton.service.semantic.localize import signed_depth

ROOT = Path(__file__).resolve().parents[3]
DB_PATH = ROOT / "baton" / "databases" / "vito_cylinder.yaml"


@pytest.fixture(scope="module")
def db() -> Database:
    return load_database(DB_PATH).db


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("vito")


@pytest.fixture(scope="module")
def reach(scene: Scene, db: Database) -> Reachability:
    return Reachability(scene, db)


def test_polygon_samples_stay_inside(db: Database) -> None:
    rng = np.random.default_rng(0)
    for ws in db.workspaces:
        points = sample_polygon(ws, rng, 50, border=0.02)
        assert len(points) == 50
        assert ws.polygon is not None
        assert all(signed_depth(ws.polygon, x, y) >= 0.02 for x, y in points)


@pytest.mark.parametrize(
    ("hand", "grasp", "workspace"),
    [
        ("right_hand", "right_top", "right"),
        ("right_hand", "right_top", "middle"),
        ("left_hand", "left_top", "left"),
        ("left_hand", "left_top", "middle"),
        ("right_hand", "right_side", "right"),
        ("left_hand", "left_side", "middle"),
    ],
)
def test_hand_reaches_its_workspaces(
    reach: Reachability, hand: str, grasp: str, workspace: str
) -> None:
    cell = reach.table_grasp_cell(
        hand, grasp, workspace, np.random.default_rng(1), positions=3, rotations=8
    )
    assert cell.reachable == cell.positions == 3


@pytest.mark.parametrize(
    ("hand", "grasp", "workspace"),
    [("right_hand", "right_top", "left"), ("left_hand", "left_top", "right")],
)
def test_hand_does_not_reach_the_far_side(
    reach: Reachability, hand: str, grasp: str, workspace: str
) -> None:
    cell = reach.table_grasp_cell(
        hand, grasp, workspace, np.random.default_rng(2), positions=3, rotations=4
    )
    assert cell.reachable == 0


def test_handoffs_in_the_middle(reach: Reachability) -> None:
    rng = np.random.default_rng(3)
    forward = reach.handoff_cell("right_top", "left_bottom", "middle", rng, samples=3)
    backward = reach.handoff_cell("left_top", "right_bottom", "middle", rng, samples=3)
    assert forward.feasible == 3 and backward.feasible == 3


@pytest.mark.slow
def test_every_listed_cell_is_reachable_everywhere(reach: Reachability, db: Database) -> None:
    """All grasps of both hands at 6 positions of every workspace the database lists."""
    listed = {e.id: set(e.workspaces) for e in db.end_effectors}
    cells = list(
        reach.survey(np.random.default_rng(4), positions=6, rotations=8, all_workspaces=False)
    )
    assert len(cells) == 12
    short = [c for c in cells if c.reachable < c.positions]
    assert not short, short
    assert all(c.workspace in listed[c.end_effector] for c in cells)


@pytest.mark.slow
def test_reach_command_prints_json() -> None:
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "baton.cli",
            "reach",
            "--db",
            str(DB_PATH),
            "--positions",
            "1",
            "--rotations",
            "8",
            "--handoff-samples",
            "1",
            "--listed-only",
            "--json",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
        check=False,
    )
    assert out.returncode in (0, 1), out.stderr
    doc = json.loads(out.stdout)  # progress goes to stderr, never into the JSON
    assert "baton reach: " in out.stderr
    assert {c["grasp"] for c in doc["cells"]} == {
        "left_top",
        "left_side",
        "left_bottom",
        "right_top",
        "right_side",
        "right_bottom",
    }
    assert len(doc["handoffs"]) == 3


def test_reach_text_columns_fit_long_grasp_ids() -> None:
    """vito_objects' grasp ids ('cylinder.left_side_0') are wider than the grasp column was:
    the columns after it were pushed right row by row (outside tester)."""
    from tests.zenoh_util import run_baton

    out = run_baton(
        "reach", "--db", "vito_objects", "--scene", "vito_objects", "--object", "cylinder",
        "--positions", "1", "--rotations", "1", "--handoff-samples", "1", "--listed-only",
    )  # fmt: skip
    assert out.returncode in (0, 1), out.stderr
    header, *rows = [line for line in out.stdout.splitlines() if not line.startswith("handoff")]
    assert any(len(r.split()[1]) > 14 for r in rows)  # wider than the old column
    column = header.index("listed")
    assert rows and all(r[column:].split()[0] in ("yes", "no") for r in rows), out.stdout
    assert all(r[column - 1] == " " for r in rows)


def test_reach_takes_the_databases_own_scene_when_none_is_given(tmp_path) -> None:
    """Without --scene, reach used Vito's whatever the database: a user's database got
    "scene 'vito' does not fit" (outside trial). A shipped database's own scene is taken; one
    derived from a user's scene is told to give its folder."""
    from tests.zenoh_util import run_baton

    out = run_baton(
        "reach", "--db", "vito_objects", "--object", "cylinder",
        "--positions", "1", "--rotations", "1", "--handoff-samples", "1", "--listed-only",
    )  # fmt: skip
    assert out.returncode in (0, 1), out.stderr  # vito's binding has no box or sphere
    text = (ROOT / "baton" / "databases" / "vito_objects.yaml").read_text()
    assert "scene: vito_objects" in text
    (tmp_path / "mine.yaml").write_text(text.replace("scene: vito_objects", "scene: my_cell"))
    out = run_baton("reach", "--db", str(tmp_path / "mine.yaml"))
    assert out.returncode == 2
    assert "was derived from scene 'my_cell', which is not a shipped scene; give its folder" in (
        out.stderr
    )
