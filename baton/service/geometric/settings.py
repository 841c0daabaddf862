"""The ``geometric`` section of the planner node's settings: which motion planner, its
budgets, the collision margin and the conversion's distances, validated at start-up and
passed down to the geometric stage (``build_cartesian_stage``)."""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from baton.service.geometric.backends import CollisionBackend
from baton.service.geometric.registry import known_motion_planner
from baton.service.geometric.steps import ConversionSettings

_DEFAULTS = ConversionSettings()


class GeometricSettings(BaseModel):
    """Settings of cartesian planning (a ``geometric:`` mapping in the settings file)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    motion_planner: Annotated[str, AfterValidator(known_motion_planner)] = "rrt_connect"
    """Registered motion planner (``baton/service/geometric/registry.py``)."""
    max_checks: Annotated[int, Field(ge=1)] = 200_000
    """Validity checks after which one motion plan gives up (reason ``no_path``)."""
    motion_checks: Annotated[int, Field(ge=1)] = _DEFAULTS.motion_checks
    """Validity checks one joint-space motion may spend (the budget that decides: the same
    plans come out on an idle and on a busy machine)."""
    park_checks: Annotated[int, Field(ge=1)] = _DEFAULTS.park_checks
    """Validity checks for parking a released hand (optional, skipped when it fails)."""
    motion_budget_s: Annotated[float, Field(gt=0)] = _DEFAULTS.motion_budget_s
    """Wall-clock cap of one joint-space motion, a last resort (the request's deadline may
    cut it too)."""
    park_budget_s: Annotated[float, Field(gt=0)] = _DEFAULTS.park_budget_s
    """Wall-clock cap of parking, a last resort."""
    collision_margin: Annotated[float, Field(ge=0, le=0.2)] = 0.01
    """Metres robot geometry must keep from obstacles."""
    collision_backend: CollisionBackend = "mujoco"
    """The motion planner's validity check: ``mujoco`` (``mj_collision``, fast, margins as
    true distances) or ``fcl`` (python-fcl's inflated primitives); distances are FCL's."""
    lift_height: Annotated[float, Field(ge=0, le=0.5)] = _DEFAULTS.lift_height
    """Metres the object is lifted after a pick and lowered before a place."""
    backoff: Annotated[float, Field(gt=0, le=0.5)] = _DEFAULTS.backoff
    """Metres a hand backs away when its approach-reversed retreat is blocked."""
    max_rounds: Annotated[int, Field(ge=1, le=1000)] = 10
    """Semantic plans tried (geometric backtracking) before a request fails."""
    split_share: Annotated[float, Field(ge=0, le=1)] = _DEFAULTS.split_share
    """Share of a handoff motion's check budget each arm gets when the giver, then the
    receiver, move alone; 0: both arms always planned as one problem."""
    simultaneous: bool = _DEFAULTS.simultaneous
    """Run independent steps of different hands at once (one merged step) when a joint
    collision check allows it; ``false``: one step after another, as the conversion builds
    them (to measure the difference)."""
    per_link_resolution: bool = _DEFAULTS.per_link_resolution
    """Space motion checks by each joint's sweep radius over the largest (the joint that
    sweeps the most keeps the step ``resolution``); ``false``: the same step in radians for
    every joint (to measure the difference)."""
    resume_rounds: bool = _DEFAULTS.resume_rounds
    """A backtracking round resumes after the actions its plan shares with an earlier
    round's, instead of converting them again (the same plan); ``false``: every round from
    the start (to measure the difference)."""

    def conversion(self) -> ConversionSettings:
        return ConversionSettings(
            lift_height=self.lift_height,
            motion_checks=self.motion_checks,
            park_checks=self.park_checks,
            motion_budget_s=self.motion_budget_s,
            park_budget_s=self.park_budget_s,
            backoff=self.backoff,
            split_share=self.split_share,
            simultaneous=self.simultaneous,
            resume_rounds=self.resume_rounds,
            per_link_resolution=self.per_link_resolution,
        )
