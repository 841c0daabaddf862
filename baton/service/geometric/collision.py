"""Collision checking of robot configurations with python-fcl, built from the scene's MJCF.

``CollisionWorld(scene, margin)`` turns every colliding MJCF geom into an FCL primitive and
computes the allowed-collision matrix once: the pairs MuJoCo itself never collides (same
body, welded parent-child, contype/conaffinity, ``<exclude>``), static-static pairs, and
pairs already within the margin at the home keyframe. A ``CollisionQuery`` fixes a
situation: the joints that move, every other joint at a given ``qpos``, and the objects
(free at a world pose, or held by a hand and moving with its site). Then

- ``query.is_valid(q)``: fast boolean check, geometry inflated by ``margin / 2`` so two
  shapes closer than the margin collide (a broad phase of vectorised AABBs, then
  ``fcl.collide`` on the overlapping pairs only);
- ``query.check(q)``: a ``CollisionReport`` with every pair closer than the margin, by geom
  name, and the smallest signed distance (exact geometry, ``fcl.distance``).

``q`` is a full MuJoCo ``qpos`` or the values of the query's moving joints, in order.
Objects of the scene that a query does not mention are left out. The object frame is the
object's MJCF body frame. A world is immutable; a query owns its scratch ``MjData`` and FCL
objects, so use one query per thread.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace

import fcl
import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.errors import SceneError
from baton.service.geometric.backends import COLLISION_BACKENDS, CollisionBackend
from baton.service.geometric.collision_geometry import (
    GeomShape,
    aabb_extents,
    colliding_geoms,
    mujoco_never_collides,
)
from baton.service.geometric.mj_validity import MujocoValidity, PlacedObject, margin_model
from baton.transforms import Transform

logger = logging.getLogger(__name__)

Pair = tuple[str, str]


@dataclass(frozen=True)
class ObjectState:
    """Where an object is during a check, and what may touch it."""

    object_id: str
    T_world_object: Transform | None = None
    """A free object's pose (e.g. resting on the table)."""
    held_by: str | None = None
    """The hand holding the object; it then moves with that hand's site."""
    T_site_object: Transform | None = None
    touching: frozenset[str] = frozenset()
    """Hands whose gripper (every geom from the site's body down: palm and fingers) may touch
    the object; the holder always may."""
    on_surfaces: frozenset[str] = frozenset()
    """Surfaces (end-effector ids) the object may touch (resting on them, leaving them)."""

    def __post_init__(self) -> None:
        free = self.T_world_object is not None
        held = self.held_by is not None and self.T_site_object is not None
        if free == held:
            raise ValueError(
                f"object {self.object_id!r}: give either T_world_object or held_by with T_site_object"
            )

    @classmethod
    def free(
        cls,
        object_id: str,
        T_world_object: Transform,
        *,
        on_surfaces: Iterable[str] = (),
        touching: Iterable[str] = (),
    ) -> ObjectState:
        return cls(
            object_id,
            T_world_object=T_world_object,
            on_surfaces=frozenset(on_surfaces),
            touching=frozenset(touching),
        )

    @classmethod
    def held(
        cls,
        object_id: str,
        hand: str,
        T_site_object: Transform,
        *,
        touching: Iterable[str] = (),
        on_surfaces: Iterable[str] = (),
    ) -> ObjectState:
        return cls(
            object_id,
            held_by=hand,
            T_site_object=T_site_object,
            touching=frozenset(touching) | {hand},
            on_surfaces=frozenset(on_surfaces),
        )


@dataclass(frozen=True)
class CollisionReport:
    colliding: tuple[Pair, ...]
    """Geom-name pairs closer than the margin (or penetrating), sorted."""
    min_distance: float
    """Smallest signed distance over the checked pairs, metres (negative: penetration)."""
    closest: Pair | None
    margin: float

    @property
    def valid(self) -> bool:
        return not self.colliding


@dataclass(frozen=True)
class _Item:
    """A shape placed in a query: a scene geom, or an object geom."""

    shape: GeomShape
    source: str  # "model" (pose from MjData), "held" (from a hand site), "free" (fixed)
    object_id: str | None = None
    hand_site: int = -1
    T_site_object: Transform | None = None
    T_world_object: Transform | None = None


LAYOUTS_KEPT = 512
"""Query layouts a world keeps (a plan's hundreds of queries share a few dozen situations)."""


@dataclass(frozen=True, eq=False)
class _QueryLayout:
    """The part of a query its situation fixes, whatever the poses: which joints and items
    move, and which item pairs are checked. Object items carry no pose here."""

    moving_qpos: np.ndarray
    moving_names: tuple[str, ...] | None
    items: tuple[_Item, ...]
    object_items: tuple[tuple[int, int], ...]
    """(item index, index of its object in the query's ``objects``)."""
    is_moving: np.ndarray
    moving_pairs: np.ndarray
    fixed_pairs: np.ndarray
    moving_contact_pairs: np.ndarray
    fixed_contact_pairs: np.ndarray
    """Scene item pairs checked for contact only (:meth:`CollisionWorld._split_home_contacts`)."""
    moving_items: np.ndarray
    geom_ids: np.ndarray

    @classmethod
    def of(
        cls, world: CollisionWorld, moving: Sequence[str] | None, objects: Sequence[ObjectState]
    ) -> _QueryLayout:
        model = world.model
        # which bodies move
        if moving is None:
            moving_bodies = {b for b in range(model.nbody) if model.body_weldid[b] != 0}
            moving_qpos = np.arange(model.nq)
        else:
            moving_bodies = set()
            adrs = []
            for name in moving:
                if not world.index.has_joint(name):
                    raise SceneError(f"joint {name!r} is not in scene {world.scene.name!r}")
                adrs.append(world.index.qpos_address(name))
                moving_bodies |= world.index.bodies_moved_by(name)
            moving_qpos = np.array(adrs, dtype=int)

        # items: scene shapes, then object shapes (their poses are each query's)
        items = list(world._scene_items)
        object_items: list[tuple[int, int]] = []
        object_allowed: list[set[int]] = []
        for index, state in enumerate(objects):
            geoms = world._object_geoms.get(state.object_id)
            if geoms is None:
                raise SceneError(
                    f"object {state.object_id!r} is not in scene {world.scene.name!r}; "
                    f"objects: {', '.join(sorted(world._object_geoms))}"
                )
            allowed = set()
            for hand in state.touching:
                allowed |= world._finger_geoms.get(hand, set())
            for surface in state.on_surfaces:
                if surface not in world._surface_geoms:
                    raise SceneError(
                        f"surface {surface!r} is not in scene {world.scene.name!r}; "
                        f"surfaces: {', '.join(sorted(world._surface_geoms))}"
                    )
                allowed.add(world._surface_geoms[surface])
            for shape in geoms:
                object_items.append((len(items), index))
                if state.held_by is not None:
                    if state.held_by not in world._site_ids:
                        raise SceneError(
                            f"hand {state.held_by!r} is not in scene {world.scene.name!r}; "
                            f"hands: {', '.join(sorted(world._site_ids))}"
                        )
                    items.append(
                        _Item(shape, "held", state.object_id, world._site_ids[state.held_by])
                    )
                else:
                    items.append(_Item(shape, "free", state.object_id))
                object_allowed.append(allowed)

        n_scene = len(world.shapes)
        is_moving = np.zeros(len(items), dtype=bool)
        for k, item in enumerate(items):
            if item.source == "model":
                is_moving[k] = item.shape.body_id in moving_bodies
            elif item.source == "held":
                is_moving[k] = int(model.site_bodyid[item.hand_site]) in moving_bodies

        blocks = [world._pair_array]
        scene_geoms = world._shape_geom_ids
        for a in range(n_scene, len(items)):
            allowed = object_allowed[a - n_scene]
            scene = np.flatnonzero(~np.isin(scene_geoms, list(allowed)))
            later = [
                b for b in range(a + 1, len(items)) if items[b].object_id != items[a].object_id
            ]
            block = np.empty((len(scene) + len(later), 2), dtype=int)
            block[: len(scene), 0], block[: len(scene), 1] = scene, a  # (scene item, object)
            block[len(scene) :, 0], block[len(scene) :, 1] = a, later  # object-object once
            blocks.append(block)
        pair_array = np.vstack(blocks) if len(blocks) > 1 else blocks[0]
        involves_moving = is_moving[pair_array[:, 0]] | is_moving[pair_array[:, 1]]
        contact = world._contact_pair_array  # scene shapes: their item indices are theirs
        contact_moving = is_moving[contact[:, 0]] | is_moving[contact[:, 1]]
        out = cls(
            moving_qpos=moving_qpos,
            moving_names=None if moving is None else tuple(moving),
            items=tuple(items),
            object_items=tuple(object_items),
            is_moving=is_moving,
            moving_pairs=pair_array[involves_moving],
            fixed_pairs=pair_array[~involves_moving],
            moving_contact_pairs=contact[contact_moving],
            fixed_contact_pairs=contact[~contact_moving],
            moving_items=np.flatnonzero(is_moving),
            geom_ids=np.array([item.shape.geom_id for item in items], dtype=int),
        )
        for array in (
            out.moving_qpos, out.is_moving, out.moving_pairs, out.fixed_pairs,
            out.moving_contact_pairs, out.fixed_contact_pairs, out.moving_items, out.geom_ids,
        ):  # fmt: skip
            array.setflags(write=False)
        return out


class CollisionWorld:
    """The scene's collision geometry and allowed-collision matrix (immutable)."""

    def __init__(
        self, scene: Scene, margin: float = 0.01, backend: CollisionBackend = "mujoco"
    ) -> None:
        if margin < 0.0:
            raise ValueError(f"margin must be >= 0, got {margin}")
        if backend not in COLLISION_BACKENDS:
            raise ValueError(
                f"unknown collision backend {backend!r}; known: {', '.join(COLLISION_BACKENDS)}"
            )
        self.backend: CollisionBackend = backend
        self.scene = scene
        # the fast check's model (margins set), once per world, shared by its queries
        self.margin_model = margin_model(scene.model, margin) if backend == "mujoco" else None
        self.model = scene.model
        self.margin = margin
        model = self.model
        try:
            shapes = colliding_geoms(model)
        except ValueError as exc:
            raise SceneError(f"scene {scene.name!r}: {exc}") from exc

        index = scene.index
        self.index = index
        self._object_geoms: dict[str, list[GeomShape]] = {}
        object_geom_ids: set[int] = set()
        by_id = {s.geom_id: s for s in shapes}
        for obj_id, obj in index.objects.items():
            geoms = [by_id[g] for g in obj.bound_geoms if g in by_id]
            self._object_geoms[obj_id] = geoms
            object_geom_ids.update(s.geom_id for s in geoms)
        self._object_bodies = {o.body for o in index.objects.values()}
        self.shapes: tuple[GeomShape, ...] = tuple(
            s
            for s in shapes
            if s.geom_id not in object_geom_ids and s.body_id not in self._object_bodies
        )
        self._static = np.array(
            [model.body_weldid[s.body_id] == 0 for s in self.shapes], dtype=bool
        )

        # a hand touching the object may do so with its whole gripper (palm and fingers)
        self._finger_geoms = {hand: set(h.geoms) for hand, h in index.hands.items()}
        self._surface_geoms = {sid: s.geom for sid, s in index.surfaces.items()}
        self._site_ids = {hand: h.site for hand, h in index.hands.items()}

        pairs = []
        for i, a in enumerate(self.shapes):
            for j in range(i + 1, len(self.shapes)):
                if self._static[i] and self._static[j]:
                    continue
                if mujoco_never_collides(model, a.geom_id, self.shapes[j].geom_id):
                    continue
                pairs.append((i, j))
        self._pairs, self._contact_pairs = self._split_home_contacts(pairs)
        self._pair_array = np.array(self._pairs, dtype=int).reshape(-1, 2)
        self._pair_array.setflags(write=False)
        self._contact_pair_array = np.array(self._contact_pairs, dtype=int).reshape(-1, 2)
        self._contact_pair_array.setflags(write=False)
        self._shape_geom_ids = np.array([s.geom_id for s in self.shapes], dtype=int)
        self._scene_items = tuple(_Item(s, "model") for s in self.shapes)
        self._layouts: dict[tuple[object, ...], _QueryLayout] = {}
        logger.debug(
            "collision world %s: %d shapes, %d robot pairs (%d checked for contact only), "
            "margin %.3f m",
            scene.name,
            len(self.shapes),
            len(self._pairs) + len(self._contact_pairs),
            len(self._contact_pairs),
            margin,
        )

    def _split_home_contacts(
        self, pairs: list[tuple[int, int]]
    ) -> tuple[tuple[tuple[int, int], ...], tuple[tuple[int, int], ...]]:
        """The pairs checked at the margin, and those checked for contact only: apart at
        home but within the margin (a hand folded near its forearm), so that the margin
        would refuse the home itself. A pair that touches or overlaps at home touches by
        design (a finger in its palm) and is never checked."""
        data = self.scene.make_data()
        exact = [_fcl_object(s, 0.0) for s in self.shapes]
        for obj, shape in zip(exact, self.shapes, strict=True):
            _place(
                obj,
                shape,
                data.geom_xmat[shape.geom_id].reshape(3, 3),
                data.geom_xpos[shape.geom_id],
            )
        kept, contact_only = [], []
        touching: list[tuple[int, int, float]] = []
        for i, j in pairs:
            d = pair_distance(exact[i], exact[j])
            if d < self.margin:
                touching.append((self.shapes[i].geom_id, self.shapes[j].geom_id, d))
                if d > 0.0:
                    contact_only.append((i, j))
                logger.info(  # baton scene check warns about each, with what to do
                    "scene %s: %s and %s are %.1f mm apart at home, within the margin; %s",
                    self.scene.name,
                    self.shapes[i].name,
                    self.shapes[j].name,
                    1e3 * d,
                    "checked for contact only" if d > 0.0 else "never checked against each other",
                )
                continue
            kept.append((i, j))
        self.home_contacts: tuple[tuple[int, int, float], ...] = tuple(touching)
        """Geom pairs within the margin at home (geom ids, distance in m; negative: they
        overlap). Those apart (distance > 0) are checked for contact only, without the
        margin; those touching or overlapping are never checked: they touch by design, or
        the scene is wrong."""
        return tuple(kept), tuple(contact_only)

    def object_shapes(self, object_id: str) -> list[GeomShape]:
        """The collision shapes of a bound object (its binding's geoms)."""
        shapes = self._object_geoms.get(object_id)
        if shapes is None:
            raise SceneError(
                f"object {object_id!r} is not in scene {self.scene.name!r}; "
                f"objects: {', '.join(sorted(self._object_geoms))}"
            )
        return list(shapes)

    @property
    def allowed_pairs(self) -> frozenset[Pair]:
        """Robot and static geom-name pairs never checked (the allowed-collision matrix)."""
        checked = {
            (self.shapes[i].name, self.shapes[j].name)
            for i, j in (*self._pairs, *self._contact_pairs)
        }
        out = set()
        for i, a in enumerate(self.shapes):
            for b in self.shapes[i + 1 :]:
                if (a.name, b.name) not in checked:
                    out.add(tuple(sorted((a.name, b.name))))
        return frozenset(out)  # type: ignore[arg-type]

    def _layout(self, moving: Sequence[str] | None, objects: Sequence[ObjectState]) -> _QueryLayout:
        """What a query's situation (moving joints, each object's hand, touching and
        surfaces) fixes whatever the poses; made once per situation (SceneError naming
        what the scene lacks)."""
        key = (
            None if moving is None else tuple(moving),
            tuple((s.object_id, s.held_by, s.touching, s.on_surfaces) for s in objects),
        )
        found = self._layouts.get(key)
        if found is None:
            found = _QueryLayout.of(self, moving, objects)
            if len(self._layouts) >= LAYOUTS_KEPT:
                self._layouts.clear()
            self._layouts[key] = found
        return found

    # ------------------------------------------------------------ queries
    def query(
        self,
        qpos: np.ndarray | None = None,
        moving: Sequence[str] | None = None,
        objects: Sequence[ObjectState] = (),
    ) -> CollisionQuery:
        """A check situation: ``moving`` joints (default: all) vary, the rest stay at ``qpos``."""
        return CollisionQuery(self, qpos, moving, objects)

    def is_valid(self, qpos: np.ndarray, objects: Sequence[ObjectState] = ()) -> bool:
        return self.query(qpos, None, objects).is_valid(qpos)

    def check(self, qpos: np.ndarray, objects: Sequence[ObjectState] = ()) -> CollisionReport:
        return self.query(qpos, None, objects).check(qpos)


def pair_distance(o1: fcl.CollisionObject, o2: fcl.CollisionObject) -> float:
    """Signed distance of two FCL objects: the gap, or minus the penetration depth.

    ``fcl.distance(..., enable_signed_distance=True)`` is avoided: it never returns for two
    concentric spheres and takes ~60 ms for deep capsule penetrations. A boolean collide
    decides, then the gap (GJK) or the contact's penetration depth gives the value.
    """
    result = fcl.CollisionResult()
    if fcl.collide(o1, o2, fcl.CollisionRequest(enable_contact=True), result):
        depth = max((c.penetration_depth for c in result.contacts), default=0.0)
        return -float(depth)
    return max(0.0, float(fcl.distance(o1, o2, fcl.DistanceRequest())))


def _fcl_object(shape: GeomShape, inflation: float) -> fcl.CollisionObject:
    return fcl.CollisionObject(shape.fcl_geometry(inflation), fcl.Transform())


def _place(
    obj: fcl.CollisionObject, shape: GeomShape, rotation: np.ndarray, position: np.ndarray
) -> None:
    centre = position + rotation @ shape.local_offset() if shape.kind == "plane" else position
    obj.setRotation(rotation)
    obj.setTranslation(centre)


class CollisionQuery:
    """One situation to check many configurations in (not thread-safe; cheap to create)."""

    def __init__(
        self,
        world: CollisionWorld,
        qpos: np.ndarray | None,
        moving: Sequence[str] | None,
        objects: Sequence[ObjectState],
    ) -> None:
        self.world = world
        model = world.model
        self.margin = world.margin
        base = world.index.home_qpos if qpos is None else np.asarray(qpos, dtype=float)
        if base.shape != (model.nq,):
            raise ValueError(f"qpos has shape {base.shape}, expected ({model.nq},)")
        self._base = base.copy()

        layout = world._layout(moving, objects)
        self._moving_qpos = layout.moving_qpos
        self._moving_names = layout.moving_names
        self._items = [*layout.items]
        self._T_object: list[np.ndarray | None] = [None] * len(layout.items)
        for k, state_index in layout.object_items:  # this query's object poses
            state = objects[state_index]
            item = self._items[k]
            if item.source == "held":
                self._items[k] = replace(item, T_site_object=state.T_site_object)
                self._T_object[k] = state.T_site_object.homogeneous()  # type: ignore[union-attr]
            else:
                self._items[k] = replace(item, T_world_object=state.T_world_object)
                self._T_object[k] = state.T_world_object.homogeneous()  # type: ignore[union-attr]
        self._is_moving = layout.is_moving
        self._moving_pairs = layout.moving_pairs
        self._fixed_pairs = layout.fixed_pairs
        self._moving_contact_pairs = layout.moving_contact_pairs
        self._fixed_contact_pairs = layout.fixed_contact_pairs
        self._moving_items = layout.moving_items
        self._geom_ids = layout.geom_ids
        self._fast = self._mujoco_validity(base) if world.margin_model is not None else None
        self._fcl_built = False
        self._fixed_collides = False
        if self._fast is None:
            self._build_fcl()
            # MuJoCo checks the fixed pairs on every call; FCL's check does them once, here
            self._fixed_collides = self._any_collision(self._fixed_pairs) or self._any_collision(
                self._fixed_contact_pairs, exact=True
            )

    def _build_fcl(self) -> None:
        """The FCL side of the query (shapes, bounds, poses), built on first use: the
        MuJoCo backend's boolean check never needs it, only ``check`` (distances) does."""
        if self._fcl_built:
            return
        model = self.world.model
        items = self._items
        self._data = mujoco.MjData(model)
        self._data.qpos[:] = self._base
        mujoco.mj_kinematics(model, self._data)
        inflation = self.margin / 2.0
        self._fcl = [_fcl_object(item.shape, inflation) for item in items]
        self._fcl_exact: list[fcl.CollisionObject] | None = None
        self._exact_placed = np.zeros(len(items), dtype=bool)
        terms = [item.shape.bound_terms(inflation) for item in items]
        self._box = np.array([t[0] for t in terms]).reshape(-1, 3)
        self._axis = np.array([t[1] for t in terms])
        self._radius = np.array([t[2] for t in terms])
        self._disc = np.array([t[3] for t in terms], dtype=bool)
        self._rot = np.zeros((len(items), 3, 3))
        self._pos = np.zeros((len(items), 3))
        self._ext = np.zeros((len(items), 3))
        self._placed = np.zeros(len(items), dtype=bool)
        self._from_model = np.array([item.source == "model" for item in items], dtype=bool)
        self._offset = np.array([item.shape.local_offset() for item in items]).reshape(-1, 3)
        # object items' poses as 4x4 matrices: the hot loop below stays in numpy
        self._T_body_geom = [
            Transform(
                tuple(model.geom_pos[item.shape.geom_id]),  # type: ignore[arg-type]
                tuple(model.geom_quat[item.shape.geom_id]),  # type: ignore[arg-type]
            ).homogeneous()
            for item in items
        ]
        self._update_poses(np.arange(len(items)))
        self._fcl_built = True

    def _mujoco_validity(self, base: np.ndarray) -> MujocoValidity:
        """The same question (pairs, objects, margin) for MuJoCo's collision pipeline."""
        model = self.world.model
        gid = self._geom_ids
        pairs = gid[np.vstack([self._moving_pairs, self._fixed_pairs])]  # geom-id pairs
        contact_pairs = gid[np.vstack([self._moving_contact_pairs, self._fixed_contact_pairs])]
        placed: dict[str, PlacedObject] = {}
        for k, item in enumerate(self._items):
            if item.source == "model" or item.object_id is None:
                continue
            known = placed.get(item.object_id)
            if known is not None:
                placed[item.object_id] = PlacedObject(
                    (*known.geom_ids, int(gid[k])), known.qpos_adr, known.T_object, known.site_id
                )
                continue
            T_object = self._T_object[k]
            if T_object is None:  # an object item always has its pose (see __init__)
                raise SceneError(f"object {item.object_id!r} has no pose in this query")
            body = int(model.geom_bodyid[gid[k]])
            placed[item.object_id] = PlacedObject(
                (int(gid[k]),),
                int(model.jnt_qposadr[model.body_jntadr[body]]),
                T_object,
                item.hand_site if item.source == "held" else None,
            )
        assert self.world.margin_model is not None  # only called for the mujoco backend
        return MujocoValidity(
            self.world.margin_model,
            base,
            self._moving_qpos,
            pairs,
            self.margin,
            list(placed.values()),
            contact_pairs=contact_pairs,
        )

    # ------------------------------------------------------------ poses
    def _update_poses(self, which: np.ndarray) -> None:
        data = self._data
        model_items = which[self._from_model[which]]
        geom_ids = self._geom_ids[model_items]
        self._rot[model_items] = data.geom_xmat[geom_ids].reshape(-1, 3, 3)
        self._pos[model_items] = data.geom_xpos[geom_ids] + np.einsum(
            "nij,nj->ni", self._rot[model_items], self._offset[model_items]
        )
        for k in which[~self._from_model[which]]:
            item = self._items[k]
            T_object = self._T_object[k]
            assert T_object is not None
            if item.source == "held":  # T_world_object = T_world_site @ T_site_object
                sid = item.hand_site
                r_site = data.site_xmat[sid].reshape(3, 3)
                r = r_site @ T_object[:3, :3]
                p = r_site @ T_object[:3, 3] + data.site_xpos[sid]
            else:
                r, p = T_object[:3, :3], T_object[:3, 3]
            T_bg = self._T_body_geom[k]
            self._rot[k] = r @ T_bg[:3, :3]
            self._pos[k] = r @ T_bg[:3, 3] + p
        self._ext[which] = aabb_extents(
            self._rot[which],
            self._box[which],
            self._axis[which],
            self._radius[which],
            self._disc[which],
        )
        self._placed[which] = False
        self._exact_placed[which] = False

    def _set_configuration(self, q: np.ndarray) -> None:
        q = np.asarray(q, dtype=float)
        model = self.world.model
        if q.shape == (model.nq,):
            self._data.qpos[self._moving_qpos] = q[self._moving_qpos]
        elif q.shape == (len(self._moving_qpos),):
            self._data.qpos[self._moving_qpos] = q
        else:
            raise ValueError(
                f"configuration has shape {q.shape}; give a full qpos ({model.nq},) or the "
                f"{len(self._moving_qpos)} moving joints {self._moving_names}"
            )
        mujoco.mj_kinematics(model, self._data)
        self._update_poses(self._moving_items)

    # ------------------------------------------------------------ narrow phase
    def _candidates(self, pairs: np.ndarray, slack: float = 0.0) -> np.ndarray:
        if len(pairs) == 0:
            return pairs
        i, j = pairs[:, 0], pairs[:, 1]
        gap = np.abs(self._pos[i] - self._pos[j]) - self._ext[i] - self._ext[j]
        return pairs[np.all(gap <= slack, axis=1)]

    def _any_collision(self, pairs: np.ndarray, *, exact: bool = False) -> bool:
        """Whether any pair of ``pairs`` comes closer than the margin (the shapes inflated
        by half of it), or with ``exact`` touches (the exact shapes; the bounds stay the
        inflated ones, a superset of the candidates)."""
        if len(pairs) == 0:
            return False
        shapes, placed = (self._exact(), self._exact_placed) if exact else (self._fcl, self._placed)
        for i, j in self._candidates(pairs):
            for k in (i, j):
                if not placed[k]:
                    shapes[k].setRotation(self._rot[k])
                    shapes[k].setTranslation(self._pos[k])
                    placed[k] = True
            if fcl.collide(shapes[i], shapes[j]):
                return True
        return False

    def _exact(self) -> list[fcl.CollisionObject]:
        """The items' exact shapes (no inflation), made on first use."""
        if self._fcl_exact is None:
            self._fcl_exact = [_fcl_object(item.shape, 0.0) for item in self._items]
        return self._fcl_exact

    # ------------------------------------------------------------ public
    @property
    def moving_joints(self) -> tuple[str, ...] | None:
        return self._moving_names

    def is_valid(self, q: np.ndarray) -> bool:
        """True when no checked pair is closer than the margin at ``q``."""
        if self._fast is not None:  # MuJoCo checks the fixed pairs too, exactly
            return self._fast.is_valid(q)
        if self._fixed_collides:
            return False
        self._set_configuration(q)
        return not (
            self._any_collision(self._moving_pairs)
            or self._any_collision(self._moving_contact_pairs, exact=True)
        )

    def _placed_exact(self, q: np.ndarray) -> list[fcl.CollisionObject]:
        """Every item's exact shape placed at configuration ``q``."""
        self._build_fcl()
        self._set_configuration(q)
        exact = self._exact()
        for k, obj in enumerate(exact):
            obj.setRotation(self._rot[k])
            obj.setTranslation(self._pos[k])
        self._exact_placed[:] = True
        return exact

    def robot_overlaps(self, q: np.ndarray, depth_m: float) -> list[tuple[str, str, float]]:
        """(object id, geom name, depth in m) for each object of the query sunk deeper than
        ``depth_m`` into a geom of the robot (a scene geom on a moving body) at ``q``, exact
        shapes, deepest first; one entry per object and geom."""
        exact = self._placed_exact(q)
        model = self.world.model
        found: dict[tuple[str, str], float] = {}
        for i, j in np.vstack([self._moving_pairs, self._fixed_pairs]).tolist():
            a, b = self._items[i], self._items[j]
            if (a.object_id is None) == (b.object_id is None):
                continue  # scene-scene or object-object
            (k, held), (m, other) = (
                ((i, a), (j, b)) if a.object_id is not None else ((j, b), (i, a))
            )
            if other.source != "model" or model.body_weldid[other.shape.body_id] == 0:
                continue  # a static geom (the table): objects rest on it
            depth = -pair_distance(exact[k], exact[m])
            key = (str(held.object_id), other.shape.name)
            if depth > depth_m and depth > found.get(key, 0.0):
                found[key] = depth
        return sorted(((o, g, d) for (o, g), d in found.items()), key=lambda f: -f[2])

    def check(self, q: np.ndarray, *, fixed: bool = True) -> CollisionReport:
        """Every pair closer than the margin (a pair checked for contact only: touching)
        and the smallest signed distance (exact shapes); ``fixed=False``: only the pairs the
        configuration moves (what a colliding configuration is to blame for, not an object
        resting near the table's leg)."""
        exact = self._placed_exact(q)
        colliding: list[Pair] = []
        best, closest = np.inf, None
        if fixed:
            at_margin = np.vstack([self._moving_pairs, self._fixed_pairs])
            at_contact = np.vstack([self._moving_contact_pairs, self._fixed_contact_pairs])
        else:
            at_margin, at_contact = self._moving_pairs, self._moving_contact_pairs
        for (i, j), threshold in itertools.chain(
            zip(at_margin.tolist(), itertools.repeat(self.margin)),
            zip(at_contact.tolist(), itertools.repeat(0.0)),
        ):
            d = pair_distance(exact[i], exact[j])
            pair = tuple(sorted((self._items[i].shape.name, self._items[j].shape.name)))
            if d < best:
                best, closest = d, pair
            if d < threshold:
                colliding.append(pair)  # type: ignore[arg-type]
        return CollisionReport(tuple(sorted(colliding)), float(best), closest, self.margin)  # type: ignore[arg-type]
