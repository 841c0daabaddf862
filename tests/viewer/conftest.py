from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import rerun as rr

from baton.viewer.blueprint import default_blueprint
from baton.viewer.kinematics import SceneModel

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def two_arms_path() -> Path:
    return DATA / "two_arms.xml"


@pytest.fixture
def two_arms(two_arms_path: Path) -> SceneModel:
    return SceneModel.from_path(two_arms_path)


@pytest.fixture(scope="session")
def vito_planner(vito_db):
    from baton.service.planner import Planner

    return Planner(vito_db, version="test-version")


STRICT_ENV = {"RERUN_STRICT": "1"}
"""For viewer subprocesses: malformed logging raises (and the node counts it as an error)."""


@pytest.fixture(autouse=True)
def strict_rerun() -> None:
    """Malformed logging raises instead of warning, in every viewer test."""
    rr.init("baton-viewer-test", strict=True, default_enabled=False)


@pytest.fixture
def recording(tmp_path: Path) -> Iterator[tuple[rr.RecordingStream, Path]]:
    """A recording saved to a file; the test closes it with ``finish(rec)``."""
    path = tmp_path / "test.rrd"
    rec = rr.RecordingStream("baton-viewer-test")
    rec.save(path, default_blueprint=default_blueprint())
    yield rec, path
    rec.disconnect()


def finish(rec: rr.RecordingStream) -> None:
    rec.flush()
    rec.disconnect()
