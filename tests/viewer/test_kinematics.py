from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from baton.schemas.errors import SceneError
from baton.viewer.kinematics import FrameRef, SceneModel


def test_bodies_are_classified_by_what_moves_them(two_arms: SceneModel) -> None:
    assert set(two_arms.moving_bodies) == {
        f"{side}_link{i}" for side in ("left", "right") for i in (1, 2, 3)
    }
    assert two_arms.free_bodies == ("cylinder",)
    assert set(two_arms.fixed_bodies) == {"table", "torso", "head"}
    assert two_arms.joint_names == tuple(f"{s}_j{i}" for s in ("left", "right") for i in (1, 2, 3))


def test_hand_site_follows_the_shoulder_joint(two_arms: SceneModel) -> None:
    frame = two_arms.end_effector_frame("left_hand")
    assert frame == FrameRef("site", "left_hand")
    rows = two_arms.trajectory_qpos(["left_j1"], [[0.0], [math.pi / 2]])
    path = two_arms.frame_positions(rows, frame)
    np.testing.assert_allclose(path[0], [0.6, 0.2, 1.1], atol=1e-9)
    np.testing.assert_allclose(path[1], [0.0, 0.8, 1.1], atol=1e-9)


def test_trajectory_keeps_the_base_for_joints_it_does_not_name(two_arms: SceneModel) -> None:
    base = two_arms.qpos_with({"right_j2": 0.3})
    rows = two_arms.trajectory_qpos(["left_j1", "not_a_joint"], [[0.1, 9.0]], base)
    _, (adr_l1,) = two_arms.qpos_columns(["left_j1"])
    _, (adr_r2,) = two_arms.qpos_columns(["right_j2"])
    assert rows[0, adr_l1] == pytest.approx(0.1)
    assert rows[0, adr_r2] == pytest.approx(0.3)
    assert two_arms.unknown_joints(["left_j1", "not_a_joint"]) == ["not_a_joint"]


def test_geoms_are_the_mjcf_primitives(two_arms: SceneModel) -> None:
    kinds = {g.name: g.kind for g in two_arms.geoms()}
    assert kinds["floor"] == "plane"
    assert kinds["table_top"] == "box"
    assert kinds["left_link1_geom"] == "capsule"
    assert kinds["torso_geom"] == "cylinder"
    assert kinds["head_geom"] == "sphere"
    capsule = next(g for g in two_arms.geoms(["left_link1"]))
    assert capsule.size[:2] == pytest.approx((0.04, 0.125))
    assert capsule.pos_in_body == pytest.approx((0.125, 0.0, 0.0))


def test_object_body_by_id_or_binding(two_arms_path: Path) -> None:
    plain = SceneModel.from_path(two_arms_path)
    assert plain.object_body("cylinder") == "cylinder"
    assert plain.object_body("box") is None
    bound = SceneModel.from_path(two_arms_path, object_bodies={"can": "cylinder"})
    assert bound.object_body("can") == "cylinder"


def test_unreadable_scene_is_a_scene_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body><geom type='nope'/></body></worldbody></mujoco>")
    with pytest.raises(SceneError, match="bad.xml"):
        SceneModel.from_path(bad)
    with pytest.raises(SceneError):
        SceneModel.from_path(tmp_path / "missing.xml")
