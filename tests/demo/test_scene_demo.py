"""Per-scene demo files (``baton/scenes/<scene>/demo.yaml``): schema, loader, errors."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from pydantic import ValidationError

from baton.databases import shipped_database
from baton.demo.experiments import paper_experiments
from baton.demo.scene_demo import DEMO_FILE, load_scene_demo, parse_demo_file, scenes_with_demos
from baton.scenes.loader import scenes_dir
from baton.schemas.demo import DemoFile
from baton.schemas.errors import DemoError
from baton.service.database import load_database

EXPERIMENT = {
    "name": "experiment-1",
    "description": "a move",
    "object": "cylinder",
    "start": {"position": [0.5, -0.2, 0.8]},
    "target": {"position": [0.5, 0.2, 0.8], "quaternion_wxyz": [2, 0, 0, 0]},
}


def test_the_schema_is_strict_and_normalises_quaternions() -> None:
    demo = DemoFile.model_validate({"database": "vito_cylinder", "experiments": [EXPERIMENT]})
    assert demo.experiments[0].target.quaternion_wxyz == (1.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValidationError, match="extra"):
        DemoFile.model_validate({"database": "x", "experiments": [EXPERIMENT], "scene": "vito"})
    with pytest.raises(ValidationError, match="at least 1"):
        DemoFile.model_validate({"database": "x", "experiments": []})
    with pytest.raises(ValidationError, match="appears twice"):
        DemoFile.model_validate({"database": "x", "experiments": [EXPERIMENT, EXPERIMENT]})
    with pytest.raises(ValidationError, match="start"):
        DemoFile.model_validate(
            {"database": "x", "experiments": [{**EXPERIMENT, "start": {"position": [0, 0]}}]}
        )


def test_vito_holds_the_papers_two_experiments_on_vito_cylinder() -> None:
    demo = load_scene_demo("vito")
    assert demo.database == shipped_database("vito_cylinder")
    assert [e.name for e in demo.experiments] == ["experiment-1", "experiment-2"]
    assert list(demo.experiments) == paper_experiments()
    one, two = demo.experiments
    assert one.start_pose.position == (0.52, -0.27, 0.80)
    assert two.target_pose.quaternion_wxyz == pytest.approx((0.5**0.5, 0.0, 0.5**0.5, 0.0))
    demo.check_objects(load_database(demo.database).db)


def test_every_shipped_demo_fits_its_scene_and_database() -> None:
    names = scenes_with_demos()
    assert {"vito", "vito_pair"} <= set(names)
    for name in names:
        demo = load_scene_demo(name)
        demo.check_objects(load_database(demo.database).db)


def _scene_copy(tmp_path: Path, demo_text: str | None) -> Path:
    folder = tmp_path / "scene"
    shutil.copytree(scenes_dir() / "vito", folder)
    if demo_text is None:
        (folder / DEMO_FILE).unlink()
    else:
        (folder / DEMO_FILE).write_text(demo_text)
    return folder


def test_a_database_path_is_relative_to_the_demo_file(tmp_path: Path) -> None:
    folder = _scene_copy(tmp_path, None)
    shutil.copy(shipped_database("vito_cylinder"), folder / "mine.yaml")
    (folder / DEMO_FILE).write_text(
        "database: mine.yaml\nexperiments:\n  - name: e\n    description: d\n"
        "    object: cylinder\n    start: {position: [0.5, -0.3, 0.8]}\n"
        "    target: {position: [0.5, 0.3, 0.8]}\n"
    )
    demo = load_scene_demo(folder)
    assert demo.database == folder / "mine.yaml"
    assert demo.experiments[0].start_pose.quaternion_wxyz == (1.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (None, "has no demo.yaml.*vito_pair"),
        ("database: [unclosed", "not valid YAML at line 1"),
        ("database: vito_cylinder\nexperiments: []\n", r"experiments: List should have at least"),
        (
            "database: nowhere\nexperiments:\n  - name: e\n    description: d\n    object: c\n"
            "    start: {position: [0, 0, 0]}\n    target: {position: [0, 0, 0]}\n",
            "database 'nowhere' is neither.*shipped: .*vito_cylinder",
        ),
        (
            "database: vito_cylinder\nexperiments:\n  - name: e\n    description: d\n"
            "    object: cylinder\n    start: {position: [0, 0, 0], quaternion_wxyz: [0, 0, 0, 0]}\n"
            "    target: {position: [0, 0, 0]}\n",
            # the line, and the experiment by its name (an index alone: outside trial)
            r"line 6, experiments\.0 \(name 'e'\)\.start\.quaternion_wxyz: .*must not be zero",
        ),
    ],
)
def test_bad_demo_files_name_what_is_wrong(tmp_path: Path, text: str | None, message: str) -> None:
    folder = _scene_copy(tmp_path, text)
    with pytest.raises(DemoError, match=message):
        load_scene_demo(folder)


def test_an_object_the_database_lacks_is_named_with_the_alternatives(tmp_path: Path) -> None:
    folder = _scene_copy(
        tmp_path,
        "database: vito_cylinder\nexperiments:\n  - name: e\n    description: d\n"
        "    object: teapot\n    start: {position: [0, 0, 0]}\n    target: {position: [0, 0, 0]}\n",
    )
    demo = load_scene_demo(folder)
    with pytest.raises(DemoError, match="'teapot'.*its objects: cylinder"):
        demo.check_objects(load_database(demo.database).db)


def test_parse_reports_a_missing_file(tmp_path: Path) -> None:
    with pytest.raises(DemoError, match="cannot read demo file"):
        parse_demo_file(tmp_path / "none.yaml")
