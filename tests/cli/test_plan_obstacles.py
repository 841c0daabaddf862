"""``baton plan --obstacle NAME=POSE`` and ``--scene-obstacles``: the request's obstacles from
the command line, or (in-process) the scene's other objects where its scene file puts them.
A box set down where ``vito_objects``' cylinder stands is refused with either, naming the
cylinder (``invalid_request``: it was no plan, after every round); without them
(the contract's default with no executor: no obstacles) or with the cylinder moved away, it
has one."""

from __future__ import annotations

import json
import subprocess

import numpy as np

from baton.databases import shipped_database
from baton.service.factory import build_planner
from tests.zenoh_util import ROOT, baton_argv

CYLINDER_HOME = (0.55, -0.25, 0.80)
"""``scenes/vito_objects/scene.xml``: the cylinder's body in the home keyframe."""
PLAN = [
    "plan", "--db", "vito_objects", "--scene", "vito_objects", "--level", "cartesian",
    "--object", "box", "--start-pose=0.55,0.25,0.775", "--target-pose=0.55,-0.25,0.775",
    "--json",
]  # fmt: skip


def _plan(*extra: str) -> tuple[int, dict]:  # type: ignore[type-arg]
    done = subprocess.run(
        baton_argv(*PLAN, *extra), cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    return done.returncode, json.loads(done.stdout) if done.stdout else {"stderr": done.stderr}


def test_the_stage_knows_where_the_scene_file_puts_each_object() -> None:
    planner = build_planner(shipped_database("vito_objects"), "vito_objects")
    assert planner.cartesian is not None
    poses = planner.cartesian.scene_objects
    assert set(poses) == {"box", "cylinder", "sphere"}
    np.testing.assert_allclose(poses["cylinder"].position, CYLINDER_HOME, atol=1e-9)


def test_obstacles_from_the_command_line_or_the_scene_file() -> None:
    rc, clear = _plan()
    assert rc == 0 and clear["ok"], clear
    for extra in (["--scene-obstacles"], ["--obstacle", "cylinder=0.55,-0.25,0.80"]):
        rc, blocked = _plan(*extra)
        assert rc == 2 and not blocked["ok"], (extra, blocked)
        assert blocked["error"]["code"] == "invalid_request", blocked
        assert (
            "overlaps obstacle 'cylinder' at (0.550, -0.250, 0.800)" in blocked["error"]["message"]
        )
    # an --obstacle wins for its object: the cylinder moved away, the sphere still there
    rc, moved = _plan("--scene-obstacles", "--obstacle", "cylinder=0.30,0.0,0.80")
    assert rc == 0 and moved["ok"], moved


def test_an_obstacle_the_scene_does_not_bind_is_the_requests_fault() -> None:
    rc, reply = _plan("--obstacle", "teapot=0.5,0.0,0.8")
    assert rc == 2 and reply["error"]["code"] == "invalid_request", reply
    assert "obstacle(s) 'teapot' are not bound in scene 'vito_objects'" in reply["error"]["message"]
    assert "bound: box, cylinder, sphere" in reply["error"]["message"]


def test_scene_obstacles_need_an_in_process_cartesian_plan() -> None:
    done = subprocess.run(
        baton_argv("plan", "--object", "box", "--target", "table:a:w1", "--scene-obstacles"),
        cwd=ROOT, capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert done.returncode == 2 and "--scene-obstacles needs --db" in done.stderr
    assert not done.stdout
