"""``baton scene list`` and ``baton scene check`` on the shipped scenes, the bring-your-own
test scene and a bad binding (exit 2 with the loader's message)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from baton.cli.main import main

BYO = Path(__file__).parent / "data" / "byo"
ROOT = Path(__file__).resolve().parents[2]


def test_list_names_the_shipped_scenes(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scene", "list", "--json"]) == 0
    listed = {s["scene"] for s in json.loads(capsys.readouterr().out)}
    assert {"vito", "vito_objects"} <= listed


def test_check_reports_hands_surfaces_objects_and_home(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scene", "check", str(BYO), "--json", "--samples", "12", "--seed", "3"]) == 0
    report = json.loads(capsys.readouterr().out)
    arm = report["hands"]["arm"]
    assert [j["name"] for j in arm["arm_joints"]][:2] == ["shoulder_pan", "shoulder_lift"]
    assert arm["tool_site"] == "baton/arm/tool" and arm["tool_frame"].startswith("body arm6_hand")
    assert [g["joint"] for g in arm["gripper"]] == ["finger_left", "finger_right"]
    assert {f["body"] for f in arm["fingers"]} == {"arm6_finger_left", "arm6_finger_right"}
    reach = arm["reach"]
    assert reach["samples"] == 12 and 0 < reach["reached"] < 12  # the far corners are out of reach
    assert reach["fraction"] == pytest.approx(reach["reached"] / 12, abs=1e-3)
    assert 0.8 < reach["radius"] < 0.9  # 0.08 + 0.32 + 0.28 + 0.05 + 0.04 + 0.09 m of links
    table = report["surfaces"]["table"]
    assert table["height"] == pytest.approx(0.4) and table["size"] == pytest.approx([0.6, 0.8])
    assert table["top_face"] == "mesh geom table"
    can = report["objects"]["can"]
    assert can["symmetry"] == "cylinder" and can["geoms"][0]["radius"] == pytest.approx(0.03)
    assert report["home"]["source"] == "joint values"
    assert report["home"]["joints"]["elbow"] == pytest.approx(1.2)


def test_the_reach_sample_is_seeded(capsys: pytest.CaptureFixture[str]) -> None:
    runs = []
    for _ in range(2):
        assert main(["scene", "check", str(BYO), "--json", "--samples", "6", "--seed", "9"]) == 0
        runs.append(json.loads(capsys.readouterr().out)["hands"]["arm"]["reach"])
    assert runs[0] == runs[1]


def test_check_prints_text_for_a_shipped_scene(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scene", "check", "vito", "--samples", "0"]) == 0
    out = capsys.readouterr().out
    assert "left_hand: 7 arm joints" in out and "right_hand: 7 arm joints" in out
    assert "tool frame: site left_ee" in out
    assert "table: box geom table_top, top face x [0.25, 0.95] y [-0.65, 0.65]" in out
    assert "home: keyframe 'home'" in out
    assert "(not sampled)" in out


def test_a_hand_derivation_cannot_model_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A binding with one finger pad is valid (exit 0: a hand-written database needs no
    model of the gripper), but ``db derive`` would refuse it: the check says so up front."""
    assert main(["scene", "check", "vito", "--samples", "0", "--json"]) == 0
    shipped = json.loads(capsys.readouterr().out)
    assert shipped["warnings"] == []
    assert shipped["hands"]["left_hand"]["derivation"]["ok"] is True
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    binding = folder / "binding.yaml"
    one_pad = "finger_geoms: [left_finger_a]"
    binding.write_text(
        binding.read_text().replace("finger_geoms: [left_finger_a, left_finger_b]", one_pad)
    )
    assert main(["scene", "check", str(folder), "--samples", "0"]) == 0
    out = capsys.readouterr().out
    assert "derivation: not possible: hand 'left_hand': derivation needs two colliding" in out
    assert "warning: left_hand: baton db derive cannot model its gripper" in out
    assert "warning: right_hand" not in out


def test_geoms_touching_at_home_are_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The planner lets geoms that touch at home touch for ever (never checked): a post put
    where the left hand's tool is at home is reported, by name and body."""
    from baton.scenes.loader import load_scene

    vito = load_scene("vito")
    tip = vito.make_data().site_xpos[vito.model.site("left_ee").id]
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    text = xml.read_text()
    post = f'<geom name="post" type="sphere" size="0.08" pos="{tip[0]} {tip[1]} {tip[2]}"/>'
    assert text.count("<worldbody>") == 1
    xml.write_text(text.replace("<worldbody>", f"<worldbody>\n    {post}", 1))
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    touching = [c for c in report["home_contacts"] if "post (body world)" in c["geoms"]]
    assert touching and all(c["distance_m"] < 0.01 for c in touching), report["home_contacts"]
    assert all(c["checked"] == "never" for c in touching if c["distance_m"] <= 0.0)
    assert any("at home" in w and "post (body world)" in w for w in report["warnings"])


def test_geoms_apart_within_the_margin_at_home_are_checked_for_contact(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A post 5 mm from the hand at home: the report says the planner checks that pair
    for contact only, and the warning says the margin is not kept there."""
    from tests.vito_posts import vito_with_post_near_left_hand

    folder = vito_with_post_near_left_hand(tmp_path, gap=0.005)
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    near = [c for c in report["home_contacts"] if "post (body world)" in c["geoms"]]
    nearest = min(near, key=lambda c: c["distance_m"])
    assert nearest["distance_m"] == pytest.approx(0.005, abs=5e-4)
    assert nearest["checked"] == "contact"
    about_post = [w for w in report["warnings"] if "post (body world)" in w]
    assert any("5.0 mm apart" in w and "for contact only" in w for w in about_post), about_post


def test_a_round_table_top_is_a_warning(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A cylinder's top face is taken as its bounding square (the binding contract's rule):
    the check says that a fifth of it is off the table, and how to give the outline."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    box = '<geom name="table_top" type="box" pos="0 0 0.68" size="0.35 0.65 0.02"'
    round_top = '<geom name="table_top" type="cylinder" pos="0 0 0.68" size="0.6 0.02"'
    assert box in xml.read_text()
    xml.write_text(xml.read_text().replace(box, round_top))
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["surfaces"]["table"]["filled"] == pytest.approx(0.785, abs=1e-3)
    warning = next(w for w in report["warnings"] if w.startswith("table: "))
    assert "of which the geom covers 78%" in warning and "give a polygon" in warning


def test_a_rolling_object_without_rolling_friction_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A cylinder whose contact with the table has condim 3 rolls at the slightest push once
    laid down (an outside user's bottle rolled off the table mid-plan): the check names the
    geom, the surface and the fix. Vito's cylinder (condim 6) gets none (the test above)."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    rolling = 'friction="1 0.01 0.001" condim="6"'
    assert xml.read_text().count(rolling) == 1
    xml.write_text(xml.read_text().replace(rolling, 'friction="1 0.01 0.001" condim="3"'))
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (warning,) = [w for w in report["warnings"] if w.startswith("cylinder: ")]
    assert "geom cylinder meets surface table with contact condim 3" in warning
    assert 'give geom cylinder condim="6"' in warning


def test_soft_friction_is_a_warning(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """MuJoCo's default impratio (1) lets a held object slip out of the fingers (an outside
    user's Panda-like cell failed every lift as 'slipped'): the check says so and names the
    fix. Vito's impratio 10 gets none (the shipped scenes' warnings are empty, above)."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    assert xml.read_text().count(' impratio="10"') == 1
    xml.write_text(xml.read_text().replace(' impratio="10"', ' impratio="2"'))
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (warning,) = [w for w in report["warnings"] if "impratio" in w]
    assert warning.startswith("option impratio is 2 (MuJoCo's default is 1)")
    assert "set impratio to at least 5" in warning


def test_a_bad_binding_exits_2_with_the_loaders_message(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "byo"
    shutil.copytree(BYO, folder)
    binding = folder / "binding.yaml"
    binding.write_text(binding.read_text().replace("body: arm6_hand", "body: arm6_palm"))
    assert main(["scene", "check", str(folder)]) == 2
    err = capsys.readouterr().err
    assert "baton scene: error: scene binding" in err
    assert "end_effectors.arm.tool: body 'arm6_palm' is not in the MJCF; bodies: world" in err
    # with --json, the error is JSON on stdout (a tool reads one document either way)
    assert main(["scene", "check", str(folder), "--json"]) == 2
    out = json.loads(capsys.readouterr().out)
    assert out["ok"] is False and "body 'arm6_palm' is not in the MJCF" in out["error"]


def test_check_runs_as_a_program() -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-m", "baton.cli", "scene", "check", str(BYO), "--samples", "2"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "arm: 6 arm joints" in done.stdout and "surfaces:" in done.stdout


def test_a_binding_beside_its_mjcf_folder_is_checked_and_named_by_its_path(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A binding may name an MJCF in another folder; the check named ``<binding's
    folder>/scene.xml``, a file that does not exist."""
    shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    (tmp_path / "mine").mkdir()
    binding = (tmp_path / "vito" / "binding.yaml").read_text()
    assert binding.count("mjcf: scene.xml") == 1
    (tmp_path / "mine" / "binding.yaml").write_text(
        binding.replace("mjcf: scene.xml", "mjcf: ../vito/scene.xml")
    )
    assert main(["scene", "check", str(tmp_path / "mine"), "--samples", "0"]) == 0
    header = capsys.readouterr().out.splitlines()[0]
    assert header == f"scene vito: {tmp_path / 'vito' / 'scene.xml'}"


def test_a_capsule_is_round_about_its_axis_and_cannot_be_derived(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A trial's capsule read 'symmetry none', and only `db derive` said it could not take it."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    cylinder = '<geom name="cylinder" type="cylinder" size="0.035 0.10"'
    assert xml.read_text().count(cylinder) == 1
    xml.write_text(
        xml.read_text().replace(cylinder, cylinder.replace('"cylinder" size', '"capsule" size'))
    )
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["objects"]["cylinder"]["symmetry"] == "cylinder"
    assert any(
        w.startswith("cylinder: baton db derive cannot derive its grasps") and "capsule" in w
        for w in report["warnings"]
    ), report["warnings"]
    assert main(["scene", "check", "vito", "--samples", "0", "--json"]) == 0
    assert not any("cannot derive" in w for w in json.loads(capsys.readouterr().out)["warnings"])


def _byo_tool_turned(tmp_path: Path, quaternion_wxyz: str) -> Path:
    """A copy of the byo scene whose tool frame has the offset quaternion given."""
    folder = shutil.copytree(BYO, tmp_path / "byo")
    binding = folder / "binding.yaml"
    quarter = "quaternion_wxyz: [0.70710678, 0.0, 0.0, 0.70710678]"
    text = binding.read_text()
    assert quarter in text
    binding.write_text(text.replace(quarter, f"quaternion_wxyz: {quaternion_wxyz}"))
    return folder


def _checked_turned(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], quaternion_wxyz: str
) -> tuple[Any, str]:
    """``scene check`` of the byo scene with its tool frame turned: the JSON and the text."""
    folder = _byo_tool_turned(tmp_path, quaternion_wxyz)
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert main(["scene", "check", str(folder), "--samples", "0"]) == 0
    return report, capsys.readouterr().out


def test_a_tool_frame_whose_z_points_into_the_palm_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The byo tool frame turned half a turn about its x: the hand still reaches some poses
    (it fell from 14/40 to 6/40 in the robot trial, and only 0 was a warning), but its palm
    lies ahead of the frame along z."""
    assert main(["scene", "check", str(BYO), "--samples", "0", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hands"]["arm"]["palm_ahead_m"] < -0.05
    folder = _byo_tool_turned(tmp_path, "[0.0, 0.70710678, 0.70710678, 0.0]")
    assert main(["scene", "check", str(folder), "--samples", "0"]) == 0
    out = capsys.readouterr().out
    assert (
        "warning: arm: the hand's other geoms (its palm) lie 70 mm ahead of the tool frame" in out
    )


def test_a_tool_frame_whose_z_points_sideways_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The byo tool frame turned a quarter turn about its x: z lies across the hand, the
    palm neither behind nor ahead of it (robot trial: no warning)."""
    assert main(["scene", "check", str(BYO), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["hands"]["arm"]["approach_angle_deg"] < 5
    assert not any("degrees off" in w for w in report["warnings"])
    report, out = _checked_turned(tmp_path, capsys, "[0.5, 0.5, 0.5, 0.5]")
    assert report["hands"]["arm"]["approach_angle_deg"] == pytest.approx(90, abs=5)
    assert "warning: arm: the tool frame's z axis is 90 degrees off the direction from" in out
    assert "lie 70 mm ahead" not in out


def test_a_tool_frame_turned_off_the_closing_axis_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The byo tool frame turned 30 degrees more about its z: x no longer runs across the
    fingers; the derivation read a narrower opening and plans slipped (robot trial: no
    warning; at 90 degrees the derivation's check says so)."""
    assert main(["scene", "check", str(BYO), "--samples", "0", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hands"]["arm"]["closing_angle_deg"] < 1
    report, out = _checked_turned(tmp_path, capsys, "[0.5, 0.0, 0.0, 0.8660254]")
    assert report["hands"]["arm"]["closing_angle_deg"] == pytest.approx(30, abs=1)
    assert "warning: arm: the fingers close along a line 30 degrees from the tool frame's x" in out
    # 88 degrees: the pads' gap along x is no gap; it read "the fingers do not move"
    # beside the closing axis (outside trial), though they do
    report, out = _checked_turned(tmp_path / "quarter", capsys, "[0.9998477, 0.0, 0.0, 0.0174524]")
    assert "warning: arm: the fingers close along a line 88 degrees from the tool frame's x" in out
    assert "do not move" not in out and "look swapped" not in out


def test_an_arm_motor_is_a_warning(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A <general> arm actuator without biastype="affine" is a motor: nothing holds the joint
    at the executor's targets, and an outside user's plans failed as joints out of their
    limits, scene check silent. Vito's position servos get none (the shipped scenes' empty
    warnings, above)."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    text = xml.read_text()
    servo = (
        '<position name="left_j1" joint="left_j1" kp="15000" dampratio="0.7" '
        'forcerange="-176 176" ctrlrange="-2.9671 2.9671"/>'
    )
    assert text.count(servo) == 1, "vito's first left arm actuator"
    motor = '<motor name="left_j1" joint="left_j1" ctrlrange="-2.9671 2.9671"/>'
    xml.write_text(text.replace(servo, motor))
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (warning,) = [w for w in report["warnings"] if "position servo" in w]
    assert warning.startswith("left_hand: arm actuator(s) left_j1 (left_j1) are not position")


def test_a_palm_listed_among_the_finger_geoms_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A palm geom in finger_geoms was accepted silently (Panda-like trial): the executor
    counts its contacts as the grasp's and db derive measures the opening against it. Each
    finger geom's travel from open to closed is reported; one that stays put while the
    others close is a warning. Vito's pads travel (the shipped scenes' empty warnings)."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    binding = folder / "binding.yaml"
    text = binding.read_text()
    pads = "finger_geoms: [left_finger_a, left_finger_b]"
    assert text.count(pads) == 1
    binding.write_text(
        text.replace(pads, "finger_geoms: [left_finger_a, left_finger_b, left_palm]")
    )
    assert main(["scene", "check", str(folder), "--samples", "0", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    travel = {f["geom"]: f["travel_m"] for f in report["hands"]["left_hand"]["fingers"]}
    assert (
        travel["left_palm"] < 1e-4 and min(travel["left_finger_a"], travel["left_finger_b"]) > 0.01
    )
    (warning,) = [w for w in report["warnings"] if "finger geom(s)" in w]
    assert warning.startswith("left_hand: finger geom(s) left_palm (body ")
    assert "list only the geoms that close on the object" in warning
    assert not [w for w in report["warnings"] if w.startswith("right_hand")]


def test_a_surface_out_of_every_arms_reach_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A second table 2.3 m away: no hand reaches a pose above it. The check printed
    'far 0/20' in each hand's reach line and no warning; derive dropped it (outside
    trial). The reached table gets none."""
    folder = shutil.copytree(ROOT / "baton" / "scenes" / "vito", tmp_path / "vito")
    xml = folder / "scene.xml"
    text = xml.read_text()
    anchor = '    <body name="cylinder"'
    assert anchor in text
    far = '<body name="far_table" pos="2.3 0 0"><geom name="far_top" type="box" pos="0 0 0.68" size="0.2 0.2 0.02"/></body>\n'
    xml.write_text(text.replace(anchor, "    " + far + anchor, 1))
    binding = folder / "binding.yaml"
    text = binding.read_text()
    assert "objects:\n" in text
    binding.write_text(
        text.replace("objects:\n", "  far: {kind: surface, geom: far_top}\nobjects:\n", 1)
    )
    assert main(["scene", "check", str(folder), "--samples", "10"]) == 0
    out = capsys.readouterr().out
    assert "warning: far: no hand reaches any of the 20 tool poses sampled above it" in out, out
    assert "warning: table:" not in out
