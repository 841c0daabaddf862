"""Independent checks of cartesian plans with MuJoCo's own collision detection (not FCL).

Every trajectory is replayed kinematically, densely resampled; the object is put where the
plan says it is (resting, or moving with the hand that holds it) and MuJoCo's contacts are
inspected. Contacts the task needs are allowed: the object with the fingers and palm of a
hand that grasps or releases it, the object with the table only while it rests there (no
moving hand holds it: a held object carried into the table is a collision, whatever the
step is called).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from baton.schemas.cartesian import CartesianPlan, CartesianStep
from baton.transforms import from_pose, inverse, matrix_to_quat

PENETRATION = 0.003
"""Metres of penetration MuJoCo may report before a contact counts as a collision."""

RESTING_CONTACT_KINDS = frozenset({"approach", "close", "lift", "lower", "open", "retreat", "move"})
"""Steps during which a resting object (no moving holder) may touch its surface."""


@dataclass
class Finding:
    step: int
    kind: str
    time: float
    pair: tuple[str, str]
    depth: float


def _geom_name(model: mujoco.MjModel, g: int) -> str:
    return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}"


def _body_root_hand(model: mujoco.MjModel, body: int, hand_bodies: dict[int, str]) -> str | None:
    while body > 0:
        if body in hand_bodies:
            return hand_bodies[body]
        body = int(model.body_parentid[body])
    return None


class Replayer:
    def __init__(self, scene, object_id: str = "cylinder") -> None:
        self.scene = scene
        self.model = scene.model
        self.data = mujoco.MjData(self.model)
        b = scene.binding
        self.object_body = self.model.body(b.objects[object_id].body).id
        self.object_geoms = {self.model.geom(g).id for g in b.objects[object_id].geoms}
        self.table_geoms = {self.model.geom(s.geom).id for s in b.surfaces.values()}
        # the hand's gripper: bodies at and below the site's body
        self.hand_bodies: dict[int, str] = {}
        for hand, hb in b.hands.items():
            self.hand_bodies[int(self.model.site_bodyid[self.model.site(hb.site).id])] = hand
        jnt = self.model.body_jntadr[self.object_body]
        self.object_qadr = int(self.model.jnt_qposadr[jnt])
        self.site_ids = {h: self.model.site(hb.site).id for h, hb in b.hands.items()}

    def _set_object(self, T) -> None:
        self.data.qpos[self.object_qadr : self.object_qadr + 3] = T[:3, 3]
        self.data.qpos[self.object_qadr + 3 : self.object_qadr + 7] = matrix_to_quat(T[:3, :3])

    def _site(self, hand: str):
        sid = self.site_ids[hand]
        T = np.eye(4)
        T[:3, :3] = self.data.site_xmat[sid].reshape(3, 3)
        T[:3, 3] = self.data.site_xpos[sid]
        return T

    def _set_joints(self, names, values) -> None:
        for n, v in zip(names, values, strict=True):
            self.data.qpos[self.model.joint(n).qposadr[0]] = v

    def check(
        self,
        plan: CartesianPlan,
        samples_per_second: float = 100.0,
        touching: dict[int, set[str]] | None = None,
    ) -> list[Finding]:
        """Contacts of the plan's steps; ``touching`` overrides, per step index, the hands
        that may touch the object (else :func:`touching_hands` of the step)."""
        findings: list[Finding] = []
        mujoco.mj_resetDataKeyframe(
            self.model, self.data, self.model.key(self.scene.binding.home_keyframe).id
        )
        self._set_joints(list(plan.initial_joints), list(plan.initial_joints.values()))
        T_obj = from_pose(plan.object_poses[0])
        for i, step in enumerate(plan.steps):
            allowed = touching.get(i) if touching is not None else None
            findings += self._check_step(i, step, T_obj, samples_per_second, allowed)
            T_obj = from_pose(step.expected_object_pose)
        return findings

    def _check_step(
        self, i: int, step: CartesianStep, T_obj_before, rate, allowed: set[str] | None
    ) -> list[Finding]:
        traj = step.trajectory
        if traj is None:
            return []
        # where the holder's site ends, to carry a held object along
        self._set_joints(traj.joint_names, traj.positions[-1])
        mujoco.mj_kinematics(self.model, self.data)
        holder = step.holder if step.holder in self.site_ids else None
        moving_holder = holder is not None and any(
            n in self.scene.binding.hands[holder].arm_joints for n in traj.joint_names
        )
        T_so = (
            inverse(self._site(holder)) @ from_pose(step.expected_object_pose)
            if moving_holder
            else None
        )
        touching = touching_hands(step) if allowed is None else allowed
        # the object may touch the table only while it rests there: no moving hand holds it
        # (a carried object that sinks into the table is a collision whatever the step's kind)
        surface_ok = not moving_holder and step.kind in RESTING_CONTACT_KINDS
        times = np.asarray(traj.times)
        q = np.asarray(traj.positions)
        n = max(2, int(math.ceil((times[-1] - times[0]) * rate)) + 1)
        out = []
        for t in np.linspace(times[0], times[-1], n):
            values = [np.interp(t, times, q[:, j]) for j in range(q.shape[1])]
            self._set_joints(traj.joint_names, values)
            mujoco.mj_kinematics(self.model, self.data)
            self._set_object(self._site(holder) @ T_so if T_so is not None else T_obj_before)
            mujoco.mj_forward(self.model, self.data)
            for c in self.data.contact[: self.data.ncon]:
                if c.dist > -PENETRATION:
                    continue
                g1, g2 = int(c.geom1), int(c.geom2)
                if self._allowed(g1, g2, touching, surface_ok):
                    continue
                out.append(
                    Finding(
                        i,
                        step.kind,
                        float(t),
                        (_geom_name(self.model, g1), _geom_name(self.model, g2)),
                        float(c.dist),
                    )
                )
        return out

    def _allowed(self, g1: int, g2: int, touching: set[str], surface_ok: bool) -> bool:
        for a, b in ((g1, g2), (g2, g1)):
            if a in self.object_geoms:
                if b in self.table_geoms and surface_ok:
                    return True
                hand = _body_root_hand(self.model, int(self.model.geom_bodyid[b]), self.hand_bodies)
                if hand is not None and hand in touching:
                    return True
        return False


def touching_hands(step: CartesianStep) -> set[str]:
    """Hands whose fingers may touch the object during the step (grasping or releasing)."""
    touching = (
        set(step.end_effectors)
        if step.kind in ("approach", "close", "lift", "lower", "open", "retreat")
        else set()
    )
    if step.kind in ("close", "open") or step.hand:
        touching |= {h.end_effector for h in step.hand}
    return touching


def within_limits(scene, plan: CartesianPlan, tol: float = 1e-6) -> list[str]:
    bad = []
    for i, step in enumerate(plan.steps):
        if step.trajectory is None:
            continue
        for j, name in enumerate(step.trajectory.joint_names):
            lo, hi = scene.model.joint(name).range
            values = [row[j] for row in step.trajectory.positions]
            if min(values) < lo - tol or max(values) > hi + tol:
                bad.append(f"step {i} {step.kind}: {name} outside [{lo:.3f}, {hi:.3f}]")
    return bad


def continuity(plan: CartesianPlan, tol: float = 1e-6) -> list[str]:
    """Each trajectory starts where the robot was left (the previous ends, or the start)."""
    q = dict(plan.initial_joints)
    bad = []
    for i, step in enumerate(plan.steps):
        if step.trajectory is None:
            continue
        for name, v0 in zip(step.trajectory.joint_names, step.trajectory.positions[0], strict=True):
            if name in q and abs(q[name] - v0) > tol:
                bad.append(f"step {i} {step.kind}: {name} jumps {q[name]:.4f} -> {v0:.4f}")
        q.update(zip(step.trajectory.joint_names, step.trajectory.positions[-1], strict=True))
    return bad
