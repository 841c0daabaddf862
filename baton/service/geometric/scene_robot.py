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
from baton.schemas.database import Database
from baton.schemas.errors import IKFailure, SceneError
from baton.service.geometric.collision import CollisionQuery, CollisionWorld, ObjectState
from baton.service.geometric.kinematics import IKSolver
from baton.service.geometric.robot import Joints, ObjectPlacement, Vector
from baton.transforms import Matrix, Transform

DEFAULT_VELOCITY_LIMIT = 1.5
"""rad/s for every arm joint (KUKA LWR 4+ joints reach 1.7 to 2.3 rad/s)."""


class SceneRobot:
    def __init__(self, scene: Scene, *, margin: float = 0.01) -> None:
        self.scene = scene
        self.scene_name = scene.name
        self.model = scene.model
        self.ik = IKSolver(scene)
        self.collision = CollisionWorld(scene, margin=margin)
        self._home_qpos = scene.home_qpos()
        self._qadr = {
            self.model.joint(j).name: int(self.model.jnt_qposadr[j]) for j in range(self.model.njnt)
        }
        self._arm = {h: list(b.arm_joints) for h, b in scene.binding.hands.items()}
        self._site = {h: self.model.site(b.site).id for h, b in scene.binding.hands.items()}
        self._surfaces = frozenset(scene.binding.surfaces)
        self._local = threading.local()

    @classmethod
    def load(cls, name: str, db: Database) -> SceneRobot:
        scene = load_scene(name)
        scene.check_database(db)
        return cls(scene)

    # ------------------------------------------------------------------ structure
    def hands(self) -> Sequence[str]:
        return sorted(self._arm)

    def arm_joints(self, end_effector: str) -> list[str]:
        joints = self._arm.get(end_effector)
        if joints is None:
            raise SceneError(
                f"scene {self.scene_name!r} has no hand {end_effector!r}; hands: {', '.join(self.hands())}"
            )
        return joints

    def limits(self, joints: Sequence[str]) -> tuple[Vector, Vector]:
        ranges = np.array([self.model.joint(j).range for j in joints], dtype=float)
        return ranges[:, 0].copy(), ranges[:, 1].copy()

    def velocity_limits(self, joints: Sequence[str]) -> Vector:
        return np.full(len(joints), DEFAULT_VELOCITY_LIMIT)

    def home(self) -> dict[str, float]:
        return {j: float(self._home_qpos[self._qadr[j]]) for js in self._arm.values() for j in js}

    # ------------------------------------------------------------------ kinematics
    def qpos(self, q: Joints) -> np.ndarray:
        """A full MuJoCo qpos: home, with the given joints set."""
        full = self._home_qpos.copy()
        for name, value in q.items():
            full[self._qadr[name]] = value
        return full

    def site_pose(self, end_effector: str, q: Joints) -> Matrix:
        data = getattr(self._local, "data", None)
        if data is None:
            data = self._local.data = mujoco.MjData(self.model)
        data.qpos[:] = self.qpos(q)
        mujoco.mj_kinematics(self.model, data)
        sid = self._site[end_effector]
        T = np.eye(4)
        T[:3, :3] = data.site_xmat[sid].reshape(3, 3)
        T[:3, 3] = data.site_xpos[sid]
        return T

    def solve_ik(
        self,
        end_effector: str,
        T_world_site: Matrix,
        q_seed: Joints,
        rng: np.random.Generator,
        *,
        attempts: int = 4,
        placement: ObjectPlacement | None = None,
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
        except IKFailure:
            return None
        return np.array(solution.positions)

    # ------------------------------------------------------------------ collision
    def _robot_only_query(self) -> CollisionQuery:
        query = getattr(self._local, "robot_only", None)
        if query is None:
            query = self._local.robot_only = self.collision.query(self._home_qpos, None, [])
        return query

    def _objects(self, placement: ObjectPlacement) -> list[ObjectState]:
        objects = []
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
