"""A planner node on a real Zenoh session (loopback, no multicast) and clients of it."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from baton.client import PlannerClient
from baton.service.node import PlannerNode
from tests.zenoh_util import make_client, node_on_port

__all__ = ["make_client", "node_on_port"]


@pytest.fixture
def fig4_copy(tmp_path: Path, fig4_path: Path) -> Path:
    """A private copy of the Fig. 4 database (tests may rewrite it)."""
    path = tmp_path / "fig4.yaml"
    shutil.copyfile(fig4_path, path)
    return path


@pytest.fixture(scope="module")
def fig4_node(request: pytest.FixtureRequest) -> Iterator[tuple[PlannerNode, str]]:
    from tests.conftest import DATABASES

    with node_on_port(DATABASES / "paper_fig4.yaml") as served:
        yield served


@pytest.fixture
def fig4_client(fig4_node, make_client) -> PlannerClient:
    node, connect = fig4_node
    client = make_client(connect)
    client.wait_for_planner(5.0)
    return client
