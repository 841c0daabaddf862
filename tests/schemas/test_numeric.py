"""Numeric edge cases of the schemas: quaternion norms that overflow, seeds out of range, arc
costs so large their sums would overflow. Each is rejected with a clear message, or handled
exactly, before it reaches planning."""

from __future__ import annotations

import json
import math

import pytest
from pydantic import ValidationError

from baton.schemas.codec import RejectedRequest, decode
from baton.schemas.common import MAX_COST, Pose, State
from baton.schemas.database import TransitionRecord
from baton.schemas.execution import ExecuteRequest
from baton.schemas.wire import CostModel, PlanRequest
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import shortest_path


def test_a_huge_quaternion_normalises_exactly():
    # sqrt(sum of squares) overflows to inf here, and q / inf is the zero quaternion.
    pose = Pose(position=(0, 0, 0), quaternion_wxyz=(1e300, 0, 0, 0))
    assert pose.quaternion_wxyz == (1.0, 0.0, 0.0, 0.0)
    pose = Pose(position=(0, 0, 0), quaternion_wxyz=(1e300, 1e300, 0, 0))
    assert pose.quaternion_wxyz == pytest.approx((math.sqrt(0.5), math.sqrt(0.5), 0, 0))


def test_a_tiny_quaternion_normalises_exactly():
    pose = Pose(position=(0, 0, 0), quaternion_wxyz=(0, 0, 3e-10, 4e-10))
    assert pose.quaternion_wxyz == pytest.approx((0, 0, 0.6, 0.8))


def test_a_quaternion_whose_norm_is_not_finite_is_rejected():
    with pytest.raises(ValidationError, match="quaternion norm overflows"):
        Pose(position=(0, 0, 0), quaternion_wxyz=(1.7e308, 1.7e308, 0, 0))


@pytest.mark.parametrize("q", [(0, 0, 0, 0), (-0.0, 0.0, -0.0, 0.0)])
def test_a_zero_quaternion_is_rejected(q):
    with pytest.raises(ValidationError, match="must not be zero"):
        Pose(position=(0, 0, 0), quaternion_wxyz=q)


@pytest.mark.parametrize(
    ("q", "unit"),
    [
        ((1e-13, 0, 0, 0), (1, 0, 0, 0)),
        ((1e-300, 0, 0, 0), (1, 0, 0, 0)),
        ((0, 5e-324, 0, 0), (0, 1, 0, 0)),  # the smallest subnormal
        ((0, 0, 3e-310, -4e-310), (0, 0, 0.6, -0.8)),
    ],
)
def test_a_quaternion_of_tiny_but_nonzero_components_normalises(q, unit):
    """The contract: very small finite components normalise exactly; only zero is refused."""
    assert Pose(position=(0, 0, 0), quaternion_wxyz=q).quaternion_wxyz == pytest.approx(unit)


def _request(**extra) -> bytes:
    body = {
        "object": "cylinder",
        "start": {"state": {"end_effector": "e1", "grasp": "g3", "workspace": "w3"}},
        "target": {"state": {"end_effector": "e1", "grasp": "g1", "workspace": "w1"}},
        "level": "cartesian",
        **extra,
    }
    return json.dumps(body).encode()


@pytest.mark.parametrize("seed", [-1, 2**63, 10**40])
def test_a_seed_out_of_range_is_an_invalid_request(seed: int):
    with pytest.raises(RejectedRequest, match="seed") as caught:
        decode(_request(seed=seed), PlanRequest, max_bytes=1 << 16)
    assert caught.value.code == "invalid_request"


def test_a_seed_in_range_is_accepted():
    assert decode(_request(seed=2**63 - 1), PlanRequest, max_bytes=1 << 16).seed == 2**63 - 1


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_a_non_finite_cost_is_called_that(value: float):
    """Not 'should be less than or equal to 1e9', which a NaN is not either."""
    with pytest.raises(ValidationError, match="Input should be a finite number"):
        CostModel(quality_weight=value)


@pytest.mark.parametrize("text", ["NaN", "-Infinity", "Infinity"])
def test_a_non_finite_plan_cost_on_the_wire_is_called_that(text: str):
    """A plan's cost (NonNegative) as an executor receives it in ``execution/run``: NaN and
    -inf were "greater than or equal to 0", which says nothing of what is wrong."""
    body = json.dumps(
        {"object": "cylinder", "plan": {"cost": 0.0, "states": [], "actions": []}}
    ).replace('"cost": 0.0', f'"cost": {text}')
    with pytest.raises(RejectedRequest, match=r"plan\.cost: Input should be a finite number"):
        decode(body.encode(), ExecuteRequest, max_bytes=1 << 16)


@pytest.mark.parametrize("field", ["move", "transition", "quality_weight"])
def test_a_huge_request_cost_is_rejected(field: str):
    with pytest.raises(ValidationError, match="less than or equal to 1000000000"):
        CostModel(**{field: 1e308})


def test_a_huge_database_cost_is_rejected():
    with pytest.raises(ValidationError, match="less than or equal to 1000000000"):
        TransitionRecord(to="g1", cost=1e308)


def test_the_largest_costs_still_plan(fig4):
    # At MAX_COST per arc the sums stay finite and exact: the plan of Fig. 7 (5 moves or
    # transitions of each kind) costs exactly what it costs at unit prices, times MAX_COST.
    graph = SemanticGraph.build(fig4, "cylinder")
    start = graph.index_of(State.parse("e1:g3:w3"))
    target = graph.index_of(State.parse("e1:g1:w1"))
    unit = shortest_path(graph, start, target, costs=CostModel(move=1.0, transition=1.0))
    huge = shortest_path(graph, start, target, costs=CostModel(move=MAX_COST, transition=MAX_COST))
    assert math.isfinite(huge.cost)
    assert huge.cost == unit.cost * MAX_COST
