"""Boolean validity of configurations through MuJoCo's own collision pipeline.

The motion planner asks one question thousands of times per plan: does any checked pair of
geoms come closer than the margin at this configuration? MuJoCo answers it in C:
``mj_kinematics`` then ``mj_collision`` on a private ``MjData`` of a copy of the scene's
model whose geom margins are the checker's margin, so a contact exists exactly for the pairs
closer than the margin; the contacts are then filtered by the query's allowed-collision
matrix. Objects that a query places are put there through their free joints: a free one
once, a held one (moving with its hand's site) after a first kinematics pass and before a
second one (``mj_kinematics`` costs about 1.5 us), so MuJoCo's broad phase sees them where
they are.

Measured side by side with the python-fcl check (``tests/benchmarks/bench_collision.py``):
about 15 us per configuration against 70-100 us, and closer to the exact distance: FCL's
fast check inflates each primitive by half the margin, which makes box corners reach
further than the margin, so it rejects some configurations whose true clearance is just
above the margin; MuJoCo's margin is a true distance. Distances and reports (``check``)
stay with FCL, which computes them exactly.

Scratch data. An ``MjData`` costs about a millisecond to allocate (MuJoCo reserves its
arena), more than a hundred checks; a plan makes hundreds of queries. So every check runs on
one scratch ``MjData`` per model and thread, and writes the whole ``qpos`` it needs (its
base with the free objects placed, then the moving joints) before ``mj_kinematics``: nothing
a previous check of another query left there is read.

Not thread-safe: one instance per query and thread, like the query itself.
"""

from __future__ import annotations

import threading
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["MujocoValidity", "PlacedObject", "margin_model"]


def margin_model(model: mujoco.MjModel, margin: float) -> mujoco.MjModel:
    """A copy of ``model`` whose every geom has the checker's margin and no gap, so a
    contact exists exactly for the pairs closer than the margin (built once per world; the
    queries share it read-only, each with its own ``MjData``)."""
    copy = model.__copy__()
    copy.geom_margin[:] = margin
    copy.geom_gap[:] = 0.0
    return copy


_SCRATCH = threading.local()


def scratch_data(model: mujoco.MjModel) -> mujoco.MjData:
    """This thread's scratch ``MjData`` of ``model`` (made on first use, dropped with the
    model)."""
    cache: weakref.WeakKeyDictionary[mujoco.MjModel, mujoco.MjData] | None = getattr(
        _SCRATCH, "data", None
    )
    if cache is None:
        cache = _SCRATCH.data = weakref.WeakKeyDictionary()
    data = cache.get(model)
    if data is None:
        data = cache[model] = mujoco.MjData(model)
    return data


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
    ) -> None:
        if margin < 0.0:
            raise ValueError(f"margin must be >= 0, got {margin}")
        if not np.allclose(model.geom_margin, margin) or np.any(model.geom_gap != 0.0):
            raise ValueError("give the model of margin_model(scene_model, margin)")
        self._model = model
        base = np.array(base_qpos, dtype=float)
        if base.shape != (model.nq,):
            raise ValueError(f"qpos has shape {base.shape}, expected ({model.nq},)")
        self._base = base
        """The qpos every check starts from: the fixed joints, the free objects placed."""
        self._moving = np.asarray(moving_qpos, dtype=int)
        self._margin = float(margin)
        n = model.ngeom
        self._checked = np.zeros((n, n), dtype=bool)
        pairs = np.asarray(checked_pairs, dtype=int).reshape(-1, 2)
        self._checked[pairs[:, 0], pairs[:, 1]] = True
        self._checked[pairs[:, 1], pairs[:, 0]] = True
        self._objects = tuple(objects)
        # the placed objects' free joints are the query's to set, never the configuration's
        owned = {a for obj in self._objects for a in range(obj.qpos_adr, obj.qpos_adr + 7)}
        self._write = np.array([k for k, a in enumerate(self._moving) if a not in owned], int)
        self._moving_kept = self._moving[self._write]
        self._quat = np.zeros(4)
        self._held_frames = tuple(
            _HeldFrame.of(obj) for obj in self._objects if obj.site_id is not None
        )
        self._data: mujoco.MjData | None = None
        self._data_thread = -1
        self._nq, self._nmoving = model.nq, len(self._moving)
        for obj in self._objects:  # a free object stays where the query puts it
            if obj.site_id is None:
                self._write_pose(self._base, obj, obj.T_object[:3, :3], obj.T_object[:3, 3])
        # geoms of objects the query does not place never count
        placed = {g for obj in self._objects for g in obj.geom_ids}
        body_of = model.geom_bodyid
        free_bodies = {
            int(model.jnt_bodyid[j])
            for j in range(model.njnt)
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE
        }
        for g in range(n):
            if int(body_of[g]) in free_bodies and g not in placed:
                self._checked[g, :] = self._checked[:, g] = False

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

    def _scratch(self) -> mujoco.MjData:
        thread = threading.get_ident()
        if self._data is None or thread != self._data_thread:
            self._data, self._data_thread = scratch_data(self._model), thread
        return self._data

    def is_valid(self, q: np.ndarray) -> bool:
        """``q``: a full ``qpos`` or the values of the moving joints, in order."""
        if type(q) is not np.ndarray or q.dtype != np.float64:
            q = np.asarray(q, dtype=np.float64)
        data = self._scratch()
        data.qpos[:] = self._base
        size = q.shape[0] if q.ndim == 1 else -1
        if size == self._nmoving:
            data.qpos[self._moving_kept] = q[self._write]
        elif size == self._nq:
            data.qpos[self._moving_kept] = q[self._moving_kept]
        else:
            raise ValueError(
                f"configuration has shape {q.shape}; give a full qpos ({self._nq},) or "
                f"the {self._nmoving} moving joints"
            )
        mujoco.mj_kinematics(self._model, data)
        if self._held_frames:  # a second pass puts the held objects' geoms (and bounds) there
            self._place_held(data)
            mujoco.mj_kinematics(self._model, data)
        mujoco.mj_collision(self._model, data)
        n = data.ncon
        if n == 0:
            return True
        contact = data.contact
        hit = self._checked[contact.geom1[:n], contact.geom2[:n]] & (
            contact.dist[:n] < self._margin
        )
        return not bool(hit.any())
