"""Execution monitoring: is the object where the step that just ran says it should be?

After every step (once the physics has settled for a moment) the simulated object is
compared with the step's ``expected_object_pose`` and its contacts with the step's
``holder``:

- held by a hand (``holder`` is a hand): the hand's fingers touch the object, nothing else
  holds it up (no table contact once it has been lifted), and it is within tolerance of the
  expected pose. No finger contact: ``dropped``; touching but off: ``slipped`` (set down
  off its place by a ``lower``, the hand still on it: ``misplaced``). A hand of
  the step other than the holder (the giver of a handoff, once it has retreated) must have
  let go: ``not_released``.
- on a surface (``holder`` is a surface): the object touches the surface and is within
  tolerance (``misplaced`` otherwise); after a hand's ``retreat`` that hand no longer
  touches it (``not_released``).

Orientation errors are taken modulo the object's symmetry (``baton.scenes.symmetry``, the rule the planner uses too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from baton.executor.sim import Simulation
from baton.scenes.symmetry import PoseError, pose_error
from baton.schemas.cartesian import CartesianStep
from baton.schemas.common import Pose
from baton.schemas.execution import FailureKind


@dataclass(frozen=True)
class Tolerances:
    position_m: float = 0.025
    orientation_rad: float = math.radians(15.0)
    grasp_position_m: float = 0.01
    """Tighter, right after a hand has closed on the object (``close``, ``lift``): a grasp
    taken off-centre would carry its offset into the placement, while the replanning that
    catches it here starts from the pose the object really has."""
    grasp_orientation_rad: float = math.radians(8.0)

    def for_step(self, kind: str) -> tuple[float, float]:
        if kind in GRASPING:
            return self.grasp_position_m, self.grasp_orientation_rad
        return self.position_m, self.orientation_rad


@dataclass(frozen=True)
class StepCheck:
    ok: bool
    reason: FailureKind | None
    message: str
    observed: Pose
    error: PoseError
    touching: frozenset[str]
    contacts: tuple[str, ...] = ()
    """Names of the geoms touching the object."""


ON_SUPPORT = frozenset({"approach", "close"})
GRASPING = frozenset({"close", "lift"})
"""Steps after which a hand-held object may still rest on its support."""


def check_step(
    sim: Simulation,
    step: CartesianStep,
    object_id: str,
    tolerances: Tolerances = Tolerances(),
    expected: Pose | None = None,
) -> StepCheck:
    """``expected``: where the object should be, when not the step's ``expected_object_pose``
    (the executor's servo moved the hand to where the object was measured)."""
    expected = step.expected_object_pose if expected is None else expected
    observed = sim.object_pose(object_id)
    error = pose_error(observed, expected, sim.symmetry(object_id))
    touching = frozenset(sim.touching(object_id))
    tol_position, tol_orientation = tolerances.for_step(step.kind)
    in_tolerance = error.within(tol_position, tol_orientation)
    where = (
        f"object {object_id} at {_fmt(observed)}, expected {_fmt(expected)} "
        f"(error {error.position_m * 100:.1f} cm, {math.degrees(error.orientation_rad):.1f} deg; "
        f"tolerance {tol_position * 100:.1f} cm, "
        f"{math.degrees(tol_orientation):.0f} deg); touching: "
        f"{', '.join(sorted(touching)) or 'nothing'}"
    )

    contacts = tuple(sim.geom_names(sim.contacts_of(object_id)))

    def result(reason: FailureKind | None, message: str) -> StepCheck:
        return StepCheck(reason is None, reason, message, observed, error, touching, contacts)

    holder = step.holder
    if holder is None:
        return result(None, where)
    hands = sim.index.hands
    if holder in hands:
        fingers = sim.contacts_of(object_id) & hands[holder].finger_geoms
        if not fingers:
            return result(
                "dropped", f"{holder} does not hold the object after {step.kind}: {where}"
            )
        supports = touching & set(sim.index.surfaces)
        if supports and step.kind == "lower" and not in_tolerance:
            return result(
                "misplaced",
                f"the object, held by {holder}, rests on {', '.join(sorted(supports))} but not "
                f"where {step.kind} should leave it: {where}",
            )
        if supports and step.kind not in ON_SUPPORT and not in_tolerance:
            return result(
                "dropped",
                f"the object rests on {', '.join(sorted(supports))} instead of being held by "
                f"{holder} after {step.kind}: {where}",
            )
        if step.kind == "retreat":
            others = sorted((touching & set(hands)) & (set(step.end_effectors) - {holder}))
            if others:
                return result(
                    "not_released",
                    f"{', '.join(others)} still touch(es) the object after {step.kind}: {where}",
                )
        if not in_tolerance:
            return result("slipped", f"the object slipped in {holder} after {step.kind}: {where}")
        return result(None, where)
    # held by a surface (placed, or not picked yet)
    still = sorted(touching & set(step.end_effectors) & set(hands))
    if step.kind == "open" and still and holder not in touching:
        return result(
            "not_released",
            f"{', '.join(still)} still hold(s) the object off {holder} after open: {where}",
        )
    if step.kind == "retreat" and still:
        return result(
            "not_released",
            f"{', '.join(still)} still touch(es) the object after retreat: {where}",
        )
    if not in_tolerance:
        return result("misplaced", f"the object is not where {step.kind} should leave it: {where}")
    if holder in sim.index.surfaces and holder not in touching:
        return result(
            "misplaced", f"the object does not rest on {holder} after {step.kind}: {where}"
        )
    return result(None, where)


def _fmt(pose: Pose) -> str:
    x, y, z = pose.position
    return f"({x:.3f}, {y:.3f}, {z:.3f})"
