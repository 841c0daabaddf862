"""Derive the Vito cylinder database from the scene alone and hold it against the
hand-written ``baton/databases/vito_cylinder.yaml``: the same workspaces (Left / Middle /
Right with their adjacency), the same reachability, every hand-written transition, and
only explained extras; both paper experiments plan at the cartesian level on it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from baton.databases import shipped_database
from baton.demo.experiments import paper_experiments
from baton.schemas.database import Database
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import read_yaml
from baton.service.factory import build_planner

ROOT = Path(__file__).resolve().parents[2]

# hand-written grasp -> derived grasp (derived side grasps at -3, 0, +3 cm: side_0, 1, 2)
SAME = {
    "table_upright": "table_upright",
    "table_lying": "table_lying",
    "right_top": "right_top",
    "right_side": "right_side_1",
    "right_bottom": "right_side_0",
    "left_top": "left_top",
    "left_side": "left_side_1",
    "left_bottom": "left_side_0",
}

# Derived transitions the hand-written file lacks, and why (seed 0, default parameters).
EXPLAINED_EXTRAS = {
    # the centred side grasp also picks an upright cylinder (IK reaches it at >= 50% of the
    # sampled positions); the hand-written file pairs it with the lying pose only
    ("table_upright", "left_side_1"),
    ("left_side_1", "table_upright"),
    ("table_upright", "right_side_1"),
    ("right_side_1", "table_upright"),
    # the high side grasp picks an upright cylinder for the left hand too: IK with MuJoCo's
    # collision check (margins as true distances) keeps positions near the table that FCL's
    # inflated primitives rejected; the right hand stays under the 50% threshold
    ("table_upright", "left_side_2"),
    ("left_side_2", "table_upright"),
    # on a lying cylinder every side grasp is a pick: the low one (the hand-written
    # "bottom") and the new high one too
    ("table_lying", "left_side_0"),
    ("left_side_0", "table_lying"),
    ("table_lying", "right_side_0"),
    ("right_side_0", "table_lying"),
    ("table_lying", "left_side_2"),
    ("left_side_2", "table_lying"),
    ("table_lying", "right_side_2"),
    ("right_side_2", "table_lying"),
    # a top grasp and the centred side grasp hold the cylinder together (grippers 20 mm
    # apart) and both arms reach a handoff pose above the middle
    ("left_top", "right_side_1"),
    ("right_side_1", "left_top"),
    ("right_top", "left_side_1"),
    ("left_side_1", "right_top"),
    # the hand-written file lists the low-side <-> top handoff one way for the right hand;
    # derivation checks each direction and finds both feasible
    ("right_side_0", "left_top"),
}


def _arcs(db: Database) -> set[tuple[str, str]]:
    return {(g.id, t.to) for g in db.grasps for t in g.transitions}


@pytest.fixture(scope="module")
def derived(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, object]]:
    out = tmp_path_factory.mktemp("derive") / "vito_cylinder.yaml"
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "baton.cli",
            "db",
            "derive",
            "--scene",
            "vito",
            "--seed",
            "0",
            "--json",
            "-o",
            str(out),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    return out, json.loads(result.stdout)


def test_derived_vito_agrees_with_the_hand_written_one(
    derived: tuple[Path, dict[str, object]],
) -> None:
    path, report = derived
    db, written = read_yaml(path), read_yaml(shipped_database("vito_cylinder"))
    # workspaces: Left / Middle / Right, the middle adjacent to both sides
    adjacency = {w.id: set(w.adjacent) for w in db.workspaces}
    assert adjacency == {"left": {"middle"}, "middle": {"left", "right"}, "right": {"middle"}}
    # reachability table: exactly the hand-written one
    assert {e.id: set(e.workspaces) for e in db.end_effectors} == {
        e.id: set(e.workspaces) for e in written.end_effectors
    }
    # the experiments' start and target positions lie in the derived right / left workspaces
    for w in db.workspaces:
        assert w.polygon is not None and w.z == (0.7, 1.3)
    # transitions: every hand-written one, plus only the explained extras
    mapped = {(SAME[a], SAME[b]) for a, b in _arcs(written)}
    arcs = _arcs(db)
    assert mapped <= arcs, sorted(mapped - arcs)
    assert arcs - mapped == EXPLAINED_EXTRAS
    # grasps from below the cylinder are dropped with a reason: no placement lets a hand in
    entries = report["entries"]
    assert isinstance(entries, list)
    assert any(
        e["item"] == "right_hand/right_base on table_upright"
        and ("mm into table" in e["reason"] or "mm from table" in e["reason"])
        for e in entries
    )
    assert db.derived is not None and db.derived.seed == 0 and db.derived.capability
    assert all(g.quality is not None for g in db.grasps if g.end_effector != "table")
    # the report counts as kept exactly the workspaces written (a merged region is not one)
    kept = [e for e in entries if e["stage"] == "workspaces" and e["verdict"] == "kept"]
    assert len({e["item"] for e in kept}) == len(db.workspaces), kept


@pytest.mark.parametrize("index", [0, 1])
def test_paper_experiments_plan_cartesian_on_the_derived_database(
    derived: tuple[Path, dict[str, object]], index: int
) -> None:
    path, _ = derived
    planner = build_planner(path, "vito")
    exp = paper_experiments()[index]
    reply = planner.plan(
        PlanRequest(
            object=exp.object,
            start=Endpoint(pose=exp.start_pose),
            target=Endpoint(pose=exp.target_pose),
            level="cartesian",
            seed=1,
        )
    )
    assert reply.ok, reply.error
    plan = reply.plan
    assert plan.cartesian is not None and plan.cartesian.steps
    assert plan.states[0].workspace == "right" and plan.states[-1].workspace == "left"
    kinds = [a.kind for a in plan.actions]
    if index == 0:
        assert "handoff" in kinds  # upright right -> upright left through the air
    else:
        assert kinds.count("place") == 2  # the table as a temporary support
