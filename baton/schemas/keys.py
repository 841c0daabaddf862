"""The Zenoh key expressions of one robot cell (``contracts/wire.md``), from its prefix.

Every process builds its keys here, so planner, clients, executor and viewer agree.
Besides the contract's keys, each planner replica also serves its own copies of ``plan``,
``info`` and ``graph`` under ``PREFIX/planner/<id>/...``, which lets a client address one
replica (load balancing and fail-over, see ``baton/client.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Service = Literal["plan", "info", "graph"]


@dataclass(frozen=True)
class Keys:
    prefix: str = "baton"

    @property
    def plan(self) -> str:
        return f"{self.prefix}/plan"

    @property
    def info(self) -> str:
        return f"{self.prefix}/info"

    @property
    def graph(self) -> str:
        return f"{self.prefix}/graph"

    @property
    def plans_semantic(self) -> str:
        return f"{self.prefix}/plans/semantic"

    @property
    def plans_cartesian(self) -> str:
        return f"{self.prefix}/plans/cartesian"

    @property
    def execution_state(self) -> str:
        return f"{self.prefix}/execution/state"

    @property
    def execution_events(self) -> str:
        return f"{self.prefix}/execution/events"

    @property
    def execution_run(self) -> str:
        return f"{self.prefix}/execution/run"

    @property
    def execution_stop(self) -> str:
        return f"{self.prefix}/execution/stop"

    @property
    def execution_reset(self) -> str:
        """Simulation set-up: robot home, objects placed (refused while a plan runs)."""
        return f"{self.prefix}/execution/reset"

    @property
    def execution_inject(self) -> str:
        """Failure injection (served only by ``baton execute --test-hooks``)."""
        return f"{self.prefix}/execution/inject"

    @property
    def alive_executors(self) -> str:
        return f"{self.prefix}/alive/executor/*"

    def alive_executor(self, executor_id: str) -> str:
        return f"{self.prefix}/alive/executor/{executor_id}"

    @property
    def alive_planners(self) -> str:
        """Matches the liveliness token of every planner replica of the cell."""
        return f"{self.prefix}/alive/planner/*"

    @property
    def plans(self) -> str:
        """Matches both plan publications (what a viewer subscribes to)."""
        return f"{self.prefix}/plans/*"

    @property
    def execution(self) -> str:
        """Matches every publication of the executor."""
        return f"{self.prefix}/execution/**"

    @property
    def alive(self) -> str:
        """Matches the liveliness token of every process of the cell."""
        return f"{self.prefix}/alive/**"

    def alive_viewer(self, viewer_id: str) -> str:
        return f"{self.prefix}/alive/viewer/{viewer_id}"

    def viewer_status(self, viewer_id: str) -> str:
        """A viewer's status queryable (``baton.schemas.viewer.ViewerStatus``)."""
        return f"{self.prefix}/viewer/{viewer_id}/status"

    @property
    def viewer_statuses(self) -> str:
        return f"{self.prefix}/viewer/*/status"

    def alive_planner(self, planner_id: str) -> str:
        return f"{self.prefix}/alive/planner/{planner_id}"

    def planner_id_of(self, token_key: str) -> str:
        """The replica id in a liveliness token key ``PREFIX/alive/planner/<id>``."""
        return token_key.rsplit("/", 1)[-1]

    def replica(self, planner_id: str, service: Service) -> str:
        """The key on which only replica ``planner_id`` serves ``service``."""
        return f"{self.prefix}/planner/{planner_id}/{service}"

    def shared(self, service: Service) -> str:
        return f"{self.prefix}/{service}"
