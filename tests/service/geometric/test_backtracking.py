"""Geometric backtracking: when the cheapest semantic plan cannot be realised, the failing
arc is filtered, reported, and the next plan is converted."""

from __future__ import annotations

import pytest

from baton.demo.experiments import paper_experiments
from baton.schemas.database import Database
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.geometric.stage import build_cartesian_stage
from baton.service.planner import Planner


def _with_an_impossible_shortcut(db: Database) -> Database:
    """Adds a right-hand grasp approaching the cylinder from below, through the table.

    It is semantically cheaper than the real top grasp (whose pick gets an extra cost), so
    Dijkstra tries it first; geometrically it cannot be done.
    """
    data = db.model_dump(mode="json")
    grasps = {g["id"]: g for g in data["grasps"]}
    top = grasps["right_top"]
    under = dict(top)
    under["id"] = "right_under"
    under["name"] = "RightUnder"
    flip = [0.0, 0.0, 1.0, 0.0]  # approach along +z of the object: from under the table
    under["approach"] = [
        {"position": [0.0, 0.0, -0.19], "quaternion_wxyz": flip},
        {"position": [0.0, 0.0, -0.07], "quaternion_wxyz": flip},
    ]
    under["object_in_end_effector"] = {"position": [0.0, 0.0, 0.07], "quaternion_wxyz": flip}
    under["transitions"] = [
        {"to": "left_bottom", "cost": 0.0},
        {"to": "table_upright", "cost": 0.0},
    ]
    data["grasps"].append(under)
    for t in grasps["table_upright"]["transitions"]:
        if t["to"] == "right_top":
            t["cost"] = 0.5
    grasps["table_upright"]["transitions"].append({"to": "right_under", "cost": 0.0})
    return Database.model_validate(data)


@pytest.fixture(scope="module")
def planner(vito_db):
    db = _with_an_impossible_shortcut(vito_db)
    return Planner(db, version="test", cartesian=build_cartesian_stage(db, "vito"))


def test_the_infeasible_shortcut_is_filtered_and_the_next_plan_used(planner):
    exp = paper_experiments()[0]
    request = PlanRequest(
        object="cylinder",
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
    )
    semantic = planner.plan(request)
    assert semantic.ok and semantic.plan.actions[0].end.grasp == "right_under"
    reply = planner.plan(request.model_copy(update={"level": "cartesian", "seed": 2}))
    assert reply.ok, reply.error
    plan = reply.plan
    assert plan.filtered_arcs, "the failing arc is reported"
    arc = plan.filtered_arcs[0]
    assert arc.source.grasp == "table_upright" and arc.target.grasp == "right_under"
    assert arc.reason in ("ik", "collision")
    assert "right_under" not in {s.grasp for s in plan.states}
    # the next cheapest plan: the real top grasp and the handoff (8.5), unless that handoff
    # too was filtered (then it is reported, and the plan goes over the table)
    assert plan.cost >= 8.5
    if plan.cost == pytest.approx(8.5):
        assert plan.actions[0].end.grasp == "right_top"
    else:
        assert len(plan.filtered_arcs) >= 2
