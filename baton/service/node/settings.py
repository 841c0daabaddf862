"""Settings of the planner node (``baton serve``), validated at start-up."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field

from baton.databases import resolve_database_path, shipped_databases
from baton.schemas.codec import DEFAULT_MAX_PAYLOAD
from baton.schemas.costs import CostModel, CostsError, costs_from_mapping, parse_costs
from baton.schemas.keys import KeyChunk, Prefix
from baton.service.geometric.settings import GeometricSettings


def _cost_model(value: Any) -> Any:
    """``--costs`` / ``BATON_COSTS`` as text (``quality=0.5,move=1``) or a mapping (settings
    file), aliases allowed; a CostModel as it is."""
    try:
        if isinstance(value, str):
            return parse_costs(value, where="costs")
        if isinstance(value, Mapping):
            return costs_from_mapping(value, where="costs")
    except CostsError as exc:
        raise ValueError(exc.message) from None
    return value


def _database_file(value: Path) -> Path:
    """A database file: the path itself, or the shipped database of that bare name."""
    path = resolve_database_path(value)
    if not path.is_file():
        raise ValueError(
            f"path does not point to a file, and {value} is no shipped database "
            f"(shipped: {', '.join(shipped_databases())})"
        )
    return path


class NodeSettings(BaseModel):
    """What a planner node serves and how; every field can come from a flag, ``BATON_<NAME>``
    or the settings file (``baton/settings.py``)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    db: Annotated[Path, AfterValidator(_database_file)]
    """The grasp database: SQLite (``.db``) or YAML (compiled in memory). Reloaded on change."""
    scene: str | None = None
    """Scene for cartesian planning (``baton/scenes/<scene>``); unset: the planner's default."""
    prefix: Prefix = "baton"
    planner_id: KeyChunk | None = None
    """Replica id in ``PREFIX/alive/planner/<id>``; unset: the Zenoh session id."""
    workers: Annotated[int, Field(ge=1, le=256)] = 1
    """Threads draining each plan queryable and planning semantic requests. Semantic planning
    holds the GIL (all but the search kernel), so more threads overlap only Zenoh I/O and add
    handovers of the GIL: with 4 clients through zenohd on Fig. 4, 2 threads cost the planner
    160-270 us of CPU per request against 127-198 us for 1 (paired runs), and served fewer
    plans per second. More may pay on a machine with cores to spare for the search kernel."""
    cartesian_workers: Annotated[int, Field(ge=1, le=64)] = 1
    """Threads serving cartesian requests; separate, so a slow one never delays semantic ones."""
    queue_limit: Annotated[int, Field(ge=1)] = 1024
    """Requests waiting per lane; beyond it a request is answered ``unavailable`` (overloaded).
    Also the queries waiting to be read per plan queryable (info and graph: at most 64):
    beyond, the oldest is dropped unread and its query ends with no reply."""
    max_payload_bytes: Annotated[int, Field(ge=1024)] = DEFAULT_MAX_PAYLOAD
    default_timeout_s: Annotated[float, Field(gt=0)] = 30.0
    """Deadline of a request without ``timeout_s``, counted from its arrival."""
    max_timeout_s: Annotated[float, Field(gt=0)] = 600.0
    """Upper bound on a request's ``timeout_s``."""
    reload: bool = True
    """Watch the database file and reload it when it changes."""
    reload_interval_s: Annotated[float, Field(gt=0)] = 0.5
    reload_settle_s: Annotated[float, Field(ge=0, le=3600)] = 2.0
    """A file rewritten in place is reloaded once unchanged for this long (one replaced by a
    rename, e.g. ``os.replace``, at once), so a half-written file is never served."""
    localize_tolerance_m: Annotated[float, Field(ge=0, le=1.0)] = 0.02
    """Metres: a start/target pose (e.g. a dropped object's) in no workspace but this close to
    one is localised to the nearest; reported in ``PREFIX/info`` and per plan
    (``Plan.localized``). 0: such a pose is ``pose_outside_workspaces``."""
    shutdown_grace_s: Annotated[float, Field(ge=0)] = 5.0
    """On shutdown, how long requests in flight and queued may still run."""
    execute_timeout_s: Annotated[float, Field(gt=0)] = 5.0
    """How long the forwarded ``PREFIX/execution/run`` query waits for executors' answers."""
    executors: list[Annotated[str, Field(min_length=1, max_length=128)]] = Field(
        default_factory=list
    )
    """Executor ids whose ``execution/state`` is used; empty: any executor that is alive."""
    observation_max_age_s: Annotated[float, Field(gt=0)] = 10.0
    """Observed poses and joints older than this are not used."""
    max_state_bytes: Annotated[int, Field(ge=1024)] = 256 * 1024
    """Largest ``execution/state`` message taken."""
    costs: Annotated[CostModel | None, BeforeValidator(_cost_model)] = None
    """The service's cost model (``--costs quality=0.5,move=1``, or a mapping in the settings
    file): over the database's ``costs``, field by field; a request's ``costs`` win."""
    cpu_latency_us: Annotated[int, Field(ge=0, le=1_000_000)] | None = None
    """Hold a Linux PM QoS CPU latency request of this many microseconds while serving
    (``/dev/cpu_dma_latency``, root's): idle CPUs of the host wake within it, which on an idle
    cell is most of a semantic round trip. System-wide and costs power; unset: none held."""
    geometric: GeometricSettings = GeometricSettings()
    """Cartesian planning: motion planner by name, budgets, margins (a mapping in the
    settings file, e.g. ``geometric: {motion_planner: rrt_connect, motion_budget_s: 2}``)."""

    @property
    def db_path(self) -> Path:
        return Path(self.db)
