"""What each step of a cartesian plan does to the object and needs of it, read from the plan.

A step's effect is derived from the plan itself (its holders, expected object poses and
trajectories), not from how the conversion built it, so any cartesian plan can be scheduled:

* ``placement``: where the object is while the step runs (held by the hand that holds it,
  or resting where the step leaves it), which hands may touch it and whether it may touch
  its support; the collision check of a motion uses it.
* ``changes``: the step moves the object or changes who holds it (a hand command, a motion
  of the holding hand, a new holder or pose).
* ``involves``: the step depends on the object's state: its hands hold or touch the object,
  or one of them is about to (its next step of that hand approaches or closes on it).

Two steps are independent (:func:`independent`) when they share no hand and no joint and at
most one of them involves the object: a hand that neither holds the object nor is about to
touch it may move while another hand works on it. Both may involve it when only one of them
changes it and neither touches it: a receiver may move to the handoff while the giver
brings the object there.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from baton.schemas.cartesian import CartesianStep
from baton.service.geometric.robot import Held, ObjectPlacement, RobotModel
from baton.transforms import Matrix, from_pose, inverse

__all__ = ["StepEffect", "independent", "shares", "step_effects"]

TOUCHING_KINDS = frozenset({"approach", "lift", "lower", "retreat"})
"""Motions during which the step's hands may touch the object."""
SUPPORTED_KINDS = frozenset({"lift", "lower"})
"""Motions of a holding hand during which the object may still touch its support."""
ABOUT_TO_TOUCH = frozenset({"approach", "close"})
"""Steps whose hand is at the object when they start: the motion before them involves it."""
POSE_TOLERANCE = 1e-6
"""Metres (and rotation-matrix entries) under which two object poses are the same."""


@dataclass(frozen=True)
class StepEffect:
    hands: frozenset[str]
    """End-effectors the step moves or commands."""
    joints: frozenset[str]
    """Joints its trajectory drives."""
    placement: ObjectPlacement
    """The object while the step runs (a motion's collision check)."""
    changes: bool
    involves: bool
    holder_changes: bool
    """A hand command, or a new holder once the step is done."""

    @property
    def mergeable(self) -> bool:
        """A motion (a trajectory, no hand command, the same holder): picks, closes, opens
        and handoffs order the holder and are never merged."""
        return bool(self.joints) and not self.holder_changes


def shares(a: StepEffect, b: StepEffect) -> bool:
    """The two steps move a hand or a joint in common (they run one after the other)."""
    return bool(a.hands & b.hands or a.joints & b.joints)


def independent(a: StepEffect, b: StepEffect) -> bool:
    """The two steps may run at the same time (geometry permitting): they share no hand or
    joint, and at most one of them involves the object, or both do but only one of them
    changes it and neither touches it while it runs (a receiver moving to where the giver
    brings the object: the joint check sees the object moving with the giver)."""
    if shares(a, b):
        return False
    if not (a.involves and b.involves):
        return True
    untouched = not a.placement.touching and not b.placement.touching
    return untouched and not (a.changes and b.changes)


def step_effects(
    robot: RobotModel,
    steps: Sequence[CartesianStep],
    *,
    initial_joints: Mapping[str, float],
    T_world_object: Matrix,
    holder: str | None,
    object_id: str,
) -> list[StepEffect]:
    """The effect of every step, in order, starting from the plan's initial state."""
    hands_of_robot = set(robot.hands())
    q = dict(robot.home()) | dict(initial_joints)
    T_before, holder_before = T_world_object, holder
    effects: list[StepEffect] = []
    for i, step in enumerate(steps):
        commanded = {c.end_effector for c in step.hand}
        hands = frozenset(step.end_effectors) | commanded
        joints = (
            frozenset(step.trajectory.joint_names) if step.trajectory is not None else frozenset()
        )
        if step.trajectory is not None:
            q |= dict(zip(step.trajectory.joint_names, step.trajectory.positions[-1], strict=True))
        T_after = from_pose(step.expected_object_pose)
        during = step.holder if step.holder in hands_of_robot else None
        touching = hands if step.kind in TOUCHING_KINDS else frozenset()
        if during is not None:
            T_site_object = inverse(robot.site_pose(during, q)) @ T_after
            placement = ObjectPlacement(
                object_id=object_id,
                held=Held(during, T_site_object),
                touching=touching,
                on_surface=step.kind in SUPPORTED_KINDS,
            )
        else:
            placement = ObjectPlacement(
                object_id=object_id, T_world_object=T_after, touching=touching, on_surface=True
            )
        moved = not _same_pose(T_before, T_after)
        holder_changes = bool(commanded) or step.holder != holder_before
        changes = holder_changes or moved or (during is not None and during in hands)
        about_to_touch = any(_next_kind(steps, i, h) in ABOUT_TO_TOUCH for h in hands)
        involves = changes or bool(touching) or (during in hands) or about_to_touch
        effects.append(
            StepEffect(
                hands=hands,
                joints=joints,
                placement=placement,
                changes=changes,
                involves=involves,
                holder_changes=holder_changes,
            )
        )
        T_before, holder_before = T_after, step.holder
    return effects


def _next_kind(steps: Sequence[CartesianStep], i: int, hand: str) -> str | None:
    """The kind of the next step after ``i`` that moves or commands ``hand``."""
    for step in steps[i + 1 :]:
        if hand in step.end_effectors or any(c.end_effector == hand for c in step.hand):
            return step.kind
    return None


def _same_pose(a: Matrix, b: Matrix) -> bool:
    return bool(np.allclose(a, b, atol=POSE_TOLERANCE))
