"""What ``baton demo --trials N`` counts (issue 15): a planner that fails 40% of its requests
gives about 60% and a non-zero exit; only pairs with no semantic path are skipped, and those
never reach the planner or the executor."""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest

from baton.cli.demo_runner import run_demo
from baton.cli.main import build_parser
from baton.demo.experiments import default_database
from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.errors import GeometricFailure
from baton.schemas.wire import PlanRequest
from baton.service.database import dump_yaml, load_database
from baton.service.node import default_planner_factory
from baton.service.planner import CartesianStage, Conversion, Planner

pytestmark = pytest.mark.slow

TRIAL = re.compile(r"trial-(\d+)")


class FailingStage:
    """The real cartesian stage, except that first requests of trials 0, 2, 5, 7, 10, ...
    (two in five: 40%) fail with ``geometric_failure``; replans pass through."""

    def __init__(self, real: CartesianStage) -> None:
        self._real = real
        self.scene_name = real.scene_name
        self.bound_objects = real.bound_objects
        self.scene_objects = real.scene_objects
        self.failed: list[str] = []

    def remembered_failures(self) -> Sequence[FilteredArc]:
        return self._real.remembered_failures()

    def convert(self, job: Conversion) -> CartesianPlan:
        m = TRIAL.fullmatch(job.request.request_id or "")
        if m is not None and int(m.group(1)) % 5 in (0, 2):
            self.failed.append(m.group(0))
            raise GeometricFailure(f"injected failure for {m.group(0)}")
        return self._real.convert(job)


def test_a_planner_failing_40_percent_gives_about_60_percent_and_a_non_zero_exit(capsys):
    stages: list[FailingStage] = []

    def factory(path: Path, scene: str | None) -> Planner:
        planner = default_planner_factory(path, scene)
        assert planner.cartesian is not None
        stage = FailingStage(planner.cartesian)
        stages.append(stage)
        planner.cartesian = stage
        return planner

    args = build_parser().parse_args(
        ["demo", "--trials", "20", "--faces", "same", "--json", "--no-record"]
    )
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


def test_only_pairs_without_a_semantic_path_are_skipped_and_never_run(tmp_path, capsys):
    """The Vito database with no hand reaching the left workspace: a pair from or to it has
    no semantic path. The real planner and executor run only the other pairs."""
    db = load_database(default_database()).db
    hands = [
        e.model_copy(update={"workspaces": [w for w in e.workspaces if w != "left"]})
        if e.movable
        else e
        for e in db.end_effectors
    ]
    path = tmp_path / "no_left.yaml"
    path.write_text(dump_yaml(db.model_copy(update={"end_effectors": hands})))
    planned: list[str] = []

    def factory(p: Path, scene: str | None) -> Planner:
        planner = default_planner_factory(p, scene)
        real = planner.plan

        def plan(request: PlanRequest, **kwargs: Any):  # type: ignore[no-untyped-def]
            planned.append(request.request_id or "")
            return real(request, **kwargs)

        planner.plan = plan  # type: ignore[method-assign]
        return planner

    args = build_parser().parse_args(
        [
            "demo",
            "--db",
            str(path),
            "--trials",
            "3",
            "--faces",
            "same",
            "--json",
            "--no-record",
            "--seed",
            "3",
        ]
    )
    code = run_demo(args, planner_factory=factory)
    doc = json.loads(capsys.readouterr().out)
    s = doc["summary"]
    skipped = [e for e in doc["experiments"] if e["skipped"]]
    counted = [e for e in doc["experiments"] if not e["skipped"]]
    assert skipped, "seed 3 draws pairs to or from the left workspace"
    assert all("left" in e["description"] for e in skipped)
    assert all(e["outcome"] == "no_semantic_path" and e["planning_s"] == 0 for e in skipped)
    assert not {e["name"] for e in skipped} & set(planned)  # never sent to the planner
    assert len(counted) == s["counted"] == 3
    assert s["skipped_no_semantic_path"] == len(skipped) == s["pairs_drawn"] - 3
    assert {e["name"] for e in counted} <= set(planned)
    assert code == (0 if s["succeeded"] == 3 else 1)
