"""``--mirror FROM:TO``: one hand's grasps mirrored about the robot's symmetry plane onto
another hand (``baton.derive.mirror``)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from baton.derive.mirror import mirror_grasp, object_plane_normal, parse_mirror
from baton.derive.poses import from_pose, inverse
from baton.schemas.database import GraspRecord, ObjectRecord
from baton.schemas.errors import SceneError
from baton.service.database import read_yaml

ROOT = Path(__file__).resolve().parents[2]


def _grasps(out: Path, *extra: str) -> dict[str, GraspRecord]:
    done = subprocess.run(
        [sys.executable, "-m", "baton.cli", "db", "derive", "grasps", "--scene", "vito_objects",
         "--objects", "box", "-o", str(out), "-v", *extra],
        cwd=ROOT, capture_output=True, text=True, timeout=120, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return {g.id: g for g in read_yaml(out).grasps}


def _site(g: GraspRecord) -> np.ndarray:
    assert g.approach is not None
    return from_pose(g.approach[-1])


def test_mirrored_left_grasps_are_the_right_hands_own_on_the_symmetric_vito(tmp_path: Path):
    """Vito is symmetric about the world xz plane, so the mirror of each left grasp of the
    box is a grasp the right hand derives by itself (up to the gripper's own symmetry, a
    half turn about the approach): ``left_x_from_py`` (approach from +y) becomes the right
    hand's ``x_from_my``."""
    plain = _grasps(tmp_path / "plain.yaml")
    mirrored = _grasps(tmp_path / "mirror.yaml", "--mirror", "left_hand:right_hand")
    left = {k: g for k, g in plain.items() if g.end_effector == "left_hand"}
    right_own = {k: g for k, g in plain.items() if g.end_effector == "right_hand"}
    right = {k: g for k, g in mirrored.items() if g.end_effector == "right_hand"}
    assert sorted(right) == sorted(f"right_{k.removeprefix('left_')}_m" for k in left)
    assert {k: g for k, g in mirrored.items() if g.end_effector == "left_hand"} == left

    swap = {"py": "my", "my": "py"}  # y mirrored; x and z kept
    for lid, lg in left.items():
        kind = lid.removeprefix("left_")
        closing, face = kind.split("_from_")
        own = right_own[f"right_{closing}_from_{swap.get(face, face)}"]
        g = right[f"right_{kind}_m"]
        assert g.quality == lg.quality and g.hand == lg.hand and g.name == f"mirror of {lid}"
        T, T_own = _site(g), _site(own)
        np.testing.assert_allclose(T[:3, 3], T_own[:3, 3], atol=1e-6)
        np.testing.assert_allclose(T[:3, 2], T_own[:3, 2], atol=1e-6)  # the approach
        assert abs(abs(T[:3, 0] @ T_own[:3, 0]) - 1.0) < 1e-6  # the closing line
        assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0)
        assert g.object_in_end_effector is not None
        np.testing.assert_allclose(from_pose(g.object_in_end_effector), inverse(T), atol=1e-6)
    assert mirrored_header(tmp_path / "mirror.yaml") == "left_hand:right_hand"


def mirrored_header(path: Path) -> object:
    db = read_yaml(path)
    assert db.derived is not None
    return db.derived.parameters.get("grasps.mirror")


def test_mirroring_twice_gives_the_grasp_back() -> None:
    rng = np.random.default_rng(3)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    grasp = GraspRecord.model_validate(
        {
            "id": "a",
            "object": "box",
            "end_effector": "left",
            "quality": 0.5,
            "approach": [
                {"position": [0.1, -0.2, 0.3], "quaternion_wxyz": q.tolist()},
                {"position": [0.0, -0.05, 0.1], "quaternion_wxyz": [0, 1, 0, 0]},
            ],
            "object_in_end_effector": {
                "position": [0.0, 0.1, 0.0],
                "quaternion_wxyz": [0, 1, 0, 0],
            },
            "hand": [0.0, 1.0],
        }
    )
    n = np.array([0.0, 1.0, 0.0])
    once = mirror_grasp(grasp, n, "right", "b")
    assert once.end_effector == "right" and once.id == "b"
    assert once.approach is not None and once.approach[0].position == (0.1, 0.2, 0.3)
    twice = mirror_grasp(once, n, "left", "a")
    assert twice.approach is not None and grasp.approach is not None
    for p, r in zip(twice.approach, grasp.approach, strict=True):
        np.testing.assert_allclose(from_pose(p), from_pose(r), atol=1e-6)


def test_the_plane_must_be_a_mirror_plane_of_the_object() -> None:
    box = ObjectRecord.model_validate(
        {"id": "box", "shape": {"type": "box", "size": [0.05, 0.05, 0.15]}}
    )
    cylinder = ObjectRecord.model_validate(
        {"id": "can", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.1}}
    )
    tilt = math.radians(5)
    near_y = np.array([math.sin(tilt), math.cos(tilt), 0.0])
    np.testing.assert_allclose(object_plane_normal(box, np.eye(3), near_y), [0, 1, 0])
    diagonal = np.array([1.0, 1.0, 0.0]) / math.sqrt(2)
    with pytest.raises(SceneError, match=r"more than 10 degrees off every mirror plane of its box"):
        object_plane_normal(box, np.eye(3), diagonal)
    # any vertical plane through a cylinder's axis is a mirror plane of it
    np.testing.assert_allclose(object_plane_normal(cylinder, np.eye(3), diagonal), diagonal)
    with pytest.raises(SceneError, match="cylinder shape"):
        object_plane_normal(cylinder, np.eye(3), np.array([0.0, 0.6, 0.8]))


def test_bad_mirror_arguments_fail_clearly_and_write_nothing(tmp_path: Path) -> None:
    hands = ["left_hand", "right_hand"]
    with pytest.raises(SceneError, match="known: left_hand, right_hand"):
        parse_mirror("left_hand:middle_hand", hands)
    with pytest.raises(SceneError, match="two different hands"):
        parse_mirror("left_hand:left_hand", hands)
    with pytest.raises(SceneError, match="must be FROM:TO"):
        parse_mirror("left_hand", hands)
    out = tmp_path / "db.yaml"
    for args in (["grasps", "--scene", "vito"], ["--scene", "vito"]):  # a stage, the whole
        done = subprocess.run(
            [sys.executable, "-m", "baton.cli", "db", "derive", *args, "--mirror",
             "left_hand:table", "-o", str(out)],
            cwd=ROOT, capture_output=True, text=True, timeout=120, check=False,
        )  # fmt: skip
        assert done.returncode == 2
        assert "'table' is no hand of the scene; known: left_hand, right_hand" in done.stderr
        assert not out.exists()


@pytest.mark.slow
def test_a_mirrored_vito_database_runs_the_paper_experiments(tmp_path: Path) -> None:
    """The whole derivation with ``--mirror left_hand:right_hand``: the right hand holds only
    mirrored grasps, and both paper experiments plan and execute in MuJoCo on it."""
    from baton.demo.experiments import paper_experiments
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.scenes.symmetry import pose_error
    from baton.schemas.execution import ExecuteRequest
    from baton.schemas.wire import Endpoint, PlanRequest
    from baton.service.factory import build_planner
    from baton.service.geometric.settings import GeometricSettings

    out = tmp_path / "vito_mirror.yaml"
    done = subprocess.run(
        [sys.executable, "-m", "baton.cli", "db", "derive", "--scene", "vito", "--mirror",
         "left_hand:right_hand", "-o", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    db = read_yaml(out)
    right = [g.id for g in db.grasps if g.end_effector == "right_hand"]
    assert right and all(g.endswith("_m") for g in right)
    sim = load_simulation("vito")
    events: list[object] = []
    executor = Executor(sim, ExecutorConfig(scene="vito", max_replans=0), events=events.append)
    budgets = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)
    try:
        for exp in paper_experiments():
            assert executor.reset({exp.object: exp.start_pose}).ok
            reply = build_planner(out, "vito", budgets).plan(
                PlanRequest(
                    object=exp.object,
                    start=Endpoint(pose=exp.start_pose),
                    target=Endpoint(pose=exp.target_pose),
                    level="cartesian",
                    seed=1,
                )
            )
            assert reply.ok and reply.plan is not None, (exp.name, reply.error)
            assert any(s.grasp in right for s in reply.plan.states), exp.name
            events.clear()
            assert executor.submit(ExecuteRequest(object=exp.object, plan=reply.plan)).ok
            assert executor.wait_idle(300)
            assert getattr(events[-1], "kind", None) == "plan_done", exp.name
            err = pose_error(
                sim.object_pose(exp.object), exp.target_pose, sim.index.symmetry("cylinder")
            )
            assert err.position_m < 0.01 and err.orientation_rad < math.radians(5), exp.name
    finally:
        executor.close()
