"""The scene loader: bindings are checked name by name against the real MJCF."""

from __future__ import annotations

import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from baton.scenes.loader import available_scenes, load_scene, scenes_dir
from baton.schemas.database import Database
from baton.schemas.errors import SceneError

DB_PATH = Path(__file__).resolve().parents[2] / "baton" / "databases" / "vito_cylinder.yaml"


def _copy_scene(tmp_path: Path, edit: dict[str, str]) -> Path:
    folder = tmp_path / "vito"
    shutil.copytree(scenes_dir() / "vito", folder)
    text = (folder / "binding.yaml").read_text()
    for old, new in edit.items():
        assert old in text
        text = text.replace(old, new)
    (folder / "binding.yaml").write_text(text)
    return folder


def test_vito_loads_by_name_and_by_path() -> None:
    scene = load_scene("vito")
    assert scene.name == "vito"
    assert scene.mjcf_path.name == "scene.xml"
    assert set(scene.binding.hands) == {"left_hand", "right_hand"}
    assert set(scene.binding.surfaces) == {"table"}
    assert "vito" in available_scenes()
    again = load_scene(scenes_dir() / "vito")
    assert again.binding == scene.binding
    assert load_scene(scenes_dir() / "vito" / "binding.yaml").name == "vito"


def test_vito_fits_the_vito_cylinder_database() -> None:
    db = Database.model_validate(yaml.safe_load(DB_PATH.read_text()))
    load_scene("vito").check_database(db)


def test_database_with_unbound_end_effector_is_rejected() -> None:
    raw = yaml.safe_load(DB_PATH.read_text())
    raw["end_effectors"].append({"id": "third_hand", "movable": True, "workspaces": ["middle"]})
    db = Database.model_validate(raw)
    with pytest.raises(SceneError, match=r"third_hand.*bound: left_hand, right_hand, table"):
        load_scene("vito").check_database(db)


def test_unknown_scene_lists_known_scenes() -> None:
    with pytest.raises(SceneError, match=r"known scenes: .*vito"):
        load_scene("vitto")


def test_wrong_site_name_lists_valid_sites(tmp_path: Path) -> None:
    folder = _copy_scene(tmp_path, {"site: left_ee": "site: left_eef"})
    with pytest.raises(
        SceneError,
        match=r"end_effectors.left_hand.site: site 'left_eef' is not in the MJCF; "
        r"sites: left_ee, right_ee",
    ):
        load_scene(folder)


def test_every_kind_of_wrong_name_is_reported(tmp_path: Path) -> None:
    folder = _copy_scene(
        tmp_path,
        {
            "right_j7]\n    arm_actuators": "right_j8]\n    arm_actuators",
            "geom: table_top": "geom: tabletop",
            "body: cylinder": "body: cilinder",
            "closed: [0.05, 0.05]\n    finger_geoms: [right": "closed: [0.05, 0.5]\n    finger_geoms: [right",
        },
    )
    with pytest.raises(SceneError) as info:
        load_scene(folder)
    message = str(info.value)
    assert "end_effectors.right_hand.arm_joints: joint 'right_j8' is not in the MJCF" in message
    assert "geom 'tabletop' is not in the MJCF" in message
    assert "body 'cilinder' is not in the MJCF" in message
    assert "outside its ctrlrange" in message


def test_an_unknown_key_is_named_where_the_file_has_it_with_the_allowed_keys(tmp_path) -> None:
    """pydantic's location has the union's tag in it (``end_effectors.table.surface.hieght``),
    which the file does not (outside trial); the error lists the keys allowed there."""
    folder = _copy_scene(tmp_path, {"geom: table_top": "geom: table_top\n    hieght: 0.4"})
    with pytest.raises(SceneError) as info:
        load_scene(folder)
    assert str(info.value).endswith(
        "end_effectors.table.hieght: unknown key; allowed keys: kind, geom, polygon, height, "
        "frame_site, frame, pose"
    )


def test_home_keyframe_is_collision_free_and_stable() -> None:
    """5 s of simulation with the controls at home: nothing moves or drifts."""
    scene = load_scene("vito")
    model = scene.model
    data = scene.make_data()
    robot_contacts = [
        (model.geom(c.geom1).name, model.geom(c.geom2).name)
        for c in data.contact[: data.ncon]
        if "cylinder" not in (model.geom(c.geom1).name, model.geom(c.geom2).name)
    ]
    assert robot_contacts == []
    q0 = data.qpos.copy()
    cylinder = model.body("cylinder")
    steps = int(5.0 / model.opt.timestep)
    for _ in range(steps):
        mujoco.mj_step(model, data)
    robot = slice(0, model.jnt_qposadr[model.body_jntadr[cylinder.id]])
    assert np.abs(data.qpos[robot] - q0[robot]).max() < 1e-4
    assert np.linalg.norm(data.xpos[cylinder.id] - q0[robot.stop : robot.stop + 3]) < 1e-3
    z_axis = data.xmat[cylinder.id].reshape(3, 3)[:, 2]
    assert z_axis[2] > np.cos(0.01)


def test_a_folder_named_like_a_shipped_scene_does_not_hide_it(tmp_path, monkeypatch) -> None:
    """A working directory with an unrelated folder ``vito`` (no binding in it) still loads
    the shipped scene; a folder given as a path without a binding says what is missing."""
    (tmp_path / "vito").mkdir()
    (tmp_path / "empty").mkdir()
    monkeypatch.chdir(tmp_path)
    assert load_scene("vito").name == "vito"
    with pytest.raises(SceneError, match=r"folder 'empty' has no binding.yaml"):
        load_scene("empty")


def test_a_database_of_another_scene_lists_what_is_not_bound_once() -> None:
    """Every unbound end-effector and object in one problem each, with what the scene binds
    said once (it was repeated for every end-effector)."""
    from baton.databases import shipped_database
    from baton.schemas.errors import SceneMismatch
    from baton.service.database import read_database

    fig4 = read_database(shipped_database("paper_fig4"))
    with pytest.raises(SceneMismatch) as info:
        load_scene("vito").check_database(fig4)
    message = str(info.value)
    assert "end-effectors 'e1', 'e2', 'e3' of database 'paper-fig4' are not bound" in message
    assert message.count("bound: left_hand, right_hand, table") == 1
