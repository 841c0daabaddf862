"""Semantic -> cartesian conversion of one semantic plan (paper Sec. IV-D and IV-E).

For every action the commands the paper lists, each with its joint trajectory:

* ``pick``: move (free arm to the pre-grasp), approach (along the grasp's approach poses,
  put into the world frame), close, lift;
* ``place``: carry (the loaded arm to above the placement), lower, open, retreat;
* ``handoff``: both arms to the handoff pose at once (the giver carrying the object, the
  receiver to its pre-grasp: one motion in the joint space of both arms), approach,
  the receiver closes, the giver opens and retreats;
* ``move``: the carry of the next transition (a merged sequence of workspace changes is
  one motion to that transition's object pose).

Object poses for placements are sampled in the workspace (positions and rotations about
the normal); for handoffs, orientations are scored against a preferred direction and a
local search perturbs them until both arms have collision-free IK. A step that cannot be
made feasible raises :class:`StepInfeasible` naming the semantic arc, for backtracking.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from schemas.cartesian import CartesianPlan, CartesianStep, FailureReason, HandCommand, StepKind
from schemas.common import State
from schemas.database import Database, GraspRecord, WorkspaceRecord
from schemas.errors import GeometricFailure, InvalidEndpoint, NoPathFound
from service.geometric import candidates as cand
from service.geometric.motion import JointPath, first_invalid
from service.geometric.ompl_motion import OmplRRTConnect
from service.geometric.robot import Held, ObjectPlacement, RobotModel, Vector
from service.geometric.timing import time_parametrize
from service.geometric.transforms import (
    Matrix,
    from_pose,
    inverse,
    make,
    rot_z,
    to_pose,
    translated,
)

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
    motion_budget_s: float = 1.5
    early_budget_share: float = 0.25
    """Share of ``motion_budget_s`` the first candidates of a transition get."""
    park_budget_s: float = 0.25
    """Parking a released hand is optional: a short budget, skipped when it fails."""
    backoff: float = 0.10
    """Metres a hand backs away along its approach axis when the approach-reversed retreat
    is blocked."""
    resolution: float = 0.02
    hold_s: float = 0.6
    """Duration of a hand closing or opening (the arm holds still)."""
    surface_tries: int = 24
    handoff_tries: int = 48
    motion_tries: int = 4
    """Candidate poses whose approach motion is planned before the transition is given up."""
    symmetry_samples: int = 8
    """Frames tried for an object symmetric about its z axis (a cylinder)."""
    park: bool = True
    """Send a hand that released the object back to its home configuration."""
    candidates: cand.CandidateSettings = field(default_factory=cand.CandidateSettings)


@dataclass
class _World:
    q: dict[str, float]
    T_world_object: Matrix
    holder: str
    T_site_object: Matrix | None

    def snapshot(self) -> _World:
        return _World(dict(self.q), self.T_world_object, self.holder, self.T_site_object)

    def restore(self, saved: _World) -> None:
        self.q = dict(saved.q)
        self.T_world_object, self.holder = saved.T_world_object, saved.holder
        self.T_site_object = saved.T_site_object


@dataclass
class PoseMemory:
    """Object poses that worked before, per (kind, grasps, workspace): tried first."""

    poses: dict[tuple[str, ...], Matrix] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def get(self, key: tuple[str, ...]) -> Matrix | None:
        with self.lock:
            return self.poses.get(key)

    def put(self, key: tuple[str, ...], pose: Matrix) -> None:
        with self.lock:
            self.poses[key] = pose


class Converter:
    """Converts one semantic plan; single use (it carries the state of the robot)."""

    def __init__(
        self,
        robot: RobotModel,
        db: Database,
        *,
        seed: int,
        settings: ConversionSettings,
        memory: PoseMemory,
        deadline: float | None,
        cancel: threading.Event | None,
        initial_joints: dict[str, float],
        object_id: str,
    ) -> None:
        self.robot = robot
        self.object_id = object_id
        self.db = db
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.s = settings
        self.memory = memory
        self.deadline = deadline
        self.cancel = cancel
        self.initial = dict(initial_joints)
        self.motion = OmplRRTConnect()
        self.grasps = {g.id: g for g in db.grasps}
        self.workspaces = {w.id: w for w in db.workspaces}
        self.movable = {e.id: e.movable for e in db.end_effectors}
        self.shape = next((o.shape for o in db.objects if o.id == object_id), None)
        self.steps: list[CartesianStep] = []
        self._motions = 0

    # ------------------------------------------------------------------ entry
    def convert(
        self, states: Sequence[State], actions: Sequence[object], T_start: Matrix, T_target: Matrix
    ) -> CartesianPlan:
        from schemas.wire import Action

        first = states[0]
        world = _World(dict(self.initial), T_start, first.end_effector, None)
        if self.movable[first.end_effector]:
            T_so = self._in_hand(self.grasps[first.grasp])
            world.T_site_object = T_so
            world.T_world_object = self.robot.site_pose(first.end_effector, world.q) @ T_so
        poses: list[Matrix | None] = [world.T_world_object] + [None] * (len(states) - 1)
        state_at = 0
        pending_move: int | None = None
        for k, action in enumerate(actions):
            assert isinstance(action, Action)
            end_index = state_at + (len(action.via) - 1 if action.kind == "move" else 1)
            last = k == len(actions) - 1
            if action.kind == "move":
                pending_move = k
                if last:
                    self._carry_to_workspace(k, action.start, action.end, world)
            elif action.kind == "pick":
                self._pick(k, action.start, action.end, world)
            elif action.kind == "place":
                self._place(
                    k, pending_move, action.start, action.end, world, T_target if last else None
                )
                pending_move = None
            else:
                self._handoff(k, pending_move, action.start, action.end, world)
                pending_move = None
            for i in range(state_at + 1, end_index + 1):
                poses[i] = world.T_world_object
            state_at = end_index
        filled = [p if p is not None else world.T_world_object for p in poses]
        return CartesianPlan(
            scene=self.robot.scene_name,
            seed=self.seed,
            object_poses=[to_pose(p) for p in filled],
            initial_joints=self.initial,
            steps=self.steps,
        )

    # ------------------------------------------------------------------ grasps
    def _in_hand(self, g: GraspRecord) -> Matrix:
        if g.object_in_end_effector is not None:
            return from_pose(g.object_in_end_effector)
        if g.approach:
            return inverse(from_pose(g.approach[-1]))
        raise GeometricFailure(
            f"grasp {g.id!r} has no geometry (approach / object_in_end_effector)"
        )

    def _approach(self, g: GraspRecord) -> list[Matrix]:
        if not g.approach:
            raise GeometricFailure(
                f"grasp {g.id!r} has no approach poses; cartesian plans need them"
            )
        return [from_pose(p) for p in g.approach]

    def _closure(self, g: GraspRecord) -> float:
        return float(g.hand[-1]) if g.hand else 1.0

    def _workspace(self, wid: str) -> WorkspaceRecord:
        ws = self.workspaces[wid]
        if ws.polygon is None or ws.z is None:
            raise GeometricFailure(f"workspace {wid!r} has no geometry; cartesian plans need it")
        return ws

    # ------------------------------------------------------------------ primitives
    def _pick(self, k: int, start: State, end: State, world: _World) -> None:
        hand, g = end.end_effector, self.grasps[end.grasp]
        arc = (start, end)
        approach = self._approach(g)
        reasons: list[FailureReason] = []
        motions = 0
        for P in self._symmetric_variants(world.T_world_object):
            self._check_time(arc)
            chain = self._ik_chain(hand, [P @ a for a in approach], world.q)
            if chain is None:
                reasons.append("ik")
                continue
            free = self._placement(T_world_object=P, on_surface=True)
            if not self._config_valid(world.q, hand, chain[0], free):
                reasons.append("collision")
                continue
            motions += 1
            mark, saved = len(self.steps), world.snapshot()
            try:
                self._motion_step(
                    "move",
                    k,
                    [hand],
                    world,
                    {hand: chain[0]},
                    free,
                    arc=arc,
                    budget=self._attempt_budget(motions),
                )
                touch = self._placement(
                    T_world_object=P, touching=frozenset({hand}), on_surface=True
                )
                self._straight_step("approach", k, hand, world, chain, touch, arc=arc)
                self._hold_step("close", k, hand, world, self._closure(g))
                site = self.robot.site_pose(hand, world.q)
                T_so = inverse(site) @ P
                lift = self._ik_chain(hand, [translated(site, (0, 0, self.s.lift_height))], world.q)
                if lift is None:
                    raise StepInfeasible(f"no IK lifting {g.id} with {hand}", arc=arc, reason="ik")
                held = self._placement(
                    held=Held(hand, T_so), touching=frozenset({hand}), on_surface=True
                )
                self._straight_step("lift", k, hand, world, lift, held, arc=arc)
            except StepInfeasible as exc:
                del self.steps[mark:]
                world.restore(saved)
                reasons.append(exc.reason)
                if motions >= self.s.motion_tries:
                    break
                continue
            world.holder, world.T_site_object = hand, T_so
            return
        raise StepInfeasible(
            f"{hand} cannot pick the object with {g.id} ({len(reasons)} object frames tried)",
            arc=arc,
            reason=_dominant(reasons),
        )

    def _symmetric_variants(self, T: Matrix) -> list[Matrix]:
        """The same physical object pose in every frame its shape's symmetry allows."""
        shape = self.shape
        if shape is None or shape.type not in ("cylinder", "sphere", "box"):
            return [T]
        count = 2 if shape.type == "box" else self.s.symmetry_samples
        steps = sorted(range(count), key=lambda i: min(i, count - i))
        return [T @ make(rot_z(2 * math.pi * i / count)) for i in steps]

    def _place(
        self,
        k: int,
        move: int | None,
        start: State,
        end: State,
        world: _World,
        final: Matrix | None,
    ) -> None:
        hand, g_hand, g_table = start.end_effector, self.grasps[start.grasp], self.grasps[end.grasp]
        arc = (start, end)
        ws = self._workspace(end.workspace)
        assert world.T_site_object is not None and g_table.object_in_end_effector is not None
        T_so = world.T_site_object
        T_os = inverse(T_so)
        key = ("place", g_hand.id, g_table.id, ws.id)
        if final is not None:
            poses = self._symmetric_variants(final)
        else:
            remembered = self.memory.get(key)
            poses = ([remembered] if remembered is not None else []) + cand.surface_poses(
                ws, g_table.object_in_end_effector, self.rng, self.s.candidates
            )
        approach = self._approach(g_hand)
        held = self._placement(held=Held(hand, world.T_site_object))
        reasons: list[FailureReason] = []
        motions = 0
        for P in poses[: self.s.surface_tries]:
            self._check_time(arc)
            site = P @ T_os
            chain = self._ik_chain(
                hand, [translated(site, (0, 0, self.s.lift_height)), site], world.q
            )
            if chain is None:
                reasons.append("ik")
                continue
            retreat = self._ik_chain(
                hand,
                [P @ a for a in reversed(approach[:-1])],
                dict(world.q) | self._named(hand, chain[1]),
            )
            if not self._config_valid(world.q, hand, chain[0], held):
                reasons.append("collision")
                continue
            motions += 1
            mark, saved = len(self.steps), world.snapshot()
            try:
                self._motion_step(
                    "carry",
                    move if move is not None else k,
                    [hand],
                    world,
                    {hand: chain[0]},
                    held,
                    arc=arc,
                    budget=self._attempt_budget(motions),
                )
                lowered = self._placement(
                    held=Held(hand, T_so),
                    touching=frozenset({hand}),
                    on_surface=True,
                )
                self._straight_step("lower", k, hand, world, chain[1:], lowered, arc=arc)
                world.T_world_object = P
                self._hold_step("open", k, hand, world, 0.0, holder=end.end_effector)
                world.holder, world.T_site_object = end.end_effector, None
                free = self._placement(
                    T_world_object=P, touching=frozenset({hand}), on_surface=True
                )
                self._retreat(k, hand, world, retreat, free, arc)
            except StepInfeasible as exc:
                del self.steps[mark:]
                world.restore(saved)
                reasons.append(exc.reason)
                if motions >= self.s.motion_tries:
                    break
                continue
            self._park(k, hand, world, self._placement(T_world_object=P, on_surface=True))
            if final is None:
                self.memory.put(key, P)
            return
        raise StepInfeasible(
            f"no feasible placement of the object with {hand} ({g_hand.id}) on {end.end_effector} "
            f"in {ws.id} ({len(reasons)} candidates tried)",
            arc=arc,
            reason=_dominant(reasons),
        )

    def _handoff(self, k: int, move: int | None, start: State, end: State, world: _World) -> None:
        giver, receiver = start.end_effector, end.end_effector
        g_giver, g_receiver = self.grasps[start.grasp], self.grasps[end.grasp]
        arc = (start, end)
        ws = self._workspace(end.workspace)
        assert world.T_site_object is not None
        T_so_giver = world.T_site_object
        approach_r = self._approach(g_receiver)
        approach_g = self._approach(g_giver)
        home = self.robot.home()
        d = self.robot.site_pose(receiver, home)[:3, 3] - self.robot.site_pose(giver, home)[:3, 3]
        d[2] = 0.0
        preferred = d / (np.linalg.norm(d) or 1.0)
        key = ("handoff", g_giver.id, g_receiver.id, ws.id)
        remembered = self.memory.get(key)
        seeds = cand.handoff_poses(
            ws, inverse(T_so_giver), approach_r[-1], preferred, self.rng, self.s.candidates
        )
        poses = ([remembered] if remembered is not None else []) + seeds
        reasons: list[FailureReason] = []
        motions = 0
        tried = 0
        queue = list(poses)
        while queue and tried < self.s.handoff_tries:
            self._check_time(arc)
            P = queue.pop(0)
            tried += 1
            q_g = self._ik_chain(giver, [P @ inverse(T_so_giver)], world.q)
            if q_g is None:
                reasons.append("ik")
                continue
            q_mid = dict(world.q) | self._named(giver, q_g[0])
            q_r = self._ik_chain(receiver, [P @ a for a in approach_r], q_mid)
            if q_r is None:
                reasons.append("ik")
                if tried <= 6:  # local search around the best-scored candidates
                    queue[:0] = [cand.jitter(P, self.rng, 0.03, 0.25) for _ in range(2)]
                continue
            held = self._placement(held=Held(giver, T_so_giver))
            both = dict(q_mid) | self._named(receiver, q_r[0])
            check = self.robot.validity(both, [], held)
            if not check(np.zeros(0)):
                reasons.append("collision")
                continue
            motions += 1
            mark, saved = len(self.steps), world.snapshot()
            try:
                self._motion_step(
                    "move",
                    move if move is not None else k,
                    [giver, receiver],
                    world,
                    {giver: q_g[0], receiver: q_r[0]},
                    held,
                    arc=arc,
                    budget=self._attempt_budget(motions),
                )
                touch = self._placement(
                    held=Held(giver, T_so_giver), touching=frozenset({receiver})
                )
                self._straight_step("approach", k, receiver, world, q_r, touch, arc=arc)
                world.T_world_object = P
                self._hold_step("close", k, receiver, world, self._closure(g_receiver))
                T_so_receiver = inverse(self.robot.site_pose(receiver, world.q)) @ P
                self._hold_step("open", k, giver, world, 0.0, holder=receiver)
                world.holder, world.T_site_object = receiver, T_so_receiver
                retreat = self._ik_chain(giver, [P @ a for a in reversed(approach_g[:-1])], world.q)
                held_r = self._placement(
                    held=Held(receiver, T_so_receiver), touching=frozenset({giver})
                )
                self._retreat(k, giver, world, retreat, held_r, arc)
            except StepInfeasible as exc:
                del self.steps[mark:]
                world.restore(saved)
                reasons.append(exc.reason)
                if motions >= self.s.motion_tries:
                    break
                continue
            self._park(k, giver, world, self._placement(held=Held(receiver, T_so_receiver)))
            self.memory.put(key, P)
            return
        raise StepInfeasible(
            f"no feasible handoff {giver} ({g_giver.id}) -> {receiver} ({g_receiver.id}) in {ws.id} "
            f"({tried} poses tried)",
            arc=arc,
            reason=_dominant(reasons),
            exhaustive=motions < self.s.motion_tries and not queue,
        )

    def _carry_to_workspace(self, k: int, start: State, end: State, world: _World) -> None:
        """A plan ending in a hand: carry the object into the target workspace."""
        hand, arc = end.end_effector, (start, end)
        ws = self._workspace(end.workspace)
        assert world.T_site_object is not None
        cx, cy = cand.polygon_centroid(ws.polygon or [])
        assert ws.z is not None
        target = world.T_world_object.copy()
        target[:3, 3] = (cx, cy, min(ws.z[0] + 0.25, ws.z[1]))
        held = self._placement(held=Held(hand, world.T_site_object))
        for P in [target] + [cand.jitter(target, self.rng, 0.04, 0.2) for _ in range(8)]:
            chain = self._ik_chain(hand, [P @ inverse(world.T_site_object)], world.q)
            if chain is not None and self._config_valid(world.q, hand, chain[0], held):
                self._motion_step("carry", k, [hand], world, {hand: chain[0]}, held, arc=arc)
                return
        raise StepInfeasible(f"{hand} cannot carry the object into {ws.id}", arc=arc, reason="ik")

    def _park(self, k: int, hand: str, world: _World, placement: ObjectPlacement) -> None:
        if not self.s.park:
            return
        joints = self.robot.arm_joints(hand)
        home = self.robot.home()
        goal = np.array([home[j] for j in joints])
        if np.allclose(goal, [world.q[j] for j in joints], atol=1e-6):
            return
        mark = len(self.steps)
        try:
            self._motion_step(
                "move",
                k,
                [hand],
                world,
                {hand: goal},
                placement,
                arc=None,
                budget=self.s.park_budget_s,
            )
        except (StepInfeasible, GeometricFailure) as exc:
            del self.steps[mark:]
            log.debug("not parking %s: %s", hand, exc)

    # ------------------------------------------------------------------ building blocks
    def _retreat(
        self,
        k: int,
        hand: str,
        world: _World,
        chain: list[Vector] | None,
        placement: ObjectPlacement,
        arc: tuple[State, State],
    ) -> None:
        """Back the empty hand away: along its approach reversed, else along its own axis."""
        if chain:
            try:
                self._straight_step("retreat", k, hand, world, chain, placement, arc=arc)
                return
            except StepInfeasible:
                log.debug("approach-reversed retreat of %s blocked; backing off", hand)
        site = self.robot.site_pose(hand, world.q)
        back = translated(site, -self.s.backoff * site[:3, 2])
        backoff = self._ik_chain(hand, [back], world.q)
        if backoff is None:
            raise StepInfeasible(f"no IK for the retreat of {hand}", arc=arc, reason="ik")
        self._straight_step("retreat", k, hand, world, backoff, placement, arc=arc)

    def _placement(self, **fields: object) -> ObjectPlacement:
        return ObjectPlacement(object_id=self.object_id, **fields)  # type: ignore[arg-type]

    def _named(self, hand: str, q_arm: Vector) -> dict[str, float]:
        return dict(zip(self.robot.arm_joints(hand), (float(v) for v in q_arm), strict=True))

    def _ik_chain(
        self, hand: str, targets: list[Matrix], q_seed: dict[str, float]
    ) -> list[Vector] | None:
        chain: list[Vector] = []
        seed = dict(q_seed)
        robot_only = ObjectPlacement()  # self-collision and the static scene, no object
        for T in targets:
            q = self.robot.solve_ik(hand, T, seed, self.rng, placement=robot_only)
            if q is None:
                return None
            chain.append(q)
            seed |= self._named(hand, q)
        return chain

    def _config_valid(
        self, q: dict[str, float], hand: str, q_arm: Vector, placement: ObjectPlacement
    ) -> bool:
        check = self.robot.validity(dict(q) | self._named(hand, q_arm), [], placement)
        return check(np.zeros(0))

    def _check_time(self, arc: tuple[State, State]) -> None:
        if self.cancel is not None and self.cancel.is_set():
            raise StepInfeasible("cancelled", arc=arc, reason="timeout")
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise StepInfeasible("the planning deadline passed", arc=arc, reason="timeout")

    def _attempt_budget(self, attempt: int) -> float:
        """Motion budget of the n-th candidate: short ones first, the full one last, so an
        awkward candidate costs little when an easier one follows."""
        if attempt >= self.s.motion_tries:
            return self.s.motion_budget_s
        return self.s.motion_budget_s * self.s.early_budget_share

    def _budget(self) -> float:
        if self.deadline is None:
            return self.s.motion_budget_s
        return max(0.05, min(self.s.motion_budget_s, self.deadline - time.monotonic()))

    def _motion_step(
        self,
        kind: StepKind,
        k: int,
        hands: list[str],
        world: _World,
        goals: dict[str, Vector],
        placement: ObjectPlacement,
        *,
        arc: tuple[State, State] | None,
        budget: float | None = None,
    ) -> None:
        joints = [j for h in hands for j in self.robot.arm_joints(h)]
        start = np.array([world.q[j] for j in joints])
        goal = np.concatenate([goals[h] for h in hands])
        lower, upper = self.robot.limits(joints)
        is_valid = self.robot.validity(world.q, joints, placement)
        self._motions += 1
        try:
            path = self.motion.plan(
                start,
                goal,
                lower=lower,
                upper=upper,
                is_valid=is_valid,
                seed=self.seed * 1009 + self._motions,
                time_budget_s=min(budget, self._budget()) if budget else self._budget(),
                cancel=self.cancel,
                resolution=self.s.resolution,
            )
        except InvalidEndpoint as exc:
            raise StepInfeasible(
                f"{kind}: {exc.message}", arc=arc or _NO_ARC, reason="collision"
            ) from exc
        except NoPathFound as exc:
            raise StepInfeasible(
                f"{kind}: {exc.message}", arc=arc or _NO_ARC, reason=exc.reason
            ) from exc
        self._emit(kind, k, hands, joints, path, self.s.vmax, world, placement)

    def _straight_step(
        self,
        kind: StepKind,
        k: int,
        hand: str,
        world: _World,
        chain: list[Vector],
        placement: ObjectPlacement,
        *,
        arc: tuple[State, State],
    ) -> None:
        joints = self.robot.arm_joints(hand)
        waypoints = np.array([[world.q[j] for j in joints], *chain])
        is_valid = self.robot.validity(world.q, joints, placement)
        if first_invalid(waypoints, is_valid, self.s.resolution) is not None:
            raise StepInfeasible(f"{kind} of {hand} collides", arc=arc, reason="collision")
        self._emit(
            kind, k, [hand], joints, JointPath(waypoints), self.s.vmax_slow, world, placement
        )

    def _hold_step(
        self,
        kind: StepKind,
        k: int,
        hand: str,
        world: _World,
        closure: float,
        holder: str | None = None,
    ) -> None:
        joints = self.robot.arm_joints(hand)
        q = [world.q[j] for j in joints]
        from schemas.cartesian import JointTrajectory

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
        world: _World,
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


def _dominant(reasons: list[FailureReason]) -> FailureReason:
    if not reasons:
        return "pose"
    order: list[FailureReason] = ["timeout", "no_path", "collision", "ik", "pose"]
    counts = {r: reasons.count(r) for r in set(reasons)}
    return max(counts, key=lambda r: (counts[r], -order.index(r)))
