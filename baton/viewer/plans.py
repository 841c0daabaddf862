"""Plans: the action list as a log, and for cartesian plans the object poses per state (start
blue, target red, as the paper's Fig. 3) and the end-effector paths from forward kinematics."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import rerun as rr

from baton.schemas.cartesian import CartesianPlan
from baton.schemas.common import State
from baton.schemas.wire import Action, Plan
from baton.viewer import colors, entities
from baton.viewer.kinematics import GeomSpec, SceneModel
from baton.viewer.scene import log_geoms, quaternion
from baton.viewer.timelines import at_wall

PATH_RADIUS = 0.004
"""Line radius of an end-effector path, metres."""
POSE_AXIS_LENGTH = 0.08


@dataclass(frozen=True)
class PlanMessage:
    """A plan as received on ``PREFIX/plans/*``, with what the viewer knows about it."""

    object_id: str
    plan: Plan
    level: str
    request_id: str | None = None
    planner_id: str | None = None
    timing_ms: Mapping[str, float] = field(default_factory=dict)

    @property
    def title(self) -> str:
        rid = f" {self.request_id}" if self.request_id else ""
        return f"{self.level} plan{rid} for {self.object_id!r}"


@dataclass(frozen=True)
class CartesianSummary:
    """What was drawn of a cartesian plan (the tests and the step log use it)."""

    object_poses: int
    path_points: dict[str, int]
    steps: int


def describe_action(index: int, action: Action) -> str:
    if action.kind == "move":
        between = [w for w in action.via if w not in (action.start.workspace, action.end.workspace)]
        via = " via " + ", ".join(between) if between else ""
        return (
            f"{index + 1}. move {action.start.end_effector} ({action.start.grasp}) "
            f"{action.start.workspace} -> {action.end.workspace}{via}  [cost {action.cost:g}]"
        )
    return (
        f"{index + 1}. {action.kind} in {action.start.workspace}: "
        f"{action.start.end_effector}:{action.start.grasp} -> "
        f"{action.end.end_effector}:{action.end.grasp}  [cost {action.cost:g}]"
    )


def log_plan_text(
    rec: rr.RecordingStream,
    message: PlanMessage,
    *,
    wall_time: float,
    sim_time: float | None = None,
) -> None:
    """The plan's header, its states and its simplified actions as log lines."""
    at_wall(rec, wall_time, sim_time)
    plan = message.plan
    timing = ", ".join(f"{k} {v:.1f} ms" for k, v in sorted(message.timing_ms.items()))
    header = (
        f"{message.title}: cost {plan.cost:g}, {len(plan.states)} states, "
        f"{len(plan.actions)} actions" + (f" ({timing})" if timing else "")
    )
    lines = [header, "states: " + " -> ".join(str(s) for s in plan.states)]
    lines += [describe_action(i, a) for i, a in enumerate(plan.actions)]
    for arc in plan.filtered_arcs:
        detail = f": {arc.detail}" if arc.detail else ""
        lines.append(f"filtered arc {arc.source} -> {arc.target} ({arc.reason}{detail})")
    for line in lines:
        level = "WARN" if line.startswith("filtered") else "INFO"
        rec.log(entities.LOG_PLANS, rr.TextLog(line, level=level))


def _pose_color(k: int, n: int) -> colors.Rgba:
    if k == 0:
        return colors.START
    if k == n - 1:
        return colors.TARGET
    return colors.INTERMEDIATE


def log_object_poses(
    rec: rr.RecordingStream,
    object_id: str,
    poses_path: str,
    plan: CartesianPlan,
    states: Sequence[State],
    geoms: Sequence[GeomSpec],
) -> int:
    """The object at each plan state's pose: the first blue, the last red, the others grey."""
    n = len(plan.object_poses)
    for k, pose in enumerate(plan.object_poses):
        path = f"{poses_path}/{k}"
        state = str(states[k]) if k < len(states) else f"pose {k}"
        label = "start: " if k == 0 else "target: " if k == n - 1 else f"{k}: "
        rec.log(
            path,
            rr.Transform3D(translation=pose.position, quaternion=quaternion(pose.quaternion_wxyz)),
            rr.TransformAxes3D(POSE_AXIS_LENGTH),
            rr.Points3D(
                [[0, 0, 0]],
                labels=[label + state],
                show_labels=k in (0, n - 1),
                colors=[_pose_color(k, n)],
                radii=[0.005],
            ),
        )
        log_geoms(rec, path, geoms, color=_pose_color(k, n), static=False)
    return n


def end_effector_paths(
    scene: SceneModel, plan: CartesianPlan
) -> tuple[dict[str, list[np.ndarray]], dict[str, list[str]]]:
    """World paths of each end-effector, one strip per step that moves it (by kinematics).

    Joint positions carry over between steps: each step starts from where the last left the
    robot, the first from ``plan.initial_joints``.
    """
    qpos = scene.qpos_with(plan.initial_joints)
    strips: dict[str, list[np.ndarray]] = {}
    labels: dict[str, list[str]] = {}
    for index, step in enumerate(plan.steps):
        if step.trajectory is None:
            continue
        rows = scene.trajectory_qpos(step.trajectory.joint_names, step.trajectory.positions, qpos)
        for ee in step.end_effectors:
            frame = scene.end_effector_frame(ee)
            if frame is None:
                continue
            strips.setdefault(ee, []).append(scene.frame_positions(rows, frame))
            labels.setdefault(ee, []).append(f"{index + 1}: {step.kind}")
        qpos = rows[-1]
    return strips, labels


def log_cartesian_plan(
    rec: rr.RecordingStream,
    message: PlanMessage,
    *,
    scene: SceneModel | None,
    object_geoms: Sequence[GeomSpec],
    end_effector_colors: Mapping[str, colors.Rgba],
    wall_time: float,
    sim_time: float | None = None,
) -> CartesianSummary:
    """Draw a cartesian plan in 3D and list its steps; replaces the object's previous plan."""
    plan = message.plan.cartesian
    assert plan is not None, "log_cartesian_plan needs a plan with a cartesian part"
    root = entities.plan_3d(message.object_id)
    at_wall(rec, wall_time, sim_time)
    rec.log(root, rr.Clear(recursive=True))
    n_poses = log_object_poses(
        rec, message.object_id, f"{root}/object_poses", plan, message.plan.states, object_geoms
    )
    points: dict[str, int] = {}
    if scene is not None:
        strips, labels = end_effector_paths(scene, plan)
        for ee, ee_strips in strips.items():
            color = end_effector_colors.get(ee, colors.PATH)
            rec.log(
                f"{root}/end_effector_paths/{entities.part(ee)}",
                rr.LineStrips3D(
                    ee_strips,
                    colors=[color] * len(ee_strips),
                    radii=[PATH_RADIUS] * len(ee_strips),
                    labels=labels[ee],
                    show_labels=False,
                ),
            )
            points[ee] = sum(len(s) for s in ee_strips)
    ends: dict[str, list[tuple[list[float], str]]] = {}
    for index, step in enumerate(plan.steps):
        for ee, pose in step.end_effector_poses.items():
            ends.setdefault(ee, []).append((list(pose.position), f"{index + 1}: {step.kind}"))
    for ee, items in ends.items():
        rec.log(
            f"{root}/end_effector_poses/{entities.part(ee)}",
            rr.Points3D(
                [p for p, _ in items],
                labels=[label for _, label in items],
                show_labels=False,
                colors=[end_effector_colors.get(ee, colors.PATH)] * len(items),
                radii=[0.008] * len(items),
            ),
        )
    for index, step in enumerate(plan.steps):
        traj = step.trajectory
        motion = (
            f"{len(traj.times)} samples over {traj.duration:.2f} s"
            if traj is not None
            else "no motion"
        )
        hands = ", ".join(f"{h.end_effector} -> {h.closure:g}" for h in step.hand)
        rec.log(
            entities.LOG_PLANS,
            rr.TextLog(
                f"  step {index + 1}/{len(plan.steps)} {step.kind} (action {step.action_index + 1}) "
                f"{'+'.join(step.end_effectors) or '-'}: {motion}"
                + (f"; hand {hands}" if hands else "")
                + (f"; holder {step.holder}" if step.holder else ""),
                level="INFO",
            ),
        )
    return CartesianSummary(object_poses=n_poses, path_points=points, steps=len(plan.steps))


def clear_cartesian_plan(
    rec: rr.RecordingStream, object_id: str, *, wall_time: float, sim_time: float | None = None
) -> None:
    """Take the object's cartesian plan out of the 3D view (a semantic plan replaced it: the
    graph and the 3D view showed two plans; outside trial)."""
    at_wall(rec, wall_time, sim_time)
    rec.log(entities.plan_3d(object_id), rr.Clear(recursive=True))
