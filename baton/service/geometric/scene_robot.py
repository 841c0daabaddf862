"""The :class:`~baton.service.geometric.robot.RobotModel` of a MuJoCo scene.

It composes the scene's kinematics (mink IK on the MJCF), the FCL collision world built
from the same MJCF, and the scene binding (which joints and sites each hand has). One
instance serves many threads: forward kinematics uses a per-thread ``MjData``, collision
queries are created per call.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from baton.scenes.loader import Scene, load_scene
from baton.scenes.reach import anchor_to_site, body_reach, geoms_reach, joint_reach
from baton.schemas.database import Database
from baton.schemas.errors import IKFailure
from baton.service.geometric.backends import CollisionBackend
from baton.service.geometric.collision import (
    CollisionQuery,
    CollisionReport,
    CollisionWorld,
    ObjectState,
)
from baton.service.geometric.kinematics import IKSolver
from baton.service.geometric.robot import Joints, ObjectPlacement, Vector
from baton.transforms import Matrix, T_world_site, Transform

DEFAULT_VELOCITY_LIMIT = 1.5
"""rad/s for every arm joint (KUKA LWR 4+ joints reach 1.7 to 2.3 rad/s)."""


class SceneRobot:
    def __init__(
        self, scene: Scene, *, margin: float = 0.01, backend: CollisionBackend = "mujoco"
    ) -> None:
        self.scene = scene
        self.scene_name = scene.name
        self.model = scene.model
        self.index = scene.index
        self.ik = IKSolver(scene)
        self.collision = CollisionWorld(scene, margin=margin, backend=backend)
        self._home_qpos = self.index.home_qpos
        self._surfaces = frozenset(self.index.surfaces)
        self._local = threading.local()
        self._reach: Vector | None = None
        """``body_reach`` of the model (read once, on the first ``sweep_radii``)."""
        self._radii: dict[tuple[str, ...], tuple[Vector, dict[tuple[str, str], float]]] = {}

    @classmethod
    def load(cls, name: str, db: Database) -> SceneRobot:
        scene = load_scene(name)
        scene.check_database(db)
        return cls(scene)

    # ------------------------------------------------------------------ structure
    def hands(self) -> Sequence[str]:
        return sorted(self.index.hands)

    def arm_joints(self, end_effector: str) -> list[str]:
        return list(self.index.hand(end_effector).arm_joints)

    def limits(self, joints: Sequence[str]) -> tuple[Vector, Vector]:
        return self.index.joint_limits(joints)

    def velocity_limits(self, joints: Sequence[str]) -> Vector:
        return np.full(len(joints), DEFAULT_VELOCITY_LIMIT)

    def home(self) -> dict[str, float]:
        return self.index.home()

    # ------------------------------------------------------------------ kinematics
    def qpos(self, q: Joints) -> np.ndarray:
        """A full MuJoCo qpos: home, with the given joints set."""
        return self.index.qpos_with(q)

    def _data(self) -> mujoco.MjData:
        data = getattr(self._local, "data", None)
        if data is None:
            data = self._local.data = mujoco.MjData(self.model)
        return data

    def site_pose(self, end_effector: str, q: Joints) -> Matrix:
        data = self._data()
        data.qpos[:] = self.qpos(q)
        mujoco.mj_kinematics(self.model, data)
        return T_world_site(data, self.index.hand(end_effector).site)

    def site_positions(
        self, end_effector: str, q: Joints, joints: Sequence[str], samples: Vector
    ) -> Vector:
        return self.site_frames(end_effector, q, joints, samples)[0]

    def site_frames(
        self, end_effector: str, q: Joints, joints: Sequence[str], samples: Vector
    ) -> tuple[Vector, Vector]:
        data, model = self._data(), self.model
        site = self.index.hand(end_effector).site
        base = self.qpos(q)
        qpos = data.qpos
        addresses = self.index.joint_qpos(joints)
        rows = np.asarray(samples, dtype=np.float64).reshape(-1, len(addresses))
        positions, rotations = np.empty((len(rows), 3)), np.empty((len(rows), 3, 3))
        for k, row in enumerate(rows):
            qpos[:] = base
            qpos[addresses] = row
            mujoco.mj_kinematics(model, data)
            positions[k] = data.site_xpos[site]
            rotations[k] = data.site_xmat[site].reshape(3, 3)
        return positions, rotations

    def solve_ik(
        self,
        end_effector: str,
        T_world_site: Matrix,
        q_seed: Joints,
        rng: np.random.Generator,
        *,
        attempts: int = 4,
        placement: ObjectPlacement | None = None,
        why: list[str] | None = None,
    ) -> Vector | None:
        qpos = self.qpos(q_seed)
        is_valid = None
        if placement is not None:
            objects = self._objects(placement)
            # every joint varies in an IK check, so without objects the query does not
            # depend on the seed: one per thread serves every robot-only IK call
            query = self._robot_only_query() if not objects else None
            if query is None:
                query = self.collision.query(qpos, None, objects)
            is_valid = query.is_valid
        try:
            solution = self.ik.solve(
                {end_effector: Transform.from_homogeneous(T_world_site)},
                rng,
                qpos=qpos,
                seeds=attempts,
                is_valid=is_valid,
            )
        except IKFailure as exc:
            if why is not None:
                reason = (exc.details or {}).get("reason")
                why.append("collision" if reason == "collision" else "ik")
            return None
        return np.array(solution.positions)

    def sweep_radii(self, joints: Sequence[str], placement: ObjectPlacement) -> Vector:
        """For each joint, a bound of how far from it the geometry it moves reaches (metres;
        1 for a slide joint, whose every point moves as far as it), the held object
        included: ``baton/scenes/reach.py``."""
        own, to_site = self._radii_of(tuple(joints))
        held = placement.held
        if held is None or placement.object_id is None:
            return own.copy()
        obj = self.index.object(placement.object_id)
        extra = float(np.linalg.norm(held.T_site_object[:3, 3])) + geoms_reach(
            self.model, obj.bound_geoms
        )
        radii = own.copy()
        for k, name in enumerate(joints):
            reach = to_site.get((name, held.end_effector))
            if reach is not None:
                radii[k] = max(radii[k], reach + extra)
        return radii

    def _radii_of(self, joints: tuple[str, ...]) -> tuple[Vector, dict[tuple[str, str], float]]:
        """The joints' own radii, and from each to the site of each hand whose arm it is in
        (worked out once per tuple of joints)."""
        found = self._radii.get(joints)
        if found is not None:
            return found
        m = self.model
        if self._reach is None:
            self._reach = body_reach(m, skip=self.index.free_bodies())
        own = np.empty(len(joints))
        to_site: dict[tuple[str, str], float] = {}
        for k, name in enumerate(joints):
            j = int(m.joint(name).id)
            if int(m.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_SLIDE):
                own[k] = 1.0  # every point moves as far as the joint
                continue
            own[k] = joint_reach(m, j, self._reach)
            for hand, h in self.index.hands.items():
                if name in h.arm_joints:
                    to_site[(name, hand)] = anchor_to_site(m, j, h.site)
        found = self._radii[joints] = (own, to_site)
        return found

    # ------------------------------------------------------------------ collision
    def _robot_only_query(self) -> CollisionQuery:
        query = getattr(self._local, "robot_only", None)
        if query is None:
            query = self._local.robot_only = self.collision.query(self._home_qpos, None, [])
        return query

    def _objects(self, placement: ObjectPlacement) -> list[ObjectState]:
        objects = [
            ObjectState.free(other, Transform.from_homogeneous(T), on_surfaces=self._surfaces)
            for other, T in placement.obstacles
        ]
        if placement.object_id is not None:
            surfaces = self._surfaces if placement.on_surface else frozenset()
            if placement.held is not None:
                objects.append(
                    ObjectState.held(
                        placement.object_id,
                        placement.held.end_effector,
                        Transform.from_homogeneous(placement.held.T_site_object),
                        touching=placement.touching,
                        on_surfaces=surfaces,
                    )
                )
            elif placement.T_world_object is not None:
                objects.append(
                    ObjectState.free(
                        placement.object_id,
                        Transform.from_homogeneous(placement.T_world_object),
                        touching=placement.touching,
                        on_surfaces=surfaces,
                    )
                )
        return objects

    def colliding(self, q: Joints, placement: ObjectPlacement) -> CollisionReport:
        qpos = self.qpos(q)
        return self.collision.query(qpos, None, self._objects(placement)).check(qpos, fixed=False)

    def validity(
        self, q_fixed: Joints, moving: Sequence[str], placement: ObjectPlacement
    ) -> Callable[[Vector], bool]:
        objects = self._objects(placement)
        qpos = self.qpos(q_fixed)
        if not moving:
            valid = self.collision.query(qpos, None, objects).is_valid(qpos)
            return lambda _q: valid
        query = self.collision.query(qpos, list(moving), objects)
        return query.is_valid
