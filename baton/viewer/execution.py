"""The execution: robot links, object poses, joint and hand scalars over simulation time,
and the executor's events as a log with failures in red."""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import rerun as rr

from baton.schemas.execution import EventKind, ExecutionEvent, ExecutionState
from baton.viewer import colors, entities
from baton.viewer.kinematics import GeomSpec, SceneModel
from baton.viewer.scene import log_body_columns, log_geoms, xyzw
from baton.viewer.timelines import at_sim, columns

log = logging.getLogger(__name__)

FAILURES: frozenset[EventKind] = frozenset({"step_failed", "plan_failed", "plan_rejected", "error"})
WARNINGS: frozenset[EventKind] = frozenset({"replan_requested", "stopped"})


def event_level(kind: EventKind) -> str:
    if kind in FAILURES:
        return "ERROR"
    if kind in WARNINGS:
        return "WARN"
    return "INFO"


def describe_event(event: ExecutionEvent) -> str:
    where = []
    if event.plan_id:
        where.append(f"plan {event.plan_id}")
    if event.step_index is not None:
        where.append(
            f"step {event.step_index + 1}" + (f" ({event.step_kind})" if event.step_kind else "")
        )
    if event.attempt:
        where.append(f"attempt {event.attempt}")
    text = event.kind.replace("_", " ")
    if event.reason is not None:
        text += f" ({event.reason.replace('_', ' ')})"
    if where:
        text += " [" + ", ".join(where) + "]"
    if event.message:
        text += f": {event.message}"
    return text


def log_event(
    rec: rr.RecordingStream,
    event: ExecutionEvent,
    *,
    received_wall_time: float,
    sim_time: float | None = None,
) -> None:
    """An executor event as a log line at its simulation time (``sim_time`` when the
    timeline shows it elsewhere, see ``timelines.SimClock``); a failure also marks the
    object's pose in 3D."""
    wall = event.wall_time if event.wall_time > 0 else received_wall_time
    at_sim(rec, event.sim_time if sim_time is None else sim_time, wall)
    level = event_level(event.kind)
    color = colors.FAILURE if level == "ERROR" else colors.WARNING if level == "WARN" else None
    rec.log(entities.LOG_EVENTS, rr.TextLog(describe_event(event), level=level, color=color))
    if level == "ERROR" and event.object_pose is not None:
        rec.log(
            f"{entities.EVENTS_3D}/failures",
            rr.Points3D(
                [event.object_pose.position],
                colors=[colors.FAILURE],
                radii=[0.03],
                labels=[describe_event(event)],
            ),
        )


STILL = 1e-6
"""Radians, metres and quaternion components: a frame that moves nothing by more than this
from the last one logged is not logged again (what is shown stays: Rerun shows the latest)."""


def _still(a: ExecutionState, b: ExecutionState) -> bool:
    """Nothing in ``b`` moved by more than :data:`STILL` from ``a`` (same joints)."""
    if a.hands.keys() != b.hands.keys() or a.objects.keys() != b.objects.keys():
        return False
    if (a.plan_id, a.step_index) != (b.plan_id, b.step_index):
        return False
    if any(abs(x - y) > STILL for x, y in zip(a.joint_positions, b.joint_positions, strict=False)):
        return False
    if any(abs(a.hands[h] - b.hands[h]) > STILL for h in a.hands):
        return False
    for name, pose in a.objects.items():
        other = b.objects[name]
        pairs = zip(
            (*pose.position, *pose.quaternion_wxyz),
            (*other.position, *other.quaternion_wxyz),
            strict=True,
        )
        if any(abs(x - y) > STILL for x, y in pairs):
            return False
    return True


@dataclass
class ExecutionLogger:
    """Logs batches of :class:`ExecutionState` frames with columnar calls (one per entity).

    Objects the scene has as bodies move those bodies; other objects are drawn at
    ``world/objects/<id>`` with their database shapes (``object_geoms``).
    """

    rec: rr.RecordingStream
    scene: SceneModel | None
    object_geoms: dict[str, Sequence[GeomSpec]] = field(default_factory=dict)
    frames_logged: int = 0
    _last: dict[tuple[str, ...], ExecutionState] = field(default_factory=dict)
    _series_named: set[str] = field(default_factory=set)
    _objects_drawn: set[str] = field(default_factory=set)
    _unknown_joints_reported: set[str] = field(default_factory=set)

    def log_states(
        self, states: Sequence[ExecutionState], sim_times: Sequence[float] | None = None
    ) -> int:
        """Log frames; ``sim_times`` (one per frame) places them on the timeline instead of
        their own ``sim_time`` (see ``timelines.SimClock``). A frame in which nothing moved
        from the last one logged (:func:`_still`: an idle cell publishes the same state 30
        times a second, for hours) is not logged again. Returns how many were logged."""
        if not states:
            return 0
        shown = [s.sim_time for s in states] if sim_times is None else list(sim_times)
        by_joints: dict[tuple[str, ...], list[tuple[ExecutionState, float]]] = {}
        for s, t in zip(states, shown, strict=True):
            names = tuple(s.joint_names)
            last = self._last.get(names)
            if last is not None and _still(last, s):
                continue
            self._last[names] = s
            by_joints.setdefault(names, []).append((s, t))
        logged = 0
        for names, pairs in by_joints.items():
            self._log_group(list(names), [s for s, _ in pairs], [t for _, t in pairs])
            logged += len(pairs)
        self.frames_logged += logged
        return logged

    def _log_group(
        self, names: list[str], group: list[ExecutionState], sim_times: list[float]
    ) -> None:
        times = columns(sim_times, [s.wall_time for s in group])
        values = np.array([s.joint_positions for s in group], dtype=np.float64).reshape(
            len(group), len(names)
        )
        for j, name in enumerate(names):
            path = entities.joint(name)
            if path not in self._series_named:
                self.rec.log(path, rr.SeriesLines(names=[name]), static=True)
                self._series_named.add(path)
            self.rec.send_columns(
                path, indexes=times, columns=rr.Scalars.columns(scalars=values[:, j])
            )
        hand_ids = sorted({h for s in group for h in s.hands})
        for ee in hand_ids:
            rows = [k for k, s in enumerate(group) if ee in s.hands]
            self.rec.send_columns(
                entities.hand(ee),
                indexes=columns([sim_times[k] for k in rows], [group[k].wall_time for k in rows]),
                columns=rr.Scalars.columns(scalars=[group[k].hands[ee] for k in rows]),
            )
        if self.scene is not None:
            unknown = [
                n
                for n in self.scene.unknown_joints(names)
                if n not in self._unknown_joints_reported
            ]
            if unknown:
                log.warning(
                    "scene %r has no joints %s; they are plotted, not drawn",
                    self.scene.name,
                    unknown,
                )
                self._unknown_joints_reported.update(unknown)
            bodies = list(self.scene.moving_bodies)
            if bodies:
                poses = self.scene.body_poses(self.scene.trajectory_qpos(names, values), bodies)
                log_body_columns(self.rec, bodies, poses.positions, poses.quats_wxyz, times)
        self._log_objects(group, sim_times)

    def _log_objects(self, group: list[ExecutionState], sim_times: list[float]) -> None:
        object_ids = sorted({o for s in group for o in s.objects})
        for object_id in object_ids:
            picked = [k for k, s in enumerate(group) if object_id in s.objects]
            rows = [group[k] for k in picked]
            body = self.scene.object_body(object_id) if self.scene is not None else None
            if body is not None:
                path = entities.scene_body(body)
            else:
                path = f"{entities.WORLD}/objects/{entities.part(object_id)}"
                if object_id not in self._objects_drawn:
                    log_geoms(self.rec, path, self.object_geoms.get(object_id, ()))
                    self._objects_drawn.add(object_id)
            poses = [s.objects[object_id] for s in rows]
            self.rec.send_columns(
                path,
                indexes=columns([sim_times[k] for k in picked], [s.wall_time for s in rows]),
                columns=rr.Transform3D.columns(
                    translation=[p.position for p in poses],
                    quaternion=[xyzw(p.quaternion_wxyz) for p in poses],
                ),
            )
