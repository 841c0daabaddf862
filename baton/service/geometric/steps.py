"""Building blocks of cartesian steps: collision-free IK chains, planned and straight joint
motions, hand closures, each made a time-parametrised :class:`CartesianStep`.

:class:`StepBuilder` holds what one conversion needs while it builds steps (the robot, the
seeded random generator, the budget and cancellation) and appends the steps it makes;
``conversion.Converter`` decides which steps each semantic action needs.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from baton.schemas.cartesian import (
    CartesianStep,
    FailureReason,
    HandCommand,
    JointTrajectory,
    StepKind,
)
from baton.schemas.common import State
from baton.schemas.errors import GeometricFailure, InvalidEndpoint, NoPathFound
from baton.service.geometric import candidates as cand
from baton.service.geometric.motion import (
    JointPath,
    MotionPlanner,
    densify,
    first_invalid,
    sweep_weights,
)
from baton.service.geometric.robot import Joints, ObjectPlacement, RobotModel, Vector
from baton.service.geometric.timing import time_parametrize
from baton.transforms import Matrix, rotation_vector, to_pose, translated

log = logging.getLogger(__name__)


class StepInfeasible(GeometricFailure):
    """A transition (or the carry to it) has no feasible geometric realisation."""

    def __init__(
        self,
        message: str,
        *,
        arc: tuple[State, State],
        reason: FailureReason,
        exhaustive: bool = False,
    ) -> None:
        super().__init__(message)
        self.arc = arc
        self.reason: FailureReason = reason
        self.exhaustive = exhaustive
        """Every candidate was tried without a time or motion-attempt limit cutting the
        search short: the failure does not depend on luck (worth remembering)."""


@dataclass(frozen=True)
class ConversionSettings:
    lift_height: float = 0.08
    """Metres the object is lifted after a pick and lowered before a place."""
    vmax: float = 1.0
    vmax_slow: float = 0.35
    amax: float = 2.0
    dt: float = 0.02
    motion_checks: int = 40_000
    """Validity checks one joint-space motion may spend: the budget that decides whether a
    motion is found, the same on an idle and on a busy machine."""
    early_budget_share: float = 0.25
    """Share of ``motion_checks`` the first candidates of a transition get. An infeasible
    candidate's motion spends its whole budget; feasible motions of the shipped scenes take
    about 150 to 4,000 checks. Measured (``bench_cartesian``, experiment 1, cold, 8 seeds):
    0.25 gives 6,074 checks p50, 0.1 4,436, but with 0.1 one more of 50 random
    ``vito_objects`` pairs (a box pick) found no plan, so 0.25 stays."""
    park_checks: int = 4_000
    """Parking a released hand is optional: a small budget, skipped when it fails."""
    motion_budget_s: float = 10.0
    """Wall-clock cap of one motion, a last resort (the request's deadline may cut it)."""
    park_budget_s: float = 2.0
    """Wall-clock cap of parking, a last resort."""
    backoff: float = 0.10
    """Metres a hand backs away along its approach axis when the approach-reversed retreat
    is blocked."""
    resolution: float = 0.02
    straight_deviation: float = 0.02
    """Metres the hand's site may stray from the straight segment between the waypoints of
    a straight step (approach, lift, lower, retreat). A 6-joint arm has no redundancy to
    stay near a seed: two IK solutions of nearby poses may lie on different branches, and
    the joint line between them then swings the hand (dragging a placed object across the
    table); such a step is infeasible, as a colliding one is."""
    straight_turn: float = 0.1745
    """Radians (10 degrees) the hand's site may turn away from the steady turn between the
    waypoints of a straight step. The position bound alone let a lift keep the hand on its
    line while the wrist swung half a turn and back, the held cylinder upside down and
    30 mm into the table (an expert review)."""
    hold_s: float = 0.6
    """Duration of a hand closing or opening (the arm holds still)."""
    split_share: float = 0.25
    """Share of a handoff motion's check budget that each arm gets when the two arms move
    one after the other (``StepBuilder.handoff_move``); 0: always both arms at once."""
    surface_tries: int = 24
    handoff_tries: int = 48
    handoff_retries: int = 2
    """Handoffs made again at another pose when the placement right after one fails."""
    motion_tries: int = 4
    """Candidate poses whose approach motion is planned before the transition is given up."""
    symmetry_samples: int = 8
    """Frames tried for an object symmetric about its z axis (a cylinder)."""
    park: bool = True
    """Send a hand that released the object back to its home configuration."""
    simultaneous: bool = True
    """Merge independent steps of different hands into one motion when a joint collision
    check allows it (``schedule.py``); off: every step runs after the one before."""
    per_link_resolution: bool = True
    """Space motion checks by each joint's sweep radius (``RobotModel.sweep_radii``) over the
    largest: ``resolution`` radians for the joint that sweeps the most, coarser for one
    that moves less; off: ``resolution`` radians for every joint."""
    resume_rounds: bool = True
    """A backtracking round's plan resumes after the actions it shares with an earlier
    round's (``prefixes.py``: the same plan, sooner); off: every round from the start."""
    candidates: cand.CandidateSettings = field(default_factory=cand.CandidateSettings)


@dataclass
class World:
    q: dict[str, float]
    T_world_object: Matrix
    holder: str
    T_site_object: Matrix | None

    def snapshot(self) -> World:
        return World(dict(self.q), self.T_world_object, self.holder, self.T_site_object)

    def restore(self, saved: World) -> None:
        self.q = dict(saved.q)
        self.T_world_object, self.holder = saved.T_world_object, saved.holder
        self.T_site_object = saved.T_site_object


class Attempt:
    """One candidate's steps: built inside ``with``; if one of them is infeasible, they are
    undone together with the robot's state, the reason is noted, and ``failed`` is set."""

    def __init__(self, builder: StepBuilder, world: World, reasons: list[FailureReason]) -> None:
        self.builder, self.world, self.reasons = builder, world, reasons
        self.failed = False

    def __enter__(self) -> Attempt:
        self._mark = len(self.builder.steps)
        self._saved = self.world.snapshot()
        return self

    def __exit__(self, exc_type: object, exc: BaseException | None, tb: object) -> bool:
        if not isinstance(exc, StepInfeasible):
            return False
        del self.builder.steps[self._mark :]
        self.world.restore(self._saved)
        self.reasons.append(exc.reason)
        self.failed = True
        return True


@dataclass(frozen=True)
class BuilderMark:
    """A step builder's state between two actions (:meth:`StepBuilder.mark`)."""

    steps: tuple[CartesianStep, ...]
    rng: Mapping[str, Any]
    check_rng: Mapping[str, Any]
    motions: int


class StepBuilder:
    """Makes the steps of one conversion (single use: it tracks the robot's state), with
    the motion planner it is given (``geometric.motion_planner`` in the settings)."""

    def __init__(
        self,
        robot: RobotModel,
        motion: MotionPlanner,
        *,
        seed: int,
        settings: ConversionSettings,
        deadline: float | None,
        cancel: threading.Event | None,
        object_id: str,
        obstacles: tuple[tuple[str, Matrix], ...] = (),
    ) -> None:
        self.robot = robot
        self.object_id = object_id
        self.obstacles = obstacles
        """Other objects fixed at their world poses, in every check the steps make."""
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.check_rng = np.random.default_rng([seed, 1])
        """The IK of the checks made before a motion (``precheck=True``): their random
        restarts leave the plan's own sequence (``rng``) as it would be without them."""
        self.s = settings
        self.deadline = deadline
        self.cancel = cancel
        self.motion = motion
        self.steps: list[CartesianStep] = []
        self._motions = 0
        self._collided: tuple[Callable[[], Joints | None], ObjectPlacement] | None = None
        """The last configuration a check found colliding (made when asked: one IK of
        it may be needed), and its placement: what a failure's reason names."""

    def mark(self) -> BuilderMark:
        """What this builder has made and where its random sequences are, to resume from."""
        return BuilderMark(
            tuple(self.steps),
            self.rng.bit_generator.state,
            self.check_rng.bit_generator.state,
            self._motions,
        )

    def resume(self, mark: BuilderMark) -> None:
        """Carry on from ``mark`` (of a builder with the same seed and settings)."""
        self.steps = list(mark.steps)
        self.rng.bit_generator.state = mark.rng
        self.check_rng.bit_generator.state = mark.check_rng
        self._motions = mark.motions

    def park(self, k: int, hand: str, world: World, placement: ObjectPlacement) -> None:
        if not self.s.park:
            return
        joints = self.robot.arm_joints(hand)
        home = self.robot.home()
        goal = np.array([home[j] for j in joints])
        if np.allclose(goal, [world.q[j] for j in joints], atol=1e-6):
            return
        mark = len(self.steps)
        try:
            self.motion_step(
                "move",
                k,
                [hand],
                world,
                {hand: goal},
                placement,
                arc=None,
                checks=self.s.park_checks,
                cap_s=self.s.park_budget_s,
            )
        except (StepInfeasible, GeometricFailure) as exc:
            del self.steps[mark:]
            log.debug("not parking %s: %s", hand, exc)

    # ------------------------------------------------------------------ building blocks
    def retreat(
        self,
        k: int,
        hand: str,
        world: World,
        chain: list[Vector] | None,
        placement: ObjectPlacement,
        arc: tuple[State, State],
    ) -> None:
        """Back the empty hand away: along its approach reversed, else along its own axis."""
        if chain:
            try:
                self.straight_step("retreat", k, hand, world, chain, placement, arc=arc)
                return
            except StepInfeasible:
                log.debug("approach-reversed retreat of %s blocked; backing off", hand)
        backoff = self.backoff_chain(hand, world.q)
        if backoff is None:
            raise StepInfeasible(f"no IK for the retreat of {hand}", arc=arc, reason="ik")
        self.straight_step("retreat", k, hand, world, backoff, placement, arc=arc)

    def backoff_chain(
        self, hand: str, q: dict[str, float], *, precheck: bool = False
    ) -> list[Vector] | None:
        """IK of the hand backed away along its own axis by ``backoff`` from where it is at
        ``q``, or None."""
        site = self.robot.site_pose(hand, q)
        back = translated(site, -self.s.backoff * site[:3, 2])
        return self.ik_chain(hand, [back], q, precheck=precheck)

    def spacing_weights(self, joints: Sequence[str], placement: ObjectPlacement) -> Vector | None:
        """Each joint's scale in the spacing of motion checks (``motion.densify``): its
        sweep radius over the largest of ``joints``; None when ``per_link_resolution`` is
        off."""
        if not self.s.per_link_resolution:
            return None
        return sweep_weights(self.robot.sweep_radii(joints, placement))

    def placement(self, **fields: object) -> ObjectPlacement:
        return ObjectPlacement(
            object_id=self.object_id,
            obstacles=self.obstacles,
            **fields,  # type: ignore[arg-type]
        )

    def named(self, hand: str, q_arm: Vector) -> dict[str, float]:
        return dict(zip(self.robot.arm_joints(hand), (float(v) for v in q_arm), strict=True))

    def ik_chain(
        self,
        hand: str,
        targets: list[Matrix],
        q_seed: dict[str, float],
        why: list[FailureReason] | None = None,
        *,
        precheck: bool = False,
    ) -> list[Vector] | None:
        """IK of each target in turn, each seeded with the one before; None if one has none
        (``why`` gets ``"collision"`` when its accurate solutions all collide, else ``"ik"``)."""
        chain: list[Vector] = []
        seed = dict(q_seed)
        # self-collision, the static scene and the obstacles; not the object
        robot_only = ObjectPlacement(obstacles=self.obstacles)
        for T in targets:
            failed: list[str] = []
            rng = self.check_rng if precheck else self.rng
            q = self.robot.solve_ik(hand, T, seed, rng, placement=robot_only, why=failed)
            if q is None:
                if "collision" in failed:
                    self._note(self._unchecked_ik(hand, T, dict(seed)), robot_only)
                if why is not None:
                    why.append("collision" if "collision" in failed else "ik")
                return None
            chain.append(q)
            seed |= self.named(hand, q)
        return chain

    def config_valid(
        self, q: dict[str, float], hand: str, q_arm: Vector, placement: ObjectPlacement
    ) -> bool:
        return self.valid_at(dict(q) | self.named(hand, q_arm), placement)

    def valid_at(self, q: dict[str, float], placement: ObjectPlacement) -> bool:
        """``q`` is collision-free in ``placement`` (a colliding one is noted)."""
        if self.robot.validity(q, [], placement)(np.zeros(0)):
            return True
        self._note(lambda: q, placement)
        return False

    # ------------------------------------------------------------ what collided
    def _note(self, q_of: Callable[[], Joints | None], placement: ObjectPlacement) -> None:
        self._collided = (q_of, placement)

    def _unchecked_ik(
        self, hand: str, T: Matrix, seed: dict[str, float]
    ) -> Callable[[], Joints | None]:
        """The configuration an IK without collision checks puts ``hand`` at ``T`` in (its
        checked IK found only colliding ones), made when asked."""

        def solve() -> Joints | None:
            q = self.robot.solve_ik(hand, T, seed, np.random.default_rng(self.seed))
            return None if q is None else seed | self.named(hand, q)

        return solve

    def collided(self, reasons: Sequence[FailureReason] = ("collision",)) -> str:
        """``"; <what collided last>"`` when the ``reasons`` are mostly collisions and a
        colliding configuration was noted, else ``""`` (one exact check, when asked: outside
        trials were told only "(collision)")."""
        if self._collided is None or dominant(list(reasons)) != "collision":
            return ""
        q_of, placement = self._collided
        q = q_of()
        report = None if q is None else self.robot.colliding(q, placement)
        if report is None or report.closest is None or not report.colliding:
            return ""
        a, b = report.closest
        d = report.min_distance
        how = (
            f"{1e3 * -d:.0f} mm into each other"
            if d < 0
            else f"{1e3 * d:.1f} mm apart, within the {1e3 * report.margin:.0f} mm margin"
        )
        others = [f"{x} and {y}" for x, y in report.colliding if {x, y} != {a, b}]
        more = f"; also {', '.join(others[:3])}" if others else ""
        return f"; last collision: {a} and {b}, {how}{more}"

    def check_time(self, arc: tuple[State, State]) -> None:
        if self.cancel is not None and self.cancel.is_set():
            raise StepInfeasible("cancelled", arc=arc, reason="timeout")
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise StepInfeasible("the planning deadline passed", arc=arc, reason="timeout")

    def attempt_budget(self, attempt: int) -> int:
        """Validity checks of the n-th candidate's motion: small budgets first, the full one
        last, so an awkward candidate costs little when an easier one follows."""
        if attempt >= self.s.motion_tries:
            return self.s.motion_checks
        return max(1, int(self.s.motion_checks * self.s.early_budget_share))

    def _cap(self, cap_s: float) -> float:
        """The wall-clock cap of one motion, cut by the request's deadline."""
        if self.deadline is None:
            return cap_s
        return max(0.05, min(cap_s, self.deadline - time.monotonic()))

    def motion_step(
        self,
        kind: StepKind,
        k: int,
        hands: list[str],
        world: World,
        goals: dict[str, Vector],
        placement: ObjectPlacement,
        *,
        arc: tuple[State, State] | None,
        checks: int | None = None,
        cap_s: float | None = None,
    ) -> None:
        """A planned joint motion of ``hands`` to ``goals``: ``checks`` validity checks at
        most (default ``motion_checks``), ``cap_s`` seconds as a last resort."""
        joints = [j for h in hands for j in self.robot.arm_joints(h)]
        start = np.array([world.q[j] for j in joints])
        goal = np.concatenate([goals[h] for h in hands])
        lower, upper = self.robot.limits(joints)
        is_valid = self.robot.validity(world.q, joints, placement)
        weights = self.spacing_weights(joints, placement)
        self._motions += 1
        try:
            path = self.motion.plan(
                start,
                goal,
                lower=lower,
                upper=upper,
                is_valid=is_valid,
                seed=self.seed * 1009 + self._motions,
                time_budget_s=self._cap(cap_s or self.s.motion_budget_s),
                cancel=self.cancel,
                resolution=self.s.resolution,
                check_budget=checks or self.s.motion_checks,
                weights=weights,
            )
        except InvalidEndpoint as exc:
            end = dict(world.q) | dict(
                zip(joints, goal if exc.which == "goal" else start, strict=True)
            )
            self._note(lambda: end, placement)
            raise StepInfeasible(
                f"{kind}: {exc.message}{self.collided()}", arc=arc or _NO_ARC, reason="collision"
            ) from exc
        except NoPathFound as exc:
            raise StepInfeasible(
                f"{kind}: {exc.message}", arc=arc or _NO_ARC, reason=exc.reason
            ) from exc
        self._emit(kind, k, hands, joints, path, self.s.vmax, world, placement)

    def handoff_move(
        self,
        k: int,
        giver: tuple[str, Vector],
        receiver: tuple[str, Vector],
        world: World,
        held: ObjectPlacement,
        *,
        arc: tuple[State, State],
        checks: int,
    ) -> None:
        """Both hands of a handoff to their meeting configurations: the giver alone, then
        the receiver alone (two problems of one arm each, far easier than one of both arms;
        the scheduler merges them back into one motion when that is valid), else, if either
        is not found within ``split_share`` of ``checks``, both arms as one problem."""
        (g, q_g), (r, q_r) = giver, receiver
        if self.s.split_share > 0.0:
            motions = self._motions
            part = max(1, int(self.s.split_share * checks))
            with Attempt(self, world, []) as split:
                self.motion_step("move", k, [g], world, {g: q_g}, held, arc=arc, checks=part)
                self.motion_step("move", k, [r], world, {r: q_r}, held, arc=arc, checks=part)
            # one motion of the plan's count, whichever way: the split leaves the seeds of
            # the motions after it as they are without it
            if not split.failed:
                self._motions = motions + 1
                return
            log.debug("handoff move of %s then %s not found one arm at a time", g, r)
            self._motions = motions
        self.motion_step("move", k, [g, r], world, {g: q_g, r: q_r}, held, arc=arc, checks=checks)

    def straight_step(
        self,
        kind: StepKind,
        k: int,
        hand: str,
        world: World,
        chain: list[Vector],
        placement: ObjectPlacement,
        *,
        arc: tuple[State, State],
    ) -> None:
        joints = self.robot.arm_joints(hand)
        waypoints = np.array([[world.q[j] for j in joints], *chain])
        blocked = self.straight_blocked(kind, hand, world.q, waypoints, placement)
        if blocked is not None:
            said = self.collided() if blocked[1] == "collision" else ""
            raise StepInfeasible(blocked[0] + said, arc=arc, reason=blocked[1])
        self._emit(
            kind, k, [hand], joints, JointPath(waypoints), self.s.vmax_slow, world, placement
        )

    def straight_blocked(
        self,
        kind: StepKind,
        hand: str,
        q: dict[str, float],
        waypoints: Vector,
        placement: ObjectPlacement,
    ) -> tuple[str, FailureReason] | None:
        """Why the straight step of ``hand`` through ``waypoints`` (its arm joints, the
        first where it is in ``q``) is infeasible, or None: it collides, or its IK
        solutions lie on different branches."""
        joints = self.robot.arm_joints(hand)
        is_valid = self.robot.validity(q, joints, placement)
        weights = self.spacing_weights(joints, placement)
        invalid = first_invalid(waypoints, is_valid, self.s.resolution, weights)
        if invalid is not None:
            at = dict(q) | self.named(hand, invalid)
            self._note(lambda: at, placement)
            return f"{kind} of {hand} collides", "collision"
        stray, turn = self.straight_strays(hand, q, joints, waypoints)
        if stray > self.s.straight_deviation:
            return (
                f"{kind} of {hand} strays {100 * stray:.1f} cm from a straight line (its IK "
                f"solutions lie on different branches; at most "
                f"{100 * self.s.straight_deviation:.1f} cm)",
                "ik",
            )
        if turn > self.s.straight_turn:
            return (
                f"{kind} of {hand} turns its hand {np.degrees(turn):.0f} deg away from the "
                f"steady turn between its waypoints (its IK solutions lie on different "
                f"branches; at most {np.degrees(self.s.straight_turn):.0f} deg)",
                "ik",
            )
        return None

    def straight_stray(
        self, hand: str, q: dict[str, float], joints: list[str], waypoints: Vector
    ) -> float:
        """Largest distance of the hand's site, along the joint-space line through
        ``waypoints``, from the straight segment between the sites of each pair of them."""
        return self.straight_strays(hand, q, joints, waypoints)[0]

    def straight_strays(
        self, hand: str, q: dict[str, float], joints: list[str], waypoints: Vector
    ) -> tuple[float, float]:
        """Along the joint-space line through ``waypoints``: the largest distance of the
        hand's site from the straight segment between the sites of each pair of them, and
        the largest angle of its rotation from the steady turn (slerp) between theirs."""
        worst, worst_turn = 0.0, 0.0
        for qa, qb in zip(waypoints[:-1], waypoints[1:], strict=True):
            dense = densify(np.array([qa, qb]), self.s.resolution)
            sites, rotations = self.robot.site_frames(hand, q, joints, dense)
            pa, pb = sites[0], sites[-1]
            seg = pb - pa
            length2 = float(seg @ seg)
            for p in sites[1:-1]:
                t = 0.0 if length2 == 0.0 else min(1.0, max(0.0, float((p - pa) @ seg) / length2))
                worst = max(worst, float(np.linalg.norm(p - (pa + t * seg))))
            worst_turn = max(worst_turn, _turn_from_slerp(rotations))
        return worst, worst_turn

    def hold_step(
        self,
        kind: StepKind,
        k: int,
        hand: str,
        world: World,
        closure: float,
        holder: str | None = None,
    ) -> None:
        joints = self.robot.arm_joints(hand)
        q = [world.q[j] for j in joints]
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=k,
                end_effectors=[hand],
                trajectory=JointTrajectory(
                    joint_names=joints, times=[0.0, self.s.hold_s], positions=[q, q]
                ),
                hand=[HandCommand(end_effector=hand, closure=closure)],
                holder=hand if holder is None else holder,
                expected_object_pose=to_pose(world.T_world_object),
                end_effector_poses={hand: to_pose(self.robot.site_pose(hand, world.q))},
            )
        )

    def _emit(
        self,
        kind: StepKind,
        k: int,
        hands: list[str],
        joints: list[str],
        path: JointPath,
        vmax: float,
        world: World,
        placement: ObjectPlacement,
    ) -> None:
        timed = time_parametrize(path, vmax, self.s.amax, self.s.dt)
        for j, v in zip(joints, path.waypoints[-1], strict=True):
            world.q[j] = float(v)
        if placement.held is not None:
            world.T_world_object = (
                self.robot.site_pose(placement.held.end_effector, world.q)
                @ placement.held.T_site_object
            )
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=k,
                end_effectors=hands,
                trajectory=timed.to_joint_trajectory(joints),
                hand=[],
                holder=placement.held.end_effector if placement.held else world.holder,
                expected_object_pose=to_pose(world.T_world_object),
                end_effector_poses={h: to_pose(self.robot.site_pose(h, world.q)) for h in hands},
            )
        )


_NO_ARC = (
    State.model_construct(end_effector="-", grasp="-", workspace="-"),
    State.model_construct(end_effector="-", grasp="-", workspace="-"),
)


def dominant(reasons: list[FailureReason]) -> FailureReason:
    if not reasons:
        return "pose"
    order: list[FailureReason] = ["timeout", "no_path", "collision", "ik", "pose"]
    counts = {r: reasons.count(r) for r in set(reasons)}
    return max(counts, key=lambda r: (counts[r], -order.index(r)))


def _turn_from_slerp(rotations: Vector) -> float:
    """Largest angle (rad) between each rotation of a sequence and the steady turn (slerp,
    by the sample's place in the sequence) from the first to the last: numpy's Rodrigues
    formula over all samples at once (a scipy Slerp per segment cost a planning step 40 %)."""
    n = len(rotations)
    if n < 3:
        return 0.0
    first = rotations[0]
    relative = np.einsum("ji,njk->nik", first, rotations)  # first^T R_i: each from the first
    turn = rotation_vector(relative[-1])
    theta = float(np.linalg.norm(turn))
    if theta < 1e-12:
        steady = np.broadcast_to(np.eye(3), (n, 3, 3))  # no turn (or a half turn: as none)
    else:
        k = turn / theta
        K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
        angles = np.linspace(0.0, theta, n)
        steady = (
            np.eye(3)[None]
            + np.sin(angles)[:, None, None] * K[None]
            + (1.0 - np.cos(angles))[:, None, None] * (K @ K)[None]
        )
    # angle of steady_i^T relative_i, from its trace: sum over elements of steady_i * relative_i
    traces = np.einsum("nij,nij->n", steady, relative)
    return float(np.max(np.arccos(np.clip((traces - 1.0) / 2.0, -1.0, 1.0))))
