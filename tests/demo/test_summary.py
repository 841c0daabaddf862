"""The demo's figures: skipped only without a semantic path, every other failure counted."""

from __future__ import annotations

import pytest

from baton.cli.demo_runner import SemanticCheck
from baton.databases import shipped_database
from baton.demo.experiments import Experiment
from baton.demo.runner import ExperimentResult
from baton.demo.summary import summarize, summary_lines
from baton.schemas.common import Pose
from baton.service.database import load_database
from tests.vito_poses import LYING, LYING_Z, UPRIGHT, UPRIGHT_Z

START = Pose(position=(0.52, -0.27, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
TARGET = Pose(position=(0.52, 0.27, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)


def _result(name: str, *, planned=False, success=False, skipped=False, outcome="", message=""):
    r = ExperimentResult(name, "d", "cylinder", START, TARGET)
    r.planned, r.success, r.skipped, r.outcome, r.message = (
        planned,
        success,
        skipped,
        outcome,
        message,
    )
    return r


def test_planner_and_client_failures_count_and_only_skips_are_left_out():
    results = [
        _result("a", planned=True, success=True, outcome="plan_done"),
        _result("b", planned=True, success=True, outcome="plan_done"),
        _result("c", planned=True, outcome="plan_failed", message="step 3 failed"),
        _result("d", outcome="geometric_failure", message="no IK"),
        _result("e", outcome="timeout", message="no reply"),
        _result("f", outcome="reset_failed", message="no executor"),
        _result("g", skipped=True, outcome="no_semantic_path", message="no path"),
    ]
    s = summarize(results)
    assert (s["pairs_drawn"], s["skipped_no_semantic_path"], s["counted"]) == (7, 1, 6)
    assert (s["planned"], s["succeeded"]) == (3, 2)
    assert s["planning_success_rate"] == pytest.approx(3 / 6)
    assert s["execution_success_rate"] == pytest.approx(2 / 3)
    assert s["success_rate"] == pytest.approx(2 / 6)
    stages = {f["name"]: f["stage"] for f in s["failures"]}
    assert stages == {"c": "execution", "d": "planning", "e": "planning", "f": "planning"}
    text = "\n".join(summary_lines(s))
    assert "2/6 succeeded (33.3%)" in text and "planning 3/6 (50.0%)" in text
    assert "execution 2/3 (66.7%)" in text and "1 of 7 drawn pair(s) skipped" in text
    for reason in ("step 3 failed", "no IK", "no reply", "no executor"):
        assert reason in text


def test_nothing_counted_is_zero_not_a_division_error():
    s = summarize([_result("g", skipped=True)])
    assert s["success_rate"] == 0.0 and s["planning_success_rate"] is None


def test_the_semantic_check_skips_only_pairs_with_no_semantic_path(vito_path):
    check = SemanticCheck(load_database(vito_path).db)
    connected = Experiment("x", "upright -> upright", "cylinder", START, TARGET)
    assert check.no_path(connected) is None
    lying = Pose(position=(0.52, 0.27, LYING_Z), quaternion_wxyz=LYING)
    # upright -> lying: the database has no grasp sequence that turns the cylinder over
    reason = check.no_path(Experiment("y", "upright -> lying", "cylinder", START, lying))
    assert reason is not None and reason
    # a pose in no workspace is not "no path": the run reports it as a failure
    nowhere = Pose(position=(3.0, 3.0, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
    assert check.no_path(Experiment("z", "outside", "cylinder", START, nowhere)) is None


def test_a_plan_done_beyond_the_demos_tolerance_fails_and_says_so():
    """The executor accepts a placement within its own tolerance (25 mm); the demo counts
    success within 10 mm, and its failure line said only 'plan_done: object ... from the
    target' (robot trial)."""
    from baton.demo.runner import judge_end
    from baton.scenes.symmetry import Symmetry
    from baton.schemas.execution import ExecutionEvent

    said = "object cylinder 12.0 mm, 0.00 deg from the target; 20.0 s simulated in 2.0 s"
    off = Pose(position=(0.52, 0.282, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
    near = Pose(position=(0.52, 0.275, UPRIGHT_Z), quaternion_wxyz=UPRIGHT)
    results = []
    for name, pose in (("off", off), ("near", near)):
        r = ExperimentResult(name, "d", "cylinder", START, TARGET, planned=True)
        event = ExecutionEvent(kind="plan_done", plan_id=name, message=said, object_pose=pose)
        judge_end(r, event, TARGET, Symmetry("cylinder"))
        results.append(r)
    off_result, near_result = results
    assert near_result.success and near_result.message == said
    assert not off_result.success and off_result.outcome == "plan_done"
    assert off_result.position_error_m == pytest.approx(0.012)
    assert off_result.message.startswith(
        "the executor finished, but the object ended 12.0 mm / 0.0 deg from the target, "
        "beyond the demo's success tolerance (10 mm / 5 deg); the executor said: object"
    )
    lines = summary_lines(summarize(results))
    assert any(
        line.startswith("  execution failure off: plan_done: the executor finished, but")
        for line in lines
    ), lines


def test_a_long_message_is_cut_at_a_word_saying_how_much_is_left() -> None:
    """The text output cut failure messages mid-word ('...table_right_ri', URDF trial)."""
    from baton.demo.summary import cut

    message = "no plan: filtered arcs: " + ", ".join(f"table_right_right_{k}" for k in range(20))
    shown = cut(message, 70)
    assert shown.startswith("no plan: filtered arcs: table_right_right_0, table_right_right_1,")
    head = shown.split(" ... ")[0]
    assert message.startswith(head) and len(head) <= 70
    assert shown.endswith(f"({len(message) - len(head)} more characters in --json)")
    assert cut("short", 60) == "short"


def test_trials_short_of_pairs_with_a_path_keep_the_ones_run() -> None:
    """``--trials N`` stopped after 5 N draws by raising: the trials run were lost, the JSON
    never printed, one error line left (cluttered-cell trial). The trials run are returned
    with the reason there are no more, for the summary to report."""
    import argparse

    from baton.cli.demo_runner import MAX_DRAWS_PER_TRIAL, _run_trials
    from baton.demo.resting import RestingPlaces
    from baton.scenes.loader import load_scene

    db = load_database(shipped_database("vito_cylinder")).db
    # one transition kept, table_upright -> a hand grasp: picks, no place, so no pair joins
    cut_off = db.model_validate(
        {
            **db.model_dump(),
            "grasps": [
                {**g.model_dump(), "transitions": g.model_dump()["transitions"][:1]}
                if g.id == "table_upright"
                else {**g.model_dump(), "transitions": []}
                for g in db.grasps
            ],
        }
    )
    places = RestingPlaces(cut_off, load_scene("vito"), "cylinder")

    class NeverRun:
        def run(self, exp, *, seed=None):  # type: ignore[no-untyped-def]
            raise AssertionError(f"{exp.name} has no semantic path: it is not run")

    args = argparse.Namespace(trials=2, seed=0, json=True, faces="any")
    results, shortfall = _run_trials(args, places, cut_off, NeverRun())  # type: ignore[arg-type]
    assert len(results) == MAX_DRAWS_PER_TRIAL * 2 and all(r.skipped for r in results)
    assert shortfall is not None
    assert shortfall.startswith("only 0 of 10 random pairs have a semantic path on database")
    assert "asked for 2 (the draws stop at 5 per trial asked for)" in shortfall
    summary = summarize(results)
    assert summary["pairs_drawn"] == 10 and summary["counted"] == 0
