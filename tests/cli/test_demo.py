"""``baton demo`` as a user runs it: the whole system in one process, the JSON summary."""

from __future__ import annotations

import math
import subprocess

import pytest

from tests.zenoh_util import ROOT, baton_argv, baton_json

pytestmark = pytest.mark.slow

FIELDS = {
    "name",
    "object",
    "start_pose",
    "target_pose",
    "success",
    "position_error_m",
    "orientation_error_rad",
    "planning_s",
    "execution_sim_s",
    "execution_wall_s",
    "replans",
}


def test_demo_runs_both_experiments_and_records(tmp_path):
    record = tmp_path / "demo.rrd"
    doc = baton_json("demo", "--json", "--record", str(record))
    names = [e["name"] for e in doc["experiments"]]
    assert names == ["experiment-1", "experiment-2"]
    for e in doc["experiments"]:
        assert set(e) >= FIELDS, FIELDS - set(e)
        assert e["success"], e
        assert e["position_error_m"] < 0.01
        assert e["orientation_error_rad"] < math.radians(5)
        assert e["execution_sim_s"] > 0 and e["execution_wall_s"] > 0
        assert set(e["start_pose"]) == {"position", "quaternion_wxyz"}
    kinds = [[a["kind"] for a in e["semantic_plan"]] for e in doc["experiments"]]
    assert "handoff" in kinds[0]
    assert kinds[1].count("place") == 2
    assert record.is_file() and record.stat().st_size > 10_000


def test_demo_runs_a_chosen_pair_and_fails_loudly_on_an_impossible_one():
    done = subprocess.run(
        baton_argv(
            "demo",
            "--no-record",
            "--start-pose",
            "0.52,-0.27,0.80",
            "--target-pose",
            "0.52,0.27,0.735,0.7071,0,0.7071,0",
        ),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    # upright -> lying is not connected in the database: no plan, a non-zero exit, said so
    assert done.returncode == 1, done.stdout + done.stderr
    assert "FAILED (no_plan" in done.stdout
    # the cell shuts down without a warning (the planner said the executor had left)
    assert "WARNING" not in done.stderr, done.stderr


def test_demo_serve_keeps_the_web_viewer_up_until_interrupted():
    import signal
    import time
    import urllib.request

    from tests.zenoh_util import free_port

    web, grpc = free_port(), free_port()
    proc = subprocess.Popen(
        baton_argv(
            "demo",
            "--serve",
            "--web-port",
            str(web),
            "--grpc-port",
            str(grpc),
            "--start-pose",
            "0.6,-0.25,0.8",
            "--target-pose",
            "0.6,0.25,0.8",
        ),
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 300
        seen = ""
        while time.monotonic() < deadline and "press Ctrl-C" not in seen:
            line = proc.stderr.readline()
            assert line or proc.poll() is None, f"demo exited early: {seen}"
            seen += line
        assert "press Ctrl-C" in seen
        with urllib.request.urlopen(f"http://127.0.0.1:{web}/", timeout=10) as page:
            assert page.status == 200
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, out
    assert f"web viewer on http://127.0.0.1:{web}" in out


def test_a_target_a_little_inside_the_table_is_judged_where_the_plan_rests_the_object():
    """A target 1.3 cm inside the table top is planned at the object's resting height (the
    contract); the executor and the demo judged the run against the pose asked for, and a
    placement the plan made exactly was a 12.9 mm failure (URDF trial)."""
    doc = baton_json(
        "demo", "--json", "--no-record",
        "--start-pose", "0.52,-0.27,0.80", "--target-pose", "0.52,0.27,0.787",
    )  # fmt: skip
    (e,) = doc["experiments"]
    assert e["target_pose"]["position"][2] == pytest.approx(0.787)
    planned = e["planned_target_pose"]["position"]
    assert planned[2] == pytest.approx(0.80, abs=1e-3)  # the upright cylinder's resting height
    assert planned[:2] == pytest.approx([0.52, 0.27], abs=1e-6)
    assert e["success"], e["message"]
    assert e["position_error_m"] < 0.005  # from the target as planned (12.9 mm from the asked)
    assert "from the target as planned (13.0 mm, 0.00 deg from the pose asked for" in e["message"]
