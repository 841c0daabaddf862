"""Backtracking rounds resume after the actions their plan shares with an earlier round's
(``baton/service/geometric/prefixes.py``): the same plans as converting every round from the
start, and the reuse really happens."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from baton.databases import shipped_database
from baton.demo.experiments import random_pair
from baton.demo.resting import RestingPlaces
from baton.scenes.loader import load_scene
from baton.schemas.common import State
from baton.schemas.wire import Action, Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.prefixes import Checkpoint, PrefixMemo
from baton.service.geometric.settings import GeometricSettings
from baton.service.geometric.steps import BuilderMark, ConversionSettings, StepBuilder, World


def _state(e: str, g: str, w: str) -> State:
    return State(end_effector=e, grasp=g, workspace=w)


A = _state("table", "t_up", "w1")
B = _state("right", "r_top", "w1")
C = _state("right", "r_top", "w2")
D = _state("table", "t_up", "w2")
E = _state("left", "l_top", "w2")


def _actions() -> list[Action]:
    return [
        Action(kind="pick", start=A, end=B, cost=1.0),
        Action(kind="move", start=B, end=C, cost=1.0, via=["w1", "w2"]),
        Action(kind="place", start=C, end=D, cost=1.0),
        Action(kind="pick", start=D, end=E, cost=1.0),
    ]


def _checkpoint(tag: int) -> Checkpoint:
    world = World({"j": float(tag)}, np.eye(4), "table", None)
    mark = BuilderMark((), {}, {}, tag)
    return Checkpoint(world, mark, (), tag, {}, None)


def test_the_longest_shared_prefix_is_found_and_never_the_whole_plan():
    memo = PrefixMemo()
    states, actions = [A, B, C, D, E], _actions()
    memo.put(states[:2], actions[:1], _checkpoint(1))  # after the pick
    memo.put(states[:4], actions[:3], _checkpoint(3))  # after the place
    found = memo.longest(states, actions)
    assert found is not None and found[0] == 3 and found[1].state_at == 3
    # a plan that ends with the place: its last action is converted, not resumed past
    found = memo.longest(states[:4], actions[:3])
    assert found is not None and found[0] == 1
    # another plan that shares no prefix (a different first grasp)
    other = [Action(kind="pick", start=A, end=E, cost=1.0), *actions[1:]]
    assert memo.longest(states, other) is None
    # the same actions from other states are another prefix
    assert memo.longest([A, C, C, D, E], actions) is None


def test_a_builder_resumed_from_its_mark_continues_its_random_sequences(vito_db):
    from baton.service.geometric.stage import build_cartesian_stage

    stage = build_cartesian_stage(vito_db, "vito")

    def builder() -> StepBuilder:
        return StepBuilder(
            stage.robot,
            stage.motion,
            seed=5,
            settings=ConversionSettings(),
            deadline=None,
            cancel=None,
            object_id="cylinder",
        )

    first = builder()
    first.rng.random(3)
    first.check_rng.random(2)
    mark = first.mark()
    expected = (first.rng.random(4), first.check_rng.random(4))
    resumed = builder()
    resumed.resume(mark)
    assert np.array_equal(resumed.rng.random(4), expected[0])
    assert np.array_equal(resumed.check_rng.random(4), expected[1])
    assert resumed.steps == [] and resumed.steps is not first.steps


def _reply(planner, request):
    planner.cartesian.cache.poses.poses.clear()
    planner.cartesian.cache.failed_arcs.clear()
    reply = planner.plan(request)
    if not reply.ok:
        return reply.error.code, reply.error.message
    plan = reply.plan.model_dump()
    plan.pop("timing_ms", None)
    return plan


@pytest.mark.slow
def test_resumed_rounds_make_the_plans_converting_from_the_start_makes(caplog):
    """Random pairs of the box of vito_objects: its plans backtrack often (grasps the
    table or the other arm rules out late). Every reply is the same with and without
    resuming, and some conversions did resume."""
    db = shipped_database("vito_objects")
    resuming = build_planner(db, "vito_objects")
    from_start = build_planner(db, "vito_objects", GeometricSettings(resume_rounds=False))
    places = RestingPlaces(resuming.database, load_scene("vito_objects"), "box")
    rng = np.random.default_rng(2026)
    resumed = 0
    for i in range(30):
        pair = random_pair(rng, places, index=i)
        request = PlanRequest(
            object="box",
            start=Endpoint(pose=pair.start_pose),
            target=Endpoint(pose=pair.target_pose),
            level="cartesian",
            seed=i,
        )
        with caplog.at_level(logging.DEBUG, logger="baton.service.geometric.conversion"):
            caplog.clear()
            got = _reply(resuming, request)
            resumed += sum("conversion resumed" in r.getMessage() for r in caplog.records)
        assert got == _reply(from_start, request), f"pair {i}"
    assert resumed > 0, "no backtracking round resumed a shared prefix"
