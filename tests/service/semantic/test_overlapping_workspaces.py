"""A pose in two overlapping workspaces is in both states (the contract allows overlapping
workspaces): the plan is the cheapest from any state the start pose is in to any the
target pose is in, as a search over explicit states finds. It used to take the workspace the
pose lies deepest in, and planned 10 where 5 was possible."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from baton.schemas.common import Pose, State
from baton.schemas.wire import Endpoint, PlanReply, PlanRequest
from baton.service.planner import Planner
from baton.service.semantic.localize import localize_candidates, localize_pose

# wl (y 0..0.5) overlaps wm (y -0.1..0.1) on y 0..0.1. The left hand reaches wl and wm, the
# right hand wm and wr; a handoff from left to right costs 3 more than a pick by the right.
DATABASE = """\
format: baton-db/1
name: overlap
objects:
  - {id: box}
end_effectors:
  - {id: table, movable: false, workspaces: [wl, wm, wr]}
  - {id: left, movable: true, workspaces: [wl, wm]}
  - {id: right, movable: true, workspaces: [wm, wr]}
workspaces:
  - {id: wl, adjacent: [wm], polygon: [[0.3, 0.0], [0.7, 0.0], [0.7, 0.5], [0.3, 0.5]], z: [0.7, 1.0]}
  - {id: wm, adjacent: [wr], polygon: [[0.3, -0.1], [0.7, -0.1], [0.7, 0.1], [0.3, 0.1]], z: [0.7, 1.0]}
  - {id: wr, polygon: [[0.3, -0.5], [0.7, -0.5], [0.7, -0.1], [0.3, -0.1]], z: [0.7, 1.0]}
grasps:
  - id: t_up
    object: box
    end_effector: table
    transitions: [l_top, r_top]
    object_in_end_effector: {position: [0, 0, 0.05], quaternion_wxyz: [1, 0, 0, 0]}
  - {id: l_top, object: box, end_effector: left, transitions: [t_up, {to: r_top, cost: 3}]}
  - {id: r_top, object: box, end_effector: right, transitions: [t_up]}
"""


def _pose(x: float, y: float) -> Pose:
    return Pose(position=(x, y, 0.75), quaternion_wxyz=(1, 0, 0, 0))


def _plan(planner: Planner, start: Pose | State, target: Pose | State) -> PlanReply:
    def end(e: Pose | State) -> Endpoint:
        return Endpoint(pose=e) if isinstance(e, Pose) else Endpoint(state=e)

    return planner.plan(PlanRequest(object="box", start=end(start), target=end(target)))


@pytest.fixture
def planner(tmp_path: Path) -> Planner:
    path = tmp_path / "overlap.yaml"
    path.write_text(DATABASE, encoding="utf-8")
    return Planner.from_path(path)


def test_a_pose_in_two_workspaces_plans_from_the_cheaper(planner: Planner) -> None:
    start = _pose(0.5, 0.07)  # in wl (0.07 deep) and wm (0.03 deep)
    found = localize_candidates(planner.database, "box", start)
    assert [f.state.workspace for f in found] == ["wl", "wm"]  # deepest first
    reply = _plan(planner, start, _pose(0.5, -0.3))
    assert reply.ok and reply.plan is not None, reply.error
    assert reply.plan.states[0].workspace == "wm"
    # the right hand picks in wm, moves to wr, places: 2 + 1 + 2
    assert reply.plan.cost == pytest.approx(5.0)
    assert [s.workspace for s in reply.plan.states] == ["wm", "wm", "wr", "wr"]
    # localize_pose still gives the preferred state alone: planning from it costs 10 (left hand, regrasp on the table in wm)
    preferred = localize_pose(planner.database, "box", start).state
    assert preferred.workspace == "wl"
    alone = _plan(planner, preferred, _pose(0.5, -0.3))
    assert alone.plan is not None and alone.plan.cost == pytest.approx(10.0)


def test_plans_between_poses_cost_the_least_over_every_state_they_are_in(
    planner: Planner,
) -> None:
    """Against explicit-state plans: the pose plan's cost is the minimum over the pairs."""
    xs = [0.5]
    ys = [0.45, 0.3, 0.08, 0.05, 0.0, -0.05, -0.1, -0.3]
    poses = [_pose(x, y) for x in xs for y in ys]
    for start, target in itertools.permutations(poses, 2):
        reply = _plan(planner, start, target)
        assert reply.ok and reply.plan is not None, reply.error
        costs = []
        sources = localize_candidates(planner.database, "box", start)
        targets = localize_candidates(planner.database, "box", target)
        for s, t in itertools.product(sources, targets):
            if s.state == t.state:
                continue  # one state, two places: a cycle, checked by the same-state tests
            by_state = _plan(planner, s.state, t.state)
            if by_state.ok and by_state.plan is not None:
                costs.append(by_state.plan.cost)
        if costs:
            assert reply.plan.cost <= min(costs) + 1e-9, (start, target, reply.plan.cost, costs)
        assert reply.plan.states[0] in [s.state for s in sources]
        assert reply.plan.states[-1] in [t.state for t in targets]
