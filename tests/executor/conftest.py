from __future__ import annotations

import threading
from collections.abc import Callable, Iterator

import numpy as np
import pytest

from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.sim import Simulation
from baton.schemas.execution import ExecutionEvent
from baton.schemas.wire import PlanReply, PlanRequest
from tests.executor import gantry


class Recorder:
    """Collects events; ``hooks[kind]`` run on the worker thread with the simulation."""

    def __init__(self, sim: Simulation) -> None:
        self.sim = sim
        self.events: list[ExecutionEvent] = []
        self.hooks: dict[str, Callable[[ExecutionEvent, Simulation], None]] = {}
        self.lock = threading.Lock()

    def __call__(self, event: ExecutionEvent) -> None:
        with self.lock:
            self.events.append(event)
        hook = self.hooks.get(event.kind)
        if hook is not None:
            hook(event, self.sim)

    def kinds(self) -> list[str]:
        return [e.kind for e in self.events]

    def of(self, kind: str) -> list[ExecutionEvent]:
        return [e for e in self.events if e.kind == kind]


def gantry_replanner(request: PlanRequest) -> PlanReply:
    """A planner for the gantry world: a right-hand pick and place from the observed pose."""
    assert request.start is not None and request.start.pose is not None
    assert request.target.pose is not None
    plan = gantry.pick_place_plan(
        start=np.array(request.start.pose.position), target=np.array(request.target.pose.position)
    )
    return PlanReply(ok=True, request_id=request.request_id, plan=plan)


@pytest.fixture
def sim() -> Simulation:
    m = gantry.model()
    return Simulation(m, gantry.index(m))


@pytest.fixture
def recorder(sim: Simulation) -> Recorder:
    return Recorder(sim)


@pytest.fixture
def make_executor(sim: Simulation, recorder: Recorder) -> Iterator[Callable[..., Executor]]:
    made: list[Executor] = []

    def make(**config: object) -> Executor:
        replanner = config.pop("replanner", gantry_replanner)
        ex = Executor(
            sim,
            ExecutorConfig(scene="gantry", **config),  # type: ignore[arg-type]
            events=recorder,
            replanner=replanner,  # type: ignore[arg-type]
        )
        made.append(ex)
        return ex

    yield make
    for ex in made:
        ex.close()
