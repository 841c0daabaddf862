"""Plans for the viewer's tests: real semantic plans from the Planner, and a cartesian part
built by hand for the two-arm test scene (the geometric planner makes real ones)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from baton.schemas.cartesian import CartesianPlan, CartesianStep, HandCommand, JointTrajectory
from baton.schemas.common import Pose
from baton.schemas.wire import Plan, PlanPublication
from tests.viewer.geometry import site_positions

TWO_ARMS = Path(__file__).parent / "data" / "two_arms.xml"

ARM_JOINTS = {
    "left_hand": ["left_j1", "left_j2", "left_j3"],
    "right_hand": ["right_j1", "right_j2", "right_j3"],
}


def with_cartesian(plan: Plan, *, samples: int = 7, scene_path: Path = TWO_ARMS) -> Plan:
    """``plan`` with a cartesian part: a pose per state, one step per action, each hand that
    takes part moving its 3 joints; step ``k`` has ``samples + k`` waypoints. Each step's
    ``end_effector_poses`` are where MuJoCo puts the hands' sites (``scene_path``) at the
    step's end, joints carried over from step to step as a planner does."""
    joints: dict[str, float] = {}
    poses = [
        Pose(position=(0.52, -0.27 + 0.54 * k / max(1, len(plan.states) - 1), 0.8))
        for k in range(len(plan.states))
    ]
    steps = []
    for k, action in enumerate(plan.actions):
        hands = sorted({s.end_effector for s in (action.start, action.end)} & set(ARM_JOINTS))
        step_joints = [j for h in hands for j in ARM_JOINTS[h]]
        n = samples + k
        positions = np.outer(np.linspace(0.0, 0.5, n), np.ones(len(step_joints))) + 0.1 * k
        joints.update(zip(step_joints, positions[-1].tolist(), strict=True))
        sites = site_positions(scene_path, joints, hands)
        steps.append(
            CartesianStep(
                kind="move" if action.kind == "move" else "approach",
                action_index=k,
                end_effectors=hands,
                trajectory=JointTrajectory(
                    joint_names=step_joints,
                    times=list(np.linspace(0.0, 1.0, n)),
                    positions=positions.tolist(),
                ),
                hand=[HandCommand(end_effector=h, closure=1.0) for h in hands],
                holder=action.end.end_effector,
                expected_object_pose=poses[min(k + 1, len(poses) - 1)],
                end_effector_poses={
                    h: Pose(position=tuple(float(v) for v in sites[h])) for h in hands
                },
            )
        )
    cartesian = CartesianPlan(scene="two_arms", seed=1, object_poses=poses, steps=steps)
    return plan.model_copy(update={"cartesian": cartesian})


def publication(
    plan: Plan, *, request_id: str = "r1", version: str = "test-version"
) -> PlanPublication:
    return PlanPublication(
        request_id=request_id,
        planner_id="p1",
        object="cylinder",
        level="cartesian" if plan.cartesian is not None else "semantic",
        database_version=version,
        plan=plan,
    )
