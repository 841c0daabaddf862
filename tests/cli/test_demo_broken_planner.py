"""``baton demo --trials 20`` with a planner that fails 40% of its requests must report about
60% success and exit non-zero: the demo's rate counts planner failures (issue 15)."""

from __future__ import annotations

import json
import re
import threading
from pathlib import Path
from typing import Any

import pytest

from baton.cli.demo_runner import run_demo
from baton.cli.main import build_parser
from baton.schemas.common import Pose
from baton.schemas.errors import GeometricFailure
from baton.schemas.wire import Plan, PlanRequest
from baton.service.node import default_planner_factory
from baton.service.planner import CartesianStage, Planner, SemanticResult

pytestmark = pytest.mark.slow

TRIAL = re.compile(r"trial-(\d+)")


class FailingStage:
    """The real cartesian stage, except that first requests of trials 0, 2, 5, 7, 10, ...
    (two in five: 40%) fail with ``geometric_failure``; replans pass through."""

    def __init__(self, real: CartesianStage) -> None:
        self._real = real
        self.scene_name = real.scene_name
        self.failed: list[str] = []

    def plan(
        self,
        planner: Planner,
        request: PlanRequest,
        semantic: SemanticResult,
        *,
        start_pose: Pose | None,
        target_pose: Pose | None,
        deadline: float | None,
        cancel: threading.Event | None,
        initial_joints: dict[str, float] | None = None,
    ) -> Plan:
        m = TRIAL.fullmatch(request.request_id or "")
        if m is not None and int(m.group(1)) % 5 in (0, 2):
            self.failed.append(m.group(0))
            raise GeometricFailure(f"injected failure for {m.group(0)}")
        return self._real.plan(
            planner,
            request,
            semantic,
            start_pose=start_pose,
            target_pose=target_pose,
            deadline=deadline,
            cancel=cancel,
            initial_joints=initial_joints,
        )


def test_a_planner_failing_40_percent_gives_about_60_percent_and_a_non_zero_exit(capsys):
    stages: list[FailingStage] = []

    def factory(path: Path, scene: str | None) -> Planner:
        planner = default_planner_factory(path, scene)
        assert planner.cartesian is not None
        stage = FailingStage(planner.cartesian)
        stages.append(stage)
        planner.cartesian = stage
        return planner

    args = build_parser().parse_args(["demo", "--trials", "20", "--json", "--no-record"])
    code = run_demo(args, planner_factory=factory)
    out = capsys.readouterr().out
    doc: dict[str, Any] = json.loads(out)  # stdout is exactly one JSON document
    s = doc["summary"]
    assert code != 0
    assert len(stages[0].failed) == 8
    assert s["counted"] == 20 and s["skipped_no_semantic_path"] == 0
    assert s["planned"] == 12
    assert s["planning_success_rate"] == pytest.approx(0.6)
    assert 0.5 <= s["success_rate"] <= 0.6
    assert s["success_rate"] == pytest.approx(
        s["planning_success_rate"] * s["execution_success_rate"]
    )
    planning = [f for f in s["failures"] if f["stage"] == "planning"]
    assert {f["name"] for f in planning} == set(stages[0].failed)
    assert all(f["outcome"] == "geometric_failure" for f in planning)
    assert all("injected failure" in f["message"] for f in planning)
