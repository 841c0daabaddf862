"""The ``Planner`` facade: request model in, reply model out.

It composes the stages of the method (database -> semantic graph -> search -> actions, and
the geometric layer for cartesian plans). The CLI and the Zenoh node only translate to and
from calls of this class. A bad request never raises: every :class:`BatonError` becomes an
error reply with its wire code, anything else an ``internal`` error (logged).
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from baton.schemas.common import Pose, State
from baton.schemas.database import Database
from baton.schemas.errors import BatonError, GeometricFailure, InvalidRequest, PlanningTimeout
from baton.schemas.graph import GraphInfo
from baton.schemas.wire import (
    Endpoint,
    ErrorInfo,
    ObjectInfo,
    Plan,
    PlanReply,
    PlanRequest,
    ServiceInfo,
)
from baton.service import __version__
from baton.service.semantic.actions import simplify
from baton.service.semantic.construct import construct
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.localize import Tolerances, localize
from baton.service.semantic.poses import same_place
from baton.service.semantic.search import shortest_cycle, shortest_path, warm_up

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SemanticResult:
    """A semantic plan together with the graph and nodes it was found on."""

    graph: SemanticGraph
    plan: Plan
    nodes: tuple[int, ...]


class CartesianStage(Protocol):
    """The geometric layer as the facade sees it (baton/service/geometric implements it)."""

    scene_name: str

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
    ) -> Plan: ...


class Planner:
    """Plans for one loaded database (and optionally one scene)."""

    def __init__(
        self,
        database: Database,
        *,
        version: str,
        path: Path | None = None,
        cartesian: CartesianStage | None = None,
        tolerances: Tolerances = Tolerances(),
    ) -> None:
        self.database = database
        self.database_version = version
        self.database_path = path
        self.cartesian = cartesian
        self.tolerances = tolerances
        self._graphs: dict[str, SemanticGraph] = {}
        self._lock = threading.Lock()

    @classmethod
    def from_path(cls, db_path: Path | str, *, scene: str | None = None) -> Planner:
        """Load a ``.db`` (or ``.yaml``, compiled in memory) and optionally a scene."""
        from baton.service.database import load_database

        loaded = load_database(Path(db_path))
        cartesian = None
        if scene is not None:
            from baton.service.geometric.stage import build_cartesian_stage

            cartesian = build_cartesian_stage(loaded.db, scene)
        return cls(loaded.db, version=loaded.version, path=loaded.path, cartesian=cartesian)

    # ------------------------------------------------------------------ graphs
    def graph_of(self, object_id: str) -> SemanticGraph:
        """The (cached) semantic graph of an object; raises UnknownObject."""
        graph = self._graphs.get(object_id)
        if graph is None:
            with self._lock:
                graph = self._graphs.get(object_id)
                if graph is None:
                    graph = SemanticGraph.build(self.database, object_id)
                    warm_up(graph)
                    self._graphs[object_id] = graph
        return graph

    def graph(self, object_id: str) -> GraphInfo:
        """The graph for viewers, with the geometry of its workspaces and the object's shape."""
        info = self.graph_of(object_id).to_info(self.database.name)
        used = {n.state.workspace for n in info.nodes}
        shape = next(o.shape for o in self.database.objects if o.id == object_id)
        return info.model_copy(
            update={
                "workspaces": [w for w in self.database.workspaces if w.id in used],
                "object_shape": shape,
            }
        )

    # ------------------------------------------------------------------ info
    def info(self) -> ServiceInfo:
        db = self.database
        objects = []
        for obj in db.objects:
            g = self.graph_of(obj.id)
            objects.append(
                ObjectInfo(id=obj.id, grasps=len(g.grasp_ids), states=g.num_states, arcs=g.num_arcs)
            )
        counts = {
            "objects": len(db.objects),
            "end_effectors": len(db.end_effectors),
            "workspaces": len(db.workspaces),
            "grasps": len(db.grasps),
            "transitions": sum(len(g.transitions) for g in db.grasps),
            "states": sum(o.states for o in objects),
            "arcs": sum(o.arcs for o in objects),
        }
        return ServiceInfo(
            database=db.name,
            database_version=self.database_version,
            counts=counts,
            objects=objects,
            version=__version__,
            scene=self.cartesian.scene_name if self.cartesian else None,
        )

    # ------------------------------------------------------------------ planning
    def plan(
        self,
        request: PlanRequest,
        *,
        observed_object_pose: Pose | None = None,
        observed_joints: dict[str, float] | None = None,
        deadline: float | None = None,
        cancel: threading.Event | None = None,
    ) -> PlanReply:
        """Plan for ``request``; never raises for a bad request.

        ``observed_object_pose`` / ``observed_joints``: what the executor last published, used
        when the request omits ``start`` / ``start_joints``.
        """
        t0 = time.perf_counter()
        timing: dict[str, float] = {}
        try:
            if request.timeout_s is not None:
                own = time.monotonic() + request.timeout_s
                deadline = own if deadline is None else min(deadline, own)
            result = self.plan_semantic(request, observed_object_pose=observed_object_pose)
            timing["semantic"] = (time.perf_counter() - t0) * 1e3
            plan = result.plan
            if request.level == "cartesian":
                joints = request.start_joints or observed_joints
                plan = self._plan_cartesian(
                    request, result, observed_object_pose, joints, deadline=deadline, cancel=cancel
                )
                timing["cartesian"] = (time.perf_counter() - t0) * 1e3 - timing["semantic"]
            timing["total"] = (time.perf_counter() - t0) * 1e3
            return construct(
                PlanReply,
                {
                    "ok": True,
                    "request_id": request.request_id,
                    "plan": plan,
                    "error": None,
                    "timing_ms": timing,
                    "planner_id": None,
                },
            )
        except BatonError as exc:
            timing["total"] = (time.perf_counter() - t0) * 1e3
            return error_reply(request.request_id, exc.code, exc.message, timing)
        except Exception as exc:  # a bug: report it, keep serving
            log.exception("internal error planning request %s", request.request_id)
            return error_reply(
                request.request_id,
                "internal",
                f"internal error: {type(exc).__name__}: {exc}",
                timing,
            )

    def plan_semantic(
        self,
        request: PlanRequest,
        *,
        observed_object_pose: Pose | None = None,
        excluded: frozenset[tuple[int, int]] = frozenset(),
    ) -> SemanticResult:
        """The semantic plan (raises BatonError subclasses for bad input or no plan)."""
        graph = self.graph_of(request.object)
        start = request.start
        if start is None:
            if observed_object_pose is None:
                raise InvalidRequest(
                    "request has no 'start' and no observed object pose is available "
                    "(no executor has published one); give 'start' as a state or a pose"
                )
            start = Endpoint(pose=observed_object_pose)
        source = graph.index_of(self._state_of(request.object, start))
        target = graph.index_of(self._state_of(request.object, request.target))
        excluded_arcs = set(excluded)
        for arc in request.exclude_arcs:
            excluded_arcs.add((graph.index_of(arc.source), graph.index_of(arc.target)))
        if source == target and _must_move(start, request.target, self.tolerances):
            path = shortest_cycle(graph, source, costs=request.costs, excluded=excluded_arcs)
        else:
            path = shortest_path(graph, source, target, costs=request.costs, excluded=excluded_arcs)
        states = [graph.state(n) for n in path.nodes]
        plan = construct(
            Plan,
            {
                "cost": path.cost,
                "states": states,
                "actions": simplify(graph, path, states),
                "cartesian": None,
                "filtered_arcs": [],
            },
        )
        return SemanticResult(graph=graph, plan=plan, nodes=path.nodes)

    def _state_of(self, object_id: str, endpoint: Endpoint) -> State:
        if endpoint.state is not None:
            return endpoint.state
        assert endpoint.pose is not None
        return localize(self.database, object_id, endpoint.pose, self.tolerances)

    def _plan_cartesian(
        self,
        request: PlanRequest,
        semantic: SemanticResult,
        observed: Pose | None,
        joints: dict[str, float] | None,
        *,
        deadline: float | None,
        cancel: threading.Event | None,
    ) -> Plan:
        if self.cartesian is None:
            raise GeometricFailure(
                "cartesian planning needs a scene: this planner was started without one "
                "(give --scene, e.g. --scene vito)"
            )
        if deadline is not None and time.monotonic() > deadline:
            raise PlanningTimeout("deadline passed before cartesian planning started")
        start_pose = request.start.pose if request.start is not None else observed
        return self.cartesian.plan(
            self,
            request,
            semantic,
            start_pose=start_pose,
            target_pose=request.target.pose,
            deadline=deadline,
            cancel=cancel,
            initial_joints=joints,
        )


def _must_move(start: Endpoint, target: Endpoint, tolerances: Tolerances) -> bool:
    """Both ends are poses of one state but different places: the object must still move."""
    if start.pose is None or target.pose is None:
        return False
    return not same_place(start.pose, target.pose, tolerances)


def error_reply(
    request_id: str | None, code: str, message: str, timing: dict[str, float] | None = None
) -> PlanReply:
    return PlanReply(
        ok=False,
        request_id=request_id,
        error=ErrorInfo.model_validate({"code": code, "message": message}),
        timing_ms=timing or {},
    )
