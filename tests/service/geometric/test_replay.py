"""The replay oracle can fail: a carried object pushed into the table is a collision, whatever
the step is called (issue 15)."""

from __future__ import annotations

import pytest

from baton.demo.experiments import paper_experiments
from baton.scenes.loader import load_scene
from baton.schemas.cartesian import CartesianPlan
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from tests.service.geometric.replay import Replayer
from tests.vito_poses import TABLE_TOP_Z

SINK_M = 0.06
HALF_HEIGHT_M = 0.10  # the cylinder of vito_cylinder.yaml is 0.20 m tall


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito")


@pytest.fixture(scope="module")
def plan(vito_path) -> CartesianPlan:
    exp = paper_experiments()[0]
    reply = build_planner(vito_path, "vito").plan(
        PlanRequest(
            object="cylinder",
            start=Endpoint(pose=exp.start_pose),
            target=Endpoint(pose=exp.target_pose),
            level="cartesian",
            seed=1,
        )
    )
    assert reply.ok and reply.plan is not None and reply.plan.cartesian is not None, reply.error
    return reply.plan.cartesian


def _loaded_move(plan: CartesianPlan) -> int:
    """The move to the handoff: a hand carries the object."""
    i = next(
        i
        for i, s in enumerate(plan.steps)
        if s.kind == "move" and s.holder in s.end_effectors and i > 0
    )
    return i


def _sunk(plan: CartesianPlan, index: int, kind: str) -> CartesianPlan:
    """Step ``index`` relabelled ``kind``, its held object lowered in the hand so that at the
    step's start its bottom is ``SINK_M`` below the table top."""
    step = plan.steps[index]
    start_z = plan.steps[index - 1].expected_object_pose.position[2]
    bottom_z = start_z - HALF_HEIGHT_M
    dz = (bottom_z - TABLE_TOP_Z) + SINK_M
    x, y, z = step.expected_object_pose.position
    pose = Pose(position=(x, y, z - dz), quaternion_wxyz=step.expected_object_pose.quaternion_wxyz)
    steps = list(plan.steps)
    steps[index] = step.model_copy(update={"kind": kind, "expected_object_pose": pose})
    return plan.model_copy(update={"steps": steps[: index + 1]})


def test_the_real_plan_has_no_findings(scene, plan):
    assert Replayer(scene).check(plan) == []


@pytest.mark.parametrize("kind", ["move", "lift", "lower"])
def test_a_carried_object_pushed_into_the_table_fails_the_oracle(scene, plan, kind):
    index = _loaded_move(plan)
    assert plan.steps[index].holder == "right_hand"
    findings = Replayer(scene).check(_sunk(plan, index, kind))
    on_table = [f for f in findings if f.step == index and "table_top" in f.pair]
    assert on_table, findings
    assert min(f.depth for f in on_table) < -SINK_M / 2


def test_the_lift_relabelled_move_and_sunk_fails_the_oracle(scene, plan):
    lift = next(i for i, s in enumerate(plan.steps) if s.kind == "lift")
    findings = Replayer(scene).check(_sunk(plan, lift, "move"))
    assert any(f.step == lift and "table_top" in f.pair for f in findings), findings
