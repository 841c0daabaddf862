"""Property tests of the one transform module (the group axioms, as mink tests its Lie groups)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from baton import transforms as tf
from baton.schemas.common import Pose
from baton.transforms import Transform

finite = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False, allow_infinity=False)
component = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False, allow_infinity=False)


@st.composite
def quaternions(draw: st.DrawFn) -> np.ndarray:
    q = np.array([draw(component) for _ in range(4)])
    if np.linalg.norm(q) < 1e-3:
        q = np.array([1.0, 0.0, 0.0, 0.0])
    return tf.quat_normalized(q)


@st.composite
def matrices(draw: st.DrawFn) -> np.ndarray:
    return tf.from_pos_quat([draw(finite) for _ in range(3)], draw(quaternions()))


def assert_same_rotation(qa: np.ndarray, qb: np.ndarray) -> None:
    # q and -q are the same rotation
    assert min(np.abs(qa - qb).max(), np.abs(qa + qb).max()) < 1e-9


SETTINGS = settings(max_examples=60, deadline=None)


@SETTINGS
@given(matrices())
def test_inverse_composes_to_identity(T: np.ndarray) -> None:
    np.testing.assert_allclose(T @ tf.inverse(T), np.eye(4), atol=1e-9)
    np.testing.assert_allclose(tf.inverse(T) @ T, np.eye(4), atol=1e-9)
    np.testing.assert_allclose(tf.inverse(tf.inverse(T)), T, atol=1e-9)


@SETTINGS
@given(matrices(), matrices(), matrices())
def test_composition_is_associative(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> None:
    np.testing.assert_allclose((a @ b) @ c, a @ (b @ c), atol=1e-8)
    ta, tb, tc = (Transform.from_homogeneous(m) for m in (a, b, c))
    np.testing.assert_allclose(
        ((ta @ tb) @ tc).homogeneous(), (ta @ (tb @ tc)).homogeneous(), atol=1e-8
    )


@SETTINGS
@given(quaternions())
def test_quaternion_matrix_round_trip(q: np.ndarray) -> None:
    r = tf.quat_to_matrix(q)
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-9)
    back = np.array(tf.matrix_to_quat(r))
    assert back[0] >= 0.0
    assert_same_rotation(back, q)


@SETTINGS
@given(quaternions(), quaternions())
def test_quaternion_product_is_matrix_product(a: np.ndarray, b: np.ndarray) -> None:
    np.testing.assert_allclose(
        tf.quat_to_matrix(tf.quat_multiply(a, b)),
        tf.quat_to_matrix(a) @ tf.quat_to_matrix(b),
        atol=1e-9,
    )
    np.testing.assert_allclose(
        tf.quat_to_matrix(tf.quat_conjugate(a)), tf.quat_to_matrix(a).T, atol=1e-9
    )


@SETTINGS
@given(quaternions(), st.lists(finite, min_size=3, max_size=3))
def test_rotating_a_vector_agrees_with_the_matrix(q: np.ndarray, v: list[float]) -> None:
    np.testing.assert_allclose(tf.quat_rotate(q, v), tf.quat_to_matrix(q) @ v, atol=1e-9)


@SETTINGS
@given(quaternions(), quaternions())
def test_angle_is_a_metric_of_the_rotations(a: np.ndarray, b: np.ndarray) -> None:
    angle = tf.quat_angle(a, b)
    assert 0.0 <= angle <= math.pi + 1e-12
    assert angle == pytest.approx(tf.quat_angle(b, a), abs=1e-9)
    relative = tf.quat_to_matrix(a).T @ tf.quat_to_matrix(b)
    assert angle == pytest.approx(tf.rotation_angle(relative), abs=1e-6)
    assert tf.quat_angle(a, -a) == pytest.approx(0.0, abs=1e-6)


@SETTINGS
@given(st.lists(component, min_size=3, max_size=3), st.floats(-math.pi, math.pi))
def test_axis_angle_has_that_angle(axis: list[float], angle: float) -> None:
    if np.linalg.norm(axis) < 1e-3:
        axis = [0.0, 0.0, 1.0]
    r = tf.rot_axis(axis, angle)
    assert tf.rotation_angle(r) == pytest.approx(abs(angle), abs=1e-6)
    unit = np.asarray(axis) / np.linalg.norm(axis)
    np.testing.assert_allclose(r @ unit, unit, atol=1e-9)


@SETTINGS
@given(matrices())
def test_pose_and_transform_views_agree(T: np.ndarray) -> None:
    pose = tf.to_pose(T)
    np.testing.assert_allclose(tf.from_pose(pose), T, atol=1e-9)
    value = Transform.from_homogeneous(T)
    np.testing.assert_allclose(value.homogeneous(), T, atol=1e-9)
    np.testing.assert_allclose(value.inverse().homogeneous(), tf.inverse(T), atol=1e-9)
    np.testing.assert_allclose(tf.up_in_frame(pose.quaternion_wxyz), T[2, :3], atol=1e-9)


def test_rot_z_quarter_turn_maps_x_to_y() -> None:
    np.testing.assert_allclose(tf.rot_z(math.pi / 2) @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(tf.rot_x(math.pi / 2) @ [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(tf.rot_y(math.pi / 2) @ [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], atol=1e-12)


def test_pose_from_arrays_picks_w_non_negative() -> None:
    pose = tf.pose_from_arrays(np.array([1.0, 2.0, 3.0]), np.array([-1.0, 0.0, 0.0, 0.0]))
    assert pose == Pose(position=(1.0, 2.0, 3.0), quaternion_wxyz=(1.0, 0.0, 0.0, 0.0))


@pytest.mark.parametrize("bad", [(0.0, 0.0, 0.0, 0.0), (math.nan, 0.0, 0.0, 1.0)])
def test_degenerate_quaternions_are_refused(bad: tuple[float, ...]) -> None:
    with pytest.raises(ValueError, match="quaternion"):
        tf.quat_normalized(bad)
    with pytest.raises(ValueError, match="quaternion"):
        Transform((0.0, 0.0, 0.0), bad)  # type: ignore[arg-type]


def test_mujoco_frames_are_read_as_T_world_frame() -> None:
    import mujoco

    model = mujoco.MjModel.from_xml_string(
        """<mujoco><worldbody>
        <body name="b" pos="0.1 0.2 0.3" euler="10 20 30">
          <site name="s" pos="0 0 0.5" euler="0 90 0"/>
        </body></worldbody></mujoco>"""
    )
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    T_world_b = tf.T_world_body(data, model.body("b").id)
    np.testing.assert_allclose(T_world_b[:3, 3], [0.1, 0.2, 0.3])
    np.testing.assert_allclose(
        tf.matrix_to_quat(T_world_b[:3, :3]), tf.quat_normalized(data.xquat[1]), atol=1e-9
    )
    T_b_s = tf.from_pos_quat(model.site_pos[0], model.site_quat[0])
    np.testing.assert_allclose(
        tf.T_world_site(data, model.site("s").id), T_world_b @ T_b_s, atol=1e-9
    )
