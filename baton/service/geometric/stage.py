"""The geometric stage of the planner: cartesian plans with geometric backtracking.

For a semantic plan the stage runs the semantic -> cartesian conversion; when a step cannot
be made feasible, the arc that failed is filtered out of the graph and the semantic search
runs again, until a plan converts or no plan is left. The reply lists every filtered arc
with the reason. Poses that worked and arcs that failed independently of where the object
started are remembered per database and scene, so repeated requests are fast.
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from baton.schemas.cartesian import FilteredArc
from baton.schemas.common import Pose, State
from baton.schemas.database import Database
from baton.schemas.errors import (
    GeometricFailure,
    InvalidObservation,
    InvalidRequest,
    NoPlan,
    PlanningTimeout,
)
from baton.schemas.wire import Plan, PlanRequest
from baton.service.geometric.candidates import on_surface, polygon_centroid
from baton.service.geometric.conversion import (
    ConversionSettings,
    Converter,
    PoseMemory,
    StepInfeasible,
)
from baton.service.geometric.robot import RobotModel
from baton.transforms import Matrix, from_pose

if TYPE_CHECKING:
    from baton.service.planner import Planner, SemanticResult

log = logging.getLogger(__name__)

DEFAULT_SEED = 0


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
        *,
        settings: ConversionSettings | None = None,
        max_rounds: int = 10,
    ) -> None:
        self.robot = robot
        self.db = db
        self.settings = settings or ConversionSettings()
        self.max_rounds = max_rounds
        self.cache = FeasibilityCache()
        self.scene_name = robot.scene_name

    def plan(
        self,
        planner: Planner,
        request: PlanRequest,
        semantic: SemanticResult,
        *,
        start_pose: Pose | None,
        target_pose: Pose | None,
        deadline: float | None,
        cancel: threading.Event | None,
        initial_joints: dict[str, float] | None = None,
    ) -> Plan:
        graph = semantic.graph
        filtered: list[FilteredArc] = []
        excluded: set[tuple[int, int]] = set()
        for known in self.cache.known_failures():
            pair = (graph.index_of(known.source), graph.index_of(known.target))
            if pair in set(zip(semantic.nodes, semantic.nodes[1:], strict=False)):
                excluded.add(pair)
                filtered.append(known.model_copy(update={"detail": known.detail + " (remembered)"}))
        result = semantic
        if excluded:
            result = self._replan(planner, request, start_pose, excluded, filtered)
        seed = request.seed if request.seed is not None else DEFAULT_SEED
        joints = self._initial_joints(request, initial_joints)
        for _ in range(self.max_rounds):
            states, actions = result.plan.states, result.plan.actions
            T_start = from_pose(start_pose) if start_pose else self._resting_pose(states[0])
            T_target = from_pose(target_pose) if target_pose else self._resting_pose(states[-1])
            converter = Converter(
                self.robot,
                self.db,
                seed=seed,
                settings=self.settings,
                memory=self.cache.poses,
                deadline=deadline,
                cancel=cancel,
                initial_joints=joints,
                object_id=request.object,
            )
            try:
                cartesian = converter.convert(states, actions, T_start, T_target)
            except StepInfeasible as exc:
                arc = FilteredArc(
                    source=exc.arc[0], target=exc.arc[1], reason=exc.reason, detail=exc.message
                )
                log.info(
                    "filtered arc %s -> %s: %s (%s)", arc.source, arc.target, arc.reason, arc.detail
                )
                if exc.reason == "timeout":
                    raise PlanningTimeout(
                        f"cartesian planning ran out of time at {arc.source} -> {arc.target}: "
                        f"{exc.message}" + _listing(filtered)
                    ) from exc
                filtered.append(arc)
                first_arc = exc.arc[0] == states[0]
                self.cache.remember_failure(
                    arc,
                    start_independent=exc.exhaustive and not first_arc and exc.arc[1] != states[-1],
                )
                excluded.add((graph.index_of(exc.arc[0]), graph.index_of(exc.arc[1])))
                result = self._replan(planner, request, start_pose, excluded, filtered)
                continue
            return result.plan.model_copy(
                update={"cartesian": cartesian, "filtered_arcs": filtered}
            )
        raise GeometricFailure(
            f"no semantic plan converted to a cartesian one in {self.max_rounds} rounds"
            + _listing(filtered)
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
        for name, value in (given or {}).items():
            if name in home:
                lo, hi = self.robot.limits([name])
                if not lo[0] - 1e-6 <= value <= hi[0] + 1e-6:
                    if not request.start_joints:  # observed, not requested
                        raise InvalidObservation(
                            f"observed joint {name} = {value:.4f} (execution/state) is outside "
                            f"its limits [{lo[0]:.4f}, {hi[0]:.4f}]; give start_joints"
                        )
                    raise InvalidRequest(
                        f"start joint {name} = {value:.4f} is outside its limits "
                        f"[{lo[0]:.4f}, {hi[0]:.4f}]"
                    )
        return home | {k: float(v) for k, v in (given or {}).items() if k in home}

    def _replan(
        self,
        planner: Planner,
        request: PlanRequest,
        start_pose: Pose | None,
        excluded: set[tuple[int, int]],
        filtered: list[FilteredArc],
    ) -> SemanticResult:
        try:
            return planner.plan_semantic(
                request, observed_object_pose=start_pose, excluded=frozenset(excluded)
            )
        except NoPlan as exc:
            raise NoPlan(
                "no geometrically feasible plan: every semantic plan uses an infeasible arc"
                + _listing(filtered)
            ) from exc

    def _resting_pose(self, state: State) -> Matrix:
        """A concrete pose for a state given without one: the workspace centroid."""
        ws = next(w for w in self.db.workspaces if w.id == state.workspace)
        grasp = next(g for g in self.db.grasps if g.id == state.grasp)
        if ws.polygon is None or ws.z is None or grasp.object_in_end_effector is None:
            raise GeometricFailure(
                f"state {state} has no geometry to place the object (workspace polygon/z and "
                "the grasp's object_in_end_effector are needed); give a pose instead"
            )
        x, y = polygon_centroid(ws.polygon)
        return on_surface(ws, grasp.object_in_end_effector, x, y, 0.0)


def _listing(filtered: list[FilteredArc]) -> str:
    if not filtered:
        return ""
    return "; filtered arcs: " + ", ".join(
        f"{a.source} -> {a.target} ({a.reason})" for a in filtered
    )


def build_cartesian_stage(db: Database, scene: str) -> GeometricStage:
    """The stage for a named scene (``baton/scenes/<scene>``) and a database."""
    from baton.service.geometric.scene_robot import SceneRobot

    return GeometricStage(SceneRobot.load(scene, db), db)
