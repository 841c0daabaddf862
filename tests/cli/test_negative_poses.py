"""A pose option's value may start with a minus sign: ``--target-pose -0.3,0,0.81`` (argparse
alone refuses it as 'expected one argument', taking it for an option)."""

from __future__ import annotations

import subprocess

from baton.cli.main import _attach_negative_values
from tests.zenoh_util import ROOT, baton_argv


def test_negative_pose_values_are_attached_to_their_option() -> None:
    argv = ["plan", "--start-pose", "-0.2,0,0.8", "--target-pose", "-.5,1,2", "--seed", "-1"]
    assert _attach_negative_values(argv) == [
        "plan", "--start-pose=-0.2,0,0.8", "--target-pose=-.5,1,2", "--seed", "-1",
    ]  # fmt: skip
    # an option after a pose option is left alone (argparse then says the value is missing)
    assert _attach_negative_values(["--target-pose", "--json"]) == ["--target-pose", "--json"]


def test_baton_plan_takes_a_negative_target_pose() -> None:
    done = subprocess.run(
        baton_argv(
            "plan", "--db", "paper_fig4", "--object", "cylinder", "--start", "e1:g3:w3",
            "--target-pose", "-9.5,0,0.8", "--json",
        ),
        cwd=ROOT, capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert "expected one argument" not in done.stderr
    assert '"pose_outside_workspaces"' in done.stdout and "(-9.500, 0.000, 0.800)" in done.stdout
