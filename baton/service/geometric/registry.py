"""Motion planners by name, for settings (``geometric.motion_planner``).

As dm_control's ``suite`` registry does for tasks: a name that is not registered fails with
the list of the known ones. Each entry builds a fresh
:class:`~baton.service.geometric.motion.MotionPlanner`; the OMPL bindings are only imported
when an OMPL planner is built.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType

from baton.schemas.errors import UnknownChoice
from baton.service.geometric.motion import MotionPlanner

__all__ = ["MOTION_PLANNERS", "known_motion_planner", "motion_planner"]


def _rrt_connect(*, max_checks: int) -> MotionPlanner:
    from baton.service.geometric.ompl_motion import OmplRRTConnect

    return OmplRRTConnect(max_checks=max_checks)


MOTION_PLANNERS: Mapping[str, Callable[..., MotionPlanner]] = MappingProxyType(
    {"rrt_connect": _rrt_connect}
)
"""Registered motion planners: name -> factory (keyword options: ``max_checks``)."""


def known_motion_planner(name: str) -> str:
    """``name`` if it is registered, else UnknownChoice listing the registered names."""
    if name not in MOTION_PLANNERS:
        raise UnknownChoice(
            f"unknown motion planner {name!r}; known: {', '.join(sorted(MOTION_PLANNERS))}"
        )
    return name


def motion_planner(name: str, *, max_checks: int) -> MotionPlanner:
    """A new motion planner of the registered ``name``."""
    return MOTION_PLANNERS[known_motion_planner(name)](max_checks=max_checks)
