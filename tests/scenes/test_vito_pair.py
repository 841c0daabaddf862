"""The four-arm cell (``baton/scenes/vito_pair``): generated from the Vito robot, bound to
its database, collision-free at home, four hands each reaching only part of the table."""

from __future__ import annotations

import mujoco
import numpy as np

from baton.databases import shipped_database
from baton.scenes.loader import available_scenes, load_scene, scenes_dir
from baton.scenes.vito_pair.generate import generate
from baton.service.database import load_database

HANDS = {"a_left_hand", "a_right_hand", "b_left_hand", "b_right_hand"}


def test_committed_scene_is_the_generators_output() -> None:
    committed = (scenes_dir() / "vito_pair" / "scene.xml").read_text()
    assert committed == generate(), "run: python -m baton.scenes.vito_pair.generate"


def test_vito_pair_binds_four_hands_and_its_database() -> None:
    assert "vito_pair" in available_scenes()
    scene = load_scene("vito_pair")
    assert set(scene.binding.hands) == HANDS
    assert set(scene.binding.surfaces) == {"table"}
    db = load_database(shipped_database("vito_pair")).db
    scene.check_database(db)
    assert {e.id for e in db.end_effectors if e.movable} == HANDS


def test_home_is_collision_free_and_each_robot_is_a_vito() -> None:
    scene = load_scene("vito_pair")
    data = scene.make_data()
    model = scene.model
    contacts = [
        (model.geom(c.geom1).name, model.geom(c.geom2).name) for c in data.contact[: data.ncon]
    ]
    assert contacts == []
    vito = load_scene("vito").model
    for prefix in ("a_", "b_"):
        for j in range(vito.njnt):
            if vito.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
                continue
            joint = model.joint(prefix + vito.joint(j).name)
            np.testing.assert_allclose(joint.range, vito.jnt_range[j])
    # the robots stand 1.2 m apart along y, both facing +x: A's right hand outermost at -y
    y = {h: data.site_xpos[model.site(scene.binding.hands[h].site).id][1] for h in HANDS}
    assert y["a_right_hand"] < y["a_left_hand"] < y["b_right_hand"] < y["b_left_hand"]


def test_only_the_outer_hands_reach_the_ends_of_the_table() -> None:
    db = load_database(shipped_database("vito_pair")).db
    reach = {e.id: set(e.workspaces) for e in db.end_effectors if e.movable}
    ends = {h: reach[h] - set().union(*(reach[o] for o in HANDS - {h})) for h in HANDS}
    assert ends["a_right_hand"] and ends["b_left_hand"]
    assert not reach["a_right_hand"] & reach["b_left_hand"]
    assert not reach["a_right_hand"] & reach["b_right_hand"]
