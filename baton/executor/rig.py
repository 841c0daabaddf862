"""The executor's view of a scene: MuJoCo indices of every part the plans talk about.

Built once from the MJCF model and the scene binding (``baton/scenes/<name>/binding.yaml``): per
hand end-effector its site, arm joints (and the position actuators driving them), hand
actuator with its open/closed controls and the geoms of the hand (the bodies below the
site's body); per surface its geom; per object its body, free joint and geoms. Every name is
checked against the model; a missing one is a :class:`baton.schemas.errors.SceneError` listing the
valid names.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np
from numpy.typing import NDArray

from baton.scenes.symmetry import Symmetry
from baton.schemas.errors import SceneError

IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class HandSpec:
    end_effector: str
    site: str
    arm_joints: tuple[str, ...]
    actuators: tuple[str, ...]
    ctrl_open: tuple[float, ...]
    ctrl_closed: tuple[float, ...]
    finger_geoms: tuple[str, ...] = ()
    """Geoms touching a grasped object; empty: the geoms of the bodies moved by hand joints."""


@dataclass(frozen=True)
class SurfaceSpec:
    end_effector: str
    geom: str


@dataclass(frozen=True)
class ObjectSpec:
    object_id: str
    body: str


@dataclass(frozen=True)
class HandRig:
    end_effector: str
    site: int
    arm_joints: tuple[str, ...]
    arm_qpos: IntArray
    arm_actuators: IntArray
    actuators: IntArray
    ctrl_open: NDArray[np.float64]
    ctrl_closed: NDArray[np.float64]
    geoms: frozenset[int]
    """Every geom of the hand: the site's body and the bodies below it."""
    finger_geoms: frozenset[int]
    """Geoms of the bodies moved by the hand's own joints (the fingers)."""


@dataclass(frozen=True)
class SurfaceRig:
    end_effector: str
    geom: int


@dataclass(frozen=True)
class ObjectRig:
    object_id: str
    body: int
    qpos_address: int
    dof_address: int
    geoms: frozenset[int]
    symmetry: Symmetry


@dataclass(frozen=True)
class Rig:
    hands: dict[str, HandRig]
    surfaces: dict[str, SurfaceRig]
    objects: dict[str, ObjectRig]
    keyframe: int | None
    arm_joint_names: tuple[str, ...]
    arm_qpos: IntArray
    arm_actuators: IntArray
    actuator_of_joint: dict[str, int] = field(repr=False)
    qpos_of_joint: dict[str, int] = field(repr=False)

    def hand(self, end_effector: str) -> HandRig:
        try:
            return self.hands[end_effector]
        except KeyError:
            raise SceneError(
                f"end-effector {end_effector!r} is not a hand of this scene; hands: "
                f"{', '.join(sorted(self.hands))}"
            ) from None

    def object(self, object_id: str) -> ObjectRig:
        try:
            return self.objects[object_id]
        except KeyError:
            raise SceneError(
                f"object {object_id!r} is not in this scene; objects: "
                f"{', '.join(sorted(self.objects))}"
            ) from None

    def joint_actuators(self, joint_names: Sequence[str]) -> IntArray:
        """The position actuators of arm joints (SceneError for a joint no arm has)."""
        missing = [j for j in joint_names if j not in self.actuator_of_joint]
        if missing:
            raise SceneError(
                f"joint(s) {', '.join(missing)} are not arm joints of this scene; arm joints: "
                f"{', '.join(self.arm_joint_names)}"
            )
        return np.array([self.actuator_of_joint[j] for j in joint_names], dtype=np.int64)

    def joint_qpos(self, joint_names: Sequence[str]) -> IntArray:
        self.joint_actuators(joint_names)  # same check
        return np.array([self.qpos_of_joint[j] for j in joint_names], dtype=np.int64)

    def hand_of_joint(self, joint: str) -> str | None:
        for hand in self.hands.values():
            if joint in hand.arm_joints:
                return hand.end_effector
        return None


def _id(model: mujoco.MjModel, kind: mujoco.mjtObj, name: str, what: str) -> int:
    i = mujoco.mj_name2id(model, kind, name)
    if i < 0:
        count = {
            mujoco.mjtObj.mjOBJ_SITE: model.nsite,
            mujoco.mjtObj.mjOBJ_JOINT: model.njnt,
            mujoco.mjtObj.mjOBJ_ACTUATOR: model.nu,
            mujoco.mjtObj.mjOBJ_GEOM: model.ngeom,
            mujoco.mjtObj.mjOBJ_BODY: model.nbody,
        }[kind]
        names = [mujoco.mj_id2name(model, kind, k) for k in range(count)]
        raise SceneError(
            f"{what} {name!r} is not in the MJCF; valid: {', '.join(n for n in names if n)}"
        )
    return i


def _subtree_bodies(model: mujoco.MjModel, root: int) -> set[int]:
    bodies = {root}
    for b in range(root + 1, model.nbody):
        if int(model.body_parentid[b]) in bodies:
            bodies.add(b)
    return bodies


def _geoms_of(model: mujoco.MjModel, bodies: set[int]) -> frozenset[int]:
    return frozenset(g for g in range(model.ngeom) if int(model.geom_bodyid[g]) in bodies)


def build_rig(
    model: mujoco.MjModel,
    hands: Sequence[HandSpec],
    surfaces: Sequence[SurfaceSpec],
    objects: Sequence[ObjectSpec],
    *,
    keyframe: str | None = "home",
) -> Rig:
    actuator_of_joint: dict[str, int] = {}
    for a in range(model.nu):
        if int(model.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT):
            j = int(model.actuator_trnid[a, 0])
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j)
            if name:
                actuator_of_joint[name] = a
    hand_rigs: dict[str, HandRig] = {}
    all_joints: list[str] = []
    qpos_of_joint: dict[str, int] = {}
    for spec in hands:
        site = _id(model, mujoco.mjtObj.mjOBJ_SITE, spec.site, f"site of hand {spec.end_effector}")
        joints = []
        for jname in spec.arm_joints:
            j = _id(model, mujoco.mjtObj.mjOBJ_JOINT, jname, f"arm joint of {spec.end_effector}")
            if jname not in actuator_of_joint:
                raise SceneError(
                    f"arm joint {jname!r} of {spec.end_effector} has no joint actuator in the MJCF"
                )
            qpos_of_joint[jname] = int(model.jnt_qposadr[j])
            joints.append(jname)
        if not (len(spec.actuators) == len(spec.ctrl_open) == len(spec.ctrl_closed) > 0):
            raise SceneError(
                f"hand {spec.end_effector} needs one open and one closed control per actuator"
            )
        actuators = [
            _id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a, f"actuator of {spec.end_effector}")
            for a in spec.actuators
        ]
        hand_body = int(model.site_bodyid[site])
        bodies = _subtree_bodies(model, hand_body)
        if spec.finger_geoms:
            finger_geoms = frozenset(
                _id(model, mujoco.mjtObj.mjOBJ_GEOM, g, f"finger geom of {spec.end_effector}")
                for g in spec.finger_geoms
            )
        else:
            moving = {b for b in bodies if b != hand_body and int(model.body_jntnum[b]) > 0}
            fingers: set[int] = set()
            for b in moving:
                fingers |= _subtree_bodies(model, b)
            finger_geoms = _geoms_of(model, fingers)
        hand_rigs[spec.end_effector] = HandRig(
            end_effector=spec.end_effector,
            site=site,
            arm_joints=tuple(joints),
            arm_qpos=np.array([qpos_of_joint[j] for j in joints], dtype=np.int64),
            arm_actuators=np.array([actuator_of_joint[j] for j in joints], dtype=np.int64),
            actuators=np.array(actuators, dtype=np.int64),
            ctrl_open=np.array(spec.ctrl_open, dtype=float),
            ctrl_closed=np.array(spec.ctrl_closed, dtype=float),
            geoms=_geoms_of(model, bodies) | finger_geoms,
            finger_geoms=finger_geoms,
        )
        all_joints.extend(joints)
    surface_rigs = {
        s.end_effector: SurfaceRig(
            s.end_effector,
            _id(model, mujoco.mjtObj.mjOBJ_GEOM, s.geom, f"geom of {s.end_effector}"),
        )
        for s in surfaces
    }
    object_rigs: dict[str, ObjectRig] = {}
    for o in objects:
        body = _id(model, mujoco.mjtObj.mjOBJ_BODY, o.body, f"body of object {o.object_id}")
        jnt = int(model.body_jntadr[body])
        if jnt < 0 or int(model.jnt_type[jnt]) != int(mujoco.mjtJoint.mjJNT_FREE):
            raise SceneError(f"body {o.body!r} of object {o.object_id} has no free joint")
        geoms = _geoms_of(model, {body})
        object_rigs[o.object_id] = ObjectRig(
            object_id=o.object_id,
            body=body,
            qpos_address=int(model.jnt_qposadr[jnt]),
            dof_address=int(model.jnt_dofadr[jnt]),
            geoms=geoms,
            symmetry=Symmetry.of_geoms(model, sorted(geoms)),
        )
    key: int | None = None
    if keyframe is not None:
        key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, keyframe)
        if key < 0:
            raise SceneError(f"the MJCF has no keyframe {keyframe!r}")
    return Rig(
        hands=hand_rigs,
        surfaces=surface_rigs,
        objects=object_rigs,
        keyframe=key,
        arm_joint_names=tuple(all_joints),
        arm_qpos=np.array([qpos_of_joint[j] for j in all_joints], dtype=np.int64),
        arm_actuators=np.array([actuator_of_joint[j] for j in all_joints], dtype=np.int64),
        actuator_of_joint={j: actuator_of_joint[j] for j in all_joints},
        qpos_of_joint=qpos_of_joint,
    )
