"""Three and four hands, semantic to cartesian, on the four-arm cell: the graph, localisation,
handoffs between every neighbouring pair (the handoff pose chosen between giver and
receiver), IK and the collision world of four arms; each plan checked independently
(MuJoCo contacts, joint limits, continuity, the object ends at the target)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baton.databases import shipped_database
from baton.scenes.loader import load_scene
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanReply, PlanRequest
from baton.service.factory import build_planner
from baton.service.planner import Planner
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.localize import localize
from baton.transforms import from_pose
from tests.many_hands import (
    FOUR_HANDS,
    START,
    TARGET_FOUR,
    TARGET_THREE,
    THREE_HANDS,
    three_hand_database,
)
from tests.service.geometric.replay import Replayer, continuity, within_limits


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito_pair")


@pytest.fixture(scope="module")
def four() -> Planner:
    return build_planner(shipped_database("vito_pair"), "vito_pair")


@pytest.fixture(scope="module")
def three(tmp_path_factory) -> Planner:
    return build_planner(three_hand_database(tmp_path_factory.mktemp("three")), "vito_pair")


def _request(start: Pose, target: Pose, level: str = "cartesian") -> PlanRequest:
    return PlanRequest(
        object="cylinder",
        start=Endpoint(pose=start),
        target=Endpoint(pose=target),
        level=level,  # type: ignore[arg-type]
        seed=1,
    )


def _handoffs(reply: PlanReply) -> list[tuple[str, str]]:
    assert reply.plan is not None
    return [
        (a.start.end_effector, a.end.end_effector)
        for a in reply.plan.actions
        if a.kind == "handoff"
    ]


def _assert_sound(scene, reply: PlanReply, target: Pose) -> None:
    assert reply.ok, reply.error
    assert reply.plan is not None
    cart = reply.plan.cartesian
    assert cart is not None and cart.scene == "vito_pair" and cart.steps
    assert within_limits(scene, cart) == []
    assert continuity(cart) == []
    findings = Replayer(scene).check(cart)
    assert findings == [], findings[:5]
    final, goal = from_pose(cart.steps[-1].expected_object_pose), from_pose(target)
    assert np.linalg.norm(final[:3, 3] - goal[:3, 3]) < 1e-3
    assert math.acos(min(1.0, abs(float(final[:3, 2] @ goal[:3, 2])))) < 0.01


def test_the_ends_of_the_table_localise_to_the_outer_hands_workspaces(four) -> None:
    db = four.database
    reach = {e.id: set(e.workspaces) for e in db.end_effectors}
    start = localize(db, "cylinder", START)
    target = localize(db, "cylinder", TARGET_FOUR)
    assert start.end_effector == target.end_effector == "table"
    assert [h for h in FOUR_HANDS if start.workspace in reach[h]] == ["a_right_hand"]
    assert [h for h in FOUR_HANDS if target.workspace in reach[h]] == ["b_left_hand"]


def test_four_hands_semantic_plan_passes_along_the_row_of_hands(four) -> None:
    reply = four.plan(_request(START, TARGET_FOUR, level="semantic"))
    assert reply.ok, reply.error
    assert _handoffs(reply) == list(zip(FOUR_HANDS, FOUR_HANDS[1:], strict=False))
    graph = SemanticGraph.build(four.database, "cylinder")
    assert {s.end_effector for s in graph.states} == {*FOUR_HANDS, "table"}


def _home_y(scene, hand: str) -> float:
    data = scene.make_data()
    return float(data.site_xpos[scene.index.hand(hand).site][1])


def test_four_hands_cartesian_plan_is_sound_and_hands_off_between_each_pair(scene, four) -> None:
    reply = four.plan(_request(START, TARGET_FOUR))
    _assert_sound(scene, reply, TARGET_FOUR)
    assert reply.plan is not None and reply.plan.cartesian is not None
    handoffs = _handoffs(reply)
    assert len(handoffs) == 3
    moved = {ee for s in reply.plan.cartesian.steps for ee in s.end_effectors}
    assert moved == set(FOUR_HANDS)
    # every handoff happens between the giver and the receiver (the preferred direction is
    # the giver's home towards the receiver's, for any pair of hands)
    states = reply.plan.states
    poses = reply.plan.cartesian.object_poses
    for i, (a, b) in enumerate(zip(states, states[1:], strict=False)):
        if (
            a.end_effector in FOUR_HANDS
            and b.end_effector in FOUR_HANDS
            and a.end_effector != b.end_effector
        ):
            y = poses[i + 1].position[1]
            lo, hi = sorted((_home_y(scene, a.end_effector), _home_y(scene, b.end_effector)))
            assert lo - 0.05 <= y <= hi + 0.05, (a, b, y, lo, hi)


def test_three_hands_cartesian_plan_is_sound_with_two_handoffs(scene, three) -> None:
    assert {e.id for e in three.database.end_effectors if e.movable} == set(THREE_HANDS)
    reply = three.plan(_request(START, TARGET_THREE))
    _assert_sound(scene, reply, TARGET_THREE)
    assert _handoffs(reply) == list(zip(THREE_HANDS, THREE_HANDS[1:], strict=False))
    assert reply.plan is not None and reply.plan.cartesian is not None
    moved = {ee for s in reply.plan.cartesian.steps for ee in s.end_effectors}
    assert moved == set(THREE_HANDS)
