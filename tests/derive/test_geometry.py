"""The derivation's geometric pieces on the real Vito scene: gripper, grasps, placements,
outlines, and the gripper clearances (FCL)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from baton.databases import shipped_database
from baton.derive.clearance import pair_clearance, surface_clearance
from baton.derive.grasps import GraspParams, derive_grasps
from baton.derive.gripper import Gripper, gripper_of
from baton.derive.outline import cell_outline
from baton.derive.placements import derive_placements, resting_poses
from baton.derive.poses import from_pose
from baton.derive.report import Report
from baton.derive.shapes import object_records, object_shape
from baton.polygons import convex_hull
from baton.scenes.loader import Scene, load_scene
from baton.schemas.database import BoxShape, CylinderShape, GraspRecord, ObjectRecord
from baton.schemas.errors import SceneError
from baton.service.database import read_yaml


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("vito")


@pytest.fixture(scope="module")
def grippers(scene: Scene) -> dict[str, Gripper]:
    return {h: gripper_of(scene, h) for h in ("left_hand", "right_hand")}


def _grasps(
    grippers: dict[str, Gripper], obj: ObjectRecord, **kw: object
) -> dict[str, GraspRecord]:
    return {g.id: g for g in derive_grasps(obj, grippers, GraspParams(**kw), Report())}  # type: ignore[arg-type]


def test_gripper_read_from_the_mjcf(grippers: dict[str, Gripper]) -> None:
    g = grippers["right_hand"]
    # pads at x = +-0.061 with 6 mm half-thickness, 50 mm travel each (scene.xml)
    assert g.open_width == pytest.approx(0.110)
    assert g.closed_width == pytest.approx(0.010)
    assert g.tip_depth == pytest.approx(0.015)
    assert g.pad_length == pytest.approx(0.060)
    assert g.palm_gap == pytest.approx(0.045)
    assert {p.shape.name for p in g.parts} == {"right_palm", "right_finger_a", "right_finger_b"}


def test_hinge_fingers_closed_width_is_measured_in_metres() -> None:
    """Twin6's fingers turn on hinges (ranges in radians): the closed gap comes from closing
    the hand, not from subtracting 0.9 rad of travel from 105 mm."""
    g = gripper_of(load_scene("twin6"), "right_hand")
    # pads 6 mm thick on 40 mm links at x = +-0.045, leaning 0.35 rad out when open and
    # 0.55 rad in when closed (twin6.xml): gaps 2 (0.039 + 0.04 sin a), a = 0.35 / -0.55
    assert g.open_width == pytest.approx(2 * (0.039 + 0.04 * math.sin(0.35)), abs=5e-4)
    assert g.closed_width == pytest.approx(2 * (0.039 - 0.04 * math.sin(0.55)), abs=2e-3)
    assert g.spans(0.070) and not g.spans(0.030)


def test_object_shape_from_the_mjcf(scene: Scene) -> None:
    (obj,) = object_records(scene, None)
    assert obj.shape is not None and obj.shape.model_dump() == {
        "type": "cylinder",
        "radius": pytest.approx(0.035),
        "height": pytest.approx(0.20),
    }
    with pytest.raises(SceneError, match="no object 'mug'; objects: cylinder"):
        object_shape(scene, "mug")


def test_cylinder_grasps_reproduce_the_hand_written_poses(
    grippers: dict[str, Gripper], scene: Scene
) -> None:
    (obj,) = object_records(scene, None)
    derived = _grasps(grippers, obj)
    written = {g.id: g for g in read_yaml(shipped_database("vito_cylinder")).grasps}
    # hand-written top / side / bottom = derived top / side_1 / side_0 (a third, side_2, is new)
    for hand in ("left", "right"):
        for mine, theirs in (("top", "top"), ("side_1", "side"), ("side_0", "bottom")):
            d, w = derived[f"{hand}_{mine}"], written[f"{hand}_{theirs}"]
            assert d.approach is not None and w.approach is not None
            for a, b in zip(d.approach, w.approach, strict=True):
                assert np.allclose(from_pose(a), from_pose(b), atol=1e-6)
            assert d.object_in_end_effector is not None and w.object_in_end_effector is not None
            assert np.allclose(
                from_pose(d.object_in_end_effector), from_pose(w.object_in_end_effector), atol=1e-6
            )
    assert sorted(derived) == sorted(
        f"{h}_{k}" for h in ("left", "right") for k in ("top", "base", "side_0", "side_1", "side_2")
    )
    # the centred side grasp is the best: its closing line passes through the centre of mass
    q = {k: g.quality for k, g in derived.items()}
    assert q["right_side_1"] > q["right_side_0"] == q["right_side_2"] > q["right_top"]


def test_symmetric_and_angles_multiply_grasps(grippers: dict[str, Gripper], scene: Scene) -> None:
    (obj,) = object_records(scene, None)
    base = _grasps(grippers, obj)
    assert len(_grasps(grippers, obj, angles=4)) == len(base) + 2 * 3 * 3
    assert len(_grasps(grippers, obj, symmetric=2)) == 2 * len(base)


def test_box_grasps_only_across_faces_the_gripper_spans(grippers: dict[str, Gripper]) -> None:
    box = ObjectRecord(id="box", shape=BoxShape(type="box", size=(0.05, 0.05, 0.15)))
    report = Report()
    grasps = derive_grasps(box, {"right_hand": grippers["right_hand"]}, GraspParams(), report)
    kinds = sorted(g.id.removeprefix("right_") for g in grasps)
    # close along x or y (5 cm), from the four directions across each; never along z (15 cm)
    assert kinds == sorted(f"{a}_from_{s}{b}" for a in "xy" for b in "xyz" if b != a for s in "pm")
    assert sum(e.verdict == "dropped" for e in report.entries) == 4
    too_wide = ObjectRecord(id="crate", shape=BoxShape(type="box", size=(0.3, 0.3, 0.3)))
    with pytest.raises(SceneError, match="no hand can grasp it"):
        derive_grasps(too_wide, grippers, GraspParams(), Report())


def test_placements(scene: Scene) -> None:
    (obj,) = object_records(scene, None)
    placements = derive_placements(obj, ["table"], Report())
    written = {g.id: g for g in read_yaml(shipped_database("vito_cylinder")).grasps}
    for p in placements:
        assert p.object_in_end_effector is not None
        w = written[p.id].object_in_end_effector
        assert w is not None
        assert np.allclose(from_pose(p.object_in_end_effector), from_pose(w), atol=1e-6)
    box = ObjectRecord(id="box", shape=BoxShape(type="box", size=(0.05, 0.06, 0.15)))
    poses = resting_poses(box)
    assert len(poses) == 6
    for name, T in poses.items():
        # the named face is the lowest point, at the surface
        axis, sign = "xyz".index(name[-1]), (1 if name[-2] == "p" else -1)
        face_centre = T @ np.append(sign * np.eye(3)[axis] * np.array(box.shape.size) / 2, 1.0)  # type: ignore[union-attr]
        assert face_centre[2] == pytest.approx(0.0, abs=1e-9)


def test_a_resting_pose_that_tips_over_easily_is_dropped_saying_why() -> None:
    """A 40 cm bar stood on its 3 cm end tips past 4 degrees (outside trial: placed so, it
    fell); its other faces, the Vito cylinder's poses and a box on its small end are kept."""
    bar = ObjectRecord(id="bar", shape=BoxShape(type="box", size=(0.4, 0.03, 0.03)))
    report = Report()
    kept = {g.id for g in derive_placements(bar, ["table"], report)}
    assert kept == {f"table_face_{s}{a}" for s in "mp" for a in "yz"}
    dropped = [e for e in report.entries if e.verdict == "dropped"]
    assert [e.item for e in dropped] == ["bar/face_mx", "bar/face_px"]
    assert dropped[0].reason == (
        "tips over too easily: its centre 200 mm up, its support reaching 15 mm from under "
        "it, it tips past 4.3 deg (at least 10)"
    )
    cylinder = ObjectRecord(id="c", shape=CylinderShape(type="cylinder", radius=0.035, height=0.2))
    assert len(derive_placements(cylinder, ["table"], Report())) == 2
    tall = ObjectRecord(id="t", shape=BoxShape(type="box", size=(0.05, 0.05, 0.15)))
    assert len(derive_placements(tall, ["table"], Report())) == 6


def test_a_needle_lies_and_a_disc_stands() -> None:
    """Every shape keeps a way to rest: a cylinder tips past 45 degrees upright or lying."""
    needle = ObjectRecord(id="n", shape=CylinderShape(type="cylinder", radius=0.002, height=0.1))
    assert {g.id for g in derive_placements(needle, ["table"], Report())} == {"table_lying"}
    disc = ObjectRecord(id="d", shape=CylinderShape(type="cylinder", radius=0.1, height=0.004))
    assert {g.id for g in derive_placements(disc, ["table"], Report())} == {"table_upright"}


def test_surface_and_pair_clearances(grippers: dict[str, Gripper], scene: Scene) -> None:
    (obj,) = object_records(scene, None)
    g = _grasps(grippers, obj)
    rest = {
        p.id: from_pose(p.object_in_end_effector)  # type: ignore[arg-type]
        for p in derive_placements(obj, ["table"], Report())
    }
    upright, lying = rest["table_upright"], rest["table_lying"]
    left, right = grippers["left_hand"], grippers["right_hand"]
    assert surface_clearance(right, upright, g["right_top"]) > 0.05
    assert surface_clearance(right, upright, g["right_base"]) < 0  # under the table
    assert surface_clearance(right, lying, g["right_top"]) < 0  # fingers close vertically
    assert surface_clearance(right, lying, g["right_side_1"]) > 0.01
    assert pair_clearance(left, g["left_top"], right, g["right_top"]) < 0
    assert pair_clearance(left, g["left_top"], right, g["right_side_0"]) > 0.02


def test_outline_and_hull() -> None:
    assert cell_outline({(0, 0), (1, 0), (0, 1)}) == [
        (0, 0),
        (2, 0),
        (2, 1),
        (1, 1),
        (1, 2),
        (0, 2),
    ]
    assert cell_outline({(0, 0), (1, 1)}) is None  # touching at a corner only
    ring = {(i, j) for i in range(3) for j in range(3)} - {(1, 1)}
    assert cell_outline(ring) is None  # a hole
    hull = convex_hull([(0, 0), (1, 0), (1, 1), (0, 1), (0.5, 0.5)])
    assert sorted(hull) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert math.isclose(
        abs(sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(hull, hull[1:] + hull[:1], strict=True)))
        / 2,
        1.0,
    )


def test_closed_controls_short_of_the_range_set_the_closed_width(tmp_path) -> None:
    """``closed`` controls that stop the slide fingers 10 mm into their 50 mm travel: the
    gripper closes to what they hold, not to the end of the joints' range (outside trial:
    derived grasps of objects the hand cannot close on, each dropped at its close)."""
    import shutil

    from baton.scenes import loader

    folder = tmp_path / "vito"
    shutil.copytree(Path(loader.__file__).parent / "vito", folder)
    binding = folder / "binding.yaml"
    text = binding.read_text(encoding="utf-8")
    assert text.count("closed: [0.05, 0.05]") == 2
    binding.write_text(text.replace("closed: [0.05, 0.05]", "closed: [0.01, 0.01]"), "utf-8")
    g = gripper_of(load_scene(folder), "right_hand")
    # open 110 mm; each pad 10 mm in: about 90 mm (the servo holds it within a millimetre)
    assert g.open_width == pytest.approx(0.110)
    assert g.closed_width == pytest.approx(0.090, abs=1e-3)
