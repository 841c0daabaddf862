"""The geometric stage of the planner: ONE semantic plan in, its cartesian plan out.

It implements ``baton.service.cartesian.CartesianStage``: for a semantic plan it runs the
semantic -> cartesian conversion, and when a step cannot be made feasible it raises
:class:`~baton.schemas.errors.ArcInfeasible` naming the arc and the reason; the planner
facade (``baton/service/planner.py``) filters that arc and searches again, so backtracking
lives in one place and this module does not know the facade. Poses that worked and arcs
that failed independently of where the object started are remembered per database and
scene, so repeated requests are fast.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose, State
from baton.schemas.database import Database, GraspRecord, WorkspaceRecord
from baton.schemas.errors import (
    ArcInfeasible,
    GeometricFailure,
    InvalidObservation,
    InvalidRequest,
    SceneMismatch,
)
from baton.schemas.wire import PlanRequest
from baton.service.cartesian import Conversion, RoundScratch
from baton.service.geometric.candidates import on_surface, polygon_centroid
from baton.service.geometric.conversion import Converter, PoseMemory
from baton.service.geometric.motion import MotionPlanner
from baton.service.geometric.prefixes import PrefixMemo
from baton.service.geometric.registry import motion_planner
from baton.service.geometric.robot import RobotModel
from baton.service.geometric.schedule import schedule_plan
from baton.service.geometric.settings import GeometricSettings
from baton.service.geometric.steps import ConversionSettings, StepBuilder, StepInfeasible
from baton.service.semantic.localize import signed_depth
from baton.transforms import Matrix, from_pose, pose_from_arrays

if TYPE_CHECKING:
    from baton.scenes.loader import Scene

log = logging.getLogger(__name__)

DEFAULT_SEED = 0
SUPPORT_MARGIN_M = 0.01
"""How far inside its surface's top face a target resting pose must put the object's centre
of mass: one closer to the edge is set down and tips over (a trial's box, 1 mm inside)."""
LIMIT_SLACK = 0.01
"""How far past its range (rad, or m for a slide) a start joint is taken, clipped onto the
range: a joint held at its limit reads a little past it, in MuJoCo (its limits are soft
constraints) as on an encoder. Further is an error naming the joint."""


NEAR_SLACK_M = 1e-4
"""How much closer than the collision margin a start or target must be to an obstacle to be
refused as within it (the planner's checks and this one's exact distance differ by less)."""


@dataclass
class FeasibilityCache:
    """What earlier requests learnt, for one database and scene."""

    poses: PoseMemory = field(default_factory=PoseMemory)
    failed_arcs: dict[tuple[State, State], FilteredArc] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def remember_failure(self, arc: FilteredArc, *, start_independent: bool) -> None:
        """Remember an arc that failed for good: every candidate tried, not at the start or
        the target (whose poses the request fixes)."""
        if start_independent and arc.reason in ("ik", "collision", "pose"):
            with self.lock:
                self.failed_arcs[(arc.source, arc.target)] = arc

    def known_failures(self) -> list[FilteredArc]:
        with self.lock:
            return list(self.failed_arcs.values())


class GeometricStage:
    """Implements the planner's ``CartesianStage`` for one robot scene."""

    def __init__(
        self,
        robot: RobotModel,
        db: Database,
        motion: MotionPlanner,
        *,
        settings: ConversionSettings | None = None,
        bound_objects: Iterable[str] | None = None,
        scene_objects: Mapping[str, Pose] | None = None,
    ) -> None:
        self.robot = robot
        self.db = db
        self.motion = motion
        self.settings = settings or ConversionSettings()
        self.bound_objects = None if bound_objects is None else frozenset(bound_objects)
        """Objects the scene binds (None: not known, not checked)."""
        self.scene_objects: Mapping[str, Pose] = dict(scene_objects or {})
        """Where the scene file puts its objects (none known: empty)."""
        self.cache = FeasibilityCache()
        self.scene_name = robot.scene_name
        self._movable = {e.id for e in db.end_effectors if e.movable}
        self._known = {e.id for e in db.end_effectors}

    def remembered_failures(self) -> Sequence[FilteredArc]:
        return self.cache.known_failures()

    def convert(self, job: Conversion) -> CartesianPlan:
        request, states, actions = job.request, job.plan.states, job.plan.actions
        self._check_bound(request.object, states)
        self._check_obstacles(job.obstacles)
        joints = self._initial_joints(request, job.initial_joints)
        seed = request.seed if request.seed is not None else DEFAULT_SEED
        T_start = from_pose(job.start_pose) if job.start_pose else self._resting_pose(states[0])
        T_target = from_pose(job.target_pose) if job.target_pose else self._resting_pose(states[-1])
        if job.target_pose is not None:
            T_target = self._at_rest_height(states[-1], T_target)
            self._check_support(request.object, "target", states[-1], T_target)
        asked_start = request.start is not None and request.start.pose is not None
        if asked_start:  # not an observed one: that is where the object is
            self._check_support(request.object, "start", states[0], T_start)
        if job.obstacles:
            self._check_robot_clear(joints, job.obstacles, request, observed=job.initial_joints)
            self._check_clear(request.object, "target", T_target, job.obstacles)
            self._check_clear(request.object, "start", T_start, job.obstacles, asked=asked_start)
        steps = StepBuilder(
            self.robot,
            self.motion,
            seed=seed,
            settings=self.settings,
            deadline=job.deadline,
            cancel=job.cancel,
            object_id=request.object,
            obstacles=tuple((k, from_pose(p)) for k, p in sorted(job.obstacles.items())),
        )
        converter = Converter(
            self.db,
            steps,
            memory=self.cache.poses,
            initial_joints=joints,
            prefixes=_prefixes(job.rounds) if self.settings.resume_rounds else None,
        )
        try:
            plan = converter.convert(states, actions, T_start, T_target)
        except StepInfeasible as exc:
            arc = FilteredArc(
                source=exc.arc[0], target=exc.arc[1], reason=exc.reason, detail=exc.message
            )
            self.cache.remember_failure(
                arc,
                start_independent=exc.exhaustive
                and not job.obstacles  # an obstacle's place is this request's
                and exc.arc[0] != states[0]
                and exc.arc[1] != states[-1],
            )
            raise ArcInfeasible(arc) from exc
        if not self.settings.simultaneous:
            return plan
        scheduled, _stats = schedule_plan(
            plan,
            self.robot,
            holder=states[0].end_effector,
            object_id=request.object,
            resolution=self.settings.resolution,
            dt=self.settings.dt,
            per_link=self.settings.per_link_resolution,
        )
        return scheduled

    def _at_rest_height(self, state: State, T_target: Matrix) -> Matrix:
        """A target on a surface at the height the object rests at there. A pose is matched
        to a placement within a height tolerance (3 cm), so a target may lie a little inside
        the top or above it; lowered there, the object was pushed into the top (the executor
        saw it 'rest on the surface' early) or dropped. Position across the surface and
        orientation stay the request's."""
        if state.end_effector in self._movable:
            return T_target
        ws, grasp = self._records(state)
        if ws is None or ws.z is None or grasp is None or grasp.object_in_end_effector is None:
            return T_target
        x, y = float(T_target[0, 3]), float(T_target[1, 3])
        z = float(on_surface(ws, grasp.object_in_end_effector, x, y, 0.0)[2, 3])
        if abs(T_target[2, 3] - z) > 1e-9:
            log.info(
                "target on %s taken at its resting height %.4f m (requested %.4f m)",
                state.end_effector,
                z,
                T_target[2, 3],
            )
        out = T_target.copy()
        out[2, 3] = z
        return out

    def _check_support(self, object_id: str, which: str, state: State, T: Matrix) -> None:
        """An InvalidRequest for a ``which`` (start or target) resting pose whose centre of
        mass is not well inside the top face of its surface (as the scene has it): a target
        there tips the object off, and a start there is not where an object can be (a start
        past a turned table's edge was planned from: outside trial)."""
        scene = getattr(self.robot, "scene", None)  # a SceneRobot's; test robots have none
        if scene is None or state.end_effector in self._movable:
            return
        top = scene.tops.get(state.end_effector)
        if top is None:
            return
        body = scene.index.object(object_id).body
        com = T @ np.append(scene.model.body_ipos[body], 1.0)
        depth = signed_depth(list(top.outline), float(com[0]), float(com[1]))
        if depth < SUPPORT_MARGIN_M:
            where = f"{depth * 1e3:.1f} mm inside" if depth >= 0 else f"{-depth * 1e3:.1f} mm past"
            advice = (
                "or the object tips over: move the target inward"
                if which == "target"
                else "where it would tip over, so it cannot rest there: give where it is"
            )
            raise InvalidRequest(
                f"the {which} pose rests object {object_id!r} on {state.end_effector!r} with "
                f"its centre of mass at ({com[0]:.3f}, {com[1]:.3f}), {where} the edge of the "
                f"surface's top face; it must be at least {SUPPORT_MARGIN_M * 1e3:.0f} mm "
                f"inside, {advice}"
            )

    def _check_clear(
        self,
        object_id: str,
        which: str,
        T_world_object: Matrix,
        obstacles: Mapping[str, Pose],
        *,
        asked: bool = True,
    ) -> None:
        """An InvalidRequest for a start or target pose inside an obstacle (``asked``: the
        request gave it; an observed start is where the object is), a GeometricFailure for
        one closer to an obstacle than the collision margin: every round of the search would
        fail as a collision of its pick or place, naming neither (robot trial, outside
        trial)."""
        world = getattr(self.robot, "collision", None)
        if world is None:  # a robot model without a scene's collision world
            return
        from baton.service.geometric.overlap import OVERLAP_M, clearances
        from baton.transforms import Transform

        found = clearances(
            world,
            object_id,
            Transform.from_homogeneous(T_world_object),
            {k: Transform.from_pose(p) for k, p in obstacles.items()},
        )
        if not found:
            return
        other, distance = found[0]
        x, y, z = (float(v) for v in T_world_object[:3, 3])
        at = obstacles[other].position
        here = f"the {which} pose of {object_id!r} at ({x:.3f}, {y:.3f}, {z:.3f})"
        there = f"obstacle {other!r} at ({at[0]:.3f}, {at[1]:.3f}, {at[2]:.3f})"
        if -distance > OVERLAP_M and asked:
            raise InvalidRequest(
                f"{here} overlaps {there} by {-distance * 1e3:.0f} mm; choose a {which} clear "
                "of it (or give obstacles without it, if it is not there)"
            )
        margin = world.margin
        if distance < margin - NEAR_SLACK_M:
            gap = f"{distance * 1e3:.0f} mm from" if distance > 0 else "touching"
            act = "moved from there" if which == "start" else "brought there"
            move = f"choose a {which}" if asked or which == "target" else "move one of them"
            raise GeometricFailure(
                f"{here} is {gap} {there}, within the planner's collision margin "
                f"({margin * 1e3:.0f} mm): the object cannot be {act} without a collision; "
                f"{move} at least {margin * 1e3:.0f} mm clear, or plan with a smaller "
                "geometric collision_margin"
            )

    def _check_robot_clear(
        self,
        joints: Mapping[str, float],
        obstacles: Mapping[str, Pose],
        request: PlanRequest,
        *,
        observed: Mapping[str, float] | None,
    ) -> None:
        """An InvalidRequest for an obstacle inside the robot at its start: every motion
        would start in collision, and each round's first step failed as a collision of its
        arc, naming neither the obstacle nor the robot (robot trial)."""
        world = getattr(self.robot, "collision", None)
        qpos_of = getattr(self.robot, "qpos", None)
        if world is None or qpos_of is None:  # a robot model without a scene's collision world
            return
        from baton.service.geometric.collision import ObjectState
        from baton.service.geometric.overlap import OVERLAP_M
        from baton.transforms import Transform

        objects = [
            ObjectState.free(k, Transform.from_pose(p)) for k, p in sorted(obstacles.items())
        ]
        qpos = qpos_of(joints)
        found = world.query(qpos, None, objects).robot_overlaps(qpos, OVERLAP_M)
        if not found:
            return
        other, geom, depth = found[0]
        at = obstacles[other].position
        if request.start_joints:
            start, advice = "the request's start_joints", ", or start_joints clear of it"
        elif observed:
            start, advice = "its joints as the executor reports them", " (the robot is there)"
        else:
            start, advice = "home", ", or start_joints clear of it"
        raise InvalidRequest(
            f"obstacle {other!r} at ({at[0]:.3f}, {at[1]:.3f}, {at[2]:.3f}) is inside the "
            f"robot at its start ({start}): geom {geom!r} sinks {depth * 1e3:.0f} mm into it; "
            f"give the obstacle where it is{advice}"
        )

    def _check_obstacles(self, obstacles: Mapping[str, Pose]) -> None:
        """An InvalidRequest for an obstacle the scene does not bind: the request named it,
        the deployment is not at fault (the request's own validator already refuses the
        planned object as one)."""
        unknown = sorted(
            o for o in obstacles if self.bound_objects is not None and o not in self.bound_objects
        )
        if unknown:
            raise InvalidRequest(
                f"obstacle(s) {', '.join(map(repr, unknown))} are not bound in scene "
                f"{self.scene_name!r}; bound: {', '.join(sorted(self.bound_objects or ())) or 'none'}"
            )

    def _check_bound(self, object_id: str, states: Sequence[State]) -> None:
        """A SceneMismatch if the plan needs a hand or an object the scene does not bind."""
        if self.bound_objects is not None and object_id not in self.bound_objects:
            raise SceneMismatch(
                f"object {object_id!r} is not bound in scene {self.scene_name!r}; bound: "
                f"{', '.join(sorted(self.bound_objects)) or 'none'}"
            )
        hands = set(self.robot.hands())
        missing = sorted(
            {
                s.end_effector
                for s in states
                if s.end_effector not in hands
                and (s.end_effector in self._movable or s.end_effector not in self._known)
            }
        )
        if missing:
            raise SceneMismatch(
                f"end-effector(s) {', '.join(missing)} of the plan are not bound as hands in "
                f"scene {self.scene_name!r}; hands: {', '.join(sorted(hands))}"
            )

    def _initial_joints(
        self, request: PlanRequest, given: dict[str, float] | None
    ) -> dict[str, float]:
        """Home, overridden by the given (requested or observed) arm joint positions."""
        home = self.robot.home()
        if request.start_joints:
            unknown = sorted(set(request.start_joints) - set(home))
            if unknown:
                raise InvalidRequest(
                    f"start_joints names joints the scene {self.scene_name!r} has no arm joint "
                    f"for: {', '.join(unknown)}; arm joints: {', '.join(sorted(home))}"
                )
        joints = dict(home)
        for name, value in (given or {}).items():
            if name not in home:
                continue
            lo, hi = (float(x[0]) for x in self.robot.limits([name]))
            if not lo - LIMIT_SLACK <= value <= hi + LIMIT_SLACK:
                if not request.start_joints:  # observed, not requested
                    raise InvalidObservation(
                        f"observed joint {name} = {value:.4f} (execution/state) is outside "
                        f"its limits [{lo:.4f}, {hi:.4f}] by more than {LIMIT_SLACK:g}; give "
                        "start_joints"
                    )
                raise InvalidRequest(
                    f"start joint {name} = {value:.4f} is outside its limits "
                    f"[{lo:.4f}, {hi:.4f}] by more than {LIMIT_SLACK:g}"
                )
            joints[name] = min(hi, max(lo, float(value)))  # a hair past a limit: onto it
        return joints

    def _records(self, state: State) -> tuple[WorkspaceRecord | None, GraspRecord | None]:
        """The database's workspace and grasp of ``state`` (None where it has none)."""
        ws = next((w for w in self.db.workspaces if w.id == state.workspace), None)
        grasp = next((g for g in self.db.grasps if g.id == state.grasp), None)
        return ws, grasp

    def _resting_pose(self, state: State) -> Matrix:
        """A concrete pose for a state given without one: the workspace centroid."""
        ws, grasp = self._records(state)
        if ws is None or grasp is None:
            raise SceneMismatch(
                f"state {state} names a workspace or grasp that database {self.db.name!r} of "
                f"scene {self.scene_name!r} does not have"
            )
        if ws.polygon is None or ws.z is None or grasp.object_in_end_effector is None:
            raise GeometricFailure(
                f"state {state} has no geometry to place the object (workspace polygon/z and "
                "the grasp's object_in_end_effector are needed); give a pose instead"
            )
        x, y = polygon_centroid(ws.polygon)
        return on_surface(ws, grasp.object_in_end_effector, x, y, 0.0)


def build_cartesian_stage(
    db: Database, scene: str, settings: GeometricSettings | None = None
) -> GeometricStage:
    """The stage for a named scene (``baton/scenes/<scene>``) and a database, configured by
    the node's ``geometric`` settings (motion planner by name, budgets, margins)."""
    from baton.scenes.loader import load_scene
    from baton.service.geometric.scene_robot import SceneRobot

    settings = settings or GeometricSettings()
    loaded = load_scene(scene)
    loaded.check_database(db)
    for mismatch in loaded.shape_mismatches(db) + loaded.object_geom_warnings():
        log.warning("%s", mismatch)
    robot = SceneRobot(loaded, margin=settings.collision_margin, backend=settings.collision_backend)
    return GeometricStage(
        robot,
        db,
        motion_planner(settings.motion_planner, max_checks=settings.max_checks),
        settings=settings.conversion(),
        bound_objects=loaded.binding.objects,
        scene_objects=_home_object_poses(loaded),
    )


def _home_object_poses(loaded: Scene) -> dict[str, Pose]:
    """Each bound object's pose in the scene's home keyframe (where an executor of the scene
    starts it)."""
    data = loaded.make_data()
    poses = {}
    for object_id in loaded.binding.objects:
        body = loaded.index.object(object_id).body
        poses[object_id] = pose_from_arrays(data.xpos[body], data.xquat[body])
    return poses


def _prefixes(rounds: RoundScratch | None) -> PrefixMemo | None:
    """The request's memo of converted prefixes (made at its first round)."""
    if rounds is None:
        return None
    memo = rounds.kept.setdefault("prefixes", PrefixMemo())
    if not isinstance(memo, PrefixMemo):
        raise TypeError(f"round scratch 'prefixes' holds a {type(memo).__name__}")
    return memo
