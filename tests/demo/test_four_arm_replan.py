"""The four-arm cell is monitored and replanned like Vito: the cylinder knocked in robot A's
outer hand as it closes is detected, replanned from where it really is, and still ends at
robot B's end of the table after the handoffs."""

from __future__ import annotations

import dataclasses
import math

import pytest

from baton.cli.demo_runner import demo_cell
from baton.cli.main import build_parser
from baton.demo.scene_demo import load_scene_demo
from baton.schemas.execution import ExecutorAck, FailureInjection
from baton.service.database import load_database

pytestmark = pytest.mark.slow


def test_a_knocked_cylinder_is_replanned_and_still_crosses_four_arms() -> None:
    args = build_parser().parse_args(["demo", "--scene", "vito_pair", "--no-record"])
    args.test_hooks = True
    demo = load_scene_demo("vito_pair")
    db = load_database(demo.database).db
    push = FailureInjection(
        step_kind="close",
        at_fraction=0.0,
        force=(0.0, 10.0, 0.0),
        point=(0.0, 0.0, -0.1),
        duration_s=0.1,
    )
    with demo_cell(args, demo.database, db) as (client, _):
        replies = list(
            client.session.get(
                client.keys.execution_inject, payload=push.model_dump_json(), timeout=10.0
            )
        )
        assert replies and replies[0].ok is not None
        assert ExecutorAck.model_validate_json(replies[0].ok.payload.to_bytes()).ok
        result = client.run(dataclasses.replace(demo.experiments[0], name="pushed"))
    failed = [e for e in result.events if e.kind == "step_failed"]
    assert failed and failed[0].reason in ("dropped", "slipped", "misplaced"), failed
    assert any(e.kind == "replan_requested" and e.object_pose for e in result.events)
    assert result.replans >= 1
    # the replanned plan's steps name the hands they move, as the first plan's do
    entries = result.to_json()["steps"]
    replanned = [s for s in entries if s["attempt"] >= 1 and s["kind"] != "replanned"]
    assert replanned and all(s["end_effectors"] for s in replanned), replanned
    # what each replan chose is said (an outside tester could not tell which grasps it used)
    said = [s["message"] for s in entries if s["kind"] == "replanned"]
    assert len(said) == result.replans and all(" steps (pick " in m for m in said), said
    failed = [s for s in entries if s["status"] == "failed"]
    assert failed and all(s["message"] for s in failed), failed
    assert result.success, (result.outcome, result.message)
    assert result.position_error_m is not None and result.position_error_m <= 0.01
    assert result.orientation_error_rad is not None
    assert result.orientation_error_rad <= math.radians(5)
