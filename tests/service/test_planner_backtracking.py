"""Geometric backtracking belongs to the facade: an injected cartesian stage converts ONE
semantic plan or raises ArcInfeasible; ``Planner`` filters that arc and searches again.

The stage here is a test double of the geometric layer only (it rejects chosen arcs and
otherwise returns an object-pose-only plan); the planner, its graph and its search are the
real ones, on the paper's Fig. 4 database.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import pytest

from baton.schemas.cartesian import CartesianPlan, FailureReason, FilteredArc
from baton.schemas.common import Pose, State
from baton.schemas.errors import ArcInfeasible, SceneMismatch
from baton.schemas.wire import PlanRequest
from baton.service.cartesian import Conversion
from baton.service.planner import Planner, Timeouts

START = State(end_effector="e1", grasp="g3", workspace="w3")
TARGET = State(end_effector="e1", grasp="g1", workspace="w1")


class RejectingStage:
    """Rejects every plan that uses one of ``rejects`` (with ``reason``); records each plan."""

    scene_name = "rejecting"
    bound_objects = None
    scene_objects: dict[str, Pose] = {}

    def __init__(
        self,
        rejects: set[tuple[State, State]],
        *,
        reason: FailureReason = "collision",
        remembered: Sequence[FilteredArc] = (),
    ) -> None:
        self.rejects = rejects
        self.reason: FailureReason = reason
        self.remembered = list(remembered)
        self.converted: list[list[State]] = []

    def remembered_failures(self) -> list[FilteredArc]:
        return self.remembered

    def convert(self, job: Conversion) -> CartesianPlan:
        states = job.plan.states
        self.converted.append(list(states))
        for arc in zip(states, states[1:], strict=False):
            if arc in self.rejects:
                raise ArcInfeasible(
                    FilteredArc(
                        source=arc[0], target=arc[1], reason=self.reason, detail="test rejects it"
                    )
                )
        poses = [Pose(position=(0.0, 0.0, 0.0))] * len(states)
        return CartesianPlan(scene=self.scene_name, seed=0, object_poses=poses, steps=[])


def _request(level: str = "cartesian", **extra: object) -> PlanRequest:
    return PlanRequest.model_validate(
        {
            "object": "cylinder",
            "level": level,
            "start": {"state": START.model_dump()},
            "target": {"state": TARGET.model_dump()},
            **extra,
        }
    )


def _arcs(states: Sequence[State]) -> list[tuple[State, State]]:
    return list(zip(states, states[1:], strict=False))


@pytest.fixture
def semantic_states(fig4_path) -> list[State]:
    reply = Planner.from_path(fig4_path).plan(_request("semantic"))
    assert reply.ok and reply.plan is not None
    return list(reply.plan.states)


def test_an_infeasible_arc_is_filtered_and_the_search_runs_again(fig4_path, semantic_states):
    rejected = _arcs(semantic_states)[1]
    stage = RejectingStage({rejected})
    planner = Planner.from_path(fig4_path, cartesian=stage)

    reply = planner.plan(_request())

    assert reply.ok, reply.error
    assert reply.plan is not None and reply.plan.cartesian is not None
    assert rejected not in _arcs(reply.plan.states)
    assert [(a.source, a.target, a.reason) for a in reply.plan.filtered_arcs] == [
        (rejected[0], rejected[1], "collision")
    ]
    assert stage.converted[0] == semantic_states  # the cheapest plan was tried first
    # The replacement is exactly the semantic plan that excludes the arc.
    excluded = Planner.from_path(fig4_path).plan(
        _request(
            "semantic",
            exclude_arcs=[{"source": rejected[0].model_dump(), "target": rejected[1].model_dump()}],
        )
    )
    assert excluded.plan is not None and reply.plan.states == excluded.plan.states


def test_every_plan_infeasible_is_a_geometric_failure_listing_the_arcs(fig4_path, semantic_states):
    """``geometric_failure``, as the wire contract says ("no motion exists for a step and no
    other semantic plan is left to try"): it was ``no_plan``, the code of a database with no
    semantic plan at all (an outside trial read the contract against it)."""
    graph = Planner.from_path(fig4_path).graph_of("cylinder")
    every_arc = {(graph.state(a), graph.state(b)) for a, b, _kind, _cost in graph.arcs()}
    stage = RejectingStage(every_arc)
    planner = Planner.from_path(fig4_path, cartesian=stage, max_rounds=1000)

    reply = planner.plan(_request())

    assert not reply.ok and reply.error is not None
    assert reply.error.code == "geometric_failure"
    assert "every semantic plan uses an infeasible arc" in reply.error.message
    first = _arcs(semantic_states)[0]
    assert f"{first[0]} -> {first[1]} (collision: test rejects it)" in reply.error.message


def test_rounds_are_bounded(fig4_path, semantic_states):
    stage = RejectingStage(set(_arcs(semantic_states)))
    planner = Planner.from_path(fig4_path, cartesian=stage, max_rounds=1)

    reply = planner.plan(_request())

    assert reply.error is not None and reply.error.code == "geometric_failure"
    assert "in 1 rounds" in reply.error.message
    assert len(stage.converted) == 1


def test_a_timeout_stops_backtracking(fig4_path, semantic_states):
    stage = RejectingStage({_arcs(semantic_states)[0]}, reason="timeout")
    planner = Planner.from_path(fig4_path, cartesian=stage)

    reply = planner.plan(_request())

    assert reply.error is not None and reply.error.code == "timeout"
    assert "ran out of time" in reply.error.message
    assert len(stage.converted) == 1


def test_remembered_failures_are_excluded_before_converting(fig4_path, semantic_states):
    arc = _arcs(semantic_states)[2]
    known = FilteredArc(source=arc[0], target=arc[1], reason="ik", detail="seen before")
    stage = RejectingStage(set(), remembered=[known])
    planner = Planner.from_path(fig4_path, cartesian=stage)

    reply = planner.plan(_request())

    assert reply.ok and reply.plan is not None
    assert arc not in _arcs(stage.converted[0])  # never offered to the stage
    assert [a.detail for a in reply.plan.filtered_arcs] == ["seen before (remembered)"]


def test_stage_errors_become_replies_with_their_code(fig4_path):
    class Mismatched(RejectingStage):
        def convert(self, job: Conversion) -> CartesianPlan:
            raise SceneMismatch("end-effector e1 is not bound")

    planner = Planner.from_path(fig4_path, cartesian=Mismatched(set()))
    reply = planner.plan(_request())
    assert reply.error is not None and reply.error.code == "scene_mismatch"


def test_internal_errors_never_send_their_text(fig4_path):
    class Broken(RejectingStage):
        def convert(self, job: Conversion) -> CartesianPlan:
            raise RuntimeError("secret /home/someone/path")

    reply = Planner.from_path(fig4_path, cartesian=Broken(set())).plan(_request())
    assert reply.error is not None and reply.error.code == "internal"
    assert "secret" not in reply.error.message and "RuntimeError" not in reply.error.message


def test_the_deadline_is_set_once_from_when_the_request_arrived(fig4_path):
    planner = Planner.from_path(fig4_path, cartesian=RejectingStage(set()))

    late = planner.plan(
        _request(timeout_s=0.5), received=time.monotonic() - 1.0, timeouts=Timeouts()
    )
    assert late.error is not None and late.error.code == "timeout"
    assert "past its deadline of 0.5 s" in late.error.message
    capped = planner.plan(
        _request(timeout_s=100.0), received=time.monotonic() - 2.0, timeouts=Timeouts(max_s=1.0)
    )
    assert capped.error is not None and capped.error.code == "timeout"
    default = planner.plan(
        _request(), received=time.monotonic() - 2.0, timeouts=Timeouts(default_s=1.0)
    )
    assert default.error is not None and default.error.code == "timeout"
    assert planner.plan(_request(), received=time.monotonic() - 2.0).ok  # no deadline at all


def test_execute_needs_a_cartesian_level(fig4_path):
    reply = Planner.from_path(fig4_path).plan(_request("semantic", execute=True))
    assert reply.error is not None and reply.error.code == "invalid_request"
    assert "execute: true needs level: 'cartesian'" in reply.error.message


def test_a_no_plan_message_quotes_each_arcs_detail_clipped():
    from baton.service.planner import LISTED_DETAIL_CHARS, _listing

    a = State(end_effector="e1", grasp="g1", workspace="w1")
    b = State(end_effector="e2", grasp="g2", workspace="w1")
    short = FilteredArc(source=a, target=b, reason="ik", detail="")
    long = FilteredArc(source=b, target=a, reason="collision", detail="x" * 1000)
    listed = _listing([short, long])
    assert listed.startswith("; filtered arcs: e1:g1:w1 -> e2:g2:w1 (ik), e2:g2:w1 -> e1:g1:w1 (")
    assert "(collision: " + "x" * (LISTED_DETAIL_CHARS - 1) + "\u2026)" in listed
