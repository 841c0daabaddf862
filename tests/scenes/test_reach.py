"""Sweep radii read off the kinematic tree (``baton/scenes/reach.py``) bound, in random
configurations, how far each joint's geometry lies from it and how far a joint step moves
it: the motion checks are spaced by them."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from baton.scenes.loader import load_scene
from baton.scenes.reach import anchor_to_site, body_reach, joint_reach
from baton.service.geometric.robot import Held, ObjectPlacement
from baton.service.geometric.scene_robot import SceneRobot


@pytest.fixture(scope="module", params=["vito", "twin6"])
def scene(request):
    return load_scene(request.param)


def _random_qpos(scene, rng):
    lower, upper = scene.index.joint_limits(scene.index.arm_joint_names)
    q = dict(zip(scene.index.arm_joint_names, rng.uniform(lower, upper), strict=True))
    return scene.index.qpos_with(q)


def test_every_point_a_joint_moves_is_within_its_reach(scene):
    m, index = scene.model, scene.index
    reach = body_reach(m, skip=index.free_bodies())
    data = mujoco.MjData(m)
    rng = np.random.default_rng(3)
    for _ in range(20):
        data.qpos[:] = _random_qpos(scene, rng)
        mujoco.mj_kinematics(m, data)
        for name in index.arm_joint_names:
            j = int(m.joint(name).id)
            r = joint_reach(m, j, reach)
            for b in index.bodies_moved_by(name):
                for g in range(m.ngeom):
                    if int(m.geom_bodyid[g]) == b:
                        far = np.linalg.norm(data.geom_xpos[g] - data.xanchor[j]) + m.geom_rbound[g]
                        assert far <= r + 1e-9, (name, g)
            for hand in index.hands.values():
                if name in hand.arm_joints:
                    to_site = np.linalg.norm(data.site_xpos[hand.site] - data.xanchor[j])
                    assert to_site <= anchor_to_site(m, j, hand.site) + 1e-9


def _arm(scene):
    """The scene's robot, its first hand and that hand's arm joints."""
    robot = SceneRobot(scene)
    hand = robot.hands()[0]
    return robot, hand, robot.arm_joints(hand)


def _holding(scene, hand: str, height: float) -> ObjectPlacement:
    """The scene's first object held ``height`` metres along the hand's site z axis."""
    T = np.eye(4)
    T[2, 3] = height
    return ObjectPlacement(object_id=next(iter(scene.index.objects)), held=Held(hand, T))


def test_a_joint_step_moves_the_hand_no_further_than_the_radii_allow(scene):
    robot, hand, joints = _arm(scene)
    for placement in (ObjectPlacement(), _holding(scene, hand, 0.07)):
        radii = robot.sweep_radii(joints, placement)
        assert np.all(radii > 0) and radii[0] == radii.max()  # the shoulder sweeps the most
        rng = np.random.default_rng(5)
        lower, upper = robot.limits(joints)
        home = robot.home()
        for _ in range(30):
            a = rng.uniform(lower, upper)
            b = a + rng.uniform(-0.05, 0.05, size=a.size)
            moved = np.linalg.norm(
                np.diff(robot.site_positions(hand, home, joints, np.array([a, b])), axis=0)
            )
            assert moved <= float(radii @ np.abs(b - a)) + 1e-9


def test_a_held_object_widens_the_radii_of_its_holders_joints(scene):
    robot, hand, joints = _arm(scene)
    empty = robot.sweep_radii(joints, ObjectPlacement())
    held = robot.sweep_radii(joints, _holding(scene, hand, 0.5))
    assert np.all(held >= empty) and np.all(held[-2:] > empty[-2:])
