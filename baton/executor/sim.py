"""A MuJoCo physics runner for one scene: the executor's robot and world.

:class:`Simulation` owns one ``MjModel``/``MjData`` pair built from ``baton/scenes/<name>/scene.xml``
(the MJCF the planner uses too) and the scene's binding (which actuators drive which arm
joints and hands, which body is the object, which geom is the table). It never moves the
object by hand during execution: arms follow position targets through their actuators,
hands through theirs, and the object moves only by contact and friction. The one exception
is :meth:`Simulation.reset`, which puts the world in its initial state (keyframe ``home``,
and the object at a given pose) before anything runs.

Stability: MuJoCo's own reset on a bad acceleration is disabled, and after every chunk of
steps :meth:`Simulation.check` turns a new MuJoCo warning or a non-finite state into a
:class:`baton.schemas.errors.PhysicsError` (as dm_control does at its step boundary), so a blow-up
is reported instead of silently restarting the world.
"""

from __future__ import annotations

import logging
import math
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from baton.scenes.checks import is_position_servo
from baton.scenes.index import SceneIndex
from baton.scenes.symmetry import Symmetry
from baton.schemas.common import Pose
from baton.schemas.errors import PhysicsError, SceneError
from baton.transforms import pose_from_arrays

log = logging.getLogger(__name__)

Vector = NDArray[np.float64]

MAX_SPEED = 50.0
"""Joint speed (rad/s or m/s) beyond which the state is called unstable."""


def _servo_lag(model: mujoco.MjModel) -> Vector:
    """Seconds each actuator's position servo trails a target moving at a steady speed:
    ``(kv + the joint's damping) / kp`` for a force ``kp (ctrl - q) - kv qdot`` on a joint
    (at a steady speed v the joint lags the target by lag * v); 0 for any other actuator."""
    lag = np.zeros(model.nu)
    joint = int(mujoco.mjtTrn.mjTRN_JOINT)
    for a in range(model.nu):
        kp, kv = -float(model.actuator_biasprm[a, 1]), -float(model.actuator_biasprm[a, 2])
        if (
            int(model.actuator_trntype[a]) != joint
            or not is_position_servo(model, a)
            or float(model.actuator_gainprm[a, 0]) != kp
            or float(model.actuator_gear[a, 0]) != 1.0
        ):
            continue
        dof = int(model.jnt_dofadr[int(model.actuator_trnid[a, 0])])
        lag[a] = max(0.0, kv + float(model.dof_damping[dof])) / kp
    return lag


@dataclass(frozen=True)
class Snapshot:
    """What vision and proprioception see at one instant (copied out of ``MjData``)."""

    sim_time: float
    joint_names: tuple[str, ...]
    joint_positions: tuple[float, ...]
    hands: dict[str, float]
    objects: dict[str, Pose]


RESET_OVERLAP_M = 0.003
"""An object a reset puts deeper than this (m) into another geom overlaps it (resting
contact is a fraction of a millimetre)."""


class Simulation:
    """One simulated world; not thread-safe: one thread steps it, others read snapshots."""

    def __init__(self, model: mujoco.MjModel, index: SceneIndex) -> None:
        if (model.nq, model.nbody, model.ngeom, model.nu) != (
            index.model.nq,
            index.model.nbody,
            index.model.ngeom,
            index.model.nu,
        ):
            raise SceneError(f"the simulated model is not the model of scene {index.name!r}")
        self.scene_name = index.name
        """The scene's name, as cartesian plans name it (``CartesianPlan.scene``)."""
        self.model = model
        self.data = mujoco.MjData(model)
        self.index = index
        model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
        self._warnings = np.zeros(len(self.data.warning), dtype=np.int64)
        self._lock = threading.Lock()
        self._snapshot: Snapshot | None = None
        self._generation = 0
        self._snapshot_generation = -1
        self._raw: tuple[float, Vector, dict[str, float], dict[str, tuple[Vector, Vector]]] = (
            -1.0,
            np.zeros(0),
            {},
            {},
        )
        self._closures: dict[str, float] = {}
        self._targets = np.zeros(model.nu)
        """Each arm actuator's position target (``ctrl`` adds the servo's lead to it)."""
        self._lag = _servo_lag(model)
        self.reset()

    # ------------------------------------------------------------ set-up
    def reset(self, object_poses: dict[str, Pose] | None = None) -> None:
        """Keyframe ``home`` (or the model's default state), hands open, objects placed."""
        m, d = self.model, self.data
        self._home(d)
        for obj_id, pose in (object_poses or {}).items():
            self._place(obj_id, pose)
        self.hold_current()
        for hand in self.index.hands.values():
            d.ctrl[hand.actuators] = hand.ctrl(0.0)
            self._closures[hand.end_effector] = 0.0
        mujoco.mj_forward(m, d)
        self._warnings[:] = d.warning.number
        self._publish_snapshot()

    def _home(self, data: mujoco.MjData) -> None:
        """``data`` at keyframe ``home``, or the model's default state."""
        key = self.index.keyframe
        if key is not None:
            mujoco.mj_resetDataKeyframe(self.model, data, key)
        else:
            mujoco.mj_resetData(self.model, data)

    def _place(self, object_id: str, pose: Pose, data: mujoco.MjData | None = None) -> None:
        d = self.data if data is None else data
        obj = self.index.object(object_id)
        adr = obj.qpos_address
        d.qpos[adr : adr + 3] = pose.position
        d.qpos[adr + 3 : adr + 7] = pose.quaternion_wxyz
        d.qvel[obj.dof_address : obj.dof_address + 6] = 0.0

    def reset_overlaps(self, object_poses: dict[str, Pose]) -> list[str]:
        """What :meth:`reset` with ``object_poses`` would put inside something else (an
        object sunk more than :data:`RESET_OVERLAP_M` into another geom), worked out on a
        scratch copy: the simulation is not touched. Reset so, the settling threw the object
        off the table and pushed another over, and the reset said ok (outside trial)."""
        m = self.model
        d = mujoco.MjData(m)
        self._home(d)
        for obj_id, pose in object_poses.items():
            self._place(obj_id, pose, d)
        mujoco.mj_forward(m, d)
        owner = {g: o for o in object_poses for g in self.index.object(o).geoms}
        worst: dict[tuple[str, str], float] = {}
        for c in d.contact[: d.ncon]:
            a, b = int(c.geom[0]), int(c.geom[1])
            if c.dist >= -RESET_OVERLAP_M or (a not in owner and b not in owner):
                continue
            obj, other = (a, b) if a in owner else (b, a)
            body = int(m.geom_bodyid[other])
            name = (
                next((o for o, ob in self.index.objects.items() if ob.body == body), None)
                or mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, other)
                or f"geom #{other}"
            )
            key2 = (owner[obj], str(name))
            worst[key2] = max(worst.get(key2, 0.0), -float(c.dist))
        return [
            f"{o} {1e3 * depth:.0f} mm into {other}" for (o, other), depth in sorted(worst.items())
        ]

    def settle_objects_on_surfaces(self, duration: float = 0.5) -> None:
        """Let freshly placed objects come to rest (arms held, hands unchanged)."""
        self.hold_current()
        self.run(duration)

    # ------------------------------------------------------------ reading
    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    def arm_positions(self) -> Vector:
        """Measured positions of every arm joint, in ``index.arm_joint_names`` order."""
        return self.data.qpos[self.index.arm_qpos].copy()

    def arm_targets(self) -> Vector:
        """The arm joints' position targets, in ``index.arm_joint_names`` order (the
        servos' controls add a lead to them while the targets move)."""
        return self._targets[self.index.arm_actuators].copy()

    def object_pose(self, object_id: str) -> Pose:
        body = self.index.object(object_id).body
        return pose_from_arrays(self.data.xpos[body], self.data.xquat[body])

    def object_speed(self, object_id: str) -> tuple[float, float]:
        """Linear (m/s) and angular (rad/s) speed of an object."""
        adr = self.index.object(object_id).dof_address
        v = self.data.qvel[adr : adr + 6]
        return float(np.linalg.norm(v[:3])), float(np.linalg.norm(v[3:]))

    def symmetry(self, object_id: str) -> Symmetry:
        return self.index.object(object_id).symmetry

    def hand_closure(self, end_effector: str) -> float:
        return self._closures[end_effector]

    def contacts_of(self, object_id: str) -> set[int]:
        """Geom ids touching any geom of the object (active contacts only)."""
        d = self.data
        geoms = self.index.object(object_id).geoms
        touching: set[int] = set()
        for i in range(d.ncon):
            c = d.contact[i]
            if c.dist > 1e-3:
                continue  # within the margin but not touching
            g1, g2 = int(c.geom1), int(c.geom2)
            if g1 in geoms and g2 not in geoms:
                touching.add(g2)
            elif g2 in geoms and g1 not in geoms:
                touching.add(g1)
        return touching

    def touching(self, object_id: str) -> set[str]:
        """Names of the scene parts (hand end-effectors, surfaces) touching the object."""
        geoms = self.contacts_of(object_id)
        parts = {h.end_effector for h in self.index.hands.values() if geoms & h.geoms}
        parts |= {s.end_effector for s in self.index.surfaces.values() if s.geom in geoms}
        return parts

    def geom_names(self, ids: Iterable[int]) -> list[str]:
        return sorted(
            mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom#{g}" for g in ids
        )

    def snapshot(self) -> Snapshot:
        """The state after the latest chunk of steps (safe to call from any thread)."""
        with self._lock:
            raw, generation = self._raw, self._generation
            if self._snapshot is not None and self._snapshot_generation == generation:
                return self._snapshot
        t, q, closures, poses = raw
        snap = Snapshot(
            sim_time=t,
            joint_names=self.index.arm_joint_names,
            joint_positions=tuple(float(v) for v in q),
            hands=closures,
            objects={o: pose_from_arrays(p, r) for o, (p, r) in poses.items()},
        )
        with self._lock:
            self._snapshot, self._snapshot_generation = snap, generation
        return snap

    def _publish_snapshot(self) -> None:
        d = self.data
        poses = {
            o: (d.xpos[r.body].copy(), d.xquat[r.body].copy())
            for o, r in self.index.objects.items()
        }
        raw = (float(d.time), d.qpos[self.index.arm_qpos].copy(), dict(self._closures), poses)
        with self._lock:
            self._raw = raw
            self._generation += 1

    # ------------------------------------------------------------ commanding
    def hold_current(self) -> None:
        """Arm targets := measured positions (stop where the arms are)."""
        arm = self.index.arm_actuators
        self._targets[arm] = self.data.qpos[self.index.arm_qpos]
        self.data.ctrl[arm] = self._targets[arm]

    def set_arm_targets(
        self, actuators: NDArray[np.int64], values: Vector, speeds: Vector | None = None
    ) -> None:
        """Position targets for ``actuators``; ``speeds``: how fast the targets move (per
        second), which a position servo trails by its lag (:func:`_servo_lag`): its control
        leads the target by as much, so the joint follows a moving target where it is
        rather than behind it (velocity feed-forward)."""
        self._targets[actuators] = values
        if speeds is None:
            self.data.ctrl[actuators] = values
        else:
            self.data.ctrl[actuators] = values + self._lag[actuators] * speeds

    def set_hand(self, end_effector: str, closure: float) -> None:
        hand = self.index.hand(end_effector)
        closure = min(1.0, max(0.0, closure))
        self._closures[end_effector] = closure
        self.data.ctrl[hand.actuators] = hand.ctrl(closure)

    def push(self, object_id: str, force: Vector, point_in_object: Vector) -> None:
        """Apply a world-frame force at a point of the object (test hook); zero to release."""
        obj = self.index.object(object_id)
        body = obj.body
        R = self.data.xmat[body].reshape(3, 3)
        point_world = self.data.xpos[body] + R @ np.asarray(point_in_object, dtype=float)
        arm = point_world - self.data.xipos[body]
        self.data.xfrc_applied[body, :3] = force
        self.data.xfrc_applied[body, 3:] = np.cross(arm, force)

    def clear_pushes(self) -> None:
        self.data.xfrc_applied[:] = 0.0

    # ------------------------------------------------------------ stepping
    def run(
        self,
        duration: float,
        control: Callable[[float], None] | None = None,
        *,
        chunk: float = 0.01,
        between: Callable[[], bool] | None = None,
    ) -> bool:
        """Advance ``duration`` seconds of sim time.

        ``control(t)`` is called before every physics step with the time since the start of
        this call; ``between()`` after every chunk of steps (state checks, pacing, stop
        requests): when it returns False the run stops early and False is returned.
        """
        m, d = self.model, self.data
        n_total = max(0, round(duration / m.opt.timestep))
        per_chunk = max(1, round(chunk / m.opt.timestep))
        dt = m.opt.timestep
        done = 0
        while done < n_total:
            n = min(per_chunk, n_total - done)
            if control is None:
                mujoco.mj_step(m, d, nstep=n)
            else:
                for k in range(n):
                    control((done + k + 1) * dt)
                    mujoco.mj_step(m, d)
            done += n
            self.check()
            self._publish_snapshot()
            if between is not None and not between():
                return False
        return True

    def check(self) -> None:
        """Raise PhysicsError on a new MuJoCo warning or a non-finite / runaway state."""
        d = self.data
        counts = np.array(d.warning.number, dtype=np.int64)
        new = np.nonzero(counts > self._warnings)[0]
        self._warnings = counts
        if new.size:
            texts = []
            for i in new:
                info = int(d.warning.lastinfo[i])
                texts.append(mujoco.mju_warningText(int(i), info).strip())
            raise PhysicsError(
                f"MuJoCo warning at t={d.time:.3f} s: {'; '.join(texts)}",
                details={"warnings": [int(i) for i in new]},
            )
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise PhysicsError(f"non-finite state at t={d.time:.3f} s")
        vmax = float(np.max(np.abs(d.qvel))) if d.qvel.size else 0.0
        if vmax > MAX_SPEED:
            dof = int(np.argmax(np.abs(d.qvel)))
            raise PhysicsError(
                f"runaway speed {vmax:.1f} at dof {dof} "
                f"({self._dof_name(dof)}) at t={d.time:.3f} s; limit {MAX_SPEED:g}"
            )
        if math.isnan(d.time):
            raise PhysicsError("simulation time is NaN")

    def _dof_name(self, dof: int) -> str:
        joint = int(self.model.dof_jntid[dof])
        return mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_JOINT, joint) or f"joint#{joint}"
