"""``baton demo --scene S``: a scene's own experiments and database; clear errors before
anything starts when a scene has no demo file."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest

from baton.cli.main import main
from baton.demo.scene_demo import scenes_with_demos
from baton.scenes.loader import scenes_dir
from tests.viewer.rrd import read_recording
from tests.zenoh_util import baton_json


def _scene_without_demo(tmp_path: Path) -> Path:
    folder = tmp_path / "bare"
    shutil.copytree(scenes_dir() / "vito", folder)
    (folder / "demo.yaml").unlink()
    return folder


def test_a_scene_without_a_demo_file_is_a_clear_error(tmp_path: Path, capsys) -> None:
    folder = _scene_without_demo(tmp_path)
    assert main(["demo", "--scene", str(folder), "--no-record"]) == 2
    err = capsys.readouterr().err
    assert "scene 'vito' has no demo.yaml" in err
    assert "vito_pair" in err  # the scenes that have one
    # --db alone does not help: there are still no experiments to run
    assert main(["demo", "--scene", str(folder), "--db", "vito_cylinder", "--no-record"]) == 2
    assert "has no demo.yaml" in capsys.readouterr().err


def test_several_objects_need_object(tmp_path: Path, capsys) -> None:
    folder = tmp_path / "objects"
    shutil.copytree(scenes_dir() / "vito_objects", folder)
    (folder / "demo.yaml").unlink()  # no demo experiment to take the object from
    code = main(["demo", "--db", "vito_objects", "--scene", str(folder), "--trials", "1"])
    assert code == 2
    assert "several objects (box, cylinder, sphere); choose one with --object" in (
        capsys.readouterr().err
    )


@pytest.mark.slow
def test_vito_pair_demo_hands_the_cylinder_across_four_arms(tmp_path: Path) -> None:
    """``baton demo --scene vito_pair``: one plan with >= 2 handoffs, executed in MuJoCo
    within 1 cm / 5 deg, recorded by the viewer."""
    record = tmp_path / "pair.rrd"
    doc = baton_json("demo", "--scene", "vito_pair", "--json", "--record", str(record))
    assert doc["database"] == "vito_pair" and doc["scene"] == "vito_pair"
    (e,) = doc["experiments"]
    assert e["success"], e
    assert e["position_error_m"] <= 0.01
    assert e["orientation_error_rad"] <= math.radians(5)
    kinds = [a["kind"] for a in e["semantic_plan"]]
    assert kinds.count("handoff") >= 2, kinds
    hands = {ee for s in e["steps"] for ee in s["end_effectors"]}
    assert hands == {"a_right_hand", "a_left_hand", "b_right_hand", "b_left_hand"}
    assert record.is_file() and record.stat().st_size > 10_000
    # the viewer drew all four arms, and moved each of them on the simulation's clock
    r = read_recording(record)
    for arm in ("a_left", "a_right", "b_left", "b_right"):
        assert f"/world/scene/{arm}_link7" in r.entity_paths()
        assert "sim_time" in r.timelines(f"/world/scene/{arm}_link7"), arm


@pytest.mark.slow
@pytest.mark.parametrize(
    "scene", [s for s in scenes_with_demos() if s not in ("vito", "vito_pair")]
)
def test_every_other_shipped_scene_runs_its_own_demo(scene: str) -> None:
    """Scenes without a dedicated test (vito: tests/cli/test_demo.py; vito_pair: above)."""
    doc = baton_json("demo", "--scene", scene, "--json", "--no-record")
    assert doc["scene"] == scene
    for e in doc["experiments"]:
        assert e["success"], e
        assert e["position_error_m"] <= 0.01
        assert e["orientation_error_rad"] <= math.radians(5)


def test_db_replaces_the_database_a_scene_demo_file_names(tmp_path: Path) -> None:
    """``baton demo --scene DIR --db X``: the file's experiments on X, even when the file
    names a database that is not there (a copied cell's demo.yaml named '../trio_adj.yaml'
    and exit 2 said it was neither shipped nor a file: robot re-trial)."""
    from baton.databases import shipped_database
    from baton.demo.scene_demo import DemoError, load_scene_demo

    folder = shutil.copytree(scenes_dir() / "vito", tmp_path / "copied")
    demo = folder / "demo.yaml"
    demo.write_text(demo.read_text().replace("database: vito_cylinder", "database: ../gone.yaml"))
    with pytest.raises(DemoError, match="neither a shipped database nor a file"):
        load_scene_demo(folder)
    ours = shipped_database("vito_cylinder")
    loaded = load_scene_demo(folder, database=ours)
    assert loaded.database == ours
    assert [e.name for e in loaded.experiments] == ["experiment-1", "experiment-2"]
