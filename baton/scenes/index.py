"""The scene index: every MuJoCo address the planner, the executor and the viewer use.

Built once from a model and its binding (``Scene.index``), it resolves every name of the
binding to model ids, as dm_control's ``Physics.named`` does: joint, actuator and qpos
addresses, each hand's site, arm, actuators and geoms, each surface's geom and frame site,
each object's body, free joint, geoms and symmetry, the home configuration and
:meth:`SceneIndex.qpos_with`. Nothing else walks body subtrees or maps joint names to
addresses; the subtree walks are mink's (``mink.utils``).

Names are checked by the loader before an index is built (``baton.scenes.checks``); an
index asked for a name it does not have raises :class:`SceneError` listing the valid names.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TypeVar

import mujoco
import numpy as np
from mink.utils import get_body_geom_ids, get_subtree_body_ids, get_subtree_geom_ids
from numpy.typing import NDArray

from baton.scenes.symmetry import Symmetry
from baton.schemas.errors import SceneError
from baton.schemas.scene import SceneBinding

__all__ = ["HandIndex", "ObjectIndex", "SceneIndex", "SurfaceIndex"]

IntArray = NDArray[np.int64]
Vector = NDArray[np.float64]

_ONE_DOF = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
_FREE = int(mujoco.mjtJoint.mjJNT_FREE)


@dataclass(frozen=True)
class HandIndex:
    end_effector: str
    site: int
    body: int
    """The body of the site (the hand's base)."""
    arm_joints: tuple[str, ...]
    arm_qpos: IntArray
    arm_dofs: IntArray
    arm_actuators: IntArray
    lower: Vector
    upper: Vector
    actuators: IntArray
    """The hand's own actuators (open/close)."""
    ctrl_open: Vector
    ctrl_closed: Vector
    geoms: frozenset[int]
    """Every geom of the hand: the site's body, the bodies below it and the finger geoms."""
    finger_geoms: frozenset[int]
    """The geoms that touch a grasped object (the binding's ``finger_geoms``)."""

    def ctrl(self, closure: float) -> Vector:
        """Hand actuator controls for a closure in [0 open, 1 closed]."""
        c = min(1.0, max(0.0, closure))
        return self.ctrl_open + c * (self.ctrl_closed - self.ctrl_open)


@dataclass(frozen=True)
class SurfaceIndex:
    end_effector: str
    geom: int
    frame_site: int


@dataclass(frozen=True)
class ObjectIndex:
    object_id: str
    body: int
    qpos_address: int
    dof_address: int
    geoms: frozenset[int]
    """Every geom of the object's body (what contacts are read against)."""
    bound_geoms: tuple[int, ...]
    """The binding's geoms of the object (its collision shapes for the planner)."""
    symmetry: Symmetry


def _name(model: mujoco.MjModel, obj: mujoco.mjtObj, index: int, fallback: str) -> str:
    name = mujoco.mj_id2name(model, obj, index)
    return name if name else f"{fallback}{index}"


T = TypeVar("T")


def _lookup(table: Mapping[str, T], key: str, missing: str, kind: str) -> T:
    try:
        return table[key]
    except KeyError:
        raise SceneError(
            f"{missing} {key!r}; {kind}: {', '.join(sorted(table)) or 'none'}"
        ) from None


class SceneIndex:
    """Read-only addresses into one model (and every model compiled from the same MJCF)."""

    def __init__(
        self,
        model: mujoco.MjModel,
        binding: SceneBinding | None = None,
        *,
        name: str = "",
    ) -> None:
        self.model = model
        self.name = name or (binding.scene if binding is not None else "")
        self.binding = binding
        self.joint_names: tuple[str, ...] = tuple(
            _name(model, mujoco.mjtObj.mjOBJ_JOINT, j, "joint")
            for j in range(model.njnt)
            if int(model.jnt_type[j]) in _ONE_DOF
        )
        """The one-degree-of-freedom joints (hinge, slide): the ones plans and states name."""
        self._moved_by: dict[str, frozenset[int]] = {}
        self._qpos_of_joint = {
            n: int(model.jnt_qposadr[model.joint(n).id]) for n in self.joint_names
        }
        self.body_names: tuple[str, ...] = tuple(
            _name(model, mujoco.mjtObj.mjOBJ_BODY, b, "body") for b in range(model.nbody)
        )
        self.keyframe: int | None = None
        self.home_qpos: Vector = np.array(model.qpos0, dtype=np.float64)
        self.hands: dict[str, HandIndex] = {}
        self.surfaces: dict[str, SurfaceIndex] = {}
        self.objects: dict[str, ObjectIndex] = {}
        if binding is not None:
            try:
                self._bind(binding)
            except KeyError as exc:  # MuJoCo's own message lists the valid names
                raise SceneError(
                    f"scene binding {self.name!r} names what its model does not have: {exc}; "
                    "bind a model with baton.scenes.loader.bind_model to see every problem"
                ) from None
        self.home_qpos.flags.writeable = False
        self.arm_joint_names: tuple[str, ...] = tuple(
            j for h in self.hands.values() for j in h.arm_joints
        )
        self.arm_qpos: IntArray = self.joint_qpos(self.arm_joint_names)
        self.actuator_of_joint: dict[str, int] = {
            j: int(a)
            for h in self.hands.values()
            for j, a in zip(h.arm_joints, h.arm_actuators, strict=True)
        }
        self.arm_actuators: IntArray = np.array(
            [self.actuator_of_joint[j] for j in self.arm_joint_names], dtype=np.int64
        )

    def _bind(self, b: SceneBinding) -> None:
        m = self.model
        self.keyframe = int(m.key(b.home_keyframe).id)
        self.home_qpos = np.array(m.key(b.home_keyframe).qpos, dtype=np.float64)
        for ee, h in sorted(b.hands.items()):
            site = int(m.site(h.site).id)
            body = int(m.site_bodyid[site])
            joints = [int(m.joint(j).id) for j in h.arm_joints]
            fingers = frozenset(int(m.geom(g).id) for g in h.finger_geoms)
            self.hands[ee] = HandIndex(
                end_effector=ee,
                site=site,
                body=body,
                arm_joints=tuple(h.arm_joints),
                arm_qpos=np.array([m.jnt_qposadr[j] for j in joints], dtype=np.int64),
                arm_dofs=np.array([m.jnt_dofadr[j] for j in joints], dtype=np.int64),
                arm_actuators=np.array([m.actuator(a).id for a in h.arm_actuators], dtype=np.int64),
                lower=m.jnt_range[joints, 0].astype(np.float64),
                upper=m.jnt_range[joints, 1].astype(np.float64),
                actuators=np.array([m.actuator(a).id for a in h.hand.actuators], dtype=np.int64),
                ctrl_open=np.array(h.hand.open, dtype=np.float64),
                ctrl_closed=np.array(h.hand.closed, dtype=np.float64),
                geoms=frozenset(get_subtree_geom_ids(m, body)) | fingers,
                finger_geoms=fingers,
            )
        for ee, s in sorted(b.surfaces.items()):
            self.surfaces[ee] = SurfaceIndex(
                ee, int(m.geom(s.geom).id), int(m.site(s.frame_site).id)
            )
        for obj_id, o in sorted(b.objects.items()):
            body = int(m.body(o.body).id)
            free = [
                j
                for j in range(
                    int(m.body_jntadr[body]), int(m.body_jntadr[body] + m.body_jntnum[body])
                )
                if int(m.jnt_type[j]) == _FREE
            ]
            if not free:
                raise SceneError(f"object {obj_id!r}: body {o.body!r} has no free joint")
            geoms = tuple(int(g) for g in get_body_geom_ids(m, body))
            symmetry = (
                Symmetry(o.symmetry) if o.symmetry is not None else Symmetry.of_geoms(m, geoms)
            )
            self.objects[obj_id] = ObjectIndex(
                object_id=obj_id,
                body=body,
                qpos_address=int(m.jnt_qposadr[free[0]]),
                dof_address=int(m.jnt_dofadr[free[0]]),
                geoms=frozenset(geoms),
                bound_geoms=tuple(int(m.geom(g).id) for g in o.geoms),
                symmetry=symmetry,
            )

    # ------------------------------------------------------------ lookups
    def hand(self, end_effector: str) -> HandIndex:
        return _lookup(self.hands, end_effector, f"scene {self.name!r} has no hand", "hands")

    def surface(self, end_effector: str) -> SurfaceIndex:
        return _lookup(
            self.surfaces, end_effector, f"scene {self.name!r} has no surface", "surfaces"
        )

    def object(self, object_id: str) -> ObjectIndex:
        return _lookup(self.objects, object_id, f"scene {self.name!r} has no object", "objects")

    def symmetry(self, object_id: str) -> Symmetry:
        return self.object(object_id).symmetry

    def hand_of_joint(self, joint: str) -> str | None:
        for hand in self.hands.values():
            if joint in hand.arm_joints:
                return hand.end_effector
        return None

    # ------------------------------------------------------------ joints and configurations
    def has_joint(self, joint: str) -> bool:
        return joint in self._qpos_of_joint

    def unknown_joints(self, joint_names: Iterable[str]) -> list[str]:
        return [n for n in joint_names if n not in self._qpos_of_joint]

    def qpos_address(self, joint: str) -> int:
        try:
            return self._qpos_of_joint[joint]
        except KeyError:
            raise SceneError(
                f"joint {joint!r} is not a hinge or slide joint of scene {self.name!r}; "
                f"joints: {', '.join(self.joint_names)}"
            ) from None

    def joint_qpos(self, joint_names: Sequence[str]) -> IntArray:
        """The qpos addresses of one-degree-of-freedom joints (SceneError for another name)."""
        return np.array([self.qpos_address(j) for j in joint_names], dtype=np.int64)

    def joint_actuators(self, joint_names: Sequence[str]) -> IntArray:
        """The position actuators of arm joints (SceneError for a joint no arm has)."""
        missing = [j for j in joint_names if j not in self.actuator_of_joint]
        if missing:
            raise SceneError(
                f"joint(s) {', '.join(missing)} are not arm joints of scene {self.name!r}; "
                f"arm joints: {', '.join(self.arm_joint_names)}"
            )
        return np.array([self.actuator_of_joint[j] for j in joint_names], dtype=np.int64)

    def joint_limits(self, joint_names: Sequence[str]) -> tuple[Vector, Vector]:
        """Lower and upper range of each named hinge or slide joint."""
        ids = [self.model.joint(j).id for j in joint_names if self.qpos_address(j) >= 0]
        return (
            self.model.jnt_range[ids, 0].astype(np.float64),
            self.model.jnt_range[ids, 1].astype(np.float64),
        )

    def qpos_ranges(self) -> tuple[Vector, Vector]:
        """Per qpos address, the range of a limited hinge or slide joint, else +-inf."""
        m = self.model
        lower, upper = np.full(m.nq, -np.inf), np.full(m.nq, np.inf)
        for j in range(m.njnt):
            if m.jnt_limited[j] and int(m.jnt_type[j]) in _ONE_DOF:
                adr = int(m.jnt_qposadr[j])
                lower[adr], upper[adr] = m.jnt_range[j]
        return lower, upper

    def home(self) -> dict[str, float]:
        """Every arm joint at the home configuration."""
        return {j: float(self.home_qpos[self._qpos_of_joint[j]]) for j in self.arm_joint_names}

    def qpos_with(
        self,
        joints: Mapping[str, float],
        base: Vector | None = None,
        *,
        ignore_unknown: bool = False,
    ) -> Vector:
        """``base`` (default: home) with the named joints set; an unknown joint is a
        SceneError unless ``ignore_unknown`` (the viewer draws what it knows)."""
        if base is None:
            qpos = self.home_qpos.copy()
        else:
            qpos = np.array(base, dtype=np.float64)
            if qpos.shape != (self.model.nq,):
                raise SceneError(
                    f"a qpos of scene {self.name!r} has {self.model.nq} values, got {qpos.size}"
                )
        addresses = self._qpos_of_joint
        for name, value in joints.items():
            adr = addresses.get(name)
            if adr is not None:
                qpos[adr] = value
            elif not ignore_unknown:
                self.qpos_address(name)  # raises, listing the joints
        return qpos

    # ------------------------------------------------------------ bodies
    def subtree_bodies(self, body: int) -> frozenset[int]:
        """The body and every body below it."""
        return frozenset(get_subtree_body_ids(self.model, body))

    def bodies_moved_by(self, joint: str) -> frozenset[int]:
        """The bodies a joint moves (its body's subtree); walked once per joint, since every
        collision query asks it for each of its moving joints."""
        moved = self._moved_by.get(joint)
        if moved is None:
            self.qpos_address(joint)
            body = int(self.model.jnt_bodyid[self.model.joint(joint).id])
            moved = self._moved_by[joint] = self.subtree_bodies(body)
        return moved

    def free_bodies(self) -> tuple[int, ...]:
        """Bodies moved by a free joint (the objects), in joint order."""
        m = self.model
        return tuple(int(m.jnt_bodyid[j]) for j in range(m.njnt) if int(m.jnt_type[j]) == _FREE)

    def free_subtrees(self) -> frozenset[int]:
        """Bodies carried by a free joint (the objects and anything attached below them)."""
        out: set[int] = set()
        for b in self.free_bodies():
            out |= self.subtree_bodies(b)
        return frozenset(out)

    def robot_bodies(self) -> tuple[int, ...]:
        """Bodies whose pose depends on a joint other than a free one (moving robot links)."""
        carried = self.free_subtrees()
        moving: set[int] = set()
        for j in range(self.model.njnt):
            if int(self.model.jnt_type[j]) != _FREE:
                moving |= self.subtree_bodies(int(self.model.jnt_bodyid[j]))
        return tuple(sorted(moving - carried))
