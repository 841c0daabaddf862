"""The Planner facade on the paper's experiments and on bad requests."""

from __future__ import annotations

import pytest

from baton.demo.experiments import paper_experiments
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.planner import Planner


@pytest.fixture(scope="module")
def planner(vito_path):
    return Planner.from_path(vito_path)


def _request(exp, **kw):
    return PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        **kw,
    )


def test_experiment_1_is_the_papers_aerial_handoff(planner):
    exp = paper_experiments()[0]
    reply = planner.plan(_request(exp, request_id="x1"))
    assert reply.ok and reply.request_id == "x1"
    plan = reply.plan
    assert [a.kind for a in plan.actions] == ["pick", "move", "handoff", "move", "place"]
    pick, move1, handoff, move2, place = plan.actions
    assert pick.end.grasp == "right_top" and pick.start.workspace == "right"
    assert move1.end.workspace == "middle"
    assert (handoff.start.grasp, handoff.end.grasp) == ("right_top", "left_bottom")
    assert move2.end.workspace == "left"
    assert place.end.grasp == "table_upright" and place.end.workspace == "left"
    assert plan.cost == 8.0


def test_experiment_2_uses_the_table_as_temporary_support(planner):
    exp = paper_experiments()[1]
    reply = planner.plan(_request(exp))
    assert reply.ok
    plan = reply.plan
    assert [a.kind for a in plan.actions] == ["pick", "move", "place", "pick", "move", "place"]
    assert plan.actions[0].end.grasp == "right_side"
    assert plan.actions[2].end.grasp == "table_lying" and plan.actions[2].end.workspace == "middle"
    assert plan.actions[3].end.grasp == "left_side"
    assert plan.actions[5].end.workspace == "left"
    assert plan.cost == 10.0


@pytest.mark.parametrize(
    ("request_json", "code"),
    [
        (
            {
                "object": "mug",
                "start": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "right",
                    }
                },
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "unknown_object",
        ),
        (
            {
                "object": "cylinder",
                "start": {
                    "state": {"end_effector": "table", "grasp": "nope", "workspace": "right"}
                },
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "unknown_state",
        ),
        (
            {
                "object": "cylinder",
                "start": {"pose": {"position": [3, 3, 3]}},
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "pose_outside_workspaces",
        ),
        (
            {
                "object": "cylinder",
                "start": {
                    "pose": {"position": [0.52, -0.27, 0.80], "quaternion_wxyz": [0.7, 0.7, 0, 0]}
                },
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "no_matching_grasp",
        ),
        (
            {
                "object": "cylinder",
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "invalid_request",
        ),
        (
            {
                "object": "cylinder",
                "start": {
                    "state": {"end_effector": "table", "grasp": "table_lying", "workspace": "right"}
                },
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "no_plan",
        ),
        (
            {
                "object": "cylinder",
                "level": "cartesian",
                "start": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "right",
                    }
                },
                "target": {
                    "state": {
                        "end_effector": "table",
                        "grasp": "table_upright",
                        "workspace": "left",
                    }
                },
            },
            "scene_mismatch",  # a planner without a scene: the deployment's fault
        ),
    ],
)
def test_bad_requests_get_error_replies(planner, request_json, code):
    reply = planner.plan(PlanRequest.model_validate(request_json))
    assert not reply.ok and reply.error.code == code, reply.error
    assert reply.error.message


def test_observed_pose_stands_in_for_a_missing_start(planner):
    exp = paper_experiments()[0]
    req = PlanRequest(object="cylinder", target=Endpoint(pose=exp.target_pose))
    reply = planner.plan(req, observed_object_pose=exp.start_pose)
    assert reply.ok and reply.plan.states[0].workspace == "right"


def test_info_counts(planner):
    info = planner.info()
    assert info.database == "vito_cylinder"
    assert info.counts["grasps"] == 8 and info.objects[0].states == info.counts["states"]
    assert len(info.database_version) == 64


def test_exclude_arcs_in_the_request(planner):
    exp = paper_experiments()[0]
    first = planner.plan(_request(exp)).plan
    handoff = first.actions[2]
    second = planner.plan(
        _request(exp, exclude_arcs=[{"source": handoff.start, "target": handoff.end}])
    ).plan
    assert second.cost >= first.cost
    pairs = set(zip(second.states, second.states[1:], strict=False))
    assert (handoff.start, handoff.end) not in pairs


def test_a_dropped_object_just_outside_a_workspace_is_replanned(vito_path):
    # The recovery of issue 14: the cylinder dropped to rest lying 4 mm outside `middle`; the
    # executor's replan request (cartesian, from the observed pose) must succeed and say so.
    from baton.schemas.common import Pose

    lying = (0.70710678, 0.0, 0.70710678, 0.0)
    request = PlanRequest(
        object="cylinder",
        start=Endpoint(pose=Pose(position=(0.422, -0.124, 0.735), quaternion_wxyz=lying)),
        target=Endpoint(pose=Pose(position=(0.52, 0.27, 0.735), quaternion_wxyz=lying)),
        level="cartesian",
        seed=1,
    )
    planner = build_planner(vito_path, "vito")
    reply = planner.plan(request)
    assert reply.ok, reply.error
    assert reply.plan is not None and reply.plan.cartesian is not None
    (localized,) = reply.plan.localized
    assert (localized.endpoint, str(localized.state)) == ("start", "table:table_lying:middle")
    assert localized.outside_m == pytest.approx(0.004, abs=1e-6)
    assert localized.tolerance_m == planner.tolerances.workspace == 0.02
    assert planner.info().localize_tolerance_m == 0.02
    # picked where it really lies (not at a point inside the workspace)
    first = reply.plan.cartesian.steps[0]
    assert first.expected_object_pose.position == pytest.approx((0.422, -0.124, 0.735))
