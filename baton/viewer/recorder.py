"""What the viewer has logged so far, and how each kind of message is logged.

The :class:`Recorder` is the viewer without Zenoh: it takes schema objects, logs them with
the modules of this package, and remembers what it needs to put the next message in
context (the graph of each object, the end-effector colours, the scene). One thread calls
it (the node's logging thread); it is not thread-safe.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import rerun as rr

from baton.schemas.database import Database, Shape, WorkspaceRecord
from baton.schemas.execution import ExecutionEvent, ExecutionState
from baton.schemas.graph import GraphInfo
from baton.schemas.wire import PlanPublication, ServiceInfo
from baton.viewer import colors, entities
from baton.viewer.execution import ExecutionLogger, log_event
from baton.viewer.graph import (
    COLUMN_SPACING,
    GraphLayout,
    graph_width,
    log_graph,
    log_plan_on_graph,
)
from baton.viewer.kinematics import SceneModel
from baton.viewer.objects import object_geoms
from baton.viewer.plans import (
    CartesianSummary,
    PlanMessage,
    clear_cartesian_plan,
    log_cartesian_plan,
    log_plan_text,
)
from baton.viewer.presence import log_presence, log_service_info
from baton.viewer.scene import log_scene
from baton.viewer.timelines import SimClock, at_wall
from baton.viewer.workspaces import log_workspaces

log = logging.getLogger(__name__)

GraphSource = Callable[[str], GraphInfo | None]

EAGER_GRAPHS = 8
"""Objects whose graphs are drawn when a planner appears, before any plan (the others when
a plan of theirs comes)."""
EAGER_GRAPH_STATES = 2_000
"""Graphs of at most this many states are drawn so; larger ones wait for a plan."""
"""Gives the graph of an object (None when nobody can say)."""


@dataclass
class ObjectView:
    """What the viewer knows about one object."""

    graph: GraphInfo
    layout: GraphLayout
    database_version: str | None
    end_effector_colors: dict[str, colors.Rgba]


@dataclass
class RecorderStats:
    plans: int = 0
    """Distinct plans logged (the semantic and cartesian publications of one plan count once)."""
    cartesian_plans: int = 0
    events: int = 0
    state_frames: int = 0
    state_frames_unchanged: int = 0
    notes: int = 0
    last_cartesian: CartesianSummary | None = None
    graphs: dict[str, int] = field(default_factory=dict)
    """Nodes logged per object graph."""


def _plan_key(publication: PlanPublication) -> tuple[object, ...]:
    plan = publication.plan
    return (
        publication.planner_id,
        publication.request_id,
        publication.object,
        plan.cost,
        tuple(str(s) for s in plan.states),
    )


class Recorder:
    def __init__(
        self,
        rec: rr.RecordingStream,
        *,
        scene: SceneModel | None = None,
        database: Database | None = None,
        graph_source: GraphSource | None = None,
    ) -> None:
        self.rec = rec
        self.scene = scene
        self.database = database
        self.graph_source = graph_source
        self.objects: dict[str, ObjectView] = {}
        self.stats = RecorderStats()
        self._workspaces_logged = False
        self._last_plan_key: tuple[object, ...] | None = None
        self._graph_x: dict[str, float] = {}
        self._sim_clock = SimClock()
        self._next_graph_x = 0.0
        self._execution = ExecutionLogger(rec, scene)

    # ------------------------------------------------------------------ start
    def start(self) -> None:
        """Log what is known before any message: the scene, and the database's workspaces."""
        if self.scene is not None:
            log_scene(self.rec, self.scene)
        if self.database is not None:
            self._log_workspaces(self.database.workspaces)
        self.note(
            "viewer started"
            + (f" with scene {self.scene.name!r}" if self.scene else " without a scene")
            + (f" and database {self.database.name!r}" if self.database else ""),
        )

    def set_scene(self, scene: SceneModel) -> None:
        """Use a scene learnt later (e.g. from the planner's info)."""
        self.scene = scene
        self._execution = ExecutionLogger(self.rec, scene, dict(self._execution.object_geoms))
        log_scene(self.rec, scene)

    def _log_workspaces(self, workspaces: Sequence[WorkspaceRecord]) -> None:
        if log_workspaces(self.rec, workspaces):
            self._workspaces_logged = True

    def note(self, text: str, *, level: str = "INFO", wall_time: float | None = None) -> None:
        """A line in the viewer's own log (``log/viewer``)."""
        at_wall(self.rec, time.time() if wall_time is None else wall_time)
        self.rec.log(entities.LOG_VIEWER, rr.TextLog(text, level=level))
        self.stats.notes += 1

    # ------------------------------------------------------------------ graphs
    def _object_shape(self, object_id: str, graph: GraphInfo | None) -> Shape | None:
        if graph is not None and graph.object_shape is not None:
            return graph.object_shape
        if self.database is not None:
            for o in self.database.objects:
                if o.id == object_id:
                    return o.shape
        return None

    def show_graph(
        self,
        graph: GraphInfo,
        *,
        database_version: str | None = None,
        wall_time: float | None = None,
    ) -> ObjectView:
        # Each object's graph gets its own place, right of the ones shown before.
        x_offset = self._graph_x.get(graph.object)
        if x_offset is None:
            x_offset = self._next_graph_x
        layout = log_graph(self.rec, graph, x_offset=x_offset)
        self._graph_x[graph.object] = x_offset
        self._next_graph_x = max(
            self._next_graph_x, x_offset + graph_width(layout) + 2 * COLUMN_SPACING
        )
        if graph.workspaces and not self._workspaces_logged:
            self._log_workspaces(graph.workspaces)
        ee_colors = colors.end_effector_colors(
            [(n.state.end_effector, n.movable) for n in graph.nodes]
        )
        view = ObjectView(graph, layout, database_version, ee_colors)
        self.objects[graph.object] = view
        self._execution.object_geoms[graph.object] = object_geoms(
            graph.object, self.scene, self._object_shape(graph.object, graph)
        )
        self.stats.graphs[graph.object] = len(graph.nodes)
        self.note(
            f"graph of {graph.object!r} from database {graph.database!r}: "
            f"{len(graph.nodes)} states, {len(graph.arcs)} arcs",
            wall_time=wall_time,
        )
        return view

    def _view_for(
        self, object_id: str, database_version: str | None, wall_time: float
    ) -> ObjectView | None:
        view = self.objects.get(object_id)
        stale = (
            view is not None
            and database_version is not None
            and view.database_version is not None
            and view.database_version != database_version
        )
        if view is not None and not stale:
            return view
        if self.graph_source is None:
            return view
        graph = self.graph_source(object_id)
        if graph is None:
            self.note(
                f"no graph for object {object_id!r}: the plan is logged without it",
                level="WARN",
                wall_time=wall_time,
            )
            return view
        return self.show_graph(graph, database_version=database_version, wall_time=wall_time)

    # ------------------------------------------------------------------ messages
    def on_plan(self, publication: PlanPublication, *, wall_time: float) -> None:
        message = PlanMessage(
            object_id=publication.object,
            plan=publication.plan,
            level=publication.level,
            request_id=publication.request_id,
            planner_id=publication.planner_id,
        )
        view = self._view_for(publication.object, publication.database_version, wall_time)
        # A cartesian plan is published twice, on plans/semantic without its cartesian part
        # and on plans/cartesian whole: its states and actions are logged once.
        key = _plan_key(publication)
        sim = self._sim_clock.now()  # a plan is shown on sim_time from when it arrived
        if key != self._last_plan_key:
            self._last_plan_key = key
            log_plan_text(self.rec, message, wall_time=wall_time, sim_time=sim)
            if view is not None and publication.plan.states:
                log_plan_on_graph(
                    self.rec,
                    publication.object,
                    view.layout,
                    publication.plan.states,
                    publication.plan.filtered_arcs,
                    wall_time=wall_time,
                    sim_time=sim,
                )
            if publication.level == "semantic":  # no cartesian part to come: the 3D one goes
                clear_cartesian_plan(
                    self.rec, publication.object, wall_time=wall_time, sim_time=sim
                )
            self.stats.plans += 1
        if publication.plan.cartesian is not None:
            shape = self._object_shape(publication.object, view.graph if view else None)
            summary = log_cartesian_plan(
                self.rec,
                message,
                scene=self.scene,
                object_geoms=object_geoms(publication.object, self.scene, shape),
                end_effector_colors=view.end_effector_colors if view else {},
                wall_time=wall_time,
                sim_time=sim,
            )
            self.stats.cartesian_plans += 1
            self.stats.last_cartesian = summary

    def _sim_time(self, sim_time: float, wall_time: float) -> float:
        shown, restarted = self._sim_clock.map(sim_time)
        if restarted:
            self.note(
                f"the executor's clock restarted at {sim_time:.2f} s (a reset): episode "
                f"{self._sim_clock.episode} is shown from sim_time {shown:.2f} s",
                wall_time=wall_time,
            )
        return shown

    def on_states(self, states: Sequence[ExecutionState]) -> None:
        shown = [self._sim_time(s.sim_time, s.wall_time) for s in states]
        logged = self._execution.log_states(states, shown)
        self.stats.state_frames += logged
        self.stats.state_frames_unchanged += len(states) - logged

    def on_event(self, event: ExecutionEvent, *, wall_time: float) -> None:
        # An event without a simulation time (0, the default) is shown at the latest one.
        if event.sim_time > 0:
            shown = self._sim_time(event.sim_time, event.wall_time or wall_time)
        else:
            shown = self._sim_clock.now()
        log_event(self.rec, event, received_wall_time=wall_time, sim_time=shown)
        self.stats.events += 1

    def on_presence(self, key: str, alive: bool, *, wall_time: float) -> None:
        log_presence(self.rec, key, alive, wall_time=wall_time)

    def on_service_info(self, info: ServiceInfo, *, wall_time: float) -> None:
        log_service_info(self.rec, info, wall_time=wall_time)
        # the graphs of what the planner serves, before any plan: a viewer started late, or
        # restarted, drew no graph and no workspaces until the next plan (outside trial)
        for obj in info.objects[:EAGER_GRAPHS]:
            if obj.id not in self.objects and obj.states <= EAGER_GRAPH_STATES:
                self._view_for(obj.id, info.database_version, wall_time)
