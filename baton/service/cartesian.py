"""The seam between the planner facade and the geometric layer.

The facade (``baton/service/planner.py``) hands ONE semantic plan to a
:class:`CartesianStage` as a :class:`Conversion`; the stage returns its cartesian plan or
raises :class:`~baton.schemas.errors.ArcInfeasible` naming the arc it could not realise,
and the facade backtracks. ``baton/service/geometric/stage.py`` implements the protocol;
neither side imports the other.
"""

from __future__ import annotations

import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from baton.schemas.cartesian import CartesianPlan, FilteredArc
from baton.schemas.common import Pose
from baton.schemas.wire import Plan, PlanRequest

__all__ = ["CartesianStage", "Conversion", "RoundScratch"]


@dataclass
class RoundScratch:
    """What a stage keeps between the backtracking rounds of ONE request: the facade makes
    one per request and hands it to every round; only the stage reads what it holds (the
    geometric stage: the checkpoints of the plans it converted, to resume the next plan
    after the actions it shares with them)."""

    kept: dict[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class Conversion:
    """One semantic plan to convert, with what the request fixes."""

    request: PlanRequest
    plan: Plan
    """The semantic plan (states and simplified actions)."""
    start_pose: Pose | None
    """The object's start pose (the request's or the observed one); None: a resting pose."""
    target_pose: Pose | None
    deadline: float | None
    """``time.monotonic()`` by which the conversion must end (None: no deadline)."""
    cancel: threading.Event | None
    initial_joints: dict[str, float] | None
    """Arm joints at the start (requested or observed); None: the scene's home."""
    obstacles: Mapping[str, Pose] = field(default_factory=dict)
    """Other objects at their world poses (requested or observed): fixed obstacles."""
    rounds: RoundScratch | None = None
    """The request's scratch across rounds (None: this conversion keeps nothing)."""


class CartesianStage(Protocol):
    """The geometric layer as the facade sees it."""

    scene_name: str
    bound_objects: frozenset[str] | None
    """Objects the scene binds (None: not known)."""
    scene_objects: Mapping[str, Pose]
    """Where the scene file puts its bound objects (its home keyframe): the obstacles of a
    plan nobody observed the cell for (no executor, no request ``obstacles``)."""

    def remembered_failures(self) -> Sequence[FilteredArc]:
        """Arcs earlier requests found infeasible wherever the object started."""
        ...

    def convert(self, job: Conversion) -> CartesianPlan:
        """The cartesian plan of ``job.plan``; raises ArcInfeasible naming the arc that has
        no feasible realisation (reason ``timeout`` when the deadline or ``cancel`` stopped
        it), other BatonErrors for bad input."""
        ...
