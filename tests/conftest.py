from __future__ import annotations

from pathlib import Path

import pytest

from tests.zenoh_util import make_client  # a fixture, shared by the client tests

__all__ = ["make_client"]

ROOT = Path(__file__).resolve().parents[1]
DATABASES = ROOT / "baton" / "databases"


@pytest.fixture(scope="session")
def fig4_path() -> Path:
    return DATABASES / "paper_fig4.yaml"


@pytest.fixture(scope="session")
def vito_path() -> Path:
    return DATABASES / "vito_cylinder.yaml"


@pytest.fixture(scope="session")
def fig4(fig4_path: Path):
    from baton.service.database.yaml_io import read_yaml

    return read_yaml(fig4_path)


@pytest.fixture(scope="session")
def vito_db(vito_path: Path):
    from baton.service.database.yaml_io import read_yaml

    return read_yaml(vito_path)
