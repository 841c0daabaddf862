"""A scene with two surfaces (``tests/scenes/data/vito_side``: the Vito scene and a lower
side table only the right arm reaches), derived as a user derives it: each surface gets its
workspaces whatever the surfaces' ids (the side table's id sorts first), a hand reaching
both surfaces joins them, and the cylinder is planned and carried from the table to the
side table in MuJoCo."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from baton.schemas.common import Pose
from baton.schemas.database import Database
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import read_yaml
from baton.service.factory import build_planner
from tests.derive.carry import carry_in_mujoco

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "tests" / "scenes" / "data" / "vito_side"
ON_TABLE = Pose(position=(0.55, -0.25, 0.80))
ON_SIDE = Pose(position=(0.42, -0.86, 0.70))  # upright: 10 cm half-length on a top at 0.60


@pytest.fixture(scope="module")
def derived(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Path, Database]]:
    out = tmp_path_factory.mktemp("vito_side") / "vito_side.yaml"
    cmd = [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", f"{SCENE}/"]
    done = subprocess.run(
        [*cmd, "--seed", "0", "-o", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "adjacency: kept 1" in done.stdout, done.stdout
    yield out, read_yaml(out)


def _reached(db: Database, hand: str) -> set[str]:
    return set(next(e.workspaces for e in db.end_effectors if e.id == hand))


def test_every_surface_gets_workspaces_whatever_its_id(derived: tuple[Path, Database]) -> None:
    _, db = derived
    by_surface = {e.id: set(e.workspaces) for e in db.end_effectors if not e.movable}
    assert sorted(by_surface) == ["side", "table"]  # 'side' is probed first
    assert by_surface["side"] == {"side_middle"}
    assert {"table_left", "table_right"} <= by_surface["table"]
    assert "side_middle" not in _reached(db, "left_hand")  # out of the left arm's reach
    assert "side_middle" in _reached(db, "right_hand")


def test_a_hand_reaching_two_surfaces_joins_their_nearest_workspaces(
    derived: tuple[Path, Database],
) -> None:
    _, db = derived
    adjacent = {w.id: set(w.adjacent) for w in db.workspaces}
    across = {w for w in adjacent["side_middle"] if not w.startswith("side_")}
    assert across == {"table_right"}  # the right arm's workspace of the table nearest it
    assert "table_right" in _reached(db, "right_hand")
    assert "side_middle" in adjacent["table_right"]
    # on one surface adjacency stays the cells' shared edges: left and right do not touch
    assert "table_right" not in adjacent["table_left"]


def test_the_cylinder_is_planned_to_the_side_table(derived: tuple[Path, Database]) -> None:
    path, _ = derived
    planner = build_planner(path, None)
    request = PlanRequest(
        object="cylinder", start=Endpoint(pose=ON_TABLE), target=Endpoint(pose=ON_SIDE)
    )
    reply = planner.plan(request)
    assert reply.ok and reply.plan is not None, reply.error
    states = reply.plan.states
    assert states[0].end_effector == "table" and states[-1].end_effector == "side"
    assert states[-1].workspace == "side_middle"


def test_the_cylinder_is_carried_to_the_side_table_in_mujoco(
    derived: tuple[Path, Database],
) -> None:
    path, _ = derived
    carry_in_mujoco(path, SCENE, "cylinder", ON_TABLE, ON_SIDE)
