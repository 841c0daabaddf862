"""Closing the loop on the object: joint offsets that put it where the plan says.

A plan's motions are joint trajectories made for the object where the plan expects it. In a
real gripper it is not exactly there: it slips between the fingers under a carry's
accelerations, or comes to rest a few millimetres off after a placement. Left alone, the
offset goes on into the placement, or into the other hand's grasp at a handoff. So before two
kinds of step the executor measures the object, as a robot's vision would, and shifts that
step's motion so that it ends where it should relative to the object:

- ``lower`` (a hand sets the object it holds down): the hand's last pose moves so that the
  object, held as it is held now (its measured pose in the hand), ends at the step's expected
  pose (modulo the object's symmetry: a cylinder turned about its axis in the hand is not
  turned back);
- ``approach`` (a hand goes to grasp the object, on a surface or in another hand): the hand's
  last pose moves with the object, keeping the planned pose of the hand relative to it.

The shift is a joint offset of that hand's arm, found by damped-least-squares inverse
kinematics on the scene's own model, and ramped in (smoothstep) over the step's motion. It is
held through the steps that stay at the object (``close``, ``lift``, ``open``, ``retreat``) and
ramped out over the arm's next transfer (``move``, ``carry``), which ends where the plan does.
A shift past :class:`ServoLimits` (the monitor's business: ``slipped``, ``misplaced``), or one
the arm cannot reach within its joint limits, is not made; a shift below the dead band is not
worth making.

A step the scheduler merged may run other motions of its hands before its own: a ``lower``
after the hand's carry. The object is measured when the lower starts
(``CartesianStep.kind_start_s``; the executor's ``runner.Later``), not at the step's start,
where it sits in the hand as it did before the carry (a slip during the carry went into the
placement, and one undone during the carry was corrected for all the same); the motions
before it ramp the offsets out, as a carry of its own would.

An ``approach`` shifted to the object leaves it where it was measured, not where the plan
has it, until the hand carries it away: :meth:`Servo.expected_object_pose` is where the
monitor should then expect it (the plan's pose moved by the measured offset, in the object's
frame), so a grasp taken as planned on an object that lay 1-3 cm off is not a ``slipped``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from baton.executor.sim import Simulation
from baton.executor.trajectory import SampledTrajectory
from baton.scenes.index import HandIndex
from baton.scenes.symmetry import Symmetry
from baton.schemas.cartesian import CartesianStep
from baton.schemas.common import Pose
from baton.transforms import (
    Matrix,
    T_world_body,
    T_world_site,
    from_pose,
    inverse,
    rotation_angle,
    rotation_vector,
    to_pose,
)

log = logging.getLogger(__name__)

Vector = NDArray[np.float64]

CORRECTING = frozenset({"lower", "approach"})
"""Steps whose end is shifted to the object's measured pose."""
HOLDING = frozenset({"close", "lift", "open", "retreat"})
"""Steps that stay at the object: an offset made before them is kept."""
STILL_RAD_S = 0.02
"""An arm whose joints all turn slower than this is still: its lag behind its targets is
sag, which stays, not motion, which goes."""
SYMMETRY_SAMPLES = 72
"""Frames tried per continuous symmetry (a cylinder's turn about its axis: 5 degrees apart)."""


@dataclass(frozen=True)
class ServoLimits:
    max_position_m: float = 0.03
    """Largest shift of a hand's last pose (a bigger error is a slip, not a correction)."""
    max_orientation_rad: float = math.radians(15.0)
    dead_band_m: float = 0.0005
    dead_band_rad: float = math.radians(0.3)
    ik_tolerance_m: float = 2e-4
    """Largest position residual of an accepted inverse kinematics solution."""
    ik_tolerance_rad: float = math.radians(0.2)
    ik_iterations: int = 40
    damping: float = 1e-4


@dataclass(frozen=True)
class Correction:
    """The joint offsets of one step, in its trajectory's joint order."""

    start: Vector
    end: Vector
    shift_m: float = 0.0
    """How far the step's last hand pose moved (0: the offset is only held or ramped out)."""
    shift_rad: float = 0.0
    hand: str | None = None

    def over(self, fractions: Vector) -> Vector:
        """The offsets at each fraction of the motion (smoothstep from start to end)."""
        s = np.clip(fractions, 0.0, 1.0)
        s = s * s * (3.0 - 2.0 * s)
        return self.start[None, :] + s[:, None] * (self.end - self.start)[None, :]

    @property
    def note(self) -> str:
        if self.hand is None:
            return ""
        return (
            f"servo: {self.hand} shifted {self.shift_m * 1e3:.1f} mm, "
            f"{math.degrees(self.shift_rad):.1f} deg to the object's measured pose"
        )


class Servo:
    """The arm joints' offsets of the plan running in one simulation (not thread-safe: the
    executor's worker thread owns it)."""

    def __init__(self, sim: Simulation, limits: ServoLimits = ServoLimits()) -> None:
        self.sim = sim
        self.limits = limits
        self._scratch = mujoco.MjData(sim.model)
        self._offsets: dict[str, float] = {}
        self._moved: tuple[str, Matrix] | None = None
        """(hand, offset): an approach of that hand was shifted to the object, which lies at
        the plan's pose times the offset (its frame) until the hand carries it away."""

    def clear(self) -> None:
        """No offset: the arms' targets are the plan's (a new plan, or after a recovery)."""
        self._offsets.clear()
        self._moved = None

    def expected_object_pose(self, step: CartesianStep) -> Pose:
        """Where the object should be once ``step`` (the last one :meth:`correct` saw) is
        done: the plan's pose, moved to where it was measured while a shifted approach
        holds."""
        if self._moved is None:
            return step.expected_object_pose
        return to_pose(from_pose(step.expected_object_pose) @ self._moved[1])

    def correct(
        self, step: CartesianStep, traj: SampledTrajectory, object_id: str
    ) -> Correction | None:
        """The offsets to add to ``step``'s trajectory; None when there is none. The offsets
        the step ends with are kept for the next one."""
        names = traj.joint_names
        start = np.array([self._offsets.get(j, 0.0) for j in names])
        end = start.copy()
        shift = (0.0, 0.0)
        hand = _moving_hand(step, self.sim) if step.kind in CORRECTING else None
        if step.kind in CORRECTING or (step.kind not in HOLDING and self._carries_away(names)):
            self._moved = None
        if hand is not None:
            found = self._shift(step, traj, object_id, hand, start)
            if found is None:
                hand = None
            else:
                columns, offsets, shift, moved = found
                end[columns] = offsets
                if moved is not None:
                    self._moved = (hand, moved)
        elif step.kind not in HOLDING:
            end[:] = 0.0
        for j, value in zip(names, end, strict=True):
            self._offsets[j] = float(value)
        if not (start.any() or end.any()):
            return None
        return Correction(start, end, shift[0], shift[1], hand)

    def _carries_away(self, names: tuple[str, ...]) -> bool:
        """Whether a step over these joints moves the arm whose shifted approach holds."""
        if self._moved is None:
            return False
        hand = self.sim.index.hands.get(self._moved[0])
        return hand is None or any(j in hand.arm_joints for j in names)

    # ------------------------------------------------------------ the shift
    def _shift(
        self,
        step: CartesianStep,
        traj: SampledTrajectory,
        object_id: str,
        hand_id: str,
        held: Vector,
    ) -> tuple[NDArray[np.int64], Vector, tuple[float, float], Matrix | None] | None:
        """(the arm's columns, their offsets, the shift in m and rad, and for an approach the
        object's measured pose in the frame of its planned one), or None: no shift."""
        sim = self.sim
        hand = sim.index.hands.get(hand_id)
        if hand is None:
            return None
        columns = np.array(
            [k for k, j in enumerate(traj.joint_names) if j in hand.arm_joints], dtype=np.int64
        )
        if columns.size == 0:
            return None
        planned = traj.end
        as_held = planned + held  # where the arm goes if nothing is corrected
        S_held = self._site_pose(hand, traj.joint_names, as_held)
        O_now = T_world_body(sim.data, sim.index.object(object_id).body)
        symmetry = sim.symmetry(object_id)
        expected = from_pose(step.expected_object_pose)
        if step.kind == "lower":
            # The object in the frame of the hand as commanded (its joints' targets) once the
            # arm is still: an arm under load sags below its targets, and it will sag the
            # same way at the end. While it moves, its position servos also lag their
            # targets (a UR-like arm with kv/kp 0.2 s ended a carry 14 mm behind them, 1 mm
            # once at rest; a merged step's lower is measured mid-motion): that lag is gone
            # at the lower's end, and taken for the grasp it moved the placement by as much
            # (outside trial). Then the hand where it is, measured with the object.
            if float(np.max(np.abs(sim.data.qvel[hand.arm_dofs]))) < STILL_RAD_S:
                targets = dict(zip(sim.index.arm_joint_names, sim.arm_targets(), strict=True))
                commanded = np.array([targets.get(j, 0.0) for j in traj.joint_names])
                frame = self._site_pose(hand, traj.joint_names, commanded)
            else:
                frame = T_world_site(sim.data, hand.site)
            in_hand = inverse(frame) @ O_now
            landing = S_held @ in_hand
            goal = _closest_symmetric(expected, landing, symmetry) @ inverse(in_hand)
            moved = None
        else:  # approach: keep the plan's hand pose relative to the object
            S_planned = self._site_pose(hand, traj.joint_names, planned)
            hand_in_object = inverse(expected) @ S_planned
            measured = _closest_symmetric(O_now, expected, symmetry)
            goal = measured @ hand_in_object
            moved = inverse(expected) @ measured
        shift_m = float(np.linalg.norm(goal[:3, 3] - S_held[:3, 3]))
        shift_rad = rotation_angle(goal[:3, :3] @ S_held[:3, :3].T)
        lim = self.limits
        if shift_m < lim.dead_band_m and shift_rad < lim.dead_band_rad:
            return None
        if shift_m > lim.max_position_m or shift_rad > lim.max_orientation_rad:
            log.info(
                "servo: no correction of %s before %s: the object is %.1f mm, %.1f deg off "
                "(limits %.0f mm, %.0f deg)",
                hand_id,
                step.kind,
                shift_m * 1e3,
                math.degrees(shift_rad),
                lim.max_position_m * 1e3,
                math.degrees(lim.max_orientation_rad),
            )
            return None
        solved = self._solve(hand, traj.joint_names, as_held, columns, goal)
        if solved is None:
            log.info("servo: no correction of %s before %s: out of reach", hand_id, step.kind)
            return None
        return columns, solved - planned[columns], (shift_m, shift_rad), moved

    def _set(self, names: tuple[str, ...], q: Vector) -> None:
        d, m = self._scratch, self.sim.model
        d.qpos[:] = self.sim.data.qpos
        d.qpos[self.sim.index.joint_qpos(names)] = q
        mujoco.mj_kinematics(m, d)

    def _site_pose(self, hand: HandIndex, names: tuple[str, ...], q: Vector) -> Matrix:
        self._set(names, q)
        return T_world_site(self._scratch, hand.site)

    def _solve(
        self,
        hand: HandIndex,
        names: tuple[str, ...],
        q0: Vector,
        columns: NDArray[np.int64],
        goal: Matrix,
    ) -> Vector | None:
        """Joint values of ``columns`` putting the hand's site at ``goal`` (damped least
        squares from ``q0``, within the joints' limits); None if it does not converge."""
        m, d, lim = self.sim.model, self._scratch, self.limits
        names_in = [names[k] for k in columns]
        dofs = np.array([m.jnt_dofadr[m.joint(j).id] for j in names_in], dtype=np.int64)
        lower, upper = self.sim.index.joint_limits(names_in)
        q = q0.copy()
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        for _ in range(lim.ik_iterations):
            self._set(names, q)
            site = T_world_site(d, hand.site)
            dp = goal[:3, 3] - site[:3, 3]
            dr = rotation_vector(goal[:3, :3] @ site[:3, :3].T)
            if (
                np.linalg.norm(dp) <= lim.ik_tolerance_m
                and np.linalg.norm(dr) <= lim.ik_tolerance_rad
            ):
                return q[columns]
            mujoco.mj_comPos(m, d)
            mujoco.mj_jacSite(m, d, jacp, jacr, hand.site)
            J = np.vstack([jacp[:, dofs], jacr[:, dofs]])
            e = np.concatenate([dp, dr])
            dq = J.T @ np.linalg.solve(J @ J.T + lim.damping * np.eye(6), e)
            q[columns] = np.clip(q[columns] + dq, lower, upper)
        return None


def _moving_hand(step: CartesianStep, sim: Simulation) -> str | None:
    """The hand a correcting step moves to or with the object: for ``lower`` the hand that
    holds it (the step's holder), for ``approach`` a hand that is not its holder. A step the
    scheduler merged names several hands, the object's not always first: of those, the one
    that ends nearest the object approaches it (the others move on their own)."""
    hands = sim.index.hands
    if step.kind == "lower":
        return step.holder if step.holder in hands else None
    candidates = [e for e in step.end_effectors if e in hands and e != step.holder]
    posed = [e for e in candidates if e in step.end_effector_poses]
    if len(candidates) <= 1 or not posed:
        return candidates[0] if candidates else None
    at = np.asarray(step.expected_object_pose.position)
    return min(
        posed,
        key=lambda e: float(np.linalg.norm(np.asarray(step.end_effector_poses[e].position) - at)),
    )


def _closest_symmetric(pose: Matrix, to: Matrix, symmetry: Symmetry) -> Matrix:
    """The frame of ``pose``'s physical pose (``pose @ F`` for a symmetric frame ``F``) whose
    orientation is closest to ``to``'s (a sphere's: ``to``'s own)."""
    if symmetry.kind == "sphere":
        out = to.copy()
        out[:3, 3] = pose[:3, 3]
        return out
    best, best_angle = pose, math.inf
    for F in symmetry.symmetric_frames(SYMMETRY_SAMPLES):
        candidate = pose @ F
        angle = rotation_angle(candidate[:3, :3] @ to[:3, :3].T)
        if angle < best_angle:
            best, best_angle = candidate, angle
    return best
