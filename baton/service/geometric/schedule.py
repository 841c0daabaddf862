"""Simultaneous motions: steps of different hands that do not depend on each other run at
once, merged into one multi-hand step.

The conversion builds a cartesian plan one step after another. This scheduler walks it in
order and lets a step start alongside the steps before it (a *group*) when

* it is a motion (picks, closes, opens and handoffs order the holder and stay alone),
* it is independent of every step of the group it does not follow on the same hands
  (``step_effects.independent``: no shared hand or joint, at most one of them involves the
  object: a hand that neither holds it nor is about to touch it may move meanwhile, or only
  one of them changes it and neither touches it: a receiver may move to the handoff while
  the giver brings the object there), and
* a joint collision check of the merged motion allows it: the robot's validity check,
  sampled along the merged trajectories at the planner's resolution (spaced per link, as
  ``motion.densify`` does, and checked in bisection order), with the object where the step
  that changes it has it (attached to the hand holding it, or resting).

Steps of the same hands in a group run one after another (a *chain*; a lift, after which
the executor checks the grasp more tightly, ends its chain); a chain that collides when it
starts with the group may start a little later (after a share of the group's duration,
``DELAYS``), still overlapping the rest. The group is one :class:`CartesianStep` over the
union of its joints on one time grid, a chain held at its start before it starts and at
its end once it is done. After a group every arm is where the plan, run sequentially,
leaves it, so the steps that follow were checked in the situation they run in; a park that
would block another arm's motion fails the joint check and stays sequential. The merged
step keeps the final holder and object pose of its last step and the kind (and action) of
the step that changes the object (else of the one that involves it), so the executor and
its monitor run it unchanged, and says when that step's motion starts in it
(``kind_start_s``: a lower after its carry), where the executor measures the object.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from baton.schemas.cartesian import CartesianPlan, CartesianStep, JointTrajectory
from baton.schemas.common import Pose
from baton.schemas.limits import MAX_WAYPOINTS
from baton.service.geometric.motion import bisection_order, segment_steps, sweep_weights
from baton.service.geometric.robot import RobotModel, Vector
from baton.service.geometric.step_effects import (
    StepEffect,
    independent,
    shares,
    step_effects,
)
from baton.transforms import Matrix, from_pose

log = logging.getLogger(__name__)

__all__ = ["DELAYS", "MergedMotion", "ScheduleStats", "merge_chains", "schedule_plan"]

_EPS_S = 1e-9
CHECKPOINTS = frozenset({"lift"})
"""Steps after which the executor checks the grasp more tightly: they end their chain, so a
merge never skips that check (a lift may still run beside another hand's motion)."""
DELAYS = (0.0, 0.25, 0.5, 0.75)
"""Shares of a group's duration after which a new chain may start when starting at once
collides (a later start still overlaps the rest of the group)."""


@dataclass(frozen=True)
class ScheduleStats:
    steps_before: int
    steps_after: int
    groups: int
    """Merged steps (each of two steps or more)."""
    rejected: int
    """Merges the joint collision check refused."""
    checks: int
    """Configurations the joint collision checks visited."""
    duration_before_s: float
    duration_after_s: float
    time_s: float


@dataclass(frozen=True)
class MergedMotion:
    """Chains of steps on one time grid: ``positions[k]`` holds ``joint_names`` at ``times[k]``."""

    joint_names: list[str]
    times: Vector
    positions: Vector
    intervals: dict[int, tuple[float, float]]
    """Each member step's start and end on the grid."""

    def active(self, chain: Sequence[int], t: float) -> int:
        """The member of ``chain`` running at ``t`` (the last one once the chain is done)."""
        for m in chain:
            if t <= self.intervals[m][1] + _EPS_S:
                return m
        return chain[-1]


def merge_chains(
    steps: Sequence[CartesianStep],
    chains: Sequence[Sequence[int]],
    q_before: dict[str, float],
    offsets: Sequence[float] | None = None,
) -> MergedMotion:
    """The chains' trajectories side by side from ``q_before``, chain ``c`` starting at
    ``offsets[c]`` seconds (0 for all by default) and holding still before."""
    names: list[str] = []
    samples: dict[str, tuple[list[float], list[float]]] = {}
    intervals: dict[int, tuple[float, float]] = {}
    for c, chain in enumerate(chains):
        chain_joints: list[str] = []
        for m in chain:
            traj = steps[m].trajectory
            assert traj is not None  # only motions are merged
            chain_joints += [j for j in traj.joint_names if j not in chain_joints]
        names += chain_joints
        t0 = 0.0 if offsets is None else float(offsets[c])
        for j in chain_joints:
            samples[j] = ([0.0, t0], [q_before[j], q_before[j]])
        for m in chain:
            traj = steps[m].trajectory
            assert traj is not None
            ts = np.asarray(traj.times, dtype=np.float64) - traj.times[0]
            columns = dict(zip(traj.joint_names, np.asarray(traj.positions).T, strict=True))
            for j in chain_joints:
                xs, ys = samples[j]
                if j in columns:
                    xs += (t0 + ts).tolist()
                    ys += columns[j].tolist()
                else:
                    xs.append(t0 + float(ts[-1]))
                    ys.append(ys[-1])
            intervals[m] = (t0, t0 + float(ts[-1]))
            t0 += float(ts[-1])
    grid = np.unique(np.round(np.concatenate([samples[j][0] for j in names]), 9))
    positions = np.stack([np.interp(grid, *samples[j]) for j in names], axis=1)
    return MergedMotion(names, grid, positions, intervals)


@dataclass(frozen=True)
class _Group:
    """Chains of steps (each of one set of hands, run in order) and when each chain starts."""

    chains: list[list[int]]
    offsets: list[float]

    def ends(self, steps: Sequence[CartesianStep]) -> list[float]:
        return [
            offset + sum(_duration(steps[m]) for m in chain)
            for chain, offset in zip(self.chains, self.offsets, strict=True)
        ]

    @property
    def members(self) -> list[int]:
        return sorted(m for chain in self.chains for m in chain)


class _Scheduler:
    def __init__(
        self,
        robot: RobotModel,
        steps: Sequence[CartesianStep],
        effects: Sequence[StepEffect],
        q_at: Sequence[dict[str, float]],
        resolution: float,
        dt: float,
        delays: Sequence[float],
        per_link: bool = True,
    ) -> None:
        self.robot, self.steps, self.effects, self.q_at = robot, steps, effects, q_at
        self.resolution, self.dt, self.delays = resolution, dt, tuple(delays)
        self.per_link = per_link
        self.rejected = 0
        self.checks = 0

    def run(self) -> tuple[list[CartesianStep], int]:
        out: list[CartesianStep] = []
        groups = 0
        i = 0
        while i < len(self.steps):
            group = self._group_from(i)
            if len(group.chains) < 2:
                out.append(self.steps[i])
                i += 1
                continue
            out.append(self._merged_step(group))
            groups += 1
            i = group.members[-1] + 1
        return out, groups

    def _group_from(self, i: int) -> _Group:
        """The longest group of steps i, i+1, ... the rules and the joint check allow.

        Steps of hands already in the group extend their chain (tentatively while the group
        has one chain only); a step of other hands starts a chain, at once or, when that
        collides, a little later (``delays``: shares of the group's duration)."""
        effects = self.effects
        group = accepted = _Group([[i]], [0.0])
        if not effects[i].mergeable:
            return group
        for j in range(i + 1, len(self.steps)):
            e = effects[j]
            if not e.mergeable:
                break
            chains = group.chains
            touching = [
                c for c, chain in enumerate(chains) if any(shares(effects[m], e) for m in chain)
            ]
            if len(touching) > 1:
                break
            own = touching[0] if touching else None
            others = [m for c, chain in enumerate(chains) if c != own for m in chain]
            if not all(independent(effects[m], e) for m in others):
                break
            if own is not None:
                if self.steps[chains[own][-1]].kind in CHECKPOINTS:
                    break
                extended = [[*chain, j] if c == own else chain for c, chain in enumerate(chains)]
                candidate = _Group(extended, group.offsets)
                if len(chains) >= 2:
                    ends = group.ends(self.steps)
                    if ends[own] + _EPS_S >= max(ends):
                        break  # no gain: it would end after the group
                    if not self._allowed(candidate):
                        self.rejected += 1
                        break
                    accepted = candidate
                group = candidate
                continue
            started = self._start_chain(group, j)
            if started is None:
                self.rejected += 1
                break
            group = accepted = started
        return accepted

    def _start_chain(self, group: _Group, j: int) -> _Group | None:
        """The group with step ``j`` starting a chain of its own, at the earliest delay the
        joint check allows, or None."""
        duration = max(group.ends(self.steps))
        delays = sorted({round(duration * share / self.dt) * self.dt for share in self.delays})
        for delay in delays:
            if delay >= duration - _EPS_S:
                break
            candidate = _Group([*group.chains, [j]], [*group.offsets, delay])
            if self._allowed(candidate):
                return candidate
        return None

    def _allowed(self, group: _Group) -> bool:
        """The joint collision check of the merged motion."""
        first = group.members[0]
        motion = merge_chains(self.steps, group.chains, self.q_at[first], group.offsets)
        if motion.times.size > MAX_WAYPOINTS:
            return False
        involved = [c for c in group.chains if any(self.effects[m].involves for m in c)]
        changing = [c for c in involved if any(self.effects[m].changes for m in c)]
        reference = (changing or involved or group.chains)[0]
        checks: dict[int, Callable[[Vector], bool]] = {}
        weights = self._weights(motion.joint_names, group) if self.per_link else None
        samples = _samples(motion.times, motion.positions, self.resolution, weights)
        for i in bisection_order(len(samples)):
            t, q = samples[i]
            m = motion.active(reference, t)
            check = checks.get(m)
            if check is None:
                placement = self.effects[m].placement
                check = self.robot.validity(self.q_at[first], motion.joint_names, placement)
                checks[m] = check
            self.checks += 1
            if not check(q):
                log.debug("steps %s stay sequential: collision at t=%.2f s", group.chains, t)
                return False
        return True

    def _weights(self, joints: Sequence[str], group: _Group) -> Vector:
        """Each joint's sweep radius, the largest over the placements of the group's steps
        (the object held or not), over the largest of all: the check spacing of
        ``motion.densify``."""
        return sweep_weights(
            np.max(
                [self.robot.sweep_radii(joints, self.effects[m].placement) for m in group.members],
                axis=0,
            )
        )

    def _merged_step(self, group: _Group) -> CartesianStep:
        members = group.members
        motion = merge_chains(self.steps, group.chains, self.q_at[members[0]], group.offsets)
        last = self.steps[members[-1]]
        involving = [m for m in members if self.effects[m].involves]
        changing = [m for m in involving if self.effects[m].changes]
        p = (changing or involving)[-1] if involving else members[-1]
        primary = self.steps[p]
        hands: list[str] = []
        poses: dict[str, Pose] = {}
        for m in members:
            hands += [h for h in self.steps[m].end_effectors if h not in hands]
            poses |= self.steps[m].end_effector_poses
        return CartesianStep(
            kind=primary.kind,
            action_index=primary.action_index,
            end_effectors=hands,
            trajectory=JointTrajectory(
                joint_names=motion.joint_names,
                times=motion.times.tolist(),
                positions=motion.positions.tolist(),
            ),
            hand=[],
            holder=last.holder,
            expected_object_pose=last.expected_object_pose,
            end_effector_poses=poses,
            kind_start_s=round(motion.intervals[p][0], 9),
        )


def schedule_plan(
    plan: CartesianPlan,
    robot: RobotModel,
    *,
    holder: str | None,
    object_id: str,
    resolution: float,
    dt: float = 0.02,
    delays: Sequence[float] = DELAYS,
    per_link: bool = True,
) -> tuple[CartesianPlan, ScheduleStats]:
    """The plan with independent steps merged; ``holder`` holds the object at the start.

    ``resolution``: the joint-space step (radians) of the joint collision check; ``dt``: the
    trajectories' sampling period, to which a delayed chain's start is rounded; ``delays``:
    the shares of a group's duration a new chain may start after (``DELAYS``); ``per_link``:
    the check's spacing scaled per joint by its sweep radius (``motion.densify``), else
    ``resolution`` radians for every joint."""
    if not (resolution > 0.0 and dt > 0.0):
        raise ValueError(f"resolution and dt must be > 0, got {resolution} and {dt}")
    if not all(0.0 <= share < 1.0 for share in delays):
        raise ValueError(f"delays are shares of a group's duration in [0, 1), got {delays}")
    started = time.perf_counter()
    steps = plan.steps
    T_start: Matrix = from_pose(plan.object_poses[0])
    effects = step_effects(
        robot,
        steps,
        initial_joints=plan.initial_joints,
        T_world_object=T_start,
        holder=holder,
        object_id=object_id,
    )
    q = dict(robot.home()) | dict(plan.initial_joints)
    q_at: list[dict[str, float]] = []
    for step in steps:
        q_at.append(dict(q))
        if step.trajectory is not None:
            q |= dict(zip(step.trajectory.joint_names, step.trajectory.positions[-1], strict=True))
    scheduler = _Scheduler(robot, steps, effects, q_at, resolution, dt, delays, per_link)
    scheduled, groups = scheduler.run()
    out = plan.model_copy(update={"steps": scheduled})
    stats = ScheduleStats(
        steps_before=len(steps),
        steps_after=len(scheduled),
        groups=groups,
        rejected=scheduler.rejected,
        checks=scheduler.checks,
        duration_before_s=plan.duration,
        duration_after_s=out.duration,
        time_s=time.perf_counter() - started,
    )
    log.info(
        "simultaneous motions: %d -> %d steps (%d merged, %d refused by the joint check), "
        "%.2f -> %.2f s of motion, scheduled in %.1f ms",
        stats.steps_before,
        stats.steps_after,
        stats.groups,
        stats.rejected,
        stats.duration_before_s,
        stats.duration_after_s,
        stats.time_s * 1e3,
    )
    return out, stats


def _duration(step: CartesianStep) -> float:
    return step.trajectory.duration if step.trajectory is not None else 0.0


def _samples(
    times: Vector, positions: Vector, resolution: float, weights: Vector | None = None
) -> list[tuple[float, Vector]]:
    """Configurations every ``resolution`` (joint-space Euclidean, each joint scaled by its
    ``weights`` entry if given) along the merged motion, with their times; the grid's own
    points included."""
    out = [(float(times[0]), positions[0])]
    for k in range(len(times) - 1):
        a, b = positions[k], positions[k + 1]
        n = segment_steps(a, b, resolution, weights)
        for s in range(1, n + 1):
            f = s / n
            out.append((float(times[k] + f * (times[k + 1] - times[k])), a + f * (b - a)))
    return out
