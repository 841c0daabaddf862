"""An outside tester's cell of two different arms (tests/scenes/data/mixed): a linkage
gripper's pads are found on the followers a connect constraint closes to its driven links,
and its turned tables have their turned tops."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from baton.cli.main import main
from baton.scenes.loader import load_scene

MIXED = Path(__file__).parent / "data" / "mixed"


def test_a_linkage_grippers_fingers_are_its_followers() -> None:
    """The actuator turns the driver links; the pads ride on followers closed to them by a
    connect. The drivers alone were taken for the fingers: the gripper read 30-30 mm and
    every grasp of the arm was dropped, with false warnings (outside trial)."""
    scene = load_scene(MIXED)
    assert set(scene.binding.hands["arm_a"].finger_geoms) == {
        "right_follower_geom", "right_pad", "left_follower_geom", "left_pad",
    }  # fmt: skip
    assert set(scene.binding.hands["arm_b"].finger_geoms) == {"pb_left_pad", "pb_right_pad"}


def test_the_cell_checks_without_warnings(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scene", "check", str(MIXED), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    derivation = report["hands"]["arm_a"]["derivation"]
    assert derivation["ok"]
    assert derivation["open_width"] == pytest.approx(0.086, abs=0.002)
    assert derivation["closed_width"] == pytest.approx(0.032, abs=0.002)
    assert report["warnings"] == []
    main_table = report["surfaces"]["main_table"]
    assert main_table["size"] == pytest.approx([0.4, 0.9], abs=1e-4)  # along its own edges
    assert len(main_table["outline"]) == 4
