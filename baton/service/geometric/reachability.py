"""Which workspaces each hand really reaches with each grasp, by IK sampling.

For a hand, a grasp of it and a workspace: object poses resting on the surface are sampled
in the workspace polygon (positions, and rotations about the normal); a position counts as
reachable when for at least one rotation every approach pose of the grasp and a 10 cm lift
have collision-free IK solutions (the other arm at home). For a handoff, upright object
poses in the air above the workspace are sampled; it counts when both hands reach their
grasp poses at once and the receiver its pre-grasp, without collisions.

This checks the database against the robot (``reachability`` table of the paper); the
``baton reach`` command prints the survey.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.common import Pose
from baton.schemas.database import Database, GraspRecord, WorkspaceRecord
from baton.schemas.errors import DatabaseError, IKFailure, SceneError
from baton.service.geometric.candidates import geometry_of
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.service.geometric.kinematics import IKSolution, IKSolver
from baton.service.semantic.localize import signed_depth
from baton.transforms import T_world_site, Transform

LIFT = 0.10


@dataclass(frozen=True)
class ReachCell:
    """Reachability of one (hand, grasp, workspace)."""

    end_effector: str
    grasp: str
    workspace: str
    positions: int
    reachable: int
    """Positions with at least one feasible rotation about the normal."""
    rotation_fraction: float
    """Mean, over positions, of the fraction of sampled rotations that are feasible."""

    @property
    def fraction(self) -> float:
        return self.reachable / self.positions if self.positions else 0.0


@dataclass(frozen=True)
class HandoffCell:
    giver_grasp: str
    receiver_grasp: str
    workspace: str
    samples: int
    feasible: int

    @property
    def fraction(self) -> float:
        return self.feasible / self.samples if self.samples else 0.0


def _spin(angle: float) -> Transform:
    return Transform(quaternion_wxyz=(math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)))


def sample_polygon(
    ws: WorkspaceRecord, rng: np.random.Generator, count: int, border: float = 0.02
) -> list[tuple[float, float]]:
    """Uniform points of the workspace polygon, at least ``border`` inside its edges."""
    if ws.polygon is None:
        raise SceneError(f"workspace {ws.id!r} has no polygon; reachability needs geometry")
    xs = [p[0] for p in ws.polygon]
    ys = [p[1] for p in ws.polygon]
    points: list[tuple[float, float]] = []
    for _ in range(count * 200):
        if len(points) == count:
            break
        x, y = float(rng.uniform(min(xs), max(xs))), float(rng.uniform(min(ys), max(ys)))
        if signed_depth(ws.polygon, x, y) >= border:
            points.append((x, y))
    return points


class Reachability:
    """Samples IK over a database's workspaces for a scene's hands."""

    def __init__(
        self,
        scene: Scene,
        db: Database,
        *,
        ik: IKSolver | None = None,
        world: CollisionWorld | None = None,
        object_id: str | None = None,
    ) -> None:
        scene.check_database(db)
        self.scene = scene
        self.db = db
        self.ik = ik or IKSolver(scene)
        self.world = world or CollisionWorld(scene)
        self.object_id = object_id or db.objects[0].id
        self.grasps = {g.id: g for g in db.grasps if g.object == self.object_id}
        self.workspaces = {w.id: w for w in db.workspaces}
        self.end_effectors = {e.id: e for e in db.end_effectors}
        data = scene.make_data()
        self._surfaces = {
            sid: Transform.from_homogeneous(T_world_site(data, s.frame_site))
            for sid, s in scene.index.surfaces.items()
        }
        self._home = scene.home_qpos()

    # ------------------------------------------------------------ helpers
    def table_partners(self, grasp: GraspRecord) -> list[GraspRecord]:
        """Surface grasps this hand grasp picks from or places to."""
        out = []
        for g in self.grasps.values():
            if self.end_effectors[g.end_effector].movable:
                continue
            if any(t.to == grasp.id for t in g.transitions) or any(
                t.to == g.id for t in grasp.transitions
            ):
                out.append(g)
        return out

    def _grasp(self, grasp_id: str) -> GraspRecord:
        grasp = self.grasps.get(grasp_id)
        if grasp is None or grasp.approach is None:
            raise SceneError(
                f"grasp {grasp_id!r} of object {self.object_id!r} has no approach poses; grasps with "
                f"geometry: {', '.join(sorted(g for g, r in self.grasps.items() if r.approach))}"
            )
        return grasp

    def resting_pose(
        self, surface_grasp: GraspRecord, xy: tuple[float, float], angle: float
    ) -> Transform:
        """T_world_object resting on the surface at world (x, y), rotated about the normal."""
        T_world_surface = self._surfaces[surface_grasp.end_effector]
        local = T_world_surface.inverse().apply(
            np.array([xy[0], xy[1], T_world_surface.translation[2]])
        )
        return (
            T_world_surface
            @ Transform((float(local[0]), float(local[1]), 0.0))
            @ _spin(angle)
            @ Transform.from_pose(_object_in_end_effector(surface_grasp))
        )

    def _chain(
        self,
        hand: str,
        grasp: GraspRecord,
        T_world_object: Transform,
        surface: str,
        rng: np.random.Generator,
        attempts: int = 3,
    ) -> list[IKSolution] | None:
        """IK of every approach pose, then the lift, each seeded by the previous solution;
        up to ``attempts`` chains from different first solutions. None when all fail."""
        approach = _approach(grasp)
        joints = list(self.scene.index.hand(hand).arm_joints)
        free = ObjectState.free(
            self.object_id, T_world_object, on_surfaces=[surface], touching=[hand]
        )
        query = self.world.query(self._home, joints, [free])
        T_site_object = Transform.from_pose(_object_in_end_effector(grasp))
        held = ObjectState.held(self.object_id, hand, T_site_object)
        lift_query = self.world.query(self._home, joints, [held])
        targets = [T_world_object @ Transform.from_pose(pose) for pose in approach]
        lifted = Transform((0.0, 0.0, LIFT)) @ T_world_object @ T_site_object.inverse()
        for attempt in range(attempts):
            chain: list[IKSolution] = []
            try:
                chain.append(
                    self.ik.solve(
                        {hand: targets[0]},
                        rng,
                        qpos=self._home,
                        seeds=None if attempt == 0 else self.ik.settings.seeds // 2,
                        is_valid=query.is_valid,
                    )
                )
                for target in targets[1:]:
                    chain.append(
                        self.ik.solve(
                            {hand: target},
                            rng,
                            qpos=chain[-1].qpos,
                            seeds=2,
                            is_valid=query.is_valid,
                        )
                    )
                chain.append(
                    self.ik.solve(
                        {hand: lifted},
                        rng,
                        qpos=chain[-1].qpos,
                        seeds=2,
                        is_valid=lift_query.is_valid,
                    )
                )
            except IKFailure:
                continue
            return chain
        return None

    # ------------------------------------------------------------ surveys
    def table_grasp_cell(
        self,
        hand: str,
        grasp_id: str,
        workspace_id: str,
        rng: np.random.Generator,
        *,
        positions: int = 10,
        rotations: int = 8,
    ) -> ReachCell:
        grasp = self._grasp(grasp_id)
        partners = self.table_partners(grasp)
        if not partners:
            raise SceneError(f"grasp {grasp_id!r} has no transition to or from a surface grasp")
        ws = self.workspaces[workspace_id]
        points = sample_polygon(ws, rng, positions)
        reachable = 0
        fractions = []
        for xy in points:
            ok = 0
            for k in range(rotations):
                angle = 2 * math.pi * k / rotations
                feasible = any(
                    self._chain(hand, grasp, self.resting_pose(p, xy, angle), p.end_effector, rng)
                    is not None
                    for p in partners
                )
                ok += feasible
            reachable += ok > 0
            fractions.append(ok / rotations)
        return ReachCell(
            hand,
            grasp_id,
            workspace_id,
            len(points),
            reachable,
            float(np.mean(fractions)) if fractions else 0.0,
        )

    def handoff_cell(
        self,
        giver_grasp_id: str,
        receiver_grasp_id: str,
        workspace_id: str,
        rng: np.random.Generator,
        *,
        samples: int = 10,
        heights: tuple[float, ...] = (0.15, 0.20, 0.25),
        rotations: int = 12,
    ) -> HandoffCell:
        """Upright object poses above the workspace at ``heights`` over its z_min."""
        giver, receiver = self._grasp(giver_grasp_id), self._grasp(receiver_grasp_id)
        receiver_approach = _approach(receiver)
        ws = self.workspaces[workspace_id]
        z_min = geometry_of(ws)[1][0]
        g_hand, r_hand = giver.end_effector, receiver.end_effector
        joints = [
            *self.scene.index.hand(g_hand).arm_joints,
            *self.scene.index.hand(r_hand).arm_joints,
        ]
        T_site_object = Transform.from_pose(_object_in_end_effector(giver))
        held = ObjectState.held(self.object_id, g_hand, T_site_object, touching=[r_hand])
        both = self.world.query(self._home, joints, [held])
        feasible = 0
        points = sample_polygon(ws, rng, samples)
        for i, (x, y) in enumerate(points):
            z = z_min + heights[i % len(heights)]
            for k in range(rotations):
                T_world_object = Transform((x, y, z)) @ _spin(2 * math.pi * k / rotations)
                try:
                    grasped = self.ik.solve(
                        {
                            g_hand: T_world_object @ T_site_object.inverse(),
                            r_hand: T_world_object @ Transform.from_pose(receiver_approach[-1]),
                        },
                        rng,
                        is_valid=both.is_valid,
                    )
                    receiver_only = self.world.query(
                        grasped.qpos, list(self.scene.index.hand(r_hand).arm_joints), [held]
                    )
                    self.ik.solve(
                        {r_hand: T_world_object @ Transform.from_pose(receiver_approach[0])},
                        rng,
                        qpos=grasped.qpos,
                        seeds=2,
                        is_valid=receiver_only.is_valid,
                    )
                except IKFailure:
                    continue
                feasible += 1
                break
        return HandoffCell(giver_grasp_id, receiver_grasp_id, workspace_id, len(points), feasible)

    def survey(
        self,
        rng: np.random.Generator,
        *,
        positions: int = 10,
        rotations: int = 8,
        all_workspaces: bool = True,
    ) -> Iterator[ReachCell]:
        """Every (hand, surface-related grasp, workspace) cell."""
        for hand in sorted(self.scene.binding.hands):
            ee = self.end_effectors.get(hand)
            if ee is None:
                continue
            for grasp in sorted(
                (g for g in self.grasps.values() if g.end_effector == hand), key=lambda g: g.id
            ):
                if grasp.approach is None or not self.table_partners(grasp):
                    continue
                for ws in self.db.workspaces:
                    if not all_workspaces and ws.id not in ee.workspaces:
                        continue
                    if ws.polygon is None:
                        continue
                    yield self.table_grasp_cell(
                        hand, grasp.id, ws.id, rng, positions=positions, rotations=rotations
                    )

    def handoffs(self, rng: np.random.Generator, *, samples: int = 10) -> Iterator[HandoffCell]:
        """Every hand-to-hand transition of the database, in every workspace both hands reach."""
        for grasp in sorted(self.grasps.values(), key=lambda g: g.id):
            if not self.end_effectors[grasp.end_effector].movable or grasp.approach is None:
                continue
            for t in grasp.transitions:
                other = self.grasps.get(t.to)
                if other is None or not self.end_effectors[other.end_effector].movable:
                    continue
                shared = set(self.end_effectors[grasp.end_effector].workspaces) & set(
                    self.end_effectors[other.end_effector].workspaces
                )
                for ws_id in sorted(shared):
                    yield self.handoff_cell(grasp.id, other.id, ws_id, rng, samples=samples)


def _object_in_end_effector(grasp: GraspRecord) -> Pose:
    if grasp.object_in_end_effector is None:
        raise DatabaseError(
            f"grasp {grasp.id!r} has no object_in_end_effector; reachability needs its geometry"
        )
    return grasp.object_in_end_effector


def _approach(grasp: GraspRecord) -> list[Pose]:
    if not grasp.approach:
        raise DatabaseError(f"grasp {grasp.id!r} has no approach poses; reachability needs them")
    return list(grasp.approach)
