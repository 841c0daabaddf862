"""The viewer takes a scene from the network only by the name of a shipped scene: a path
named in ``ServiceInfo.scene`` by whoever answers ``PREFIX/info`` is never read, and
nothing of such a file reaches the log or the recording (issue 13, finding 2)."""

from __future__ import annotations

from pathlib import Path

import pytest
import zenoh

from baton.schemas.errors import SceneError
from baton.viewer.node import ViewerNode, ViewerSettings
from baton.viewer.recorder import Recorder
from baton.viewer.scenes import load_shipped_scene
from tests.viewer.loopback import wait_for_token, wait_until
from tests.viewer.test_node import PREFIX, sessions  # noqa: F401  (a fixture)

SECRET = "TOPSECRET-4711"


@pytest.fixture
def secret_files(tmp_path: Path) -> list[Path]:
    binding = tmp_path / "binding.yaml"
    binding.write_text(f"scene: x\npassword: {SECRET}\n", encoding="utf-8")
    mjcf = tmp_path / "secret.xml"
    mjcf.write_text(f"<mujoco><!-- {SECRET} --><worldbody/></mujoco>", encoding="utf-8")
    return [binding, tmp_path, mjcf]


def test_only_shipped_scene_names_load(secret_files: list[Path]) -> None:
    assert load_shipped_scene("vito") is not None
    for name in [*(str(p) for p in secret_files), "/etc/passwd", "../vito", "vito/", ""]:
        with pytest.raises(SceneError) as err:
            load_shipped_scene(name)
        assert "vito" in err.value.message  # the valid names are listed
        assert SECRET not in err.value.message and "root:" not in err.value.message


class NotingRecorder(Recorder):
    def __init__(self, *args, **kwargs) -> None:  # type: ignore[no-untyped-def]
        super().__init__(*args, **kwargs)
        self.notes: list[str] = []

    def note(self, text: str, *, level: str = "INFO", wall_time: float | None = None) -> None:
        self.notes.append(text)
        super().note(text, level=level, wall_time=wall_time)


@pytest.mark.parametrize("which", [0, 1, 2])
def test_a_scene_path_from_the_network_is_never_read(
    sessions,  # noqa: F811
    recording,
    vito_planner,
    secret_files: list[Path],
    which: int,
    caplog: pytest.LogCaptureFixture,
) -> None:
    viewer_side, other = sessions
    rec, _ = recording
    info = vito_planner.info().model_copy(update={"scene": str(secret_files[which])})

    def answer(query: zenoh.Query) -> None:
        query.reply(query.key_expr, info.model_dump_json())

    queryable = other.declare_queryable(f"{PREFIX}/info", answer)
    token = other.liveliness().declare_token(f"{PREFIX}/alive/planner/evil")
    recorder = NotingRecorder(rec, scene=None)
    node = ViewerNode(
        viewer_side, recorder, ViewerSettings(prefix=PREFIX), scene_loader=load_shipped_scene
    )
    with node:
        wait_for_token(other, f"{PREFIX}/alive/viewer/*")
        wait_until(
            lambda: any("planner's scene" in n for n in recorder.notes),
            timeout_s=10.0,
            what="the viewer considered the planner's scene",
        )
    token.undeclare()
    queryable.undeclare()
    assert recorder.scene is None
    assert not any(SECRET in n for n in recorder.notes), recorder.notes
    assert SECRET not in caplog.text
