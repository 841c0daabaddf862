"""Where things should be, computed with MuJoCo directly (not with the viewer's code), to
check what the viewer drew: end-effector paths end at each step's end-effector poses, scene
bodies sit where the model puts them."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import mujoco
import numpy as np

from baton.schemas.cartesian import CartesianPlan
from tests.viewer.rrd import Recording

TOLERANCE_M = 1e-3


def site_positions(
    model_path: Path, joints: Mapping[str, float], sites: Sequence[str]
) -> dict[str, np.ndarray]:
    """World positions of ``sites`` with ``joints`` set (every other joint at ``qpos0``)."""
    model = mujoco.MjModel.from_xml_path(str(model_path))
    data = mujoco.MjData(model)
    for name, value in joints.items():
        data.qpos[model.joint(name).qposadr[0]] = value
    mujoco.mj_kinematics(model, data)
    return {s: data.site_xpos[model.site(s).id].copy() for s in sites}


def assert_paths_end_at_end_effector_poses(
    r: Recording,
    plan: CartesianPlan,
    hands: Sequence[str],
    *,
    continuous: bool = False,
    root: str = "/world/plans/cylinder",
) -> None:
    """Each hand's strip of step k ends at step k's ``end_effector_poses[hand]`` (1 mm) and,
    for a ``continuous`` plan (a planner's: every step starts where the last ended), starts
    where the hand's previous strip ended."""
    for hand in hands:
        strips = r.last(f"{root}/end_effector_paths/{hand}", "LineStrips3D:strips")
        steps = [s for s in plan.steps if s.trajectory is not None and hand in s.end_effectors]
        assert len(strips) == len(steps), hand
        for k, (strip, step) in enumerate(zip(strips, steps, strict=True)):
            points = np.asarray(strip, dtype=float)
            goal = np.asarray(step.end_effector_poses[hand].position)
            err = float(np.linalg.norm(points[-1] - goal))
            assert err < TOLERANCE_M, f"{hand} step {k} ({step.kind}) ends {err * 1000:.1f} mm off"
            if continuous and k > 0:
                gap = float(np.linalg.norm(points[0] - np.asarray(strips[k - 1][-1])))
                assert gap < TOLERANCE_M, f"{hand} step {k} starts {gap * 1000:.1f} mm away"


def assert_bodies_where_the_model_puts_them(
    r: Recording, model: mujoco.MjModel, qpos: np.ndarray, bodies: Sequence[str]
) -> None:
    """The first logged pose of each body (the reference pose) is MuJoCo's at ``qpos``."""
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    for body in bodies:
        b = model.body(body).id
        translation = r.rows(f"/world/scene/{body}", "Transform3D:translation")
        assert translation, f"no pose logged for {body}"
        first = np.asarray(translation[0], dtype=float).reshape(3)
        np.testing.assert_allclose(first, data.xpos[b], atol=TOLERANCE_M, err_msg=body)
        quaternion = r.rows(f"/world/scene/{body}", "Transform3D:quaternion")
        if quaternion:  # Rerun stores xyzw; MuJoCo wxyz; q and -q are the same rotation
            w, x, y, z = data.xquat[b]
            q = np.asarray(quaternion[0], dtype=float).reshape(4)
            xyzw = np.array([x, y, z, w])
            assert min(np.linalg.norm(q - xyzw), np.linalg.norm(q + xyzw)) < 1e-3, body
