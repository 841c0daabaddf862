"""The node's localisation tolerance (``localize_tolerance_m``): served on loopback, reported
in PREFIX/info and, per plan, in ``Plan.localized``."""

from __future__ import annotations

from pathlib import Path

import pytest

from baton.schemas.common import Pose, State
from baton.schemas.wire import Endpoint, PlanRequest
from tests.zenoh_util import node_on_port

LYING = (0.70710678, 0.0, 0.70710678, 0.0)
DROPPED = Pose(position=(0.422, -0.124, 0.735), quaternion_wxyz=LYING)  # 4 mm outside middle
REQUEST = PlanRequest(
    object="cylinder",
    start=Endpoint(pose=DROPPED),
    target=Endpoint(state=State(end_effector="table", grasp="table_lying", workspace="left")),
)


@pytest.mark.parametrize("tolerance", [None, 0.0, 0.01])
def test_the_node_localises_within_its_tolerance(vito_path: Path, make_client, tolerance):
    settings = {} if tolerance is None else {"localize_tolerance_m": tolerance}
    with node_on_port(vito_path, **settings) as (_, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        info = client.info()
        reply = client.plan(REQUEST, timeout=10)
    expected = 0.02 if tolerance is None else tolerance
    assert info.localize_tolerance_m == expected
    if expected == 0.0:
        assert not reply.ok and reply.error is not None
        assert reply.error.code == "pose_outside_workspaces"
        assert "tolerance of 0.000 m" in reply.error.message
        return
    assert reply.ok and reply.plan is not None, reply.error
    (localized,) = reply.plan.localized
    assert str(localized.state) == "table:table_lying:middle"
    assert localized.tolerance_m == expected
    assert localized.outside_m == pytest.approx(0.004, abs=1e-6)
