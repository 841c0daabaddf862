"""The Zenoh key expressions of one robot cell (``contracts/wire.md``), from its prefix.

Every process builds its keys here, so planner, clients, executor and viewer agree.
Besides the contract's keys, each planner replica also serves its own copies of ``plan``,
``info`` and ``graph`` under ``PREFIX/planner/<id>/...``, which lets a client address one
replica (load balancing and fail-over, see ``baton/client.py``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import AfterValidator

Service = Literal["plan", "info", "graph"]

_CHUNK = re.compile(r"[A-Za-z0-9_.\-]+")
MAX_CHUNK = 64
"""Characters of an id used as one key chunk (a planner, executor or viewer id)."""


def key_chunk(value: str) -> str:
    """``value`` if it is one Zenoh key chunk Baton accepts as an id: 1-64 letters, digits,
    '_', '.', '-' (no '/', no wildcard '*' or '$', no '**'); else ValueError."""
    if len(value) > MAX_CHUNK or not _CHUNK.fullmatch(value):
        raise ValueError(
            f"id {value!r} must be 1-{MAX_CHUNK} letters, digits, '_', '.', '-' "
            "(it is one key chunk, e.g. of PREFIX/alive/planner/<id>; no '/' or wildcards)"
        )
    return value


def token_id(token_key: str) -> str | None:
    """The id a liveliness token key ``PREFIX/alive/<role>/<id>`` ends with; None when it is
    not an id Baton gives (a forged ``$*`` would make ``PREFIX/planner/$*/plan`` a wildcard)."""
    try:
        return key_chunk(token_key.rsplit("/", 1)[-1])
    except ValueError:
        return None


def key_prefix(value: str) -> str:
    """``value`` if it is a key prefix: '/'-separated chunks of letters, digits, '_', '.',
    '-' (no wildcards, no empty chunk); else ValueError."""
    if not value or any(not _CHUNK.fullmatch(c) for c in value.split("/")):
        raise ValueError(
            f"prefix {value!r} must be one or more '/'-separated chunks of letters, digits, "
            "'_', '.', '-' (no wildcards, no leading or trailing '/'), e.g. 'baton' or "
            "'cell1/baton'"
        )
    return value


KeyChunk = Annotated[str, AfterValidator(key_chunk)]
"""An id that is one key chunk (validated in pydantic models)."""
Prefix = Annotated[str, AfterValidator(key_prefix)]
"""A key prefix of one robot cell (validated in pydantic models)."""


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

    def planner_id_of(self, token_key: str) -> str | None:
        """The replica id in a liveliness token key ``PREFIX/alive/planner/<id>``
        (:func:`token_id`)."""
        return token_id(token_key)

    def replica(self, planner_id: str, service: Service) -> str:
        """The key on which only replica ``planner_id`` serves ``service``."""
        return f"{self.prefix}/planner/{planner_id}/{service}"

    def shared(self, service: Service) -> str:
        return f"{self.prefix}/{service}"
