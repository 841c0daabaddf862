"""INTERIM: what the viewer needs from the service helper's work before it lands on main.

``schemas/keys.py`` (key expressions), ``schemas.wire.PlanPublication`` (the payload of
``PREFIX/plans/*``) are being written on the ``service`` branch. This module mirrors the
parts the viewer uses, with the same names and fields, so switching is a change of imports;
delete it once they are on main.
"""

from __future__ import annotations

from dataclasses import dataclass

from schemas.common import Id, Strict
from schemas.wire import Level, Plan


class PlanPublication(Strict):
    """Published on ``PREFIX/plans/semantic`` and ``PREFIX/plans/cartesian``."""

    request_id: str | None = None
    planner_id: str | None = None
    object: Id
    level: Level
    database_version: str
    plan: Plan
    execute: bool = False


@dataclass(frozen=True)
class Keys:
    prefix: str = "baton"

    @property
    def info(self) -> str:
        return f"{self.prefix}/info"

    @property
    def graph(self) -> str:
        return f"{self.prefix}/graph"

    @property
    def plans(self) -> str:
        return f"{self.prefix}/plans/*"

    @property
    def plans_semantic(self) -> str:
        return f"{self.prefix}/plans/semantic"

    @property
    def plans_cartesian(self) -> str:
        return f"{self.prefix}/plans/cartesian"

    @property
    def execution(self) -> str:
        return f"{self.prefix}/execution/**"

    @property
    def execution_state(self) -> str:
        return f"{self.prefix}/execution/state"

    @property
    def execution_events(self) -> str:
        return f"{self.prefix}/execution/events"

    @property
    def alive(self) -> str:
        return f"{self.prefix}/alive/**"

    def viewer_status(self, viewer_id: str) -> str:
        """Each viewer's status queryable (``schemas.viewer.ViewerStatus``); not in the service
        helper's ``Keys`` yet."""
        return f"{self.prefix}/viewer/{viewer_id}/status"

    def alive_viewer(self, viewer_id: str) -> str:
        return f"{self.prefix}/alive/viewer/{viewer_id}"
