"""Checks a plan must pass before the executor runs it.

``problems_of``: is the plan well formed for this scene (a cartesian part for this scene,
known object, arm joints and hands, trajectories that continue one another)? Any problem
rejects it with reason ``invalid``. ``start_mismatch``: does its start match the robot and
the object as they are now (arm joints within ``joint_tolerance_rad`` of ``initial_joints``,
the object within the monitor's tolerances of ``object_poses[0]``)? Otherwise reason
``mismatch``. Neither moves the robot.
"""

from __future__ import annotations

import math

from baton.executor.monitor import Tolerances
from baton.executor.sim import Snapshot
from baton.scenes.index import SceneIndex
from baton.scenes.symmetry import pose_error
from baton.schemas.errors import SceneError
from baton.schemas.wire import Plan

JOINT_TOLERANCE_RAD = 0.05
CONTINUITY_TOLERANCE_RAD = 0.05


def problems_of(plan: Plan, rig: SceneIndex, scene: str, object_id: str) -> list[str]:
    cart = plan.cartesian
    if cart is None:
        return ["the plan has no cartesian part (plan with level: cartesian)"]
    problems: list[str] = []
    if cart.scene != scene:
        problems.append(f"the plan is for scene {cart.scene!r}, this executor simulates {scene!r}")
    if object_id not in rig.objects:
        problems.append(
            f"object {object_id!r} is not in scene {scene!r}; objects: {', '.join(sorted(rig.objects))}"
        )
    if not cart.object_poses:
        problems.append("the plan gives no object poses (object_poses is empty)")
    unknown = [j for j in cart.initial_joints if j not in rig.actuator_of_joint]
    if unknown:
        problems.append(
            f"initial_joints name(s) {', '.join(unknown)} that are not arm joints; arm joints: "
            f"{', '.join(rig.arm_joint_names)}"
        )
    commanded: dict[str, float] = dict(cart.initial_joints)
    surfaces_and_hands = set(rig.hands) | set(rig.surfaces)
    for k, step in enumerate(cart.steps):
        for cmd in step.hand:
            if cmd.end_effector not in rig.hands:
                problems.append(
                    f"step {k} ({step.kind}) commands {cmd.end_effector!r}, not a hand; hands: "
                    f"{', '.join(sorted(rig.hands))}"
                )
        if step.holder is not None and step.holder not in surfaces_and_hands:
            problems.append(
                f"step {k} ({step.kind}) holder {step.holder!r} is neither a hand nor a surface "
                f"of the scene; known: {', '.join(sorted(surfaces_and_hands))}"
            )
        if step.action_index >= len(plan.actions):
            problems.append(
                f"step {k} belongs to action {step.action_index}, the plan has {len(plan.actions)}"
            )
        traj = step.trajectory
        if traj is None:
            continue
        try:
            rig.joint_actuators(traj.joint_names)
        except SceneError as exc:
            problems.append(f"step {k} ({step.kind}): {exc.message}")
            continue
        if len(set(traj.joint_names)) != len(traj.joint_names):
            problems.append(f"step {k} ({step.kind}) names a joint twice")
        for j, name in enumerate(traj.joint_names):
            first = traj.positions[0][j]
            before = commanded.get(name)
            if before is not None and abs(first - before) > CONTINUITY_TOLERANCE_RAD:
                problems.append(
                    f"step {k} ({step.kind}) starts joint {name} at {first:.3f} rad but the plan "
                    f"leaves it at {before:.3f} rad (jump {abs(first - before):.3f} rad, "
                    f"tolerance {CONTINUITY_TOLERANCE_RAD:g})"
                )
                break
        for j, name in enumerate(traj.joint_names):
            commanded[name] = traj.positions[-1][j]
    return problems


def start_mismatch(
    plan: Plan,
    rig: SceneIndex,
    snapshot: Snapshot,
    object_id: str,
    *,
    joint_tolerance_rad: float = JOINT_TOLERANCE_RAD,
    tolerances: Tolerances = Tolerances(),
) -> str | None:
    """Why the plan cannot start from the current state, or None if it can."""
    cart = plan.cartesian
    assert cart is not None
    current = dict(zip(snapshot.joint_names, snapshot.joint_positions, strict=True))
    worst = max(
        ((abs(v - current[j]), j) for j, v in cart.initial_joints.items() if j in current),
        default=(0.0, ""),
    )
    if worst[0] > joint_tolerance_rad:
        j = worst[1]
        return (
            f"the plan starts joint {j} at {cart.initial_joints[j]:.3f} rad, the robot is at "
            f"{current[j]:.3f} rad ({worst[0]:.3f} rad apart, tolerance {joint_tolerance_rad:g})"
        )
    observed = snapshot.objects.get(object_id)
    if observed is None:
        return f"object {object_id!r} is not simulated"
    error = pose_error(observed, cart.object_poses[0], rig.objects[object_id].symmetry)
    if not error.within(tolerances.position_m, tolerances.orientation_rad):
        x, y, z = observed.position
        ex, ey, ez = cart.object_poses[0].position
        return (
            f"the plan starts with {object_id} at ({ex:.3f}, {ey:.3f}, {ez:.3f}), it is at "
            f"({x:.3f}, {y:.3f}, {z:.3f}) ({error.position_m * 100:.1f} cm, "
            f"{math.degrees(error.orientation_rad):.1f} deg apart; tolerance "
            f"{tolerances.position_m * 100:.1f} cm, {math.degrees(tolerances.orientation_rad):.0f} deg)"
        )
    return None
