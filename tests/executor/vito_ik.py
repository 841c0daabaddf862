"""Hand-made cartesian plans for the Vito scene (test helper): mink IK on the scene's MJCF,
joint-space interpolation between IK solutions along cartesian waypoints, minimum-jerk
timing sampled at 20 ms. No collision checking: the paths are chosen to be clear.

It exists so the executor's physics (the gripper holding the cylinder through a pick, carry
and place) can be tested without the geometric planner; end-to-end tests use the planner.
"""

from __future__ import annotations

import math

import mink
import mujoco
import numpy as np

from baton.scenes.loader import load_scene
from baton.schemas.cartesian import CartesianPlan, CartesianStep, HandCommand, JointTrajectory
from baton.schemas.common import Pose, State
from baton.schemas.wire import Action, Plan

SITE_DOWN = (0.0, 1.0, 0.0, 0.0)  # site z along world -z: a top grasp


def _mat(q_wxyz):
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q_wxyz, float))
    return m.reshape(3, 3)


class VitoIK:
    def __init__(self) -> None:
        self.scene = load_scene("vito")
        self.model = self.scene.fresh_model()  # its own: the wrist ranges are narrowed below
        for side in ("left", "right"):  # beyond ~1.55 rad the wrist's links 5 and 7 touch
            j6 = self.model.joint(f"{side}_j6").id
            self.model.jnt_range[j6] = (-1.45, 1.45)
        self.config = mink.Configuration(self.model)
        self.limits = [mink.ConfigurationLimit(self.model)]
        self.home = self.scene.home_qpos()
        b = self.scene.binding
        self.joints = {h: list(hb.arm_joints) for h, hb in b.hands.items()}
        self.qadr = {
            h: [int(self.model.jnt_qposadr[self.model.joint(j).id]) for j in js]
            for h, js in self.joints.items()
        }
        self.dofs = {
            h: [int(self.model.jnt_dofadr[self.model.joint(j).id]) for j in js]
            for h, js in self.joints.items()
        }
        self.sites = {h: hb.site for h, hb in b.hands.items()}

    def site_pose(self, hand: str, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        self.config.update(q)
        T = self.config.get_transform_frame_to_world(self.sites[hand], "site")
        return T.translation(), T.rotation().wxyz

    def solve(self, hand: str, pos, quat_wxyz, q_seed: np.ndarray) -> np.ndarray:
        """Full qpos with ``hand``'s arm at the IK solution (others as in the seed)."""
        task = mink.FrameTask(self.sites[hand], "site", position_cost=1.0, orientation_cost=0.5)
        task.set_target(
            mink.SE3.from_rotation_and_translation(
                mink.SO3(np.asarray(quat_wxyz, float)), np.asarray(pos, float)
            )
        )
        posture = mink.PostureTask(self.model, cost=1e-3)
        posture.set_target(q_seed)
        self.config.update(q_seed.copy())
        others = [d for d in range(self.model.nv) if d not in self.dofs[hand]]
        for _ in range(300):
            v = mink.solve_ik(
                self.config, [task, posture], 0.05, solver="daqp", damping=1e-3, limits=self.limits
            )
            v[others] = 0.0
            self.config.integrate_inplace(v, 0.05)
            err = task.compute_error(self.config)
            if np.linalg.norm(err[:3]) < 1e-4 and np.linalg.norm(err[3:]) < 1e-3:
                break
        else:
            raise AssertionError(f"no IK for {hand} at {pos}: error {np.linalg.norm(err):.4f}")
        return self.config.q.copy()


def _min_jerk_rows(a: np.ndarray, b: np.ndarray, n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n + 1)
    s = 10 * s**3 - 15 * s**4 + 6 * s**5
    return a[None, :] + s[:, None] * (b - a)[None, :]


class VitoPlanBuilder:
    """Steps for the Vito robot, tracking the configuration and the object."""

    def __init__(self, object_pose: Pose) -> None:
        self.ik = VitoIK()
        self.q = self.ik.home.copy()
        self.initial = self.q.copy()
        self.steps: list[CartesianStep] = []
        self.object = object_pose
        self.poses = [object_pose]

    def path(self, kind, hand, waypoints, holder, *, speed=0.25, obj: Pose | None = None, action=0):
        """Through cartesian site waypoints [(pos, quat)], each by IK, min-jerk in joints."""
        adr = self.ik.qadr[hand]
        rows = [self.q[adr]]
        q = self.q
        p_prev = self.ik.site_pose(hand, q)[0]
        lengths = []
        for pos, quat in waypoints:
            q = self.ik.solve(hand, pos, quat, q)
            rows.append(q[adr])
            lengths.append(np.linalg.norm(np.asarray(pos) - p_prev))
            p_prev = np.asarray(pos)
        times, out = [0.0], [rows[0]]
        for k in range(1, len(rows)):
            dq = float(np.max(np.abs(rows[k] - rows[k - 1])))
            duration = max(lengths[k - 1] / speed, dq / 0.8, 0.4)
            n = max(2, math.ceil(duration / 0.02))
            seg = _min_jerk_rows(rows[k - 1], rows[k], n)[1:]
            for r in seg:
                times.append(times[-1] + 0.02)
                out.append(r)
        self.q = q
        if obj is not None:
            self.object = obj
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=action,
                end_effectors=[hand],
                trajectory=JointTrajectory(
                    joint_names=self.ik.joints[hand],
                    times=[round(t, 6) for t in times],
                    positions=[r.tolist() for r in out],
                ),
                holder=holder,
                expected_object_pose=self.object,
            )
        )

    def hand(self, kind, hand, closure, holder, action=0):
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=action,
                end_effectors=[hand],
                hand=[HandCommand(end_effector=hand, closure=closure)],
                holder=holder,
                expected_object_pose=self.object,
            )
        )

    def plan(self, actions, states) -> Plan:
        names = [j for js in self.ik.joints.values() for j in js]
        adr = [int(self.ik.model.jnt_qposadr[self.ik.model.joint(j).id]) for j in names]
        return Plan(
            cost=float(len(actions)),
            states=states,
            actions=actions,
            cartesian=CartesianPlan(
                scene="vito",
                seed=0,
                object_poses=[*self.poses, self.object],
                initial_joints={j: float(self.initial[a]) for j, a in zip(names, adr, strict=True)},
                steps=self.steps,
            ),
        )


def _pose(p, q=(1.0, 0.0, 0.0, 0.0)) -> Pose:
    return Pose(position=tuple(float(v) for v in p), quaternion_wxyz=tuple(q))


def top_pick_place_plan(start=(0.55, -0.25, 0.80), target=(0.55, -0.10, 0.80), hand="right_hand"):
    """Pick the upright cylinder from the top, lift, carry, lower, release, retreat, park."""
    start, target = np.asarray(start, float), np.asarray(target, float)
    b = VitoPlanBuilder(_pose(start))
    top = np.array([0.0, 0.0, 0.07])
    up = np.array([0.0, 0.0, 0.12])
    b.path("move", hand, [(start + top + up, SITE_DOWN)], "table", speed=0.4)
    b.path(
        "approach",
        hand,
        [(start + top + up * s, SITE_DOWN) for s in (0.5, 0.0)],
        "table",
        speed=0.1,
    )
    b.hand("close", hand, 1.0, hand)
    lift = start + np.array([0.0, 0.0, 0.10])
    b.path("lift", hand, [(lift + top, SITE_DOWN)], hand, speed=0.1, obj=_pose(lift))
    above = target + np.array([0.0, 0.0, 0.10])
    b.path("carry", hand, [(above + top, SITE_DOWN)], hand, speed=0.3, obj=_pose(above), action=1)
    b.path(
        "lower",
        hand,
        [(target + top + np.array([0, 0, 0.003]), SITE_DOWN)],
        hand,
        speed=0.1,
        obj=_pose(target),
        action=1,
    )
    b.hand("open", hand, 0.0, "table", action=1)
    b.path("retreat", hand, [(target + top + up, SITE_DOWN)], "table", speed=0.1, action=1)
    home_pos, home_quat = b.ik.site_pose(hand, b.ik.home)
    b.path("move", hand, [(home_pos, home_quat)], "table", speed=0.4, action=1)
    side = "right" if hand == "right_hand" else "left"
    s0 = State(end_effector="table", grasp="table_upright", workspace=side)
    s1 = State(end_effector=hand, grasp=f"{side}_top", workspace=side)
    return b.plan(
        [
            Action(kind="pick", start=s0, end=s1, cost=2),
            Action(kind="place", start=s1, end=s0, cost=2),
        ],
        [s0, s1, s0],
    )
