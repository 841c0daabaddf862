"""The ``Planner`` facade: request model in, reply model out.

It composes the stages of the method (database -> semantic graph -> search -> actions, and
the geometric layer for cartesian plans) and owns every decision about a request: its
deadline, where its start comes from, and geometric backtracking (a cartesian stage converts
ONE semantic plan or raises :class:`~baton.schemas.errors.ArcInfeasible`; the facade filters
that arc and searches again). The CLI and the Zenoh node only translate to and from calls of
this class. A bad request never raises: :meth:`Planner.plan` is the one place where errors
become replies (``baton.schemas.codec``), a BatonError with its wire code, anything else an
``internal`` error (logged, its text never sent).

The geometric stage (``baton.service.cartesian.CartesianStage``) is injected
(``cartesian=``) by a composition root (``baton.service.factory``, used by ``baton serve``
and ``baton plan``); this module imports nothing of ``baton.service.geometric``.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Literal, NamedTuple

from baton.scenes.symmetry import Symmetry
from baton.schemas import codec
from baton.schemas.cartesian import FilteredArc
from baton.schemas.common import Pose, State
from baton.schemas.costs import CostModel, layered
from baton.schemas.database import Database
from baton.schemas.errors import (
    ArcInfeasible,
    BatonError,
    GeometricFailure,
    InvalidObservation,
    InvalidRequest,
    NoPlan,
    PlanningTimeout,
    SceneMismatch,
    Unavailable,
    UnknownObject,
    UnknownState,
)
from baton.schemas.graph import GraphInfo
from baton.schemas.wire import (
    Endpoint,
    LocalizedPose,
    ObjectInfo,
    Plan,
    PlanReply,
    PlanRequest,
    ServiceInfo,
)
from baton.service import __version__
from baton.service.cartesian import CartesianStage, Conversion, RoundScratch
from baton.service.semantic.actions import simplify
from baton.service.semantic.construct import construct
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.localize import Tolerances, localize_candidates
from baton.service.semantic.poses import same_place
from baton.service.semantic.search import Path as SearchPath
from baton.service.semantic.search import shortest_cycle, shortest_path, warm_up

__all__ = ["CartesianStage", "Conversion", "Planner", "SemanticResult", "Timeouts"]

log = logging.getLogger(__name__)


class SemanticResult(NamedTuple):
    """A semantic plan together with the graph and nodes it was found on (a named tuple:
    immutable, and built in a fifth of a frozen dataclass's time, once per plan)."""

    graph: SemanticGraph
    plan: Plan
    nodes: tuple[int, ...]


@dataclass(frozen=True)
class Timeouts:
    """How a request's deadline is set: its ``timeout_s``, else ``default_s`` (None: no
    deadline), never more than ``max_s``; counted from when the request was received."""

    default_s: float | None = None
    max_s: float | None = None

    def deadline(self, request: PlanRequest, received: float) -> tuple[float | None, float | None]:
        """(the timeout in seconds, the ``time.monotonic()`` deadline), or (None, None)."""
        timeout = request.timeout_s if request.timeout_s is not None else self.default_s
        if timeout is None:
            return None, None
        if self.max_s is not None:
            timeout = min(timeout, self.max_s)
        return timeout, received + timeout


DEFAULT_MAX_ROUNDS = 10
"""Semantic plans tried for one cartesian request before giving up."""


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
        max_rounds: int = DEFAULT_MAX_ROUNDS,
        costs: CostModel | None = None,
        warm: bool = True,
    ) -> None:
        """``costs``: the service's cost model, over the database's ``costs`` (field by
        field); a request's ``costs`` override both. ``warm``: make a large graph's first
        search as fast as the next ones when the graph is built (loads the compiled search,
        about 0.6 s once per process: what a service wants, not a process that plans once)."""
        if max_rounds < 1:
            raise ValueError(f"max_rounds must be >= 1, got {max_rounds}")
        self.database = database
        self.database_version = version
        self.database_path = path
        self.cartesian = cartesian
        self.tolerances = tolerances
        self.max_rounds = max_rounds
        self.warm = warm
        self.costs = layered(database.costs, costs)
        """The default cost model of this planner's plans (None: the contract's)."""
        self._graphs: dict[str, SemanticGraph] = {}
        self._lock = threading.Lock()
        self._symmetries = {
            o.id: Symmetry.of_shape(None if o.shape is None else o.shape.type)
            for o in database.objects
        }
        """Each object's symmetry: which of its poses are the same place."""

    @classmethod
    def from_path(
        cls,
        db_path: Path | str,
        *,
        cartesian: CartesianStage | None = None,
        max_rounds: int = DEFAULT_MAX_ROUNDS,
        costs: CostModel | None = None,
    ) -> Planner:
        """Load a ``.db`` (or ``.yaml``, compiled in memory); ``cartesian``: the geometric
        stage (``baton.service.factory.build_planner`` builds one for a scene)."""
        from baton.service.database import load_database

        loaded = load_database(Path(db_path))
        return cls(
            loaded.db,
            version=loaded.version,
            path=loaded.path,
            cartesian=cartesian,
            max_rounds=max_rounds,
            costs=costs,
        )

    # ------------------------------------------------------------------ graphs
    def graph_of(self, object_id: str) -> SemanticGraph:
        """The (cached) semantic graph of an object; raises UnknownObject."""
        graph = self._graphs.get(object_id)
        if graph is None:
            with self._lock:
                graph = self._graphs.get(object_id)
                if graph is None:
                    graph = SemanticGraph.build(self.database, object_id)
                    if self.warm:
                        warm_up(graph, self.costs)
                    self._graphs[object_id] = graph
        return graph

    def graph(self, object_id: str) -> GraphInfo:
        """The graph for viewers, with the geometry of its workspaces and the object's shape;
        its arcs cost what they cost in this service's plans (the database's costs, then the
        service's)."""
        info = self.graph_of(object_id).to_info(self.database.name, self.costs)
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
            localize_tolerance_m=self.tolerances.workspace,
            costs=self.costs,
        )

    # ------------------------------------------------------------------ planning
    def plan(
        self,
        request: PlanRequest,
        *,
        received: float | None = None,
        timeouts: Timeouts = Timeouts(),
        observed_object_pose: Pose | None = None,
        observed_joints: dict[str, float] | None = None,
        observed_objects: Mapping[str, Pose] | None = None,
        cancel: threading.Event | None = None,
    ) -> PlanReply:
        """Plan for ``request``; never raises for a bad request.

        ``received``: the ``time.monotonic()`` the request arrived (default: now); its
        deadline is set from it by ``timeouts``, and a request already past it (it waited in
        a queue) is answered ``timeout`` without planning. ``observed_object_pose`` /
        ``observed_joints``: what the executor last published, used when the request omits
        ``start`` / ``start_joints``; ``observed_objects``: every object pose it published,
        the other objects' poses the obstacles of a cartesian plan when the request omits
        ``obstacles``.
        """
        t0 = time.perf_counter()
        timing: dict[str, float] = {}
        try:
            now = time.monotonic()
            arrived = now if received is None else received
            timeout, deadline = timeouts.deadline(request, arrived)
            if deadline is not None and now >= deadline:
                raise PlanningTimeout(
                    f"request waited {(now - arrived) * 1e3:.0f} ms for a worker, "
                    f"past its deadline of {timeout:g} s"
                )
            if request.execute and request.level != "cartesian":
                raise InvalidRequest(
                    "execute: true needs level: 'cartesian' (a semantic plan has no motions "
                    "to execute)"
                )
            result = self.plan_semantic(request, observed_object_pose=observed_object_pose)
            timing["semantic"] = (time.perf_counter() - t0) * 1e3
            plan = result.plan
            if request.level == "cartesian":
                joints = request.start_joints or observed_joints
                plan = self._plan_cartesian(
                    request,
                    result,
                    observed_object_pose,
                    joints,
                    self._obstacles(request, observed_objects),
                    deadline=deadline,
                    cancel=cancel,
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
        except Exception as exc:  # the one place a failure becomes a reply
            if not isinstance(exc, BatonError):  # a bug: report it, keep serving
                log.exception("internal error planning request %s", request.request_id)
            timing["total"] = (time.perf_counter() - t0) * 1e3
            return codec.reply_for_exception(exc, request_id=request.request_id, timing_ms=timing)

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
                    f"the request gives no 'start' and no pose of object {request.object!r} "
                    "has been observed (no executor has published one, or the one that did has "
                    "left); give start.state or "
                    "start.pose, or run an executor that publishes the object's pose"
                )
            start = Endpoint(pose=observed_object_pose)
        localized: list[LocalizedPose] = []
        try:
            sources = [
                graph.index_of(s)
                for s in self._states_of(request.object, start, "start", localized)
            ]
        except (UnknownObject, UnknownState):
            raise
        except BatonError as exc:
            if request.start is not None:
                raise
            # the observed pose, not the request, is at fault: say so (its own code)
            raise InvalidObservation(
                f"the pose of {request.object!r} observed on execution/state cannot be a "
                f"start: {exc.message}; give 'start'"
            ) from exc
        targets = [
            graph.index_of(s)
            for s in self._states_of(request.object, request.target, "target", localized)
        ]
        excluded_arcs = set(excluded)
        for arc in request.exclude_arcs:
            excluded_arcs.add((graph.index_of(arc.source), graph.index_of(arc.target)))
        costs = layered(self.costs, request.costs)
        must_move = _must_move(
            start, request.target, self.tolerances, self._symmetries[request.object]
        )
        try:
            if len(sources) == 1 and len(targets) == 1:
                path = _search(
                    graph,
                    sources[0],
                    targets[0],
                    must_move=must_move,
                    costs=costs,
                    excluded=excluded_arcs,
                )
            else:  # a pose in overlapping workspaces: the cheapest plan from any of its states
                search = partial(
                    _search, graph, must_move=must_move, costs=costs, excluded=excluded_arcs
                )
                path = _cheapest(partial(search, s, t) for s in sources for t in targets)
        except NoPlan as exc:
            if self.database.derived is None:
                raise
            # where the missing chain of grasps went (outside trial: a cube that can never be
            # turned over, said at derive time only)
            raise NoPlan(
                f"{exc.message}; database {self.database.name!r} was derived by baton db "
                "derive, whose report (-v for every item) says which grasps, placements and "
                "transitions it dropped, and why"
            ) from exc
        states = [graph.state(n) for n in path.nodes]
        plan = construct(
            Plan,
            {
                "cost": path.cost,
                "states": states,
                "actions": simplify(graph, path, states),
                "cartesian": None,
                "filtered_arcs": [],
                "localized": localized,
            },
        )
        return SemanticResult(graph=graph, plan=plan, nodes=path.nodes)

    def _states_of(
        self,
        object_id: str,
        endpoint: Endpoint,
        which: Literal["start", "target"],
        localized: list[LocalizedPose],
    ) -> list[State]:
        """The endpoint's states: its state, or every state its pose is in (one per
        workspace containing it, preferred first); a pose localised just outside a workspace
        (then in that one only) joins ``localized``."""
        if endpoint.state is not None:
            return [endpoint.state]
        if endpoint.pose is None:  # the Endpoint model forbids it; a constructed one may not
            raise InvalidRequest("an endpoint needs a 'state' or a 'pose'")
        found = localize_candidates(self.database, object_id, endpoint.pose, self.tolerances)
        if found[0].outside_m > 0:
            localized.append(
                LocalizedPose(
                    endpoint=which,
                    state=found[0].state,
                    outside_m=found[0].outside_m,
                    tolerance_m=self.tolerances.workspace,
                )
            )
        return [f.state for f in found]

    def _obstacles(
        self, request: PlanRequest, observed: Mapping[str, Pose] | None
    ) -> dict[str, Pose]:
        """The request's obstacles, else the other observed objects the scene binds."""
        if request.obstacles is not None:
            return dict(request.obstacles)
        bound = self.cartesian.bound_objects if self.cartesian is not None else None
        return {
            k: v
            for k, v in (observed or {}).items()
            if k != request.object and (bound is None or k in bound)
        }

    # ------------------------------------------------------------------ backtracking
    def _plan_cartesian(
        self,
        request: PlanRequest,
        semantic: SemanticResult,
        observed: Pose | None,
        joints: dict[str, float] | None,
        obstacles: dict[str, Pose],
        *,
        deadline: float | None,
        cancel: threading.Event | None,
    ) -> Plan:
        """Convert semantic plans until one converts: each infeasible arc is filtered out of
        the graph and the search runs again (paper Sec. IV-E), at most ``max_rounds`` times."""
        stage = self.cartesian
        if stage is None:
            raise SceneMismatch(  # the deployment's fault, as the contract says
                "cartesian planning needs a scene: this planner was started without one "
                "(give --scene, e.g. --scene vito)"
            )
        if deadline is not None and time.monotonic() > deadline:
            raise PlanningTimeout("deadline passed before cartesian planning started")
        start_pose = request.start.pose if request.start is not None else observed
        graph = semantic.graph
        filtered: list[FilteredArc] = []
        excluded: set[tuple[int, int]] = set()
        on_path = set(zip(semantic.nodes, semantic.nodes[1:], strict=False))
        for known in stage.remembered_failures():
            pair = (graph.index_of(known.source), graph.index_of(known.target))
            if pair in on_path:
                excluded.add(pair)
                filtered.append(known.model_copy(update={"detail": known.detail + " (remembered)"}))
        result = semantic
        if excluded:
            result = self._replan(request, start_pose, excluded, filtered)
        rounds = RoundScratch()
        for _ in range(self.max_rounds):
            try:
                cartesian = stage.convert(
                    Conversion(
                        request=request,
                        plan=result.plan,
                        start_pose=start_pose,
                        target_pose=request.target.pose,
                        deadline=deadline,
                        cancel=cancel,
                        initial_joints=joints,
                        obstacles=obstacles,
                        rounds=rounds,
                    )
                )
            except ArcInfeasible as exc:
                arc = exc.arc
                log.info(
                    "filtered arc %s -> %s: %s (%s)", arc.source, arc.target, arc.reason, arc.detail
                )
                if arc.reason == "timeout" and cancel is not None and cancel.is_set():
                    # cancel is set only by the node's shutdown, past its grace: not the
                    # request's deadline, so not 'timeout' (another replica may plan it)
                    raise Unavailable(
                        "the planner is shutting down: planning stopped at "
                        f"{arc.source} -> {arc.target}; retry on another replica"
                    ) from exc
                if arc.reason == "timeout":
                    raise PlanningTimeout(
                        f"cartesian planning ran out of time at {arc.source} -> {arc.target}: "
                        f"{arc.detail}" + _listing(filtered)
                    ) from exc
                filtered.append(arc)
                excluded.add((graph.index_of(arc.source), graph.index_of(arc.target)))
                result = self._replan(request, start_pose, excluded, filtered)
                continue
            return result.plan.model_copy(
                update={"cartesian": cartesian, "filtered_arcs": filtered}
            )
        raise GeometricFailure(
            f"no semantic plan converted to a cartesian one in {self.max_rounds} rounds"
            + _listing(filtered)
        )

    def _replan(
        self,
        request: PlanRequest,
        start_pose: Pose | None,
        excluded: set[tuple[int, int]],
        filtered: list[FilteredArc],
    ) -> SemanticResult:
        try:
            return self.plan_semantic(
                request, observed_object_pose=start_pose, excluded=frozenset(excluded)
            )
        except NoPlan as exc:  # semantic plans there were, each infeasible: geometry's
            raise GeometricFailure(
                "no geometrically feasible plan: every semantic plan uses an infeasible arc"
                + _listing(filtered)
            ) from exc


LISTED_DETAIL_CHARS = 300
"""Of each filtered arc's detail, what a no-plan message quotes (the reply's plan, when
there is one, carries the whole)."""


def _listing(filtered: list[FilteredArc]) -> str:
    """The filtered arcs, each with its reason and why (outside trial: "(collision)" alone
    said nothing of what collided)."""
    if not filtered:
        return ""

    def why(a: FilteredArc) -> str:
        if not a.detail:
            return a.reason
        detail = a.detail
        if len(detail) > LISTED_DETAIL_CHARS:
            detail = detail[: LISTED_DETAIL_CHARS - 1] + "\u2026"
        return f"{a.reason}: {detail}"

    return "; filtered arcs: " + ", ".join(f"{a.source} -> {a.target} ({why(a)})" for a in filtered)


def _search(
    graph: SemanticGraph,
    source: int,
    target: int,
    *,
    must_move: bool,
    costs: CostModel | None,
    excluded: set[tuple[int, int]],
) -> SearchPath:
    """The shortest path, or the shortest cycle when both ends are one state but the object
    must still move (two places of one state)."""
    if source == target and must_move:
        return shortest_cycle(graph, source, costs=costs, excluded=excluded)
    return shortest_path(graph, source, target, costs=costs, excluded=excluded)


def _cheapest(searches: Iterable[Callable[[], SearchPath]]) -> SearchPath:
    """The cheapest path of ``searches`` (one per start and target state a pose is in), the
    first on a tie; NoPlan (the first search's) only when none finds a path."""
    best: SearchPath | None = None
    first_failure: NoPlan | None = None
    for search in searches:
        try:
            path = search()
        except NoPlan as exc:
            first_failure = first_failure or exc
            continue
        if best is None or path.cost < best.cost:
            best = path
    if best is None:
        assert first_failure is not None  # at least one search ran
        raise first_failure
    return best


def _must_move(
    start: Endpoint, target: Endpoint, tolerances: Tolerances, symmetry: Symmetry
) -> bool:
    """Both ends are poses of one state but different places (up to the object's
    ``symmetry``): the object must still move."""
    if start.pose is None or target.pose is None:
        return False
    return not same_place(start.pose, target.pose, tolerances, symmetry)
