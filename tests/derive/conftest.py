"""Fixtures of the derivation tests that execute plans physically."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest


@pytest.fixture(scope="module")
def cell() -> Iterator[tuple[Any, Any, list[Any]]]:
    """The ``vito_objects`` simulation and an executor on it (no replans), with the events
    it emits; one per test module."""
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation

    sim = load_simulation("vito_objects")
    events: list[Any] = []
    executor = Executor(
        sim, ExecutorConfig(scene="vito_objects", max_replans=0), events=events.append
    )
    try:
        yield sim, executor, events
    finally:
        executor.close()
