"""Error codes as a client sees them over real Zenoh: a scene that does not bind the
database's end-effectors is ``scene_mismatch`` (never ``internal``), and the codec's size
limit holds on every queryable."""

from __future__ import annotations

from pathlib import Path

import pytest
import zenoh

from baton.schemas.errors import SceneMismatch
from baton.schemas.wire import ErrorInfo
from baton.service.database.yaml_io import read_yaml
from baton.service.geometric.stage import build_cartesian_stage
from baton.service.planner import Planner
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.service.node.test_node import TABLE_STATES, raw_get, state_request
from tests.zenoh_util import node_on_port

FIG4 = DATABASES / "paper_fig4.yaml"


def _fig4_with_the_vito_stage(path: Path, scene: str | None) -> Planner:
    """The Fig. 4 database (hands e1..e3) planned with the Vito scene's stage: a deployment
    error the node must report as such."""
    vito = read_yaml(DATABASES / "vito_cylinder.yaml")
    planner = Planner.from_path(path, cartesian=build_cartesian_stage(vito, "vito"))
    return planner


def test_a_scene_that_binds_no_hand_of_the_plan_is_scene_mismatch_on_the_wire(make_client):
    with node_on_port(FIG4, planner_factory=_fig4_with_the_vito_stage) as (_node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        reply = client.plan(
            state_request(TABLE_STATES[2], TABLE_STATES[0], level="cartesian", request_id="m1"),
            timeout=10,
        )
        semantic = client.plan(state_request(TABLE_STATES[2], TABLE_STATES[0]), timeout=10)
    assert not reply.ok and reply.request_id == "m1"
    assert reply.error is not None and reply.error.code == "scene_mismatch"
    assert "not bound as hands in scene 'vito'" in reply.error.message
    assert "left_hand, right_hand" in reply.error.message
    assert semantic.ok  # the semantic level does not need the scene


def test_loading_a_scene_that_does_not_fit_the_database_is_scene_mismatch(fig4):
    with pytest.raises(SceneMismatch, match="does not fit database") as caught:
        build_cartesian_stage(fig4, "vito")
    assert caught.value.code == "scene_mismatch"


def test_the_size_limit_holds_on_the_graph_queryable():
    with node_on_port(FIG4, max_payload_bytes=2048) as (node, connect):
        with zenoh.open(loopback_config(connect=[connect])) as session:
            big = b'{"object": "' + b"c" * 4000 + b'"}'
            replies = raw_get(session, node.keys.graph, big)
    assert len(replies) == 1
    ok, err = replies[0]
    assert ok is None and err is not None
    info = ErrorInfo.model_validate_json(err)
    assert info.code == "invalid_request" and "exceeds the limit of 2048 bytes" in info.message
