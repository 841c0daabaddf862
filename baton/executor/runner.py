"""Running one cartesian step in the simulation.

The arm joints of the step's trajectory follow it through their position actuators: the
trajectory is interpolated at every physics step (``baton/executor/trajectory.py``); the
other arm joints keep their targets. Each hand command ramps that hand's actuator from its
current closure to the commanded one (a smooth step) over the step's motion, or over
``HAND_TIME_S`` when the step has no motion or a shorter one. Then the targets are held for
``SETTLE_S`` so that contacts settle before the monitor looks. A push (failure injection)
can be applied to the object during the step. The servo's offsets (``servo.py``) are added
to the trajectory; those of a correction measured while the step runs (:class:`Later`: a
merged step's lower after its carry) from the moment it is measured.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from baton.executor.servo import Correction
from baton.executor.sim import Simulation
from baton.executor.trajectory import SampledTrajectory
from baton.schemas.cartesian import CartesianStep
from baton.schemas.execution import FailureInjection

HAND_TIME_S = 0.6
"""Shortest time a hand takes to open or close."""
SETTLE_S = 0.25
"""Time the targets are held after a step before it is checked."""


@dataclass(frozen=True)
class StepTiming:
    motion_s: float
    hand_s: float
    settle_s: float

    @property
    def total_s(self) -> float:
        return max(self.motion_s, self.hand_s) + self.settle_s


@dataclass
class Later:
    """A correction measured ``at_s`` seconds into the step's motion, when the motion its kind
    names starts (``CartesianStep.kind_start_s``), and ramped in over the rest of the motion;
    the correction given to :func:`run_step` then covers the motions before it. ``made``: what
    ``measure`` gave, once the step got there."""

    at_s: float
    measure: Callable[[], Correction | None]
    made: Correction | None = None


def step_timing(step: CartesianStep, settle_s: float = SETTLE_S) -> StepTiming:
    motion = step.trajectory.duration if step.trajectory is not None else 0.0
    hand = max(motion, HAND_TIME_S) if step.hand else 0.0
    return StepTiming(motion, hand, settle_s)


def _smoothstep(x: float) -> float:
    x = min(1.0, max(0.0, x))
    return x * x * (3.0 - 2.0 * x)


def run_step(
    sim: Simulation,
    step: CartesianStep,
    object_id: str,
    *,
    between: Callable[[], bool],
    injection: FailureInjection | None = None,
    settle_s: float = SETTLE_S,
    correction: Correction | None = None,
    later: Later | None = None,
) -> bool:
    """Run the step's motion, hand commands and settling; False if ``between`` stopped it.
    ``correction``: joint offsets added to the trajectory (``servo.py``), ramped over it, or
    with ``later`` over its first ``later.at_s`` seconds, ``later``'s over the rest."""
    timing = step_timing(step, settle_s)
    dt = sim.timestep
    n = max(1, round(timing.total_s / dt))
    ts = (np.arange(n, dtype=np.float64) + 1.0) * dt
    arm_rows: np.ndarray | None = None
    planned: np.ndarray | None = None
    actuators = np.zeros(0, dtype=np.int64)
    span = 0.0
    if step.trajectory is not None:
        traj = SampledTrajectory.from_wire(step.trajectory)
        actuators = sim.index.joint_actuators(traj.joint_names)
        arm_rows = traj.sample(ts)
        span = traj.duration
        if later is not None:
            later.at_s = min(max(later.at_s, 0.0), span)
            planned = arm_rows.copy()
        if correction is not None:
            lead = later.at_s if later is not None else span
            arm_rows += correction.over(ts / lead if lead > 0 else np.ones_like(ts))
    pending = later if arm_rows is not None else None
    hands = [
        (
            sim.index.hand(cmd.end_effector).end_effector,
            sim.hand_closure(cmd.end_effector),
            cmd.closure,
        )
        for cmd in step.hand
    ]
    push_from = push_to = -1.0
    if injection is not None:
        push_from = injection.at_fraction * max(timing.motion_s, timing.hand_s)
        push_to = push_from + injection.duration_s
    force = np.asarray(injection.force if injection else (0.0, 0.0, 0.0), dtype=float)
    point = np.asarray(injection.point if injection else (0.0, 0.0, 0.0), dtype=float)
    pushing = False

    def control(t: float) -> None:
        nonlocal pushing, pending
        k = min(n - 1, max(0, round(t / dt) - 1))
        if pending is not None and ts[k] > pending.at_s:
            assert arm_rows is not None and planned is not None
            made = pending.made = pending.measure()
            if made is not None:
                rest = span - pending.at_s
                s = (ts[k:] - pending.at_s) / rest if rest > 0 else np.ones(n - k)
                arm_rows[k:] = planned[k:] + made.over(s)
            pending = None
        if arm_rows is not None:
            before, after = max(0, k - 1), min(n - 1, k + 1)
            speeds = (arm_rows[after] - arm_rows[before]) / (max(1, after - before) * dt)
            sim.set_arm_targets(actuators, arm_rows[k], speeds)
        for ee, c0, c1 in hands:
            a = _smoothstep(t / timing.hand_s) if timing.hand_s > 0 else 1.0
            sim.set_hand(ee, c0 + (c1 - c0) * a)
        if injection is not None:
            if push_from <= t < push_to:
                sim.push(object_id, force, point)
                pushing = True
            elif pushing:
                sim.clear_pushes()
                pushing = False

    try:
        return sim.run(n * dt, control, between=between)
    finally:
        sim.clear_pushes()
