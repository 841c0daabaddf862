"""A waiting time that is not > 0 is a usage error naming the option (exit 2), before any
session opens; ``inf`` is accepted ("no limit")."""

from __future__ import annotations

import argparse
import json
import math
import subprocess

import pytest

from baton.cli.numbers import seconds
from tests.zenoh_util import ROOT, baton_argv


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        (
            ["plan", "--object", "cylinder", "--start", "e1:g3:w3", "--target", "e1:g1:w1"],
            "--timeout",
        ),
        (["info"], "--timeout"),
        (["demo"], "--plan-timeout"),
    ],
)
@pytest.mark.parametrize("value", ["0", "-1", "nan", "soon"])
def test_a_bad_waiting_time_is_a_usage_error(argv: list[str], option: str, value: str) -> None:
    done = subprocess.run(
        baton_argv(*argv, f"{option}={value}"),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert done.returncode == 2 and not done.stdout, done.stderr
    assert f"argument {option}: '{value}'" in done.stderr
    assert "Traceback" not in done.stderr


def test_seconds_accepts_positive_numbers_and_inf() -> None:
    assert seconds("0.5") == 0.5
    assert seconds("inf") == math.inf
    with pytest.raises(argparse.ArgumentTypeError, match="seconds must be > 0"):
        seconds("-0")


@pytest.mark.parametrize(
    ("extra", "said"),
    [
        (["--wait"], "--wait follows an execution: it needs --execute, and a service"),
        (
            ["--execute", "--wait", "--db", "baton/databases/paper_fig4.yaml"],
            "--execute sends the plan to a service's executor",
        ),
        (  # it planned here and exited 0, nothing run (trial)
            ["--execute", "--db", "baton/databases/paper_fig4.yaml"],
            "--execute sends the plan to a service's executor",
        ),
    ],
)
def test_wait_and_execute_need_a_service(extra: list[str], said: str) -> None:
    done = subprocess.run(
        baton_argv("plan", "--object", "cylinder", "--start", "e1:g3:w3",
                   "--target", "e1:g1:w1", *extra),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert done.returncode == 2 and not done.stdout, done.stderr
    assert said in done.stderr


def test_wait_without_a_reachable_router_still_prints_a_plan_reply() -> None:
    """``--json`` promises a PlanReply on stdout: with --wait too when no session opens."""
    from tests.zenoh_util import free_port

    dead = f"tcp/127.0.0.1:{free_port()}"
    done = subprocess.run(
        baton_argv("plan", "--object", "cylinder", "--start", "e1:g3:w3", "--target",
                   "e1:g1:w1", "--execute", "--wait", "1", "--json", "--mode", "client",
                   "--connect", dead),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert done.returncode == 1, done.stderr
    reply = json.loads(done.stdout)
    assert reply["ok"] is False and reply["error"]["code"] == "unavailable"
    assert "cannot open a Zenoh session" in reply["error"]["message"]


def test_an_invalid_request_id_is_not_echoed_in_process_either() -> None:
    """The service echoes only a valid request_id (null for one of 129 characters); the
    in-process reply echoed all of it (a contract-only client's trial)."""
    long_id = "a" * 129
    done = subprocess.run(
        baton_argv("plan", "--db", "baton/databases/paper_fig4.yaml", "--object", "cylinder",
                   "--start", "e1:g3:w3", "--target", "e1:g1:w1", "--request-id", long_id,
                   "--json"),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    reply = json.loads(done.stdout)
    assert done.returncode == 2 and reply["error"]["code"] == "invalid_request"
    assert reply["request_id"] is None and "at most 128 characters" in reply["error"]["message"]


def test_a_wait_that_ends_before_the_execution_says_it_is_still_running() -> None:
    """The error asked 'is an executor running?' after the executor had accepted the plan
    (operations trial): it names the last event when there was one."""
    from baton.cli.commands.plan import unfinished
    from baton.schemas.execution import ExecutionEvent

    accepted = ExecutionEvent(kind="plan_accepted", plan_id="p", sim_time=0.0, wall_time=0.0)
    said = unfinished("p", 20.0, accepted)
    assert said.startswith("no end of execution of p within 20 s (it is still running: the")
    assert "last event was plan_accepted" in said and "is an executor running" not in said
    assert "is an executor running?" in unfinished("p", 20.0, None)
