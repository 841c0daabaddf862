"""Boolean validity of configurations through MuJoCo's own collision pipeline.

The motion planner asks one question thousands of times per plan: does any checked pair of
geoms come closer than the margin at this configuration? MuJoCo answers it in C:
``mj_kinematics`` then ``mj_collision`` on a private ``MjData`` of a copy of the scene's
model whose geom margins are the checker's margin, so a contact exists exactly for the pairs
closer than the margin; the contacts are then filtered by the query's allowed-collision
matrix. Each query also sets MuJoCo's own contact filter (``contype`` / ``conaffinity``,
:func:`contact_masks`) so that MuJoCo pairs only the geoms the query checks: the narrow
phase never runs for an allowed pair (fingers on the object they hold, an object on its
table, an object the query does not place), and a valid configuration usually ends with no
contact at all. The masks live on a per-thread copy of the margin model and are rewritten
only when a thread turns to another query. Objects that a query places are put there through
their free joints: a free one once, a held one (moving with its hand's site) after a first
kinematics pass and before a second one (``mj_kinematics`` costs about 1.5 us), so MuJoCo's
broad phase sees them where they are.

Measured side by side with the python-fcl check (``tests/benchmarks/bench_collision.py``):
about 15 us per configuration against 70-100 us, and closer to the exact distance: FCL's
fast check inflates each primitive by half the margin, which makes box corners reach further
than the margin, so it rejects some configurations whose true clearance is just above the
margin. MuJoCo's margin contact distance is exact for most pairs of primitives; for a box
against a box it can be short of the true distance (an expert review measured 7.33 mm for
8.46 mm, 9.71 for 12.35): conservative, it refuses some valid configurations and accepts no
closer one. Distances and reports (``check``) stay with FCL, which computes them exactly. The
margin holds at the configurations checked: between two of them (the motion's resolution
per link) a hand may pass a millimetre or two closer (the review found 8.1-9.0 mm in 3 of
118 plans, against the 10 mm margin; no contact).

Scratch data. A model copy and an ``MjData`` cost about a millisecond to allocate (MuJoCo
reserves its arena), more than a hundred checks; a plan makes hundreds of queries. So every
check runs on one scratch model and ``MjData`` per margin model and thread, and writes the
whole ``qpos`` it needs (its base with the free objects placed, then the moving joints)
before ``mj_kinematics``: nothing a previous check of another query left there is read.

Not thread-safe: one instance per query and thread, like the query itself.
"""

from __future__ import annotations

import itertools
import threading
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["MujocoValidity", "PlacedObject", "contact_masks", "margin_model"]


def margin_model(model: mujoco.MjModel, margin: float) -> mujoco.MjModel:
    """A copy of ``model`` whose every geom has the checker's margin and no gap, so a
    contact exists exactly for the pairs closer than the margin (built once per world; the
    queries share it read-only, each with its own ``MjData``)."""
    copy = model.__copy__()
    copy.geom_margin[:] = margin
    copy.geom_gap[:] = 0.0
    # MuJoCo's midphase (the BVH of a body with several geoms) prunes geom pairs by the
    # compile-time body_margin, not by geom_margin: left at the MJCF's (0 by default), it
    # culled every pair of two such bodies that did not touch, so a finger 3 mm above a
    # table top of several geoms passed a 10 mm margin
    copy.body_margin[:] = margin
    return copy


TOUCH_TOLERANCE = 1e-6
"""Metres: a pair closer than the margin by less than this is not too close. A robot may keep
a pair at exactly the margin by design (the hand of ``tests/scenes/data/byo`` stays 1 cm from
its forearm whatever the wrist does, in a family of IK solutions); without a tolerance,
rounding at the 1e-16 level decided each of them, and a derivation's outcome with it."""

MASK_BITS = 31
"""Bits of MuJoCo's ``contype`` / ``conaffinity`` a query's contact masks use (the sign bit
of the int32 left alone)."""


@dataclass
class Scratch:
    """A thread's scratch copy of a margin model and its ``MjData``. The model's contact
    masks are those of the query that checked on it last (``masked_for``)."""

    model: mujoco.MjModel
    data: mujoco.MjData
    masked_for: int = -1

    def __post_init__(self) -> None:
        self.qpos = self.data.qpos  # a view: no new array per check


_SCRATCH = threading.local()
_TOKENS = itertools.count()


def new_scratch(model: mujoco.MjModel) -> Scratch:
    """A scratch copy of ``model`` (about a millisecond: MuJoCo reserves the data's arena)."""
    copy = model.__copy__()
    return Scratch(copy, mujoco.MjData(copy))


def scratch(model: mujoco.MjModel) -> Scratch:
    """This thread's scratch of ``model`` (made on first use, dropped with the model)."""
    cache: weakref.WeakKeyDictionary[mujoco.MjModel, Scratch] | None = getattr(
        _SCRATCH, "cache", None
    )
    if cache is None:
        cache = _SCRATCH.cache = weakref.WeakKeyDictionary()
    found = cache.get(model)
    if found is None:
        found = cache[model] = new_scratch(model)
    return found


@dataclass(frozen=True)
class ContactMasks:
    """MuJoCo's per-geom contact filter for one query (:func:`contact_masks`)."""

    contype: np.ndarray
    conaffinity: np.ndarray
    exact: bool
    """MuJoCo makes contacts for checked pairs only: no contact needs filtering."""
    body_contype: np.ndarray
    body_conaffinity: np.ndarray
    """Per body, the OR of its geoms' masks: MuJoCo also filters a geom against a body of
    several geoms by the body's masks (its midphase), which the compiler set from the
    model's own geom masks; left so, a body of several geoms (an object of a body and a
    handle) never touched the query's geoms (outside trial: a carried mug 35 mm into a
    table was valid)."""

    @classmethod
    def of(
        cls, model: mujoco.MjModel, contype: np.ndarray, conaffinity: np.ndarray, exact: bool
    ) -> ContactMasks:
        body_contype = np.zeros(model.nbody, dtype=np.int64)
        body_conaffinity = np.zeros(model.nbody, dtype=np.int64)
        np.bitwise_or.at(body_contype, model.geom_bodyid, contype.astype(np.int64))
        np.bitwise_or.at(body_conaffinity, model.geom_bodyid, conaffinity.astype(np.int64))
        return cls(
            contype.astype(np.int32),
            conaffinity.astype(np.int32),
            exact,
            body_contype.astype(np.int32),
            body_conaffinity.astype(np.int32),
        )


def contact_masks(model: mujoco.MjModel, checked: np.ndarray) -> ContactMasks:
    """Per-geom ``contype`` / ``conaffinity`` under which MuJoCo's contact filter passes
    every pair of ``checked`` (a symmetric geom-by-geom boolean matrix) that the model's own
    masks pass, and as few other pairs as the bits allow.

    MuJoCo pairs two geoms when ``contype`` of either shares a bit with ``conaffinity`` of
    the other. Each geom that is in a checked pair gets one group bit as its ``contype`` and
    the bits of its partners' groups as its ``conaffinity``. Up to ``MASK_BITS`` such geoms,
    each is a group of its own and MuJoCo makes contacts for the checked pairs only; beyond,
    geoms that pair with no member join a group greedily, and a pair across two groups may
    pass too (the caller's filter still drops it). A geom in no checked pair gets no bits.
    The model's own masks (not exact) when even the greedy groups need more bits."""
    own_type = model.geom_contype.astype(np.int64)
    own_affinity = model.geom_conaffinity.astype(np.int64)
    passes = ((own_type[:, None] & own_affinity[None, :]) != 0) | (
        (own_type[None, :] & own_affinity[:, None]) != 0
    )
    pairs = checked & passes
    np.fill_diagonal(pairs, False)
    nodes = np.flatnonzero(pairs.any(axis=1))
    group = np.full(model.ngeom, -1)
    if len(nodes) <= MASK_BITS:
        group[nodes] = np.arange(len(nodes))
    else:
        members: list[list[int]] = []
        for g in nodes.tolist():
            for k, gs in enumerate(members):
                if not pairs[g, gs].any():
                    gs.append(g)
                    group[g] = k
                    break
            else:
                group[g] = len(members)
                members.append([g])
        if len(members) > MASK_BITS:
            return ContactMasks.of(model, model.geom_contype, model.geom_conaffinity, False)
    contype = np.zeros(model.ngeom, dtype=np.int64)
    conaffinity = np.zeros(model.ngeom, dtype=np.int64)
    bit = np.left_shift(np.int64(1), group[nodes])
    contype[nodes] = bit
    for k, g in enumerate(nodes.tolist()):  # the OR of the partners' group bits
        conaffinity[nodes[pairs[nodes, g]]] |= bit[k]
    return ContactMasks.of(model, contype, conaffinity, exact=len(nodes) <= MASK_BITS)


_MARGINS: weakref.WeakKeyDictionary[mujoco.MjModel, float] = weakref.WeakKeyDictionary()
"""The margin each model was checked to have (the check costs more than the rest of a
query's set-up)."""
_FREE_GEOMS: weakref.WeakKeyDictionary[mujoco.MjModel, np.ndarray] = weakref.WeakKeyDictionary()


def free_body_geoms(model: mujoco.MjModel) -> np.ndarray:
    """Per geom of ``model``: whether its body has a free joint (an object), read-only."""
    found = _FREE_GEOMS.get(model)
    if found is None:
        free = model.jnt_bodyid[model.jnt_type == mujoco.mjtJoint.mjJNT_FREE]
        found = np.isin(model.geom_bodyid, free)
        found.setflags(write=False)
        _FREE_GEOMS[model] = found
    return found


@dataclass(frozen=True, eq=False)
class _Layout:
    """What a check's situation fixes whatever the poses (which pairs count, MuJoCo's masks
    for them, which qpos entries the configuration writes): made once per situation."""

    checked: np.ndarray
    """Geom by geom: the pair is checked (at the margin, or for contact only)."""
    flat_threshold: np.ndarray
    """Geom by geom, flattened: a contact of the pair closer than this is a collision
    (``-inf``: never; the margin less :data:`TOUCH_TOLERANCE`; or, for a pair checked for
    contact only, ``-TOUCH_TOLERANCE``)."""
    uniform: bool
    """Every checked pair has the margin's threshold."""
    masks: ContactMasks
    write: np.ndarray
    moving_kept: np.ndarray
    identity_write: bool
    token: int
    """Which masks a thread's scratch model holds (shared by the queries of one layout)."""


_LAYOUTS: weakref.WeakKeyDictionary[mujoco.MjModel, dict[bytes, _Layout]] = (
    weakref.WeakKeyDictionary()
)
LAYOUTS_KEPT = 512
"""Layouts kept per model: a plan's hundreds of queries share a few dozen situations."""


def _layout(
    model: mujoco.MjModel,
    moving: np.ndarray,
    pairs: np.ndarray,
    objects: Sequence[PlacedObject],
    contact_pairs: np.ndarray,
    too_close: float,
) -> _Layout:
    kept = _LAYOUTS.get(model)
    if kept is None:
        kept = _LAYOUTS[model] = {}
    # each object its free joint, its geom count and its geoms (objects of one geom and of
    # several in one query: rows of different lengths, so one flat row)
    placed = [v for obj in objects for v in (obj.qpos_adr, len(obj.geom_ids), *obj.geom_ids)]
    key = b"|".join(
        [
            moving.tobytes(),
            pairs.tobytes(),
            np.array(placed, dtype=np.int64).tobytes(),
            contact_pairs.tobytes(),
            np.float64(too_close).tobytes(),
        ]
    )
    found = kept.get(key)
    if found is not None:
        return found
    n = model.ngeom
    threshold = np.full((n, n), -np.inf)
    for block, value in ((pairs, too_close), (contact_pairs, -TOUCH_TOLERANCE)):
        threshold[block[:, 0], block[:, 1]] = value
        threshold[block[:, 1], block[:, 0]] = value
    # geoms of objects the query does not place never count
    unplaced = free_body_geoms(model).copy()
    unplaced[[g for obj in objects for g in obj.geom_ids]] = False
    threshold[unplaced, :] = -np.inf
    threshold[:, unplaced] = -np.inf
    checked = threshold > -np.inf
    checked.setflags(write=False)
    flat_threshold = threshold.ravel()
    flat_threshold.setflags(write=False)
    # the placed objects' free joints are the query's to set, never the configuration's
    owned = {a for obj in objects for a in range(obj.qpos_adr, obj.qpos_adr + 7)}
    write = np.array([k for k, a in enumerate(moving) if a not in owned], dtype=int)
    found = _Layout(
        checked=checked,
        flat_threshold=flat_threshold,
        uniform=bool(np.all(flat_threshold[checked.ravel()] == too_close)),
        # MuJoCo then makes contacts for (about) the checked pairs only: no narrow phase for
        # the others, and most valid configurations have no contact left to filter
        masks=contact_masks(model, checked),
        write=write,
        moving_kept=moving[write],
        identity_write=bool(np.array_equal(write, np.arange(len(moving)))),
        token=next(_TOKENS),
    )
    if len(kept) >= LAYOUTS_KEPT:
        kept.clear()
    kept[key] = found
    return found


@dataclass(frozen=True)
class PlacedObject:
    """An object (a body with a free joint) and where the query puts it.

    ``T_object`` is the pose of the object's body frame in the world (``site_id`` None) or in
    the frame of the site ``site_id`` of the hand that holds it, as a 4x4 matrix;
    ``qpos_adr`` the address of its free joint in ``qpos``.
    """

    geom_ids: tuple[int, ...]
    qpos_adr: int
    T_object: np.ndarray
    site_id: int | None = None


@dataclass(frozen=True, eq=False)
class _HeldFrame:
    """A held object's pose in its hand's site frame as MuJoCo's small vectors, with the
    buffers the check writes into."""

    site_id: int
    qpos_adr: int
    object_quat: np.ndarray
    object_position: np.ndarray
    site_quat: np.ndarray
    quat: np.ndarray
    position: np.ndarray

    @classmethod
    def of(cls, obj: PlacedObject) -> _HeldFrame:
        assert obj.site_id is not None
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(obj.T_object[:3, :3]).ravel())
        return cls(
            site_id=obj.site_id,
            qpos_adr=obj.qpos_adr,
            object_quat=quat,
            object_position=np.array(obj.T_object[:3, 3], dtype=np.float64),
            site_quat=np.zeros(4),
            quat=np.zeros(4),
            position=np.zeros(3),
        )


class MujocoValidity:
    """``is_valid(q)``: no checked geom pair closer than ``margin`` at ``q``; ``model`` is
    :func:`margin_model` of the scene's model for that margin."""

    def __init__(
        self,
        model: mujoco.MjModel,
        base_qpos: np.ndarray,
        moving_qpos: np.ndarray,
        checked_pairs: Sequence[tuple[int, int]] | np.ndarray,
        margin: float,
        objects: Sequence[PlacedObject] = (),
        *,
        contact_pairs: Sequence[tuple[int, int]] | np.ndarray = (),
    ) -> None:
        """``checked_pairs``: geom-id pairs too close within ``margin``; ``contact_pairs``:
        pairs too close only when they touch (apart at home but within the margin)."""
        if margin < 0.0:
            raise ValueError(f"margin must be >= 0, got {margin}")
        if _MARGINS.get(model) != margin:
            if not np.allclose(model.geom_margin, margin) or np.any(model.geom_gap != 0.0):
                raise ValueError("give the model of margin_model(scene_model, margin)")
            _MARGINS[model] = margin
        self._model = model
        base = np.array(base_qpos, dtype=float)
        if base.shape != (model.nq,):
            raise ValueError(f"qpos has shape {base.shape}, expected ({model.nq},)")
        self._base = base
        """The qpos every check starts from: the fixed joints, the free objects placed."""
        self._moving = np.asarray(moving_qpos, dtype=int)
        self._margin = float(margin)
        self._too_close = self._margin - TOUCH_TOLERANCE
        self._objects = tuple(objects)
        pairs = np.asarray(checked_pairs, dtype=int).reshape(-1, 2)
        contact = np.asarray(contact_pairs, dtype=int).reshape(-1, 2)
        layout = _layout(model, self._moving, pairs, self._objects, contact, self._too_close)
        self._checked = layout.checked
        self._flat_threshold = layout.flat_threshold
        self._uniform = layout.uniform
        self._masks = layout.masks
        self._token = layout.token
        self._write = layout.write
        self._moving_kept = layout.moving_kept
        self._identity_write = layout.identity_write
        self._ngeom = model.ngeom
        self._quat = np.zeros(4)
        self._held_frames = tuple(
            _HeldFrame.of(obj) for obj in self._objects if obj.site_id is not None
        )
        self._scratch_of: Scratch | None = None
        self._scratch_thread = -1
        self._nq, self._nmoving = model.nq, len(self._moving)
        for obj in self._objects:  # a free object stays where the query puts it
            if obj.site_id is None:
                self._write_pose(self._base, obj, obj.T_object[:3, :3], obj.T_object[:3, 3])

    def _write_pose(
        self, qpos: np.ndarray, obj: PlacedObject, rotation: np.ndarray, position: np.ndarray
    ) -> None:
        adr = obj.qpos_adr
        qpos[adr : adr + 3] = position
        mujoco.mju_mat2Quat(self._quat, rotation.ravel())
        qpos[adr + 3 : adr + 7] = self._quat

    def _place_held(self, data: mujoco.MjData) -> None:
        """Write the held objects' free-joint poses from their hands' sites (MuJoCo's own
        small-vector functions: this runs at every check of a carrying motion)."""
        qpos = data.qpos
        for frame in self._held_frames:
            sid = frame.site_id
            mujoco.mju_mat2Quat(frame.site_quat, data.site_xmat[sid])
            mujoco.mju_mulQuat(frame.quat, frame.site_quat, frame.object_quat)
            mujoco.mju_rotVecQuat(frame.position, frame.object_position, frame.site_quat)
            adr = frame.qpos_adr
            qpos[adr : adr + 3] = frame.position + data.site_xpos[sid]
            qpos[adr + 3 : adr + 7] = frame.quat

    def _scratch(self) -> Scratch:
        """This thread's scratch model and data, with this query's contact masks."""
        thread = threading.get_ident()
        found = self._scratch_of
        if found is None or thread != self._scratch_thread:
            found = self._scratch_of = scratch(self._model)
            self._scratch_thread = thread
        if found.masked_for != self._token:
            found.model.geom_contype[:] = self._masks.contype
            found.model.geom_conaffinity[:] = self._masks.conaffinity
            found.model.body_contype[:] = self._masks.body_contype
            found.model.body_conaffinity[:] = self._masks.body_conaffinity
            found.masked_for = self._token
        return found

    def is_valid(self, q: np.ndarray) -> bool:
        """``q``: a full ``qpos`` or the values of the moving joints, in order."""
        if type(q) is not np.ndarray or q.dtype != np.float64:
            q = np.asarray(q, dtype=np.float64)
        work = self._scratch()
        model, data, qpos = work.model, work.data, work.qpos
        qpos[:] = self._base
        size = q.shape[0] if q.ndim == 1 else -1
        if size == self._nmoving:
            qpos[self._moving_kept] = q if self._identity_write else q[self._write]
        elif size == self._nq:
            qpos[self._moving_kept] = q[self._moving_kept]
        else:
            raise ValueError(
                f"configuration has shape {q.shape}; give a full qpos ({self._nq},) or "
                f"the {self._nmoving} moving joints"
            )
        mujoco.mj_kinematics(model, data)
        if self._held_frames:  # a second pass puts the held objects' geoms (and bounds) there
            self._place_held(data)
            mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        if data.ncon == 0:
            return True
        contact = data.contact
        if self._masks.exact and self._uniform:  # every contact: a pair checked at the margin
            return min(contact.dist.tolist()) >= self._too_close
        geom = contact.geom
        hit = contact.dist < self._flat_threshold[geom[:, 0] * self._ngeom + geom[:, 1]]
        return not bool(hit.any())
