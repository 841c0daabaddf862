"""Resolve a user's binding (``SceneBindingFile``) against its MJCF into the canonical
``SceneBinding`` the planner, executor, viewer and derivation use.

The MJCF file is never edited: the model is parsed into a ``mujoco.MjSpec``, the elements a
canonical binding needs and the model lacks are added under the reserved prefix ``baton/``
(``contracts/scene-binding.md``), and the spec is compiled once:

- a site ``baton/<ee>/tool`` for a tool frame given as a body plus an offset;
- a site ``baton/<ee>/frame`` for a surface frame given as a body plus an offset, a world
  pose, or left to its default (the top face's centre, world axes);
- a non-colliding, invisible box geom ``baton/<ee>/surface`` for a polygon surface without geom;
- a keyframe ``baton/home`` for a home given as joint values (or qpos0 when the model has no
  ``home`` keyframe and the binding names none);
- the name ``baton/<joint>`` for an unnamed actuator found as the one driving a joint, and
  ``baton/<ee>/finger<k>`` for an unnamed finger geom found below the hand.

Every name is checked against the model first; problems are collected and raised together
(:class:`SceneError`, listing what the model has), and nothing is added then.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
from mink.utils import get_subtree_body_ids

from baton.polygons import convex_hull
from baton.scenes.checks import (
    KINDS,
    arm_actuator_problems,
    ctrl_problems,
    element_id,
    is_position_servo,
    missing,
    names,
    object_problems,
)
from baton.schemas.errors import SceneError
from baton.schemas.scene import (
    RESERVED_PREFIX,
    BodyFrame,
    EndEffectorBinding,
    HandActuation,
    HandBinding,
    HandSpec,
    ObjectBinding,
    ObjectSpec,
    Offset,
    SceneBinding,
    SceneBindingFile,
    SurfaceBinding,
    SurfaceSpec,
)

__all__ = ["Resolved", "SurfaceTop", "parse_mjcf", "resolve_binding"]

logger = logging.getLogger(__name__)

_ONE_DOF = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
_TOP_FACE_GEOMS = {
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
    int(mujoco.mjtGeom.mjGEOM_MESH): "mesh",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
}
TOP_FACE_GEOM_NAMES = tuple(sorted(_TOP_FACE_GEOMS.values()))
"""The geom types a surface's top face can be read from (``contracts/scene-binding.md``)."""
TOP_FACE_TOLERANCE = 0.001
"""Metres: a surface geom's vertices this close below its highest make its top face."""
MARKER_HALF_THICKNESS = 0.0005
"""Half the thickness (m) of the invisible marker box of a polygon surface."""


@dataclass(frozen=True)
class SurfaceTop:
    """A surface's top face in the world: its outline, (x, y) vertices in order, at ``height``."""

    outline: tuple[tuple[float, float], ...]
    height: float

    @property
    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """((x min, y min), (x max, y max)) of the outline."""
        xy = np.array(self.outline)
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        return (float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1]))


@dataclass(frozen=True)
class Resolved:
    """The compiled model with everything the canonical binding names, and that binding."""

    model: mujoco.MjModel = field(repr=False)
    binding: SceneBinding
    tops: dict[str, SurfaceTop]
    added: tuple[str, ...]
    """Names of the elements added under the reserved prefix (and names given)."""


# ---------------------------------------------------------------- parsing (includes, assets)
_ASSET_DIRS = {
    "meshes": "meshdir",
    "hfields": "meshdir",
    "skins": "meshdir",
    "textures": "texturedir",
}


def parse_mjcf(path: Path) -> mujoco.MjSpec:
    """The spec of an MJCF file and the files it ``<include>``s, with every asset file that
    MuJoCo would look for relative to the main file resolved relative to the file that names it
    (an included robot's ``meshdir`` applies to its own folder)."""
    path = path.resolve()  # MuJoCo prefixes included files' assets with the path as given
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except (ValueError, FileNotFoundError) as exc:
        raise SceneError(f"MJCF {path} does not load: {exc}") from exc
    root = path.parent
    for collection, dir_attr in _ASSET_DIRS.items():
        asset_dir = str(getattr(spec, dir_attr) or "")
        for asset in getattr(spec, collection):
            name = str(getattr(asset, "file", "") or "")
            found = _asset_file(root, asset_dir, name) if name else None
            if found is not None:
                asset.file = str(found)
    return spec


def _asset_file(root: Path, asset_dir: str, name: str) -> Path | None:
    """Where an asset file lives when MuJoCo would not find it (None: it would).

    MuJoCo prefixes a file named in an included MJCF with that file's folder and then looks in
    ``root/asset_dir/name`` (or at ``name`` itself when that is absolute), so an included
    robot's own ``meshdir`` is applied above its folder, and a scene's assets get the included
    robot's ``meshdir``. This tries ``asset_dir`` below each folder of ``name``, then ``name``
    relative to ``root``."""
    named = Path(name)
    native = named if named.is_absolute() else root / asset_dir / named
    if native.is_file():
        return None
    parts = named.parts
    first = 1 if named.is_absolute() else 0
    for k in range(len(parts) - 1, first - 1, -1):
        candidate = Path(*parts[:k], asset_dir, *parts[k:])
        candidate = candidate if candidate.is_absolute() else root / candidate
        if candidate.is_file():
            return candidate.resolve()
    plain = named if named.is_absolute() else root / named
    return plain.resolve() if plain.is_file() else None


def compile_spec(spec: mujoco.MjSpec, what: str) -> mujoco.MjModel:
    try:
        return spec.compile()
    except ValueError as exc:
        raise SceneError(f"{what} does not compile: {exc}") from exc


_OBJ = {
    "actuator": mujoco.mjtObj.mjOBJ_ACTUATOR,
    "geom": mujoco.mjtObj.mjOBJ_GEOM,
    "tendon": mujoco.mjtObj.mjOBJ_TENDON,
    "joint": mujoco.mjtObj.mjOBJ_JOINT,
    "equality": mujoco.mjtObj.mjOBJ_EQUALITY,
}


def _driven_joints(model: mujoco.MjModel, actuator: int) -> list[int]:
    """The joints an actuator moves: its joint, or the joints of the fixed tendon it pulls
    (a gripper whose fingers one actuator drives through a tendon, as published models
    couple them); none for other transmissions."""
    kind, target = int(model.actuator_trntype[actuator]), int(model.actuator_trnid[actuator, 0])
    if kind == int(mujoco.mjtTrn.mjTRN_JOINT):
        return [target]
    if kind != int(mujoco.mjtTrn.mjTRN_TENDON):
        return []
    first, count = int(model.tendon_adr[target]), int(model.tendon_num[target])
    return [
        int(model.wrap_objid[w])
        for w in range(first, first + count)
        if int(model.wrap_type[w]) == int(mujoco.mjtWrap.mjWRAP_JOINT)
    ]


def _coupled(model: mujoco.MjModel, joint: int) -> list[tuple[int, int]]:
    """(joint, equality) of every joint an active joint equality constraint couples to
    ``joint``, directly or through others (a finger that mirrors the driven one)."""
    found: dict[int, int] = {}
    frontier = [joint]
    while frontier:
        j = frontier.pop()
        for e in range(model.neq):
            if int(model.eq_type[e]) != int(mujoco.mjtEq.mjEQ_JOINT) or not model.eq_active0[e]:
                continue
            a, b = int(model.eq_obj1id[e]), int(model.eq_obj2id[e])
            other = b if a == j else a if b == j else -1
            if other >= 0 and other != joint and other not in found:
                found[other] = e
                frontier.append(other)
    return list(found.items())


def _linked(model: mujoco.MjModel, driven: Sequence[int]) -> list[int]:
    """The bodies an active ``connect`` or ``weld`` equality ties to the driven fingers'
    subtrees, not in them: a linkage gripper's followers, which carry its pads (a Robotiq
    2F-85 the MuJoCo Menagerie way: the actuator turns the driver links, and the pads ride
    on followers closed to them by a connect; the drivers alone were taken for the fingers,
    and the gripper read as never moving: outside trial). Empty for a gripper without."""
    subtree: set[int] = set()
    for root in driven:
        subtree.update(get_subtree_body_ids(model, root))
    found: list[int] = []
    frontier = set(subtree)
    while frontier:
        reached: set[int] = set()
        for e in range(model.neq):
            kind = int(model.eq_type[e])
            if kind not in (int(mujoco.mjtEq.mjEQ_CONNECT), int(mujoco.mjtEq.mjEQ_WELD)):
                continue
            if not model.eq_active0[e] or int(model.eq_objtype[e]) != int(mujoco.mjtObj.mjOBJ_BODY):
                continue
            a, b = int(model.eq_obj1id[e]), int(model.eq_obj2id[e])
            for here, there in ((a, b), (b, a)):
                if here in frontier and there not in subtree and there not in found and there > 0:
                    found.append(there)
                    reached.update(get_subtree_body_ids(model, there))
        subtree |= reached
        frontier = reached
    return found


def _label(model: mujoco.MjModel, kind: str, index: int) -> str:
    name = mujoco.mj_id2name(model, _OBJ[kind], index)
    return repr(name) if name else f"#{index} (unnamed)"


# ---------------------------------------------------------------- the resolution
@dataclass
class _Edits:
    """What to add to the spec once every problem is known to be absent."""

    sites: list[tuple[str, str | None, Offset]] = field(default_factory=list)
    """(name, body or None for the world, offset in the body frame)."""
    markers: list[tuple[str, tuple[float, float, float], tuple[float, float, float]]] = field(
        default_factory=list
    )
    """(name, world centre, half sizes) of invisible non-colliding boxes."""
    actuator_names: dict[int, str] = field(default_factory=dict)
    geom_names: dict[int, str] = field(default_factory=dict)
    key: tuple[str, np.ndarray, np.ndarray] | None = None

    def added(self) -> tuple[str, ...]:
        out = [s[0] for s in self.sites] + [m[0] for m in self.markers]
        out += list(self.actuator_names.values()) + list(self.geom_names.values())
        if self.key is not None:
            out.append(self.key[0])
        return tuple(out)


class _Resolver:
    def __init__(self, user: SceneBindingFile, model: mujoco.MjModel) -> None:
        self.user = user
        self.m = model
        self.data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, self.data)
        self.problems: list[str] = []
        self.edits = _Edits()
        self.tops: dict[str, SurfaceTop] = {}

    # -------------------------------------------------------- helpers
    def has(self, kind: str, name: str, where: str) -> bool:
        p = missing(self.m, kind, name, where)
        if p:
            self.problems.append(p)
        return p is None

    def one_dof_joint(self, name: str, where: str, role: str) -> int | None:
        if not self.has("joint", name, where):
            return None
        j = element_id(self.m, "joint", name)
        if int(self.m.jnt_type[j]) not in _ONE_DOF:
            self.problems.append(f"{where}: {role} {name!r} must be a hinge or slide joint")
            return None
        return j

    def actuator_of(self, joint: str, j: int, where: str) -> str | None:
        """The name of the one position actuator driving joint ``j`` (named if unnamed)."""
        m = self.m
        driving = [
            a
            for a in range(m.nu)
            if int(m.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT)
            and int(m.actuator_trnid[a, 0]) == j
        ]
        if len(driving) > 1:  # a position servo next to a velocity or motor actuator
            servos = [a for a in driving if is_position_servo(m, a)]
            driving = servos if len(servos) == 1 else driving
        if not driving:
            through = [
                a
                for a in range(m.nu)
                if int(m.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_TENDON)
                and j in _driven_joints(m, a)
            ]
            followed = [
                (c, e)
                for c, e in _coupled(m, j)
                if any(
                    int(m.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT)
                    and int(m.actuator_trnid[a, 0]) == c
                    for a in range(m.nu)
                )
            ]
            if followed and not through:
                c, e = followed[0]
                leader = _label(m, "joint", c)
                self.problems.append(
                    f"{where}: joint {joint!r} has no actuator of its own: it follows joint "
                    f"{leader} through equality constraint {_label(m, 'equality', e)}; list "
                    f"only the driven joint {leader} (its coupled fingers are found with it)"
                )
                return None
            if through:
                a = through[0]
                tendon = _label(m, "tendon", int(m.actuator_trnid[a, 0]))
                self.problems.append(
                    f"{where}: joint {joint!r} has no actuator of its own: actuator "
                    f"{_label(m, 'actuator', a)} drives it through tendon {tendon}; bind the "
                    "hand by its actuators (hand: {actuators: [...], open: [...], "
                    "closed: [...]}, one control each)"
                )
                return None
        if not driving:
            self.problems.append(
                f"{where}: no actuator drives joint {joint!r}; Baton moves joints through "
                f'position actuators: add one to the scene\'s MJCF (<position joint="{joint}" '
                'kp="..."/> in an <actuator> section of the scene file that includes the '
                "robot; a model MuJoCo compiled from a URDF has none)"
            )
            return None
        if len(driving) != 1:
            shown = ", ".join(_label(m, "actuator", a) for a in driving)
            self.problems.append(
                f"{where}: joint {joint!r} must be driven by exactly one position actuator to be "
                f"found, but {len(driving)} drive it ({shown}); name the actuator in the binding"
            )
            return None
        a = driving[0]
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)
        if name:
            return str(name)
        self.edits.actuator_names[a] = f"{RESERVED_PREFIX}{joint}"
        return self.edits.actuator_names[a]

    def subtree_geoms(self, roots: Sequence[int]) -> tuple[list[int], list[int]]:
        """The geoms of the bodies at and below ``roots``, and those of them that collide
        (``contype`` or ``conaffinity`` non-zero)."""
        m = self.m
        bodies = {b for r in roots for b in get_subtree_body_ids(m, r)}
        geoms = [g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in bodies]
        return geoms, [g for g in geoms if m.geom_contype[g] or m.geom_conaffinity[g]]

    def geom_name(self, g: int, default: str) -> str:
        name = mujoco.mj_id2name(self.m, mujoco.mjtObj.mjOBJ_GEOM, g)
        if name:
            return str(name)
        self.edits.geom_names.setdefault(g, default)
        return self.edits.geom_names[g]

    def frame_site(self, ee: str, suffix: str, frame: BodyFrame, where: str) -> str | None:
        if not self.has("body", frame.body, where):
            return None
        name = f"{RESERVED_PREFIX}{ee}/{suffix}"
        self.edits.sites.append((name, frame.body, frame.offset))
        return name

    # -------------------------------------------------------- the parts
    def reserved_names(self) -> None:
        for kind in KINDS:
            taken = [n for n in names(self.m, kind) if n.startswith(RESERVED_PREFIX)]
            if taken:
                self.problems.append(
                    f"the MJCF names {kind}(s) {', '.join(map(repr, taken[:10]))} with the "
                    f"prefix {RESERVED_PREFIX!r}, which Baton reserves for what it adds; rename them"
                )

    def hand(self, ee: str, h: HandSpec) -> HandBinding | None:
        where = f"end_effectors.{ee}"
        before = len(self.problems)
        if h.site is not None:
            self.has("site", h.site, f"{where}.site")
            site = h.site
            tool_body = (
                int(self.m.site_bodyid[element_id(self.m, "site", h.site)])
                if element_id(self.m, "site", h.site) >= 0
                else -1
            )
        else:
            assert h.tool is not None  # the schema wants one of the two
            site = self.frame_site(ee, "tool", h.tool, f"{where}.tool") or ""
            tool_body = element_id(self.m, "body", h.tool.body)
        joints = [self.one_dof_joint(n, f"{where}.arm_joints", "arm joint") for n in h.arm_joints]
        if all(j is not None for j in joints):
            self.chain_order(where, h.arm_joints, [j for j in joints if j is not None], tool_body)
        if h.arm_actuators is not None:
            arm_actuators = list(h.arm_actuators)
            self.problems += arm_actuator_problems(
                self.m, h.arm_joints, arm_actuators, f"{where}.arm_actuators"
            )
        else:
            found = [
                self.actuator_of(n, j, f"{where}.arm_actuators") if j is not None else None
                for n, j in zip(h.arm_joints, joints, strict=True)
            ]
            arm_actuators = [a or "" for a in found]
        finger_bodies: list[int] = []
        if h.hand.actuators is not None:
            hand_actuators = list(h.hand.actuators)
            for a in hand_actuators:
                if not self.has("actuator", a, f"{where}.hand"):
                    continue
                driven = _driven_joints(self.m, element_id(self.m, "actuator", a))
                for jid in driven + [c for j in driven for c, _ in _coupled(self.m, j)]:
                    finger_bodies.append(int(self.m.jnt_bodyid[jid]))
                    joint = mujoco.mj_id2name(self.m, mujoco.mjtObj.mjOBJ_JOINT, jid)
                    if joint is not None and joint in h.arm_joints:
                        self.problems.append(
                            f"{where}.hand.actuators: {a!r} drives joint {joint!r}, also listed "
                            "in arm_joints; a joint is an arm joint or a finger joint, not both"
                        )
        else:
            assert h.hand.joints is not None
            hand_actuators = []
            for n in h.hand.joints:
                j = self.one_dof_joint(n, f"{where}.hand", "finger joint")
                if j is None:
                    continue
                finger_bodies.append(int(self.m.jnt_bodyid[j]))
                finger_bodies += [int(self.m.jnt_bodyid[c]) for c, _ in _coupled(self.m, j)]
                hand_actuators.append(self.actuator_of(n, j, f"{where}.hand") or "")
        if len(hand_actuators) == len(h.hand.open) and all(hand_actuators):
            self.problems += ctrl_problems(
                self.m, hand_actuators, h.hand.open, h.hand.closed, f"{where}.hand"
            )
        if h.finger_geoms is not None:
            finger_geoms = list(h.finger_geoms)
            for g in finger_geoms:
                if g.startswith(RESERVED_PREFIX) and element_id(self.m, "geom", g) < 0:
                    self.problems.append(
                        f"{where}.finger_geoms: {g!r} is a name Baton gives an unnamed geom "
                        f"(names under {RESERVED_PREFIX!r} are added to the model, not the "
                        "MJCF's); leave finger_geoms out to take the geoms below the finger "
                        "joints the hand's actuators drive, or list geoms the MJCF names"
                    )
                    continue
                self.has("geom", g, f"{where}.finger_geoms")
        else:
            linked = _linked(self.m, finger_bodies)
            finger_geoms = self.default_fingers(ee, linked or finger_bodies, tool_body, where)
        if len(self.problems) > before:
            return None
        return HandBinding(
            site=site,
            arm_joints=list(h.arm_joints),
            arm_actuators=arm_actuators,
            hand=HandActuation(actuators=hand_actuators, open=h.hand.open, closed=h.hand.closed),
            finger_geoms=finger_geoms,
        )

    def chain_order(
        self, where: str, names: Sequence[str], joints: Sequence[int], tool_body: int
    ) -> None:
        """Arm joints are listed base to tip: each one's body carries the next one's, and
        the last one's carries the tool frame."""
        bodies = [int(self.m.jnt_bodyid[j]) for j in joints]
        for k in range(len(bodies) - 1):
            if not self._carries(bodies[k], bodies[k + 1]):
                after = (
                    "is further from the base than"
                    if self._carries(bodies[k + 1], bodies[k])
                    else "is not on one chain with"
                )
                self.problems.append(
                    f"{where}.arm_joints: {names[k]!r} {after} {names[k + 1]!r}, which "
                    "follows it; list an arm's joints base to tip, each moving the next"
                )
                return
        if tool_body >= 0 and not self._carries(bodies[-1], tool_body):
            self.problems.append(
                f"{where}.arm_joints: the last one, {names[-1]!r}, does not move the tool "
                "frame; list an arm's joints base to tip, the tool frame on the last body"
            )

    def _carries(self, ancestor: int, body: int) -> bool:
        """``ancestor`` is ``body`` or one of the bodies above it."""
        while body != ancestor and body > 0:
            body = int(self.m.body_parentid[body])
        return body == ancestor

    def default_fingers(
        self, ee: str, finger_bodies: Sequence[int], tool_body: int, where: str
    ) -> list[str]:
        roots = list(finger_bodies) or ([tool_body] if tool_body >= 0 else [])
        if not roots:
            return []
        geoms, colliding = self.subtree_geoms(roots)
        chosen = colliding or geoms
        if not chosen:
            self.problems.append(
                f"{where}: no finger geoms found below the finger joints or the tool frame's "
                "body; name them in finger_geoms"
            )
            return []
        return [self.geom_name(g, f"{RESERVED_PREFIX}{ee}/finger{k}") for k, g in enumerate(chosen)]

    def surface(self, ee: str, s: SurfaceSpec) -> SurfaceBinding | None:
        where = f"end_effectors.{ee}"
        before = len(self.problems)
        top: SurfaceTop | None = None
        geom = s.geom
        if s.geom is not None and self.has("geom", s.geom, where):
            g = element_id(self.m, "geom", s.geom)
            body = int(self.m.geom_bodyid[g])
            if int(self.m.body_weldid[body]) != 0:
                self.problems.append(
                    f"{where}: surface geom {s.geom!r} is on a body that moves (a joint moves "
                    "it or a body above it); a surface must be fixed to the world"
                )
            elif int(self.m.geom_type[g]) not in _TOP_FACE_GEOMS and s.polygon is None:
                kind = mujoco.mjtGeom(int(self.m.geom_type[g])).name.removeprefix("mjGEOM_")
                self.problems.append(
                    f"{where}: surface geom {s.geom!r} is a {kind.lower()}; a surface geom must "
                    f"be a {', '.join(TOP_FACE_GEOM_NAMES)} (or give a polygon "
                    "and height)"
                )
            elif s.polygon is None:
                top = self.geom_top(g)
        if s.polygon is not None and s.height is not None:
            top = SurfaceTop(tuple((float(x), float(y)) for x, y in s.polygon), float(s.height))
        if top is not None and geom is None:
            (x0, y0), (x1, y1) = top.bounds
            geom = f"{RESERVED_PREFIX}{ee}/surface"
            centre = ((x0 + x1) / 2, (y0 + y1) / 2, top.height - MARKER_HALF_THICKNESS)
            self.edits.markers.append(
                (geom, centre, ((x1 - x0) / 2, (y1 - y0) / 2, MARKER_HALF_THICKNESS))
            )
        frame: str | None
        if s.frame_site is not None:
            frame = s.frame_site if self.has("site", s.frame_site, where) else None
        elif s.frame is not None:
            frame = self.frame_site(ee, "frame", s.frame, f"{where}.frame")
        else:
            offset = s.pose
            if offset is None and top is not None:
                (x0, y0), (x1, y1) = top.bounds
                centre = ((x0 + x1) / 2, (y0 + y1) / 2, top.height)
                yaw = self.box_yaw(element_id(self.m, "geom", s.geom)) if s.geom else None
                if yaw and s.polygon is None:  # along the box's edges: its grid fits it
                    turn = (float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2)))
                    offset = Offset(position=centre, quaternion_wxyz=turn)
                else:
                    offset = Offset(position=centre)
            frame = None
            if offset is not None:
                frame = f"{RESERVED_PREFIX}{ee}/frame"
                self.edits.sites.append((frame, None, offset))
        if len(self.problems) > before or geom is None or frame is None or top is None:
            return None
        self.tops[ee] = top
        return SurfaceBinding(geom=geom, frame_site=frame)

    def geom_top(self, g: int) -> SurfaceTop:
        """The top face of a fixed geom from its extent: the convex hull, in the world's
        (x, y), of its vertices (a mesh's, or the corners of its bounding box in the geom
        frame) within ``TOP_FACE_TOLERANCE`` of the highest; for a box turned about the
        vertical, its turned top (the world bounding box of a table yawed 30 degrees took
        the floor beside it for table top: outside trial)."""
        m, d = self.m, self.data
        if int(m.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_MESH) and m.geom_dataid[g] >= 0:
            mesh = int(m.geom_dataid[g])
            start, count = int(m.mesh_vertadr[mesh]), int(m.mesh_vertnum[mesh])
            local = np.asarray(m.mesh_vert[start : start + count], dtype=np.float64)
        else:
            centre, half = m.geom_aabb[g, :3], m.geom_aabb[g, 3:]
            signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            local = centre + signs * half
        world = local @ d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g]
        # mesh vertices are float32: keep the micrometre, not the float noise below it
        world = np.round(world, 6)
        height = float(world[:, 2].max())
        top = world[world[:, 2] >= height - TOP_FACE_TOLERANCE]
        outline = convex_hull([(float(x), float(y)) for x, y in top[:, :2]])
        if len(outline) < 3:  # no face up there (an edge or a point): its bounding box
            lo, hi = world.min(axis=0), world.max(axis=0)
            outline = [
                (float(lo[0]), float(lo[1])),
                (float(hi[0]), float(lo[1])),
                (float(hi[0]), float(hi[1])),
                (float(lo[0]), float(hi[1])),
            ]
        return SurfaceTop(tuple(outline), height)

    def box_yaw(self, g: int) -> float | None:
        """The turn about the vertical of a box geom whose faces are level, or None."""
        if int(self.m.geom_type[g]) != int(mujoco.mjtGeom.mjGEOM_BOX):
            return None
        R = self.data.geom_xmat[g].reshape(3, 3)
        if abs(abs(float(R[2, 2])) - 1.0) > 1e-9:
            return None
        return float(np.arctan2(R[1, 0], R[0, 0]))

    def home(self) -> str:
        u, m = self.user, self.m
        if u.home_keyframe is not None:
            if self.has("keyframe", u.home_keyframe, "home_keyframe"):
                self.keyframe_in_range(u.home_keyframe, "home_keyframe")
            return u.home_keyframe
        if u.home is None and element_id(m, "keyframe", "home") >= 0:
            self.keyframe_in_range("home", "home (the model's keyframe 'home')")
            return "home"
        qpos = np.array(m.qpos0, dtype=np.float64)
        for name, value in (u.home or {}).items():
            j = self.one_dof_joint(name, "home", "joint")
            if j is None:
                continue
            if m.jnt_limited[j]:
                lo, hi = m.jnt_range[j]
                if not lo - 1e-9 <= value <= hi + 1e-9:
                    self.problems.append(
                        f"home: joint {name!r} value {value} is outside its range [{lo}, {hi}]"
                    )
            qpos[int(m.jnt_qposadr[j])] = value
        self.defaults_in_range(qpos, set(u.home or {}))
        self.edits.key = (f"{RESERVED_PREFIX}home", qpos, self.home_ctrl(qpos))
        return self.edits.key[0]

    def keyframe_in_range(self, key: str, where: str) -> None:
        """The home keyframe puts every arm joint inside its range: the planner takes the
        home as a valid configuration, and the executor's observed joints must be in range."""
        m = self.m
        qpos = m.key_qpos[element_id(m, "keyframe", key)]
        for ee, h in self.user.hands.items():
            for name in h.arm_joints:
                j = element_id(m, "joint", name)
                if j < 0 or int(m.jnt_type[j]) not in _ONE_DOF or not m.jnt_limited[j]:
                    continue
                lo, hi = (float(v) for v in m.jnt_range[j])
                value = float(qpos[int(m.jnt_qposadr[j])])
                if not lo - 1e-9 <= value <= hi + 1e-9:
                    self.problems.append(
                        f"{where}: keyframe {key!r} puts arm joint {name!r} of {ee!r} at "
                        f"{value:g}, outside its range [{lo:g}, {hi:g}]; move it inside the "
                        "range in the MJCF's keyframe, or give the home as joint values (home:)"
                    )

    def defaults_in_range(self, qpos: np.ndarray, given: set[str]) -> None:
        """Each arm joint the home leaves out keeps the model's default (``qpos0``), which
        must lie in its range too (a published arm's may not: the Panda's fourth joint)."""
        m = self.m
        for ee, h in self.user.hands.items():
            for name in h.arm_joints:
                j = element_id(m, "joint", name)
                if name in given or j < 0 or int(m.jnt_type[j]) not in _ONE_DOF:
                    continue
                lo, hi = (float(v) for v in m.jnt_range[j])
                value = float(qpos[int(m.jnt_qposadr[j])])
                if m.jnt_limited[j] and not lo - 1e-9 <= value <= hi + 1e-9:
                    self.problems.append(
                        f"home: arm joint {name!r} of {ee!r} is not given, and the model's "
                        f"default (qpos0) {value:g} is outside its range [{lo:g}, {hi:g}]; "
                        "give it in home, or name a keyframe in home_keyframe"
                    )

    def home_ctrl(self, qpos: np.ndarray) -> np.ndarray:
        """Controls holding ``qpos``: each position servo's target at its joint's value."""
        m = self.m
        ctrl = np.zeros(m.nu)
        for a in range(m.nu):
            if int(m.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT) and is_position_servo(
                m, a
            ):
                j = int(m.actuator_trnid[a, 0])
                if int(m.jnt_type[j]) in _ONE_DOF:
                    ctrl[a] = qpos[int(m.jnt_qposadr[j])]
            if m.actuator_ctrllimited[a]:
                ctrl[a] = np.clip(ctrl[a], *m.actuator_ctrlrange[a])
        return ctrl

    def shared_joints(self) -> None:
        """A joint belongs to one hand, as an arm joint or a finger joint, never to two."""
        owner: dict[str, str] = {}
        for ee, h in self.user.hands.items():
            for joint in [*h.arm_joints, *(h.hand.joints or [])]:
                other = owner.setdefault(joint, ee)
                if other != ee:
                    self.problems.append(
                        f"end_effectors.{ee}: joint {joint!r} is also a joint of hand {other!r}; "
                        "each joint belongs to one hand"
                    )
            fingers = set(h.hand.joints or []) & set(h.arm_joints)
            if fingers:
                self.problems.append(
                    f"end_effectors.{ee}.hand.joints: {', '.join(map(repr, sorted(fingers)))} "
                    "also listed in arm_joints; a joint is an arm joint or a finger joint, not both"
                )

    def resolve(self) -> SceneBinding | None:
        self.reserved_names()
        self.shared_joints()
        home = self.home()
        ees: dict[str, EndEffectorBinding] = {}
        for ee, spec in self.user.end_effectors.items():
            resolved = self.hand(ee, spec) if isinstance(spec, HandSpec) else self.surface(ee, spec)
            if resolved is not None:
                ees[ee] = resolved
        objects = {oid: self.object(oid, spec) for oid, spec in self.user.objects.items()}
        named = {oid: o for oid, o in objects.items() if o is not None}
        given = {oid: o for oid, o in named.items() if self.user.objects[oid].geoms is not None}
        self.problems += object_problems(given, self.m)
        if self.problems:
            self.problems = list(dict.fromkeys(self.problems))
            return None
        # the open ctrl of each hand at home (the keyframe's hand actuators start open)
        if self.edits.key is not None:
            name, qpos, ctrl = self.edits.key
            for hand in (b for b in ees.values() if isinstance(b, HandBinding)):
                for act, value in zip(hand.hand.actuators, hand.hand.open, strict=True):
                    a = element_id(self.m, "actuator", act)
                    if a >= 0:
                        ctrl[a] = value
            self.edits.key = (name, qpos, ctrl)
        return SceneBinding(
            scene=self.user.scene,
            mjcf=self.user.mjcf,
            home_keyframe=home,
            end_effectors=ees,
            objects=named,
        )

    def object(self, oid: str, spec: ObjectSpec) -> ObjectBinding | None:
        """The object's binding; without ``geoms``, the colliding geoms of its body's subtree
        (named if unnamed). Its body and free joint are checked with the given geoms
        (``object_problems``); here only what the default needs."""
        if spec.geoms is not None:
            return ObjectBinding(body=spec.body, geoms=spec.geoms, symmetry=spec.symmetry)
        where = f"objects.{oid}"
        if not self.has("body", spec.body, where):
            return None
        _geoms, colliding = self.subtree_geoms([element_id(self.m, "body", spec.body)])
        if not colliding:
            self.problems.append(
                f"{where}: body {spec.body!r} has no colliding geom (contype or conaffinity "
                "non-zero) to take as the object's; name its geoms in geoms"
            )
            return None
        names = [
            self.geom_name(g, f"{RESERVED_PREFIX}{oid}/geom{k}") for k, g in enumerate(colliding)
        ]
        binding = ObjectBinding(body=spec.body, geoms=names, symmetry=spec.symmetry)
        self.problems += object_problems({oid: binding}, self.m, check_geoms=False)
        return binding


def _apply(spec: mujoco.MjSpec, edits: _Edits) -> None:
    for a, name in edits.actuator_names.items():
        spec.actuators[a].name = name
    for g, name in edits.geom_names.items():
        spec.geoms[g].name = name
    for name, body, offset in edits.sites:
        parent = spec.worldbody if body is None else spec.body(body)
        parent.add_site(
            name=name,
            pos=list(offset.position),
            quat=list(offset.quaternion_wxyz),
            group=5,
            rgba=[0.0, 0.0, 0.0, 0.0],
        )
    for name, centre, half in edits.markers:
        spec.worldbody.add_geom(
            name=name,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=list(centre),
            size=list(half),
            contype=0,
            conaffinity=0,
            group=5,
            rgba=[0.0, 0.0, 0.0, 0.0],
        )
    if edits.key is not None:
        name, qpos, ctrl = edits.key
        spec.add_key(name=name, qpos=qpos.tolist(), ctrl=ctrl.tolist())


def resolve_binding(user: SceneBindingFile, spec: mujoco.MjSpec, what: str) -> Resolved:
    """Resolve ``user`` against ``spec`` (which this extends); SceneError listing every problem,
    the spec untouched then."""
    model = compile_spec(spec, what)
    resolver = _Resolver(user, model)
    binding = resolver.resolve()
    if binding is None:
        raise SceneError(f"{what}:\n  " + "\n  ".join(resolver.problems))
    if not resolver.edits.added():
        return Resolved(model, binding, resolver.tops, ())
    _apply(spec, resolver.edits)
    resolved_model = compile_spec(spec, what)
    for a, name in resolver.edits.actuator_names.items():  # ids are kept by naming
        if element_id(resolved_model, "actuator", name) != a:
            raise SceneError(f"{what}: naming actuator #{a} {name!r} moved it (internal error)")
    for g, name in resolver.edits.geom_names.items():
        k = element_id(resolved_model, "geom", name)
        if not np.array_equal(resolved_model.geom_size[k], model.geom_size[g]):
            raise SceneError(f"{what}: naming geom #{g} {name!r} named another (internal error)")
    logger.debug("scene %s: added %s", user.scene, ", ".join(resolver.edits.added()))
    return Resolved(resolved_model, binding, resolver.tops, resolver.edits.added())
