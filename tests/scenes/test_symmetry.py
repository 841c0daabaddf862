"""The one symmetry rule: the frames the planner tries are the ones the monitor forgives."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from baton import transforms as tf
from baton.scenes.symmetry import Symmetry
from baton.schemas.errors import SceneError


def _quat_of(R: np.ndarray) -> tuple[float, float, float, float]:
    return tf.matrix_to_quat(R)


TILTED = tf.rot_axis((0.3, -0.2, 0.9), 0.7)


@pytest.mark.parametrize("kind", ["box", "cylinder", "sphere"])
def test_every_upright_frame_the_planner_tries_is_no_error_for_the_monitor(kind: str) -> None:
    symmetry = Symmetry.of_shape(kind)
    frames = symmetry.upright_frames(8)
    assert len(frames) == (2 if kind == "box" else 8)
    np.testing.assert_allclose(frames[0], np.eye(4))
    for F in frames:
        rotated = TILTED @ F[:3, :3]
        assert symmetry.orientation_error(_quat_of(rotated), _quat_of(TILTED)) < 1e-6


def test_a_box_is_forgiven_its_half_turns_and_nothing_else() -> None:
    box = Symmetry("box")
    for R in (tf.rot_x(math.pi), tf.rot_y(math.pi), tf.rot_z(math.pi)):
        assert box.orientation_error(_quat_of(TILTED @ R), _quat_of(TILTED)) < 1e-6
    quarter = box.orientation_error(_quat_of(TILTED @ tf.rot_z(math.pi / 2)), _quat_of(TILTED))
    assert quarter == pytest.approx(math.pi / 2, abs=1e-6)
    tilt = box.orientation_error(_quat_of(TILTED @ tf.rot_x(0.3)), _quat_of(TILTED))
    assert tilt == pytest.approx(0.3, abs=1e-6)


def test_no_symmetry_counts_every_rotation() -> None:
    none = Symmetry.of_shape("mesh")
    assert none.upright_frames(8) == [pytest.approx(np.eye(4))]
    err = none.orientation_error(_quat_of(TILTED @ tf.rot_z(math.pi)), _quat_of(TILTED))
    assert err == pytest.approx(math.pi, abs=1e-6)


def test_a_cylinder_is_forgiven_its_axis_and_its_flip_but_not_a_tilt() -> None:
    cyl = Symmetry("cylinder")
    assert cyl.orientation_error(_quat_of(TILTED @ tf.rot_z(1.1)), _quat_of(TILTED)) < 1e-6
    assert cyl.orientation_error(_quat_of(TILTED @ tf.rot_x(math.pi)), _quat_of(TILTED)) < 1e-6
    err = cyl.orientation_error(_quat_of(TILTED @ tf.rot_x(0.4)), _quat_of(TILTED))
    assert err == pytest.approx(0.4, abs=1e-6)


def test_a_sphere_has_no_orientation_error() -> None:
    assert Symmetry("sphere").orientation_error(_quat_of(TILTED), (1.0, 0.0, 0.0, 0.0)) == 0.0


def test_the_rule_of_an_mjcf_object_is_its_one_centred_geom() -> None:
    model = mujoco.MjModel.from_xml_string(
        """<mujoco><worldbody>
        <body name="b"><freejoint/><geom type="box" size=".1 .2 .3"/></body>
        <body name="s"><freejoint/><geom type="sphere" size=".1"/></body>
        <body name="off"><freejoint/><geom type="cylinder" size=".1 .2" pos=".1 0 0"/></body>
        <body name="two"><freejoint/><geom type="box" size=".1 .1 .1"/>
          <geom type="box" size=".1 .1 .1" pos="0 0 .2"/></body>
        </worldbody></mujoco>"""
    )
    kinds = {
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b): Symmetry.of_geoms(
            model,
            [g for g in range(model.ngeom) if int(model.geom_bodyid[g]) == b],
        ).kind
        for b in range(1, model.nbody)
    }
    assert kinds == {"b": "box", "s": "sphere", "off": "none", "two": "none"}


def test_an_unknown_symmetry_lists_the_known_ones() -> None:
    with pytest.raises(SceneError, match="box, cylinder, sphere"):
        Symmetry("cone")  # type: ignore[arg-type]


@pytest.mark.parametrize("kind", ["box", "cylinder"])
def test_the_end_over_end_frames_the_planner_tries_are_no_error_for_the_monitor(kind: str) -> None:
    symmetry = Symmetry.of_shape(kind)
    upright, frames = symmetry.upright_frames(8), symmetry.symmetric_frames(8)
    assert len(frames) == 2 * len(upright)
    flipped = frames[len(upright) :]
    for F in flipped:
        assert F[2, 2] == pytest.approx(-1.0)  # the other end up
        rotated = TILTED @ F[:3, :3]
        assert symmetry.orientation_error(_quat_of(rotated), _quat_of(TILTED)) < 1e-6


def test_a_mesh_or_a_sphere_gets_no_end_over_end_frames() -> None:
    assert len(Symmetry.of_shape("mesh").symmetric_frames(8)) == 1
    assert len(Symmetry.of_shape("sphere").symmetric_frames(8)) == 8


def _unit(v) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    return a / np.linalg.norm(a)


def test_resting_up_directions_modulo_symmetry() -> None:
    """``up_error``: the angle between the world's up seen in the object frame and a resting
    pose's, over the frames that are the same physical pose."""
    cyl, box, ball, none = (Symmetry(k) for k in ("cylinder", "box", "sphere", "none"))
    side = _unit((1, 0, 0))  # up across the axis: the cylinder lies
    rolled = _unit((math.cos(1.0), math.sin(1.0), 0))  # the same, rolled 1 rad about its axis
    assert cyl.up_error(rolled, side) == pytest.approx(0.0, abs=1e-12)
    assert none.up_error(rolled, side) == pytest.approx(1.0)
    assert cyl.up_error(_unit((0, 0, -1)), _unit((0, 0, 1))) == pytest.approx(0.0)  # other end
    tilt = _unit((math.sin(0.3), 0, math.cos(0.3)))
    assert cyl.up_error(tilt, _unit((0, 0, 1))) == pytest.approx(0.3)  # a tilt is not forgiven
    assert box.up_error(_unit((0, 0, -1)), _unit((0, 0, 1))) == pytest.approx(0.0)  # half over
    assert box.up_error(_unit((1, 0, 0)), _unit((0, 0, 1))) == pytest.approx(math.pi / 2)
    assert ball.up_error(_unit((1, 2, 3)), _unit((0, 0, 1))) == 0.0
