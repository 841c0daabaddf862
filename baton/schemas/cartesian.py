"""Cartesian plans: object poses, and for each step a time-parametrised joint trajectory.

A cartesian plan can be replayed in MuJoCo from ``baton/scenes/<scene>/scene.xml`` alone: joint
names are the MJCF joint names, times are seconds from the start of the step.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from baton.schemas.common import FiniteFloat, Id, Pose, State, Strict
from baton.schemas.limits import (
    MAX_HANDS,
    MAX_JOINTS,
    MAX_MESSAGE_LENGTH,
    MAX_NAME_LENGTH,
    MAX_PLAN_DURATION_S,
    MAX_STEP_DURATION_S,
    MAX_STEPS,
    MAX_WAYPOINTS,
)

StepKind = Literal[
    "move",  # a free or loaded arm motion between two configurations (transit / transfer)
    "approach",  # along the grasp's approach poses towards the object
    "close",  # a hand closes on the object
    "lift",  # the object leaves its support, held by the hand
    "carry",  # a loaded arm brings the object above its placement
    "lower",  # the object is set down onto the support
    "open",  # a hand opens, releasing the object
    "retreat",  # an empty hand backs away along its approach
]

FailureReason = Literal["ik", "collision", "no_path", "timeout", "pose"]

Name = Annotated[str, Field(min_length=1, max_length=MAX_NAME_LENGTH)]
"""An MJCF name (joint, actuator)."""
StepTime = Annotated[float, Field(ge=0.0, le=MAX_STEP_DURATION_S, allow_inf_nan=False)]
"""Seconds from the start of a step (``limits.MAX_STEP_DURATION_S`` at most)."""
JointValue = Annotated[float, Field(allow_inf_nan=False)]
"""A joint position in a trajectory. Trajectory numbers are checked by pydantic's core, not
by a Python validator per number: a trajectory holds thousands of them."""


class JointTrajectory(Strict):
    """Joint positions over time; ``positions[k][j]`` is joint ``joint_names[j]`` at ``times[k]``."""

    joint_names: Annotated[list[Name], Field(max_length=MAX_JOINTS)]
    times: Annotated[list[StepTime], Field(max_length=MAX_WAYPOINTS)]
    positions: Annotated[
        list[Annotated[list[JointValue], Field(max_length=MAX_JOINTS)]],
        Field(max_length=MAX_WAYPOINTS),
    ]

    @model_validator(mode="after")
    def _shapes(self) -> JointTrajectory:
        if len(self.times) != len(self.positions):
            raise ValueError(
                f"trajectory has {len(self.times)} times but {len(self.positions)} waypoints"
            )
        if not self.times:
            raise ValueError("trajectory needs at least one waypoint")
        for k, row in enumerate(self.positions):
            if len(row) != len(self.joint_names):
                raise ValueError(
                    f"waypoint {k} has {len(row)} values for {len(self.joint_names)} joints"
                )
        if any(b < a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError("trajectory times must not decrease")
        return self

    @property
    def duration(self) -> float:
        return self.times[-1] - self.times[0]


class HandCommand(Strict):
    """Drive a hand's actuator to a closure in [0 open, 1 closed] during the step."""

    end_effector: Id
    closure: Annotated[float, Field(ge=0.0, le=1.0)]


class CartesianStep(Strict):
    kind: StepKind
    action_index: Annotated[int, Field(ge=0)]
    """Index into ``Plan.actions`` of the action this step belongs to."""
    end_effectors: Annotated[list[Id], Field(max_length=MAX_HANDS)]
    trajectory: JointTrajectory | None = None
    hand: Annotated[list[HandCommand], Field(max_length=MAX_HANDS)] = Field(default_factory=list)
    holder: Id | None
    """End-effector holding the object once the step is done (a surface for a placed object)."""
    expected_object_pose: Pose
    """Object pose in the world frame once the step is done."""
    end_effector_poses: Annotated[dict[Name, Pose], Field(max_length=MAX_HANDS)] = Field(
        default_factory=dict
    )
    """Frames of the end-effectors involved, in the world frame, at the end of the step."""
    kind_start_s: StepTime = 0.0
    """Seconds from the step's start at which the motion its ``kind`` names starts: 0 but in a
    step the scheduler merged, whose hands may first make other motions (a carry before its
    lower). An executor that measures the object before a ``lower`` or ``approach`` measures
    it then."""

    @model_validator(mode="after")
    def _kind_starts_in_the_motion(self) -> CartesianStep:
        if self.kind_start_s > 0.0 and (
            self.trajectory is None or self.kind_start_s > self.trajectory.duration
        ):
            duration = 0.0 if self.trajectory is None else self.trajectory.duration
            raise ValueError(
                f"kind_start_s {self.kind_start_s:g} s is past the end of the step's motion "
                f"({duration:g} s)"
            )
        return self


class FilteredArc(Strict):
    """An arc of the semantic graph that geometric planning found infeasible."""

    source: State
    target: State
    reason: FailureReason
    detail: Annotated[str, Field(max_length=MAX_MESSAGE_LENGTH)] = ""


class CartesianPlan(Strict):
    scene: Name
    seed: int
    object_poses: Annotated[list[Pose], Field(max_length=MAX_STEPS + 1)]
    """One object pose per semantic state of the plan, in the world frame."""
    initial_joints: Annotated[dict[Name, FiniteFloat], Field(max_length=MAX_JOINTS)] = Field(
        default_factory=dict
    )
    """Robot joint positions (MJCF names) the plan starts from."""
    steps: Annotated[list[CartesianStep], Field(max_length=MAX_STEPS)]

    @model_validator(mode="after")
    def _bounded_duration(self) -> CartesianPlan:
        if self.duration > MAX_PLAN_DURATION_S:
            raise ValueError(
                f"plan lasts {self.duration:.1f} s, over the limit of {MAX_PLAN_DURATION_S:g} s"
            )
        return self

    @property
    def duration(self) -> float:
        return sum(s.trajectory.duration for s in self.steps if s.trajectory is not None)
