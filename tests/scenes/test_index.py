"""The scene index: addresses resolved once, the same for planner, executor and viewer."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from baton.scenes.index import SceneIndex
from baton.scenes.loader import bind_model, load_scene, scenes_dir
from baton.scenes.symmetry import Symmetry
from baton.schemas.database import Database
from baton.schemas.errors import SceneError
from baton.schemas.scene import SceneBinding
from tests.executor import gantry

DB_PATH = Path(__file__).resolve().parents[2] / "baton" / "databases" / "vito_cylinder.yaml"


@pytest.fixture(scope="module")
def index() -> SceneIndex:
    return load_scene("vito").index


def test_addresses_agree_with_mujoco(index: SceneIndex) -> None:
    m = index.model
    hand = index.hand("left_hand")
    for k, joint in enumerate(hand.arm_joints):
        assert hand.arm_qpos[k] == m.jnt_qposadr[m.joint(joint).id]
        assert hand.arm_dofs[k] == m.jnt_dofadr[m.joint(joint).id]
        assert m.actuator_trnid[hand.arm_actuators[k], 0] == m.joint(joint).id
    assert hand.site == m.site("left_ee").id
    assert hand.finger_geoms == {m.geom("left_finger_a").id, m.geom("left_finger_b").id}
    assert hand.finger_geoms < hand.geoms
    assert not hand.geoms & index.hand("right_hand").geoms
    obj = index.object("cylinder")
    assert obj.qpos_address == m.jnt_qposadr[m.body("cylinder").jntadr[0]]
    assert obj.symmetry == Symmetry("cylinder")
    assert index.surface("table").geom == m.geom("table_top").id
    np.testing.assert_array_equal(index.home_qpos, m.key("home").qpos)


def test_qpos_with_sets_named_joints_over_home(index: SceneIndex) -> None:
    q = index.qpos_with({"left_j2": 0.25, "right_j7": -0.5})
    assert q[index.qpos_address("left_j2")] == 0.25
    assert q[index.qpos_address("right_j7")] == -0.5
    others = np.ones(index.model.nq, dtype=bool)
    others[[index.qpos_address("left_j2"), index.qpos_address("right_j7")]] = False
    np.testing.assert_array_equal(q[others], index.home_qpos[others])
    assert index.home() == {
        j: index.home_qpos[index.qpos_address(j)] for j in index.arm_joint_names
    }
    with pytest.raises(ValueError):
        index.home_qpos[0] = 1.0  # the home configuration is read-only


def test_unknown_names_are_scene_errors_listing_the_valid_ones(index: SceneIndex) -> None:
    with pytest.raises(SceneError, match="left_j1"):
        index.qpos_with({"elbow": 0.1})
    assert index.qpos_with({"elbow": 0.1}, ignore_unknown=True).tolist() == (
        index.home_qpos.tolist()
    )
    with pytest.raises(SceneError, match="left_hand, right_hand"):
        index.hand("table")
    with pytest.raises(SceneError, match="objects: cylinder"):
        index.object("box")
    with pytest.raises(SceneError, match="arm joints: left_j1"):
        index.joint_actuators(["left_j1", "cylinder_free"])


def test_bodies_moved_by_a_joint_are_its_subtree(index: SceneIndex) -> None:
    m = index.model
    moved = index.bodies_moved_by("left_j7")
    assert m.site_bodyid[index.hand("left_hand").site] in moved
    assert not moved & index.bodies_moved_by("right_j7")
    assert index.object("cylinder").body in index.free_bodies()
    assert index.object("cylinder").body not in index.robot_bodies()


def test_a_model_bound_elsewhere_is_checked_like_a_shipped_scene() -> None:
    binding = gantry.binding("box").model_dump()
    binding["objects"]["box"]["geoms"] = ["no_such_geom"]
    with pytest.raises(SceneError, match="geom 'no_such_geom' is not in the MJCF"):
        bind_model(gantry.model("box"), SceneBinding.model_validate(binding))


def test_a_binding_symmetry_wins_over_the_geoms() -> None:
    binding = gantry.binding("box").model_dump()
    binding["objects"]["box"]["symmetry"] = "none"
    index = bind_model(gantry.model("box"), SceneBinding.model_validate(binding))
    assert index.symmetry("box") == Symmetry("none")
    assert gantry.index(gantry.model("box"), "box").symmetry("box") == Symmetry("box")


def test_a_database_shape_with_another_symmetry_than_the_scene_is_refused(
    tmp_path: Path,
) -> None:
    db = Database.model_validate(yaml.safe_load(DB_PATH.read_text()))
    load_scene("vito").check_database(db)  # a cylinder in both
    raw = db.model_dump()
    for obj in raw["objects"]:
        obj["shape"] = {"type": "box", "size": (0.05, 0.05, 0.2)}
    boxed = Database.model_validate(raw)
    with pytest.raises(SceneError, match="symmetry box.*symmetry cylinder"):
        load_scene("vito").check_database(boxed)
    # a binding that says so makes them agree
    folder = tmp_path / "vito"
    shutil.copytree(scenes_dir() / "vito", folder)
    text = (folder / "binding.yaml").read_text()
    (folder / "binding.yaml").write_text(
        text.replace("    geoms: [cylinder]", "    geoms: [cylinder]\n    symmetry: box")
    )
    load_scene(folder).check_database(boxed)


def test_an_index_built_directly_on_a_wrong_binding_is_a_scene_error() -> None:
    binding = gantry.binding("box").model_dump()
    binding["end_effectors"]["right_hand"]["site"] = "no_such_site"
    with pytest.raises(SceneError, match="no_such_site"):
        SceneIndex(gantry.model("box"), SceneBinding.model_validate(binding))
