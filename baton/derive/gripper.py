"""A hand's gripper as rigid geometry in its end-effector site frame, read from the MJCF.

The gripper is every colliding geom from the site's body down (palm and fingers), posed
at the home keyframe with the fingers open. From it: the opening range (inner gap between
the finger pads, open and closed), the fingertips' depth beyond the site, the pads' length,
and FCL distances of the gripper placed in an object's frame against another gripper or a
support surface. This is the paper's "absence of collisions between the end-effectors when
both grasps are performed at the same time", without the arms.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import fcl
import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.errors import SceneError
from baton.service.geometric.collision import pair_distance
from baton.service.geometric.collision_geometry import GeomShape, aabb_extents, colliding_geoms

SURFACE_HALF_EXTENT = 5.0
SURFACE_HALF_THICKNESS = 0.25


@dataclass(frozen=True)
class GripperPart:
    shape: GeomShape
    T_site_geom: np.ndarray = field(repr=False)
    """4x4 pose of the geom in the site frame."""
    finger: bool


@dataclass(frozen=True)
class Gripper:
    hand: str
    parts: tuple[GripperPart, ...]
    open_width: float
    """Inner gap between the finger pads, fully open (metres)."""
    closed_width: float
    """Inner gap with the fingers at the end of their travel."""
    tip_depth: float
    """How far the fingertips reach beyond the site along the approach (site z)."""
    pad_length: float
    """Length of the finger pads along the approach."""
    pad_half_height: float
    """Half extent of a pad along site y (across the approach and the closing axis)."""
    palm_gap: float
    """Distance along the approach from the site back to the nearest non-finger geom."""
    _objects: list[fcl.CollisionObject] = field(default_factory=list, repr=False, compare=False)

    def spans(self, width: float, margin: float = 0.005) -> bool:
        """True when a part of ``width`` fits between the open pads and is gripped closed."""
        return self.closed_width + margin <= width <= self.open_width - margin

    def width_margin(self, width: float) -> float:
        """0 at either end of the opening range, 1 in its middle."""
        half = (self.open_width - self.closed_width) / 2
        return max(0.0, min(width - self.closed_width, self.open_width - width) / half)

    def placed(self, T_frame_site: np.ndarray) -> list[fcl.CollisionObject]:
        """FCL objects of the gripper with its site at ``T_frame_site`` (fresh objects)."""
        out = []
        for part in self.parts:
            T = T_frame_site @ part.T_site_geom
            obj = fcl.CollisionObject(part.shape.fcl_geometry(), fcl.Transform())
            obj.setRotation(T[:3, :3])
            obj.setTranslation(T[:3, 3])
            out.append(obj)
        return out


def gripper_of(scene: Scene, hand: str) -> Gripper:
    """The gripper of ``hand``: the colliding geoms of the site body's subtree."""
    binding = scene.hand(hand)
    model = scene.model
    data = scene.make_data()
    site = model.site(binding.site).id
    root = int(model.site_bodyid[site])
    subtree = {root}
    for b in range(root + 1, model.nbody):
        if int(model.body_parentid[b]) in subtree:
            subtree.add(b)
    T_world_site = _pose(data.site_xmat[site], data.site_xpos[site])
    T_site_world = np.linalg.inv(T_world_site)
    fingers = set(binding.finger_geoms)
    parts = []
    for shape in colliding_geoms(model):
        if shape.body_id not in subtree:
            continue
        g = shape.geom_id
        T_site_geom = T_site_world @ _pose(data.geom_xmat[g], data.geom_xpos[g])
        parts.append(GripperPart(shape, T_site_geom, shape.name in fingers))
    pads = [p for p in parts if p.finger]
    if len(pads) < 2:
        raise SceneError(
            f"hand {hand!r}: derivation needs two colliding finger geoms, found "
            f"{', '.join(p.shape.name for p in pads) or 'none'}"
        )
    bounds = [_extent(p) for p in pads]
    negative = [hi[0] for lo, hi in bounds if lo[0] + hi[0] < 0]
    positive = [lo[0] for lo, hi in bounds if lo[0] + hi[0] > 0]
    if not negative or not positive:
        raise SceneError(
            f"hand {hand!r}: the finger pads are not on both sides of the tool frame's x axis "
            f"(site {binding.site!r}); the fingers must close along it"
        )
    inner_neg, inner_pos = max(negative), min(positive)
    open_width = float(inner_pos - inner_neg)
    closed_width = _closed_width(scene, hand, pads, open_width)
    tip = max(hi[2] for _, hi in bounds)
    pad_bottom = min(lo[2] for lo, _ in bounds)
    others = [p for p in parts if not p.finger]
    palm_gap = -max((_extent(p)[1][2] for p in others), default=-np.inf)
    return Gripper(
        hand=hand,
        parts=tuple(parts),
        open_width=open_width,
        closed_width=closed_width,
        tip_depth=float(tip),
        pad_length=float(tip - pad_bottom),
        pad_half_height=float(max((hi[1] - lo[1]) / 2 for lo, hi in bounds)),
        palm_gap=float(palm_gap),
    )


CLOSING_TIME_S = 1.0
"""Simulated seconds a hand gets to close in the air when its fingers turn on hinges."""


CLOSED_SHORT_M = 0.001
"""Slide fingers whose closed controls leave the pads this much wider apart than the
joints' full travel stop where the controls hold them, not at the end of the range."""


def _closed_width(scene: Scene, hand: str, pads: list[GripperPart], open_width: float) -> float:
    """Inner gap between the pads with the hand at its ``closed`` controls.

    The hand is closed in the air (its actuators at their closed controls, the arms holding
    home) and the gap between the pads measured. Slide fingers closed to the end of their
    range: the open gap less the joints' travel (exact; the servo's last fraction of a
    millimetre is not the gripper's). Closed controls that stop the fingers short of it
    (``closed: [0.01, 0.01]`` on 45 mm joints) are what the hand does: a width measured
    from the joints' range said the gripper closed to 18 mm where it stops at 88, and the
    derived grasps of 50-60 mm objects were dropped at every close (outside trial)."""
    model = scene.model
    joints = [
        j
        for part in pads
        for j in range(model.njnt)
        if int(model.jnt_bodyid[j]) == part.shape.body_id and model.jnt_limited[j]
    ]
    measured = _gap_at(scene, hand, pads, open_width, scene.index.hand(hand).ctrl_closed)
    if all(int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_SLIDE) for j in joints):
        travel = sum(float(model.jnt_range[j][1] - model.jnt_range[j][0]) for j in joints)
        exact = max(0.0, open_width - travel)
        return measured if measured > exact + CLOSED_SHORT_M else exact
    return measured


def pad_gaps(scene: Scene, gripper: Gripper) -> tuple[float, float]:
    """The inner gap between ``gripper``'s pads (``gripper_of``) after its hand has held its
    ``open`` controls, and then its ``closed`` ones, for ``CLOSING_TIME_S`` each, in the air
    (arms at home)."""
    hand = gripper.hand
    pads = [p for p in gripper.parts if p.finger]
    index = scene.index.hand(hand)
    wide = 10.0 * max(gripper.open_width, 0.1)  # no cap: the gap as it is
    return (
        _gap_at(scene, hand, pads, wide, index.ctrl_open),
        _gap_at(scene, hand, pads, wide, index.ctrl_closed),
    )


def finger_travel(scene: Scene, hand: str) -> dict[int, float]:
    """How far each of ``hand``'s finger geoms moves in its tool frame (metres) from the
    hand's ``open`` controls to its ``closed`` ones, each held ``CLOSING_TIME_S`` from home:
    a pad closes on the object; a palm or a finger's base listed as one does not move."""
    index = scene.index.hand(hand)
    at_open, T_open = _held(scene, hand, index.ctrl_open)
    at_closed, T_closed = _held(scene, hand, index.ctrl_closed)
    travel = {}
    for g in sorted(index.finger_geoms):
        a = T_open[:3, :3] @ at_open.geom_xpos[g] + T_open[:3, 3]
        b = T_closed[:3, :3] @ at_closed.geom_xpos[g] + T_closed[:3, 3]
        travel[g] = float(np.linalg.norm(b - a))
    return travel


def _held(scene: Scene, hand: str, ctrl: np.ndarray) -> tuple[mujoco.MjData, np.ndarray]:
    """The scene after the hand's actuators held ``ctrl`` for ``CLOSING_TIME_S`` from home,
    and the world's pose in its tool frame then."""
    model = scene.model
    index = scene.index.hand(hand)
    data = scene.make_data()
    data.ctrl[index.actuators] = ctrl
    mujoco.mj_step(model, data, nstep=max(1, round(CLOSING_TIME_S / model.opt.timestep)))
    return data, np.linalg.inv(_pose(data.site_xmat[index.site], data.site_xpos[index.site]))


def _gap_at(
    scene: Scene, hand: str, pads: list[GripperPart], cap: float, ctrl: np.ndarray
) -> float:
    """The inner gap between the pads (at most ``cap``) after the hand's actuators held
    ``ctrl`` for ``CLOSING_TIME_S`` from home."""
    data, T_site_world = _held(scene, hand, ctrl)
    inner = []
    for part in pads:
        g = part.shape.geom_id
        moved = GripperPart(
            part.shape, T_site_world @ _pose(data.geom_xmat[g], data.geom_xpos[g]), True
        )
        inner.append(_extent(moved))
    negative = [hi[0] for lo, hi in inner if lo[0] + hi[0] < 0]
    positive = [lo[0] for lo, hi in inner if lo[0] + hi[0] > 0]
    if not negative or not positive:
        return 0.0  # the pads met (or crossed) at the site
    return float(min(cap, max(0.0, min(positive) - max(negative))))


def gripper_distance(
    a: Gripper, T_frame_site_a: np.ndarray, b: Gripper, T_frame_site_b: np.ndarray
) -> float:
    """Smallest signed distance between two grippers posed in one frame (negative: overlap)."""
    objs_a, objs_b = a.placed(T_frame_site_a), b.placed(T_frame_site_b)
    return min(pair_distance(oa, ob) for oa in objs_a for ob in objs_b)


def surface_distance(gripper: Gripper, T_surface_site: np.ndarray) -> float:
    """Smallest signed distance of the gripper to the surface (the half-space z <= 0 of the
    surface frame, as a large slab)."""
    slab = fcl.CollisionObject(
        fcl.Box(2 * SURFACE_HALF_EXTENT, 2 * SURFACE_HALF_EXTENT, 2 * SURFACE_HALF_THICKNESS),
        fcl.Transform(np.eye(3), np.array([0.0, 0.0, -SURFACE_HALF_THICKNESS])),
    )
    return min(pair_distance(o, slab) for o in gripper.placed(T_surface_site))


def _pose(xmat: np.ndarray, xpos: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = np.asarray(xmat).reshape(3, 3)
    T[:3, 3] = xpos
    return T


def _extent(part: GripperPart) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounds (lo, hi) of a part in the site frame."""
    box, axis, radius, disc = part.shape.bound_terms()
    R = part.T_site_geom[:3, :3][None]
    half = _aabb(R, box, axis, radius, disc)
    centre = part.T_site_geom[:3, 3]
    return centre - half, centre + half


def _aabb(R: np.ndarray, box: np.ndarray, axis: float, radius: float, disc: bool) -> np.ndarray:
    return aabb_extents(R, box[None], np.array([axis]), np.array([radius]), np.array([disc]))[0]


__all__ = ["Gripper", "GripperPart", "gripper_distance", "gripper_of", "surface_distance"]
