"""A scene written the way published models are (``tests/scenes/data/byo``): the robot in its
own included file and asset folder, unnamed actuators, no tool site, a mesh table, the home
as joint values. It loads without editing the MJCF, indexes, and plans IK; each bad binding
gets its own specific error and changes nothing."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest

from baton.scenes.loader import Scene, load_scene
from baton.schemas.errors import SceneError
from baton.service.geometric.kinematics import IKSolver
from baton.transforms import Transform

BYO = Path(__file__).parent / "data" / "byo"
ARM = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_roll", "wrist_pitch", "wrist_twist"]


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(BYO)


def _copy(tmp_path: Path, replace: dict[str, str], file: str = "binding.yaml") -> Path:
    folder = tmp_path / "byo"
    shutil.copytree(BYO, folder)
    _replace_in(folder / file, replace)
    return folder


def _replace_in(path: Path, replace: dict[str, str]) -> None:
    text = path.read_text(encoding="utf-8")
    for old, new in replace.items():
        assert old in text, old
        text = text.replace(old, new)
    path.write_text(text, encoding="utf-8")


def _error(folder: Path) -> str:
    with pytest.raises(SceneError) as info:
        load_scene(folder)
    return str(info.value)


# ---------------------------------------------------------------- resolution
def test_the_included_robot_and_its_assets_load(scene: Scene) -> None:
    m = scene.model
    assert m.nmesh == 2 and m.mesh("palm").id >= 0 and m.mesh("table").id >= 0
    assert m.njnt == 9 and m.nu == 8  # 6 arm joints, 2 fingers, the can's free joint


def test_a_body_plus_offset_tool_frame_becomes_a_site(scene: Scene) -> None:
    hand = scene.binding.hands["arm"]
    assert hand.site == "baton/arm/tool"
    m, d = scene.model, scene.make_data()
    site, body = m.site(hand.site).id, m.body("arm6_hand").id
    assert m.site_bodyid[site] == body
    expected = d.xpos[body] + d.xmat[body].reshape(3, 3) @ np.array([0.0, 0.0, 0.09])
    np.testing.assert_allclose(d.site_xpos[site], expected, atol=1e-12)
    R_body, R_site = d.xmat[body].reshape(3, 3), d.site_xmat[site].reshape(3, 3)
    np.testing.assert_allclose(R_site[:, 0], R_body[:, 1], atol=1e-8)  # x: the closing axis
    np.testing.assert_allclose(R_site[:, 2], R_body[:, 2], atol=1e-8)  # z: the approach


def test_unnamed_actuators_are_found_from_their_joints(scene: Scene) -> None:
    m, hand = scene.model, scene.index.hand("arm")
    for joint, a in zip(ARM, hand.arm_actuators, strict=True):
        assert m.actuator_trnid[a, 0] == m.joint(joint).id
        assert m.actuator(int(a)).name == f"baton/{joint}"
    fingers = [m.joint(j).id for j in ("finger_left", "finger_right")]
    assert [int(m.actuator_trnid[a, 0]) for a in hand.actuators] == fingers


def test_finger_geoms_default_to_the_geoms_the_finger_joints_move(scene: Scene) -> None:
    m, hand = scene.model, scene.index.hand("arm")
    bodies = {int(m.geom_bodyid[g]) for g in hand.finger_geoms}
    assert bodies == {m.body("arm6_finger_left").id, m.body("arm6_finger_right").id}
    assert hand.finger_geoms < hand.geoms


def test_a_mesh_table_top_face_and_frame_from_its_vertices(scene: Scene) -> None:
    top = scene.tops["table"]
    assert top.height == pytest.approx(0.40, abs=1e-6)
    assert top.bounds == ((0.3, -0.4), (0.9, 0.4))
    m, d = scene.model, scene.make_data()
    frame = m.site(scene.binding.surfaces["table"].frame_site).id
    np.testing.assert_allclose(d.site_xpos[frame], [0.6, 0.0, 0.4], atol=1e-6)
    np.testing.assert_allclose(d.site_xmat[frame].reshape(3, 3), np.eye(3), atol=1e-12)
    assert scene.index.surface("table").geom == m.geom("table").id


def test_the_home_from_joint_values_holds_its_controls(scene: Scene) -> None:
    home = scene.index.home()
    assert home == pytest.approx(
        {
            "shoulder_pan": 0,
            "shoulder_lift": 0.4,
            "elbow": 1.2,
            "wrist_roll": 0,
            "wrist_pitch": 1.0,
            "wrist_twist": 0,
        }
    )
    d = scene.make_data()
    hand = scene.index.hand("arm")
    np.testing.assert_allclose(d.ctrl[hand.arm_actuators], d.qpos[hand.arm_qpos])
    np.testing.assert_allclose(d.ctrl[hand.actuators], hand.ctrl_open)
    # the model sits still at home under its own controls
    for _ in range(500):
        mujoco.mj_step(scene.model, d)
    assert np.max(np.abs(d.qpos[hand.arm_qpos] - list(home.values()))) < 0.02


def test_the_user_binding_is_kept_and_the_mjcf_untouched(scene: Scene) -> None:
    assert scene.user_binding is not None and scene.user_binding.hands["arm"].site is None
    assert "baton/" not in (BYO / "scene.xml").read_text() + (BYO / "robot/arm6.xml").read_text()
    assert all(name.startswith("baton/") for name in scene.added)
    assert scene.fresh_model() is not scene.model
    assert scene.fresh_model().nsite == scene.model.nsite


def test_ik_reaches_a_grasp_above_the_table(scene: Scene) -> None:
    ik = IKSolver(scene)
    down = Transform.from_matrix(np.diag([1.0, -1.0, -1.0]), np.array([0.55, 0.1, 0.52]))
    solution = ik.solve({"arm": down}, np.random.default_rng(0))
    assert solution.position_error < 1e-3 and solution.rotation_error < 1e-2
    reached = ik.forward(solution.qpos)["arm"]
    np.testing.assert_allclose(reached.position, down.position, atol=1e-3)


# ---------------------------------------------------------------- bad bindings
def test_unknown_tool_body_lists_the_bodies(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"body: arm6_hand": "body: arm6_wrist"}))
    assert "end_effectors.arm.tool: body 'arm6_wrist' is not in the MJCF" in message
    assert "arm6_hand" in message and "arm6_link5" in message


def test_a_joint_driven_twice_names_the_actuators(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path,
        {
            '<position class="arm6" joint="elbow" ctrlrange="-2.6 2.6"/>': (
                '<position class="arm6" joint="elbow" ctrlrange="-2.6 2.6"/>\n'
                '    <position name="elbow_servo_2" class="arm6" joint="elbow"/>'
            )
        },
        file="robot/arm6.xml",
    )
    message = _error(folder)
    assert "joint 'elbow' must be driven by exactly one position actuator" in message
    assert "2 drive it (#2 (unnamed), 'elbow_servo_2')" in message


def test_a_joint_without_actuator_is_named(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path,
        {'    <position class="arm6" joint="wrist_roll" ctrlrange="-3.1 3.1"/>\n': ""},
        file="robot/arm6.xml",
    )
    message = _error(folder)
    # 'name the actuator in the binding' had nothing to name (URDF trial)
    assert "no actuator drives joint 'wrist_roll'; Baton moves joints through position" in message
    assert '<position joint="wrist_roll" kp="..."/> in an <actuator> section' in message


def test_both_site_and_tool(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"    tool:\n": "    site: somewhere\n    tool:\n"}))
    assert "give exactly one tool frame" in message


def test_a_polygon_of_two_points(tmp_path: Path) -> None:
    message = _error(
        _copy(tmp_path, {"geom: table\n": "polygon: [[0.3, -0.4], [0.9, 0.4]]\n    height: 0.4\n"})
    )
    assert "end_effectors.table.polygon: " in message and "at least 3" in message


def test_an_object_without_geoms_takes_its_bodys_colliding_geoms(tmp_path: Path) -> None:
    """Published models often leave an object's geoms unnamed: ``geoms`` left out, the
    body's colliding geoms are the object's (an unnamed one named ``baton/<object>/geom0``),
    with the symmetry of its one geom."""
    folder = _copy(tmp_path, {"    geoms: [can]\n": ""})
    xml = folder / "scene.xml"
    text = xml.read_text()
    assert '<geom name="can" type="cylinder"' in text
    xml.write_text(text.replace('<geom name="can" type="cylinder"', '<geom type="cylinder"'))
    scene = load_scene(folder)
    can = scene.binding.objects["can"]
    assert can.geoms == ["baton/can/geom0"]
    assert scene.model.geom("baton/can/geom0").bodyid == scene.model.body("can").id
    assert scene.index.symmetry("can").kind == "cylinder"
    assert scene.user_binding is not None and scene.user_binding.objects["can"].geoms is None


def test_an_object_whose_body_has_no_colliding_geom_says_so(tmp_path: Path) -> None:
    folder = _copy(tmp_path, {"    geoms: [can]\n": ""})
    xml = folder / "scene.xml"
    xml.write_text(
        xml.read_text().replace(
            '<geom name="can" type="cylinder"',
            '<geom name="can" contype="0" conaffinity="0" type="cylinder"',
        )
    )
    message = _error(folder)
    assert "objects.can: body 'can' has no colliding geom" in message
    assert "name its geoms in geoms" in message


def test_a_polygon_on_one_line(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path, {"geom: table\n": "polygon: [[0, 0], [1, 1], [2, 2]]\n    height: 0.4\n"}
    )
    assert "encloses no area" in _error(folder)


def test_a_polygon_without_height(tmp_path: Path) -> None:
    folder = _copy(tmp_path, {"geom: table\n": "polygon: [[0, 0], [1, 0], [1, 1]]\n"})
    assert "'polygon' and 'height' go together" in _error(folder)


def test_two_surface_frames(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path,
        {"geom: table\n": "geom: table\n    frame_site: x\n    pose: {position: [0, 0, 0.4]}\n"},
    )
    assert "at most one surface frame, not frame_site and pose" in _error(folder)


def test_a_plane_is_no_surface(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"geom: table\n": "geom: floor\n"}))
    assert (
        "surface geom 'floor' is a plane; a surface geom must be a box, cylinder, mesh" in message
    )


def test_a_moving_surface_geom(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"geom: table\n": "geom: can\n"}))
    assert "surface geom 'can' is on a body that moves" in message


def test_both_home_forms(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"home:\n": "home_keyframe: home\nhome:\n"}))
    assert "at most one of 'home_keyframe' and 'home'" in message


def test_home_values_are_checked(tmp_path: Path) -> None:
    message = _error(_copy(tmp_path, {"elbow: 1.2": "elbow: 3.0\n  knee: 0.1"}))
    assert "home: joint 'elbow' value 3.0 is outside its range [-2.6, 2.6]" in message
    assert "home: joint 'knee' is not in the MJCF" in message


def test_an_unknown_home_keyframe_lists_none(tmp_path: Path) -> None:
    text = (BYO / "binding.yaml").read_text()
    home = text[text.index("home:\n") : text.index("end_effectors:")]
    message = _error(_copy(tmp_path, {home: "home_keyframe: ready\n"}))
    assert "home_keyframe: keyframe 'ready' is not in the MJCF; keyframes: none" in message


def test_no_home_at_all_is_qpos0(tmp_path: Path) -> None:
    text = (BYO / "binding.yaml").read_text()
    home = text[text.index("home:\n") : text.index("end_effectors:")]
    scene = load_scene(_copy(tmp_path, {home: ""}))
    assert scene.binding.home_keyframe == "baton/home"
    assert all(v == 0.0 for v in scene.index.home().values())


def test_the_reserved_prefix_is_refused(tmp_path: Path) -> None:
    folder = _copy(tmp_path, {'<body name="can"': '<body name="baton/can"'}, file="scene.xml")
    message = _error(folder)
    assert "prefix 'baton/', which Baton reserves" in message


def test_every_problem_is_reported_at_once(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path,
        {
            "body: arm6_hand": "body: nohand",
            "finger_left, finger_right]": "finger_left, finger_middle]",
            "closed: [0.04, 0.04]": "closed: [0.04, 0.4]",
            "body: can": "body: tin",
        },
    )
    message = _error(folder)
    for part in (
        "body 'nohand' is not in the MJCF",
        "joint 'finger_middle' is not in the MJCF",
        "body 'tin' is not in the MJCF",
    ):
        assert part in message


# ---------------------------------------------------------------- other forms
def test_a_polygon_surface_gets_an_invisible_non_colliding_marker(tmp_path: Path) -> None:
    polygon = "polygon: [[0.4, -0.3], [0.8, -0.3], [0.8, 0.3], [0.4, 0.3]]\n    height: 0.4\n"
    scene = load_scene(_copy(tmp_path, {"geom: table\n": polygon}))
    m, d = scene.model, scene.make_data()
    marker = m.geom(scene.binding.surfaces["table"].geom).id
    assert m.geom(marker).name == "baton/table/surface"
    assert m.geom_contype[marker] == 0 and m.geom_conaffinity[marker] == 0
    assert m.geom_rgba[marker][3] == 0
    np.testing.assert_allclose(m.geom_size[marker][:2], [0.2, 0.3])
    assert d.geom_xpos[marker][2] + m.geom_size[marker][2] == pytest.approx(0.4)
    frame = m.site(scene.binding.surfaces["table"].frame_site).id
    np.testing.assert_allclose(d.site_xpos[frame], [0.6, 0.0, 0.4], atol=1e-12)
    assert scene.tops["table"].outline[0] == (0.4, -0.3)


def test_a_polygon_with_the_geom_keeps_the_geom_for_contacts(tmp_path: Path) -> None:
    polygon = "geom: table\n    polygon: [[0.4, -0.3], [0.8, -0.3], [0.6, 0.3]]\n    height: 0.4\n"
    scene = load_scene(_copy(tmp_path, {"geom: table\n": polygon}))
    assert scene.binding.surfaces["table"].geom == "table"
    assert len(scene.tops["table"].outline) == 3


def test_a_surface_frame_on_a_body_and_as_a_pose(tmp_path: Path) -> None:
    on_body = "geom: table\n    frame: {body: table, offset: {position: [0.3, 0.4, 0.4]}}\n"
    scene = load_scene(_copy(tmp_path, {"geom: table\n": on_body}))
    m, d = scene.model, scene.make_data()
    site = m.site(scene.binding.surfaces["table"].frame_site).id
    assert m.site_bodyid[site] == m.body("table").id
    np.testing.assert_allclose(d.site_xpos[site], [0.6, 0.0, 0.4], atol=1e-12)

    as_pose = "geom: table\n    pose: {position: [0.5, 0.1, 0.4], quaternion_wxyz: [0, 0, 0, 2]}\n"
    scene = load_scene(_copy(tmp_path / "pose", {"geom: table\n": as_pose}))
    m, d = scene.model, scene.make_data()
    site = m.site(scene.binding.surfaces["table"].frame_site).id
    assert m.site_bodyid[site] == 0
    np.testing.assert_allclose(d.site_xpos[site], [0.5, 0.1, 0.4], atol=1e-12)
    np.testing.assert_allclose(
        d.site_xmat[site].reshape(3, 3), np.diag([-1.0, -1.0, 1.0]), atol=1e-12
    )


def _hand_by_actuators(tmp_path: Path, *more: tuple[str, str]) -> Path:
    """The byo scene with its hand given by named actuators (and ``more`` binding edits)."""
    folder = _copy(
        tmp_path,
        {
            'joint="finger_left"/>': 'joint="finger_left" name="grip_l"/>',
            'joint="finger_right"/>': 'joint="finger_right" name="grip_r"/>',
        },
        file="robot/arm6.xml",
    )
    text = (folder / "binding.yaml").read_text()
    text = text.replace("joints: [finger_left, finger_right]", "actuators: [grip_l, grip_r]")
    for old, new in more:
        assert old in text
        text = text.replace(old, new)
    (folder / "binding.yaml").write_text(text)
    return folder


def test_named_hand_actuators_and_finger_geoms_still_work(tmp_path: Path) -> None:
    named = _hand_by_actuators(tmp_path)
    scene = load_scene(named)
    assert scene.binding.hands["arm"].hand.actuators == ["grip_l", "grip_r"]
    # fingers found from the joints those actuators drive
    bodies = {int(scene.model.geom_bodyid[g]) for g in scene.index.hand("arm").finger_geoms}
    assert bodies == {
        scene.model.body("arm6_finger_left").id,
        scene.model.body("arm6_finger_right").id,
    }


def test_the_bare_mjcf_compiles_from_a_relative_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """MuJoCo alone cannot: it looks for the robot's mesh under the scene's folder with the
    robot's meshdir, and for the scene's table under the robot's meshdir."""
    from baton.scenes.resolve import parse_mjcf

    monkeypatch.chdir(BYO.parent)
    with pytest.raises(ValueError, match="Error opening file"):
        mujoco.MjModel.from_xml_path("byo/scene.xml")
    model = parse_mjcf(Path("byo/scene.xml")).compile()
    assert model.nmesh == 2


def test_a_joint_in_two_hands(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path, {"joints: [finger_left, finger_right]": "joints: [finger_left, wrist_twist]"}
    )
    assert "end_effectors.arm.hand.joints: 'wrist_twist' also listed in arm_joints" in _error(
        folder
    )


def test_a_finger_joint_driven_by_a_hand_actuator_and_listed_as_an_arm_joint(
    tmp_path: Path,
) -> None:
    """The same mistake as above, the hand given by its actuators (a trial's binding passed)."""
    folder = _hand_by_actuators(
        tmp_path, ("wrist_pitch, wrist_twist]", "wrist_pitch, wrist_twist, finger_left]")
    )
    assert (
        "end_effectors.arm.hand.actuators: 'grip_l' drives joint 'finger_left', also listed in "
        "arm_joints" in _error(folder)
    )


def test_arm_joints_are_listed_base_to_tip(tmp_path: Path) -> None:
    folder = _copy(
        tmp_path,
        {"[shoulder_pan, shoulder_lift, elbow,": "[shoulder_lift, shoulder_pan, elbow,"},
    )
    assert (
        "end_effectors.arm.arm_joints: 'shoulder_lift' is further from the base than "
        "'shoulder_pan', which follows it; list an arm's joints base to tip" in _error(folder)
    )


def test_swapped_open_and_closed_controls_are_a_warning(tmp_path: Path) -> None:
    from baton.cli.scene_check import scene_report

    folder = _copy(
        tmp_path,
        {
            "open: [0.0, 0.0]\n      closed: [0.04, 0.04]": "open: [0.04, 0.04]\n      closed: [0.0, 0.0]"
        },
    )
    warnings = scene_report(load_scene(folder), samples=0, seed=0)["warnings"]
    assert any("hand.open and hand.closed look swapped" in w for w in warnings), warnings
    assert not any(
        "swapped" in w for w in scene_report(load_scene(BYO), samples=0, seed=0)["warnings"]
    )


def test_a_joint_shared_by_two_hands(tmp_path: Path) -> None:
    from baton.scenes.loader import scenes_dir

    folder = tmp_path / "vito"
    shutil.copytree(scenes_dir() / "vito", folder)
    binding = folder / "binding.yaml"
    text = binding.read_text()
    binding.write_text(
        text.replace(
            "right_j6, right_j7]\n    arm_actuators", "right_j6, left_j7]\n    arm_actuators"
        )
    )
    message = _error(folder)
    assert (
        "end_effectors.right_hand: joint 'left_j7' is also a joint of hand 'left_hand'" in message
    )


# ---------------------------------------------------------------- a tendon-driven gripper
TENDON_GRIPPER = {
    '    <position class="finger" joint="finger_left"/>\n'
    '    <position class="finger" joint="finger_right"/>\n': (
        '    <general name="grip" tendon="split" ctrlrange="0 255" forcerange="-60 60" '
        'gainprm="0.01568627451 0 0" biasprm="0 -100 -10"/>\n'
    ),
    "  <actuator>": (
        "  <tendon>\n"
        '    <fixed name="split">\n'
        '      <joint joint="finger_left" coef="0.5"/>\n'
        '      <joint joint="finger_right" coef="0.5"/>\n'
        "    </fixed>\n"
        "  </tendon>\n"
        "  <equality>\n"
        '    <joint joint1="finger_left" joint2="finger_right"/>\n'
        "  </equality>\n"
        "  <actuator>"
    ),
}
"""The byo arm's fingers driven as published models drive them (e.g. MuJoCo Menagerie's
Panda): one actuator on a fixed tendon coupling the two finger joints, an equality between
them, the finger geoms unnamed."""
BY_ACTUATOR = {
    "      joints: [finger_left, finger_right]\n"
    "      open: [0.0, 0.0]\n"
    "      closed: [0.04, 0.04]": "      actuators: [grip]\n      open: [0]\n      closed: [255]",
}


def _tendon_cell(tmp_path: Path, binding: dict[str, str]) -> Path:
    folder = _copy(tmp_path, TENDON_GRIPPER, "robot/arm6.xml")
    _replace_in(folder / "binding.yaml", binding)
    return folder


def test_a_tendon_driven_gripper_finds_its_fingers_below_the_tendons_joints(tmp_path):
    """Its fingers are the geoms below the joints the tendon pulls, not every geom of the
    hand (the palm was taken for a finger: robot trial)."""
    scene = load_scene(_tendon_cell(tmp_path, BY_ACTUATOR))
    m, hand = scene.model, scene.binding.hands["arm"]
    assert hand.hand.actuators == ["grip"]
    bodies = {m.body(int(m.geom_bodyid[m.geom(g).id])).name for g in hand.finger_geoms}
    assert bodies == {"arm6_finger_left", "arm6_finger_right"}


def test_finger_joints_a_tendon_drives_say_to_bind_the_hand_by_its_actuator(tmp_path):
    message = _error(_tendon_cell(tmp_path, {}))
    assert "joint 'finger_left' has no actuator of its own" in message
    assert "actuator 'grip' drives it through tendon 'split'" in message
    assert "hand: {actuators: [...]" in message


def test_a_name_baton_gives_an_unnamed_geom_is_not_taken_as_a_finger_geom(tmp_path):
    extra = {"      closed: [255]": "      closed: [255]\n    finger_geoms: [baton/arm/finger0]"}
    message = _error(_tendon_cell(tmp_path, BY_ACTUATOR | extra))
    assert "'baton/arm/finger0' is a name Baton gives an unnamed geom" in message
    assert "leave finger_geoms out" in message


def test_a_home_that_leaves_an_arm_joint_at_a_default_outside_its_range_is_refused(tmp_path):
    """The model's default (qpos0, 0) of a joint whose range excludes 0, left out of home:
    the arm would start outside its limits (robot trial: a Panda's fourth joint; every arc
    was then filtered as 'ik')."""
    folder = _copy(
        tmp_path,
        {
            'name="elbow" axis="0 1 0" range="-2.6 2.6"': (
                'name="elbow" axis="0 1 0" range="0.1 2.6"'
            )
        },
        "robot/arm6.xml",
    )
    binding = folder / "binding.yaml"
    text = binding.read_text(encoding="utf-8")
    assert "  elbow: 1.2\n" in text
    binding.write_text(text.replace("  elbow: 1.2\n", ""), encoding="utf-8")
    message = _error(folder)
    assert "home: arm joint 'elbow' of 'arm' is not given" in message
    assert "default (qpos0) 0 is outside its range [0.1, 2.6]" in message
    binding.write_text(text, encoding="utf-8")  # given in home: loads
    load_scene(folder)


def test_a_binding_whose_aliases_expand_to_millions_is_refused_at_once(tmp_path):
    """An alias bomb: 8 lines of nested anchors, 10^8 values once expanded, which validation
    walked for minutes at 70 MB/s (hidden-database trial, the same loader's kind)."""
    bomb = "bomb:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"  a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]\n" for i in range(1, 8)
    )
    folder = _copy(tmp_path, {"scene: byo\n": "scene: byo\n" + bomb})
    message = _error(folder)
    assert "its aliases expand to 123,45" in message and "write the values out" in message


def test_scene_check_shows_the_tendon_and_models_its_gripper(tmp_path, capsys):
    """The check names the tendon the actuator pulls, and measures the gripper between the
    fingers below it: it opens and closes, and derivation can model it (it read 'opens
    -0.06 m' and 'the fingers do not move' with the palm taken for a finger)."""
    from baton.cli.main import main

    folder = _tendon_cell(tmp_path, BY_ACTUATOR)
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    arm = report["hands"]["arm"]
    assert arm["gripper"] == [
        {"actuator": "grip", "joint": None, "tendon": "split", "open": 0.0, "closed": 255.0}
    ]
    assert arm["derivation"]["ok"] is True
    assert arm["derivation"]["gap_at_open_m"] > arm["derivation"]["gap_at_closed_m"] + 0.02
    assert not [w for w in report["warnings"] if w.startswith("arm:")], report["warnings"]
