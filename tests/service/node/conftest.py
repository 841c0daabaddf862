"""A planner node on a real Zenoh session (loopback, no multicast) and clients of it."""

from __future__ import annotations

import shutil
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
import zenoh

from clients.client import PlannerClient
from clients.zenoh_config import loopback_config
from service.node import NodeSettings, PlannerNode
from service.node.reload import PlannerFactory
from tests.zenoh_util import endpoint, free_port


@contextmanager
def node_on_port(
    db: Path,
    *,
    port: int | None = None,
    planner_factory: PlannerFactory | None = None,
    **settings: Any,
) -> Iterator[tuple[PlannerNode, str]]:
    """A started PlannerNode listening on a free loopback port; stopped and closed after."""
    port = port or free_port()
    settings.setdefault("reload", False)
    node_settings = NodeSettings.model_validate({"db": db, **settings})
    with zenoh.open(loopback_config(listen=[endpoint(port)])) as session:
        node = PlannerNode(session, node_settings, planner_factory=planner_factory)
        node.start()
        try:
            yield node, endpoint(port)
        finally:
            node.stop()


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
def make_client() -> Iterator[Callable[..., PlannerClient]]:
    clients: list[PlannerClient] = []

    def make(connect: str, prefix: str = "baton") -> PlannerClient:
        client = PlannerClient.open(loopback_config(connect=[connect]), prefix=prefix)
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.close()


@pytest.fixture
def fig4_client(fig4_node, make_client) -> PlannerClient:
    node, connect = fig4_node
    client = make_client(connect)
    client.wait_for_planner(5.0)
    return client
