"""Three hands executed physically: ``baton demo`` on the four-arm cell with a database that
binds three of its hands (B's outer hand absent), planned, executed in MuJoCo and measured."""

from __future__ import annotations

import json
import math
from pathlib import Path

from baton.cli.main import main
from tests.many_hands import START, TARGET_THREE, THREE_HANDS, three_hand_database


def _pose(p) -> str:
    return ",".join(str(v) for v in (*p.position, *p.quaternion_wxyz))


def test_three_hands_hand_the_cylinder_twice_in_mujoco(tmp_path: Path, capsys) -> None:
    db = three_hand_database(tmp_path)
    argv = ["demo", "--scene", "vito_pair", "--db", str(db), "--json", "--no-record"]
    argv += ["--start-pose", _pose(START), "--target-pose", _pose(TARGET_THREE)]
    code = main(argv)
    doc = json.loads(capsys.readouterr().out)
    (e,) = doc["experiments"]
    assert code == 0, e
    assert e["success"] and e["outcome"] == "plan_done"
    assert e["position_error_m"] <= 0.01 and e["orientation_error_rad"] <= math.radians(5)
    kinds = [a["kind"] for a in e["semantic_plan"]]
    assert kinds.count("handoff") == 2, kinds
    assert {ee for s in e["steps"] for ee in s["end_effectors"]} == set(THREE_HANDS)
