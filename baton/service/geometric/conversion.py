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
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from baton.scenes.symmetry import Symmetry
from baton.schemas.cartesian import CartesianPlan, FailureReason
from baton.schemas.common import Pose, State
from baton.schemas.database import Database, GraspRecord, WorkspaceRecord
from baton.schemas.errors import GeometricFailure
from baton.schemas.wire import Action
from baton.service.geometric import candidates as cand
from baton.service.geometric.prefixes import Checkpoint, PrefixMemo
from baton.service.geometric.robot import Held
from baton.service.geometric.steps import (
    Attempt,
    ConversionSettings,
    StepBuilder,
    StepInfeasible,
    World,
    dominant,
)
from baton.service.semantic.localize import signed_depth
from baton.transforms import (
    Matrix,
    from_pose,
    inverse,
    make,
    rot_z,
    to_pose,
    translated,
    up_in_frame,
)

log = logging.getLogger(__name__)

NEAR_EDGE_M = 0.03
"""A pick or place that fails for want of IK this close inside its workspace's edge says so."""

__all__ = ["ConversionSettings", "Converter", "PoseMemory", "StepInfeasible"]


@dataclass
class PoseMemory:
    """Object poses of plans found before, per (kind, grasps, workspace): tried first."""

    poses: dict[tuple[str, ...], Matrix] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def get(self, key: tuple[str, ...]) -> Matrix | None:
        with self.lock:
            return self.poses.get(key)

    def put(self, key: tuple[str, ...], pose: Matrix) -> None:
        with self.lock:
            self.poses[key] = pose


class Converter:
    """Converts one semantic plan with the steps its :class:`StepBuilder` makes; single use
    (the builder carries the state of the robot)."""

    def __init__(
        self,
        db: Database,
        build: StepBuilder,
        *,
        memory: PoseMemory,
        initial_joints: dict[str, float],
        prefixes: PrefixMemo | None = None,
    ) -> None:
        self.db = db
        self.build = build
        self.robot = build.robot
        self.s = build.s
        self.memory = memory
        self.prefixes = prefixes
        """Checkpoints of this request's earlier rounds (``prefixes.py``); None: none kept."""
        self._handoff_pose: Matrix | None = None
        """The object pose of the last handoff made."""
        self._learned: dict[tuple[str, ...], Matrix] = {}
        """Poses that worked in this conversion: remembered once the whole plan is found (a
        handoff pose after which the placement fails is not one to try first again)."""
        self.initial = dict(initial_joints)
        self.grasps = {g.id: g for g in db.grasps}
        self.workspaces = {w.id: w for w in db.workspaces}
        self.movable = {e.id: e.movable for e in db.end_effectors}
        self.shape = next((o.shape for o in db.objects if o.id == build.object_id), None)

    # ------------------------------------------------------------------ entry
    def convert(
        self, states: Sequence[State], actions: Sequence[Action], T_start: Matrix, T_target: Matrix
    ) -> CartesianPlan:
        first = states[0]
        world = World(dict(self.initial), T_start, first.end_effector, None)
        if self.movable[first.end_effector]:
            T_so = self._in_hand(self.grasps[first.grasp])
            world.T_site_object = T_so
            world.T_world_object = self.robot.site_pose(first.end_effector, world.q) @ T_so
        poses: list[Matrix | None] = [world.T_world_object] + [None] * (len(states) - 1)
        state_at, resume_at = 0, 0
        pending_move: int | None = None
        handoff: _HandoffDone | None = None
        resumed = self.prefixes.longest(states, actions) if self.prefixes is not None else None
        if resumed is not None:
            resume_at, checkpoint = resumed
            state_at = self._resume(checkpoint, world, poses)
            log.debug("conversion resumed after %d converted action(s)", resume_at)
        for k in range(resume_at, len(actions)):
            action = actions[k]
            end_index = state_at + (len(action.via) - 1 if action.kind == "move" else 1)
            last = k == len(actions) - 1
            if action.kind == "move":
                pending_move = k
                if last:
                    self._carry_to_workspace(k, action.start, action.end, world)
            elif action.kind == "pick":
                self._pick(k, action.start, action.end, world)
                handoff = None
            elif action.kind == "place":
                final = T_target if last else None
                redone = self._place_after(k, pending_move, action, world, final, handoff)
                if redone is not None:
                    poses[redone] = self._handoff_pose
                pending_move, handoff = None, None
            else:
                saved, mark = world.snapshot(), len(self.build.steps)
                self._handoff(k, pending_move, action.start, action.end, world)
                handoff = _HandoffDone(k, pending_move, action, saved, mark, end_index)
                pending_move = None
            for i in range(state_at + 1, end_index + 1):
                poses[i] = world.T_world_object
            state_at = end_index
            if self.prefixes is not None and not last and pending_move is None and handoff is None:
                self.prefixes.put(
                    states[: end_index + 1],
                    actions[: k + 1],
                    self._checkpoint(world, poses, end_index),
                )
        filled = [p if p is not None else world.T_world_object for p in poses]
        for key, pose in self._learned.items():
            self.memory.put(key, pose)
        return CartesianPlan(
            scene=self.robot.scene_name,
            seed=self.build.seed,
            object_poses=[to_pose(p) for p in filled],
            initial_joints=self.initial,
            steps=self.build.steps,
        )

    # ------------------------------------------------------------------ prefixes
    def _checkpoint(self, world: World, poses: list[Matrix | None], state_at: int) -> Checkpoint:
        return Checkpoint(
            world=world.snapshot(),
            builder=self.build.mark(),
            poses=tuple(poses[: state_at + 1]),
            state_at=state_at,
            learned=dict(self._learned),
            handoff_pose=self._handoff_pose,
        )

    def _resume(self, checkpoint: Checkpoint, world: World, poses: list[Matrix | None]) -> int:
        """Carry on from ``checkpoint``; returns the index of its last state."""
        world.restore(checkpoint.world)
        self.build.resume(checkpoint.builder)
        poses[: len(checkpoint.poses)] = checkpoint.poses
        self._learned = dict(checkpoint.learned)
        self._handoff_pose = checkpoint.handoff_pose
        return checkpoint.state_at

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
    def _pick(self, k: int, start: State, end: State, world: World) -> None:
        hand, g = end.end_effector, self.grasps[end.grasp]
        arc = (start, end)
        approach = self._approach(g)
        reasons: list[FailureReason] = []
        motions = 0
        rest = self.grasps[start.grasp].object_in_end_effector
        for P in self._symmetric_variants(world.T_world_object, rest):
            self.build.check_time(arc)
            chain = self.build.ik_chain(hand, [P @ a for a in approach], world.q, reasons)
            if chain is None:
                continue
            free = self.build.placement(T_world_object=P, on_surface=True)
            if not self.build.config_valid(world.q, hand, chain[0], free):
                reasons.append("collision")
                continue
            # the approach and the lift's IK, checked before the motion to the approach
            touch = self.build.placement(
                T_world_object=P, touching=frozenset({hand}), on_surface=True
            )
            q_above = dict(world.q) | self.build.named(hand, chain[0])
            blocked = self.build.straight_blocked(
                "approach", hand, q_above, np.array([chain[0], *chain]), touch
            )
            if blocked is not None:
                reasons.append(blocked[1])
                continue
            q_at = dict(world.q) | self.build.named(hand, chain[-1])
            site = self.robot.site_pose(hand, q_at)
            lifted = translated(site, (0, 0, self.s.lift_height))
            if self.build.ik_chain(hand, [lifted], q_at, precheck=True) is None:
                reasons.append("ik")
                continue
            motions += 1
            with Attempt(self.build, world, reasons) as attempt:
                self.build.motion_step(
                    "move",
                    k,
                    [hand],
                    world,
                    {hand: chain[0]},
                    free,
                    arc=arc,
                    checks=self.build.attempt_budget(motions),
                )
                self.build.straight_step("approach", k, hand, world, chain, touch, arc=arc)
                self.build.hold_step("close", k, hand, world, self._closure(g))
                site = self.robot.site_pose(hand, world.q)
                T_so = inverse(site) @ P
                lift = self.build.ik_chain(
                    hand, [translated(site, (0, 0, self.s.lift_height))], world.q
                )
                if lift is None:
                    raise StepInfeasible(f"no IK lifting {g.id} with {hand}", arc=arc, reason="ik")
                held = self.build.placement(
                    held=Held(hand, T_so), touching=frozenset({hand}), on_surface=True
                )
                self.build.straight_step("lift", k, hand, world, lift, held, arc=arc)
            if attempt.failed:
                if motions >= self.s.motion_tries:
                    break
                continue
            world.holder, world.T_site_object = hand, T_so
            return
        raise StepInfeasible(
            f"{hand} cannot pick the object with {g.id} ({len(reasons)} object frames tried)"
            + self.build.collided(reasons)
            + self._near_edge(start.workspace, world.T_world_object, reasons),
            arc=arc,
            reason=dominant(reasons),
        )

    def _near_edge(
        self, workspace: str, T_world_object: Matrix, reasons: list[FailureReason]
    ) -> str:
        """``"; <how near the edge of workspace>"`` for a pick or a place of a pose the user
        gave that failed for want of IK within :data:`NEAR_EDGE_M` of its workspace's edge,
        else ``""`` (outside trial: a pose 1 cm inside a derived workspace failed IK with no
        word of why: a workspace's edge is where its grasps stop reaching)."""
        polygon = self.workspaces[workspace].polygon
        if polygon is None or dominant(reasons) != "ik":
            return ""
        x, y = float(T_world_object[0, 3]), float(T_world_object[1, 3])
        depth = signed_depth([(float(a), float(b)) for a, b in polygon], x, y)
        if not 0.0 <= depth < NEAR_EDGE_M:
            return ""
        return (
            f"; the object is {1e3 * depth:.0f} mm inside the edge of workspace {workspace!r}, "
            "where its grasps stop reaching (a derived workspace ends where most of them "
            "fail): a pose further inside is likelier to be reached"
        )

    def _symmetric_variants(self, T: Matrix, rest: Pose | None = None) -> list[Matrix]:
        """The same physical object pose in every frame its shape's symmetry allows; for a
        cylinder resting on a surface (``rest``: its surface grasp's resting pose), the
        turns about its axis start from the one in which it rests as ``rest`` has it."""
        shape = self.shape
        symmetry = Symmetry.of_shape(None if shape is None else shape.type)
        if rest is not None and symmetry.kind == "cylinder":
            T = T @ _roll_to_rest(T, rest)
        return [T @ F for F in symmetry.symmetric_frames(self.s.symmetry_samples)]

    def _place(
        self,
        k: int,
        move: int | None,
        start: State,
        end: State,
        world: World,
        final: Matrix | None,
    ) -> None:
        hand, g_hand, g_table = start.end_effector, self.grasps[start.grasp], self.grasps[end.grasp]
        arc = (start, end)
        ws = self._workspace(end.workspace)
        T_so = _held(world, arc=arc)
        if g_table.object_in_end_effector is None:
            raise GeometricFailure(
                f"grasp {g_table.id!r} has no object_in_end_effector: the object cannot be "
                "placed on its surface"
            )
        T_os = inverse(T_so)
        key = ("place", g_hand.id, g_table.id, ws.id)
        if final is not None:
            poses = self._symmetric_variants(final, g_table.object_in_end_effector)
        else:
            remembered = self._learned.get(key, self.memory.get(key))
            poses = ([remembered] if remembered is not None else []) + cand.surface_poses(
                ws, g_table.object_in_end_effector, self.build.rng, self.s.candidates
            )
        approach = self._approach(g_hand)
        held = self.build.placement(held=Held(hand, T_so))
        reasons: list[FailureReason] = []
        motions = 0
        for P in poses[: self.s.surface_tries]:
            self.build.check_time(arc)
            site = P @ T_os
            chain = self.build.ik_chain(
                hand, [translated(site, (0, 0, self.s.lift_height)), site], world.q, reasons
            )
            if chain is None:
                continue
            retreat = self.build.ik_chain(
                hand,
                [P @ a for a in reversed(approach[:-1])],
                dict(world.q) | self.build.named(hand, chain[1]),
            )
            if not self.build.config_valid(world.q, hand, chain[0], held):
                reasons.append("collision")
                continue
            # the lowering and an IK for the retreat, checked before the carry motion
            lowered = self.build.placement(
                held=Held(hand, T_so),
                touching=frozenset({hand}),
                on_surface=True,
            )
            q_above = dict(world.q) | self.build.named(hand, chain[0])
            blocked = self.build.straight_blocked("lower", hand, q_above, np.array(chain), lowered)
            if blocked is not None:
                reasons.append(blocked[1])
                continue
            q_down = dict(world.q) | self.build.named(hand, chain[1])
            if not retreat and self.build.backoff_chain(hand, q_down, precheck=True) is None:
                reasons.append("ik")
                continue
            motions += 1
            with Attempt(self.build, world, reasons) as attempt:
                self.build.motion_step(
                    "carry",
                    move if move is not None else k,
                    [hand],
                    world,
                    {hand: chain[0]},
                    held,
                    arc=arc,
                    checks=self.build.attempt_budget(motions),
                )
                self.build.straight_step("lower", k, hand, world, chain[1:], lowered, arc=arc)
                world.T_world_object = P
                self.build.hold_step("open", k, hand, world, 0.0, holder=end.end_effector)
                world.holder, world.T_site_object = end.end_effector, None
                free = self.build.placement(
                    T_world_object=P, touching=frozenset({hand}), on_surface=True
                )
                self.build.retreat(k, hand, world, retreat, free, arc)
            if attempt.failed:
                if motions >= self.s.motion_tries:
                    break
                continue
            self.build.park(k, hand, world, self.build.placement(T_world_object=P, on_surface=True))
            if final is None:
                self._learned[key] = P
            return
        raise StepInfeasible(
            f"no feasible placement of the object with {hand} ({g_hand.id}) on {end.end_effector} "
            f"in {ws.id} ({len(reasons)} candidates tried)"
            + self.build.collided(reasons)
            + (self._near_edge(ws.id, final, reasons) if final is not None else ""),
            arc=arc,
            reason=dominant(reasons),
        )

    def _place_after(
        self,
        k: int,
        move: int | None,
        action: Action,
        world: World,
        final: Matrix | None,
        handoff: _HandoffDone | None,
    ) -> int | None:
        """The placement; if it fails right after a handoff, the handoff again at another
        pose (``handoff_retries`` times at most), then the placement again: a handoff pose
        after which no placement is feasible is not the plan's only one. Returns the state
        index of the handoff redone (its object pose changed), or None."""
        avoid: list[Matrix] = []
        redone: int | None = None
        while True:
            try:
                self._place(k, move, action.start, action.end, world, final)
                return redone
            except StepInfeasible as failure:
                if handoff is None or len(avoid) >= self.s.handoff_retries:
                    raise
                assert self._handoff_pose is not None
                avoid.append(self._handoff_pose)
                del self.build.steps[handoff.mark :]
                world.restore(handoff.saved)
                a = handoff.action
                log.debug("placement failed after a handoff (%s); another handoff pose", failure)
                try:
                    self._handoff(handoff.k, handoff.move, a.start, a.end, world, avoid=avoid)
                except StepInfeasible:
                    raise failure from None
                redone = handoff.state_index

    def _handoff(
        self,
        k: int,
        move: int | None,
        start: State,
        end: State,
        world: World,
        avoid: Sequence[Matrix] = (),
    ) -> None:
        giver, receiver = start.end_effector, end.end_effector
        g_giver, g_receiver = self.grasps[start.grasp], self.grasps[end.grasp]
        arc = (start, end)
        ws = self._workspace(end.workspace)
        T_so_giver = _held(world, arc=(start, end))
        approach_r = self._approach(g_receiver)
        approach_g = self._approach(g_giver)
        home = self.robot.home()
        d = self.robot.site_pose(receiver, home)[:3, 3] - self.robot.site_pose(giver, home)[:3, 3]
        d[2] = 0.0
        preferred = d / (np.linalg.norm(d) or 1.0)
        key = ("handoff", g_giver.id, g_receiver.id, ws.id)
        remembered = self._learned.get(key, self.memory.get(key))
        seeds = cand.handoff_poses(
            ws, inverse(T_so_giver), approach_r[-1], preferred, self.build.rng, self.s.candidates
        )
        poses = [
            p
            for p in ([remembered] if remembered is not None else []) + seeds
            if not any(_same_place(p, a) for a in avoid)
        ]
        reasons: list[FailureReason] = []
        motions = 0
        tried = 0
        queue = list(poses)
        while queue and tried < self.s.handoff_tries:
            self.build.check_time(arc)
            P = queue.pop(0)
            tried += 1
            q_g = self.build.ik_chain(giver, [P @ inverse(T_so_giver)], world.q)
            if q_g is None:
                reasons.append("ik")
                continue
            q_mid = dict(world.q) | self.build.named(giver, q_g[0])
            q_r = self.build.ik_chain(receiver, [P @ a for a in approach_r], q_mid)
            if q_r is None:
                reasons.append("ik")
                if tried <= 6:  # local search around the best-scored candidates
                    queue[:0] = [cand.jitter(P, self.build.rng, 0.03, 0.25) for _ in range(2)]
                continue
            held = self.build.placement(held=Held(giver, T_so_giver))
            both = dict(q_mid) | self.build.named(receiver, q_r[0])
            if not self.build.valid_at(both, held):
                reasons.append("collision")
                continue
            # What follows the motion, checked before it (a handoff motion costs thousands
            # of checks, these a few hundred): the receiver's approach from where the motion
            # leaves it, and an IK for the giver's retreat once the receiver holds.
            touch = self.build.placement(
                held=Held(giver, T_so_giver), touching=frozenset({receiver})
            )
            q_now = [both[j] for j in self.robot.arm_joints(receiver)]
            blocked = self.build.straight_blocked(
                "approach", receiver, both, np.array([q_now, *q_r]), touch
            )
            if blocked is not None:
                reasons.append(blocked[1])
                continue
            q_held = dict(both) | self.build.named(receiver, q_r[-1])
            retreat_poses = [P @ a for a in reversed(approach_g[:-1])]
            if (
                not self.build.ik_chain(giver, retreat_poses, q_held, precheck=True)
                and self.build.backoff_chain(giver, q_held, precheck=True) is None
            ):
                reasons.append("ik")
                continue
            motions += 1
            with Attempt(self.build, world, reasons) as attempt:
                self.build.handoff_move(
                    move if move is not None else k,
                    (giver, q_g[0]),
                    (receiver, q_r[0]),
                    world,
                    held,
                    arc=arc,
                    checks=self.build.attempt_budget(motions),
                )
                self.build.straight_step("approach", k, receiver, world, q_r, touch, arc=arc)
                world.T_world_object = P
                self.build.hold_step("close", k, receiver, world, self._closure(g_receiver))
                T_so_receiver = inverse(self.robot.site_pose(receiver, world.q)) @ P
                self.build.hold_step("open", k, giver, world, 0.0, holder=receiver)
                world.holder, world.T_site_object = receiver, T_so_receiver
                retreat = self.build.ik_chain(giver, retreat_poses, world.q)
                held_r = self.build.placement(
                    held=Held(receiver, T_so_receiver), touching=frozenset({giver})
                )
                self.build.retreat(k, giver, world, retreat, held_r, arc)
            if attempt.failed:
                if motions >= self.s.motion_tries:
                    break
                continue
            self.build.park(
                k, giver, world, self.build.placement(held=Held(receiver, T_so_receiver))
            )
            self._learned[key] = P
            self._handoff_pose = P
            return
        raise StepInfeasible(
            f"no feasible handoff {giver} ({g_giver.id}) -> {receiver} ({g_receiver.id}) in {ws.id} "
            f"({tried} poses tried)" + self.build.collided(reasons),
            arc=arc,
            reason=dominant(reasons),
            exhaustive=motions < self.s.motion_tries and not queue,
        )

    def _carry_to_workspace(self, k: int, start: State, end: State, world: World) -> None:
        """A plan ending in a hand: carry the object into the target workspace."""
        hand, arc = end.end_effector, (start, end)
        ws = self._workspace(end.workspace)
        T_so = _held(world, arc=arc)
        polygon, (z_low, z_high) = cand.geometry_of(ws)
        cx, cy = cand.polygon_centroid(polygon)
        target = world.T_world_object.copy()
        target[:3, 3] = (cx, cy, min(z_low + 0.25, z_high))
        held = self.build.placement(held=Held(hand, T_so))
        for P in [target] + [cand.jitter(target, self.build.rng, 0.04, 0.2) for _ in range(8)]:
            chain = self.build.ik_chain(hand, [P @ inverse(T_so)], world.q)
            if chain is not None and self.build.config_valid(world.q, hand, chain[0], held):
                self.build.motion_step("carry", k, [hand], world, {hand: chain[0]}, held, arc=arc)
                return
        raise StepInfeasible(f"{hand} cannot carry the object into {ws.id}", arc=arc, reason="ik")


@dataclass(frozen=True)
class _HandoffDone:
    """A handoff just made, with what it takes to make it again at another pose."""

    k: int
    move: int | None
    action: Action
    saved: World
    mark: int
    """Steps before it."""
    state_index: int
    """Index of its end state in the plan."""


_SAME_PLACE_M = 0.02
_SAME_PLACE_COS = math.cos(math.radians(10.0))


def _same_place(a: Matrix, b: Matrix) -> bool:
    """Two object poses within 2 cm and 10 degrees of each other."""
    if float(np.linalg.norm(a[:3, 3] - b[:3, 3])) > _SAME_PLACE_M:
        return False
    cos = (float(np.trace(a[:3, :3].T @ b[:3, :3])) - 1.0) / 2.0
    return cos >= _SAME_PLACE_COS


def _held(world: World, *, arc: tuple[State, State]) -> Matrix:
    """The held object's pose in the holding hand's site frame; a plan that carries an
    object no hand holds is not a plan of this database."""
    if world.T_site_object is None:
        raise GeometricFailure(
            f"the plan carries the object at {arc[0]} -> {arc[1]} but no hand holds it"
        )
    return world.T_site_object


def _roll_to_rest(T: Matrix, rest: Pose) -> Matrix:
    """The turn about a cylinder's axis (its z) after which the world's up, seen in its
    frame, points where it does in the resting pose ``rest``: a lying cylinder that rolled
    (dropped, set down by a client) is grasped in the frame its surface grasp and the grasps
    taken from it were made for, not in one up to half a symmetry step (22.5 degrees of 8)
    away, in which a side grasp's fingers reach into the table. The identity when the axis
    is (about) vertical, where the roll does not move the up direction."""
    up = T[2, :3]  # world +z in the object frame
    rest_up = up_in_frame(rest.quaternion_wxyz)
    if math.hypot(up[0], up[1]) < 1e-6 or math.hypot(rest_up[0], rest_up[1]) < 1e-6:
        return np.eye(4)
    theta = math.atan2(up[1], up[0]) - math.atan2(rest_up[1], rest_up[0])
    return make(rot_z(theta))
