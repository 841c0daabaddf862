"""Other objects as obstacles of a cartesian plan (``PlanRequest.obstacles``): checked
against the scene, and in every collision check of the plan (real MuJoCo scene, real IK
and OMPL). Executed physically: tests/derive/test_unseen_obstacles.py."""

from __future__ import annotations

import math

import pydantic
import pytest

from baton.databases import shipped_database
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings

START = Pose(position=(0.55, -0.25, 0.80))
"""The cylinder upright on the right (vito_objects' home of it)."""
TARGET = Pose(position=(0.55, 0.30, 0.80))
"""Upright on the left, clear of the box's and the sphere's home places."""
H = math.sqrt(0.5)


@pytest.fixture(scope="module")
def planner():
    return build_planner(
        shipped_database("vito_objects"),
        "vito_objects",
        GeometricSettings(motion_checks=20_000, max_rounds=3),
    )


def _request(obstacles: dict[str, Pose] | None) -> PlanRequest:
    return PlanRequest(
        object="cylinder",
        start=Endpoint(pose=START),
        target=Endpoint(pose=TARGET),
        level="cartesian",
        seed=3,
        obstacles=obstacles,
    )


def test_the_planned_object_is_no_obstacle() -> None:
    with pytest.raises(pydantic.ValidationError, match="obstacles name the planned object"):
        _request({"cylinder": TARGET})


def test_an_unknown_obstacle_is_refused_listing_the_scenes_objects(planner) -> None:
    reply = planner.plan(_request({"teapot": TARGET}))
    assert not reply.ok and reply.error is not None
    assert "'teapot'" in reply.error.message and "box" in reply.error.message


def test_an_obstacle_on_the_target_is_an_invalid_request_naming_it(planner) -> None:
    """The target is free: the plan exists. A box standing on the target: the object cannot
    be put there. It was a collision of the placing arc after every round of the search;
    it is refused at once, naming the box and where it is (robot trial)."""
    assert planner.plan(_request({})).ok
    box_on_target = Pose(position=(0.55, 0.30, 0.775))
    reply = planner.plan(_request({"box": box_on_target}))
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "invalid_request"
    assert reply.error.message.startswith(
        "the target pose of 'cylinder' at (0.550, 0.300, 0.800) overlaps obstacle 'box' at "
        "(0.550, 0.300, 0.775) by"
    ), reply.error.message
    # the start inside an obstacle too
    on_start = _request({"box": Pose(position=(0.55, -0.25, 0.775))})
    reply = planner.plan(on_start)
    assert not reply.ok and reply.error is not None and reply.error.code == "invalid_request"
    assert "the start pose of 'cylinder'" in reply.error.message


def test_an_obstacle_beside_the_target_is_no_overlap(planner) -> None:
    """The box standing 8 cm beside the target: the shapes do not meet, nothing refused."""
    beside = Pose(position=(0.55, 0.38, 0.775))
    reply = planner.plan(_request({"box": beside}))
    assert reply.error is None or reply.error.code != "invalid_request", reply.error


def test_an_obstacle_elsewhere_changes_nothing_it_does_not_touch(planner) -> None:
    """A sphere far from every motion (the table's far corner): the same plan."""
    far = Pose(position=(0.90, 0.60, 0.74))
    free = planner.plan(_request({}))
    with_far = planner.plan(_request({"sphere": far}))
    assert free.ok and with_far.ok
    assert free.plan is not None and with_far.plan is not None
    assert with_far.plan.states == free.plan.states


def test_an_obstacle_inside_the_robot_at_its_start_is_an_invalid_request_naming_both(
    planner,
) -> None:
    """A box where the right arm's fourth link is at home: every round failed as a
    collision of its first pick, naming neither (robot trial); refused at once, naming the
    box and the link."""
    inside_arm = Pose(position=(0.364, -0.571, 1.319))
    reply = planner.plan(_request({"box": inside_arm}))
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "invalid_request", reply.error
    assert reply.error.message.startswith(
        "obstacle 'box' at (0.364, -0.571, 1.319) is inside the robot at its start (home): "
        "geom 'right_link4' sinks"
    ), reply.error.message
    # above the arm, clear of it: not refused
    above = planner.plan(_request({"box": Pose(position=(0.364, -0.571, 1.60))}))
    assert above.error is None or above.error.code != "invalid_request", above.error


def test_a_start_or_target_within_the_collision_margin_of_an_obstacle_says_so(planner) -> None:
    """The box standing 5 mm beside the cylinder's start (or its target): closer than the
    planner's 10 mm collision margin, so no pick there (no place) is collision-free. Every
    round failed as its first pick's (last place's) arc, '(ik)' or '(collision)', naming
    neither (outside trial); it is a geometric_failure at once, naming the obstacle, the
    distance and the margin. 20 mm beside: planned (test_an_obstacle_beside_the_target_...)."""
    beside_start = Pose(position=(0.55, -0.185, 0.775))  # 35 + 25 + 5 mm from the axis
    reply = planner.plan(_request({"box": beside_start}))
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "geometric_failure", reply.error
    assert reply.error.message.startswith(
        "the start pose of 'cylinder' at (0.550, -0.250, 0.800) is 5 mm from obstacle 'box' "
        "at (0.550, -0.185, 0.775), within the planner's collision margin (10 mm)"
    ), reply.error.message
    beside_target = Pose(position=(0.55, 0.365, 0.775))
    reply = planner.plan(_request({"box": beside_target}))
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "geometric_failure", reply.error
    assert reply.error.message.startswith(
        "the target pose of 'cylinder' at (0.550, 0.300, 0.800) is 5 mm from obstacle 'box'"
    ), reply.error.message
