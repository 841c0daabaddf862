"""Issue 14 item 1: poses of one state that are different places still move the object."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from baton.databases import shipped_database
from baton.scenes.symmetry import Symmetry
from baton.schemas.common import Pose, State
from baton.schemas.errors import NoPlan
from baton.schemas.wire import ArcRef, Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.planner import Planner
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.localize import Tolerances
from baton.service.semantic.poses import rotation_angle, same_place
from baton.service.semantic.search import shortest_cycle
from tests.service.semantic.brute import bellman_ford, contract_arcs
from tests.service.semantic.test_properties import databases

ROOT = Path(__file__).resolve().parents[3]
START = Pose(position=(0.52, -0.27, 0.80), quaternion_wxyz=(1.0, 0.0, 0.0, 0.0))
TARGET = Pose(position=(0.62, -0.22, 0.80), quaternion_wxyz=(1.0, 0.0, 0.0, 0.0))


@pytest.fixture(scope="module")
def planner(vito_path):
    return Planner.from_path(vito_path)


def _plan(planner, start, target, **kw):
    return planner.plan(
        PlanRequest(
            object="cylinder", start=Endpoint(pose=start), target=Endpoint(pose=target), **kw
        )
    )


def test_the_cli_moves_an_object_within_its_workspace():
    argv = [sys.executable, "-m", "baton.cli", "plan", "--db", "vito_cylinder"]
    argv += ["--object", "cylinder", "--start-pose", "0.52,-0.27,0.80"]
    argv += ["--target-pose", "0.62,-0.22,0.80", "--json"]
    done = subprocess.run(
        argv,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    reply = json.loads(done.stdout)
    kinds = [a["kind"] for a in reply["plan"]["actions"]]
    assert len(kinds) >= 2 and kinds[0] == "pick" and kinds[-1] == "place", kinds


def test_a_new_place_in_the_same_state_is_the_cheapest_pick_and_place(planner):
    reply = _plan(planner, START, TARGET)
    assert reply.ok, reply.error
    plan = reply.plan
    assert plan.states[0] == plan.states[-1]
    assert [a.kind for a in plan.actions] == ["pick", "place"]
    assert plan.cost == sum(a.cost for a in plan.actions) == 4.0
    # the cheapest cycle: nothing leaves the state and comes back for less
    graph = planner.graph_of("cylinder")
    node = graph.index_of(plan.states[0])
    assert plan.cost == _brute_cycle(graph, node)


def test_the_same_place_within_the_tolerances_needs_nothing(planner):
    for target in (START, START.model_copy(update={"position": (0.525, -0.27, 0.80)})):
        reply = _plan(planner, START, target)
        assert reply.ok and reply.plan.actions == [] and reply.plan.cost == 0.0


def _turned(pose: Pose, angle: float) -> Pose:
    """``pose`` turned ``angle`` rad about the world's z (the surface normal)."""
    q = (math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2))
    return pose.model_copy(update={"quaternion_wxyz": q})


def test_a_turn_about_the_cylinders_axis_is_the_same_place(planner):
    """Upright, 0.5 rad about its axis: the cylinder looks the same (its symmetry; the
    executor's monitor never measures the turn). It was a pick and a place that ended at a
    turn nobody asked for (outside trial); there is nothing to do."""
    reply = _plan(planner, START, _turned(START, 0.5))
    assert reply.ok and reply.plan.actions == [] and reply.plan.cost == 0.0
    # its other end up (a half turn about a diameter): the same body in the same place
    flipped = START.model_copy(update={"quaternion_wxyz": (0.0, 1.0, 0.0, 0.0)})
    assert same_place(START, flipped, Tolerances(), Symmetry("cylinder"))
    assert not same_place(START, flipped, Tolerances())


def test_a_rotation_of_a_box_about_the_surface_normal_is_a_different_place():
    """A box turned 0.5 rad where it stands: same resting grasp and workspace, a different
    pose, picked and put down turned; turned half round it looks the same: nothing."""
    boxes = Planner.from_path(shipped_database("vito_objects"))
    standing = Pose(position=(0.55, 0.25, 0.775))

    def plan(target: Pose):
        request = PlanRequest(
            object="box", start=Endpoint(pose=standing), target=Endpoint(pose=target)
        )
        return boxes.plan(request)

    reply = plan(_turned(standing, 0.5))
    assert reply.ok, reply.error
    assert [a.kind for a in reply.plan.actions] == ["pick", "place"]
    reply = plan(_turned(standing, math.pi))
    assert reply.ok and reply.plan.actions == []


def test_a_target_state_equal_to_the_start_needs_nothing(planner):
    state = planner.plan_semantic(
        PlanRequest(object="cylinder", start=Endpoint(pose=START), target=Endpoint(pose=START))
    ).plan.states[0]
    reply = planner.plan(
        PlanRequest(object="cylinder", start=Endpoint(pose=START), target=Endpoint(state=state))
    )
    assert reply.ok and reply.plan.actions == []


def test_excluded_arcs_apply_to_the_cycle(planner):
    first = _plan(planner, START, TARGET).plan
    pick = first.actions[0]
    second = _plan(
        planner, START, TARGET, exclude_arcs=[ArcRef(source=pick.start, target=pick.end)]
    )
    assert second.ok, second.error
    steps = set(zip(second.plan.states, second.plan.states[1:], strict=False))
    assert (pick.start, pick.end) not in steps
    assert second.plan.cost >= first.cost


def test_same_place_tolerances():
    tol = Tolerances()
    assert same_place(START, START, tol)
    assert not same_place(START, TARGET, tol)
    assert rotation_angle((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)) == pytest.approx(math.pi)
    # q and -q are the same rotation
    assert rotation_angle((0.6, 0.0, 0.8, 0.0), (-0.6, 0.0, -0.8, 0.0)) == pytest.approx(0.0)


def _brute_cycle(graph: SemanticGraph, node: int) -> float:
    """Least w(node, v) + dist(v, node) over the arcs leaving node, by Bellman-Ford."""
    db_nodes = {(s.end_effector, s.grasp, s.workspace) for s in graph.states}
    arcs = {
        ((a.end_effector, a.grasp, a.workspace), (b.end_effector, b.grasp, b.workspace)): w
        for s, t, _, w in graph.arcs()
        for a, b in [(graph.state(s), graph.state(t))]
    }
    key = graph.state(node)
    here = (key.end_effector, key.grasp, key.workspace)
    best = math.inf
    for (u, v), w in arcs.items():
        if u == here:
            best = min(best, w + bellman_ford(db_nodes, arcs, v)[here])
    return best


@settings(max_examples=100, deadline=None)
@given(db=databases(), data=st.data(), move=st.sampled_from([0.0, 1.0, 2.5]))
def test_shortest_cycle_matches_brute_force(db, data, move):
    from baton.schemas.wire import CostModel

    graph = SemanticGraph.build(db, "obj")
    nodes, arcs = contract_arcs(db, "obj", move=move)
    if not nodes:
        return
    here = data.draw(st.sampled_from(sorted(nodes)))
    node = graph.index_of(State(end_effector=here[0], grasp=here[1], workspace=here[2]))
    expected = min(
        (w + bellman_ford(nodes, arcs, v)[here] for (u, v), w in arcs.items() if u == here),
        default=math.inf,
    )
    try:
        cycle = shortest_cycle(graph, node, costs=CostModel(move=move))
    except NoPlan:
        assert math.isinf(expected)
        return
    assert math.isclose(cycle.cost, expected, abs_tol=1e-9)
    assert cycle.nodes[0] == cycle.nodes[-1] == node and len(cycle.nodes) >= 2
    weights = graph.weights(CostModel(move=move))
    total = 0.0
    for u, v in zip(cycle.nodes, cycle.nodes[1:], strict=False):
        lo, hi = int(graph.arc_indptr[u]), int(graph.arc_indptr[u + 1])
        k = lo + int(np.nonzero(graph.arc_target[lo:hi] == v)[0][0])
        total += float(weights[k])
    assert math.isclose(total, cycle.cost, abs_tol=1e-9)


def test_the_cartesian_plan_places_the_object_at_the_target_pose(vito_path):
    from baton.transforms import from_pose

    planner = build_planner(vito_path, "vito")
    reply = _plan(planner, START, TARGET, level="cartesian", seed=1)
    assert reply.ok, reply.error
    cartesian = reply.plan.cartesian
    assert cartesian is not None
    kinds = [s.kind for s in cartesian.steps]
    assert "close" in kinds and "open" in kinds
    last_open = max(i for i, k in enumerate(kinds) if k == "open")
    placed = from_pose(cartesian.steps[last_open].expected_object_pose)
    final = from_pose(cartesian.steps[-1].expected_object_pose)
    goal = from_pose(TARGET)
    for pose in (placed, final):
        assert np.linalg.norm(pose[:3, 3] - goal[:3, 3]) < 1e-3
        assert math.acos(min(1.0, abs(float(pose[:3, 2] @ goal[:3, 2])))) < 0.01
    assert (
        np.linalg.norm(from_pose(cartesian.steps[0].expected_object_pose)[:3, 3] - goal[:3, 3])
        > 0.1
    )
