from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from baton.schemas.common import Pose
from baton.schemas.errors import NoMatchingGrasp, PoseOutsideWorkspaces, UnknownObject
from baton.service.semantic.localize import Tolerances, localize, localize_pose

TABLE = 0.70
H = math.sqrt(0.5)


def _quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def _about_z(theta):
    return (math.cos(theta / 2), 0.0, 0.0, math.sin(theta / 2))


UPRIGHT = (1.0, 0.0, 0.0, 0.0)
LYING = (H, 0.0, H, 0.0)


@settings(max_examples=60, deadline=None)
@given(
    theta=st.floats(-math.pi, math.pi),
    x=st.floats(0.52, 0.68),
    y=st.floats(-0.36, -0.14),
    lying=st.booleans(),
)
def test_invariant_to_rotation_about_normal_and_translation_in_plane(vito_db, theta, x, y, lying):
    base = LYING if lying else UPRIGHT
    z = TABLE + (0.035 if lying else 0.10)
    pose = Pose(position=(x, y, z), quaternion_wxyz=_quat_mul(_about_z(theta), base))
    state = localize(vito_db, "cylinder", pose)
    assert state.end_effector == "table"
    assert state.workspace == "right"
    assert state.grasp == ("table_lying" if lying else "table_upright")


def test_each_workspace_is_found(vito_db):
    for y, ws in [(0.27, "left"), (0.0, "middle"), (-0.27, "right")]:
        s = localize(vito_db, "cylinder", Pose(position=(0.52, y, TABLE + 0.10)))
        assert s.workspace == ws


def test_a_pose_on_a_shared_border_is_resolved_deterministically(vito_db):
    on_border = Pose(position=(0.52, 0.15, TABLE + 0.10))
    first = localize(vito_db, "cylinder", on_border)
    assert first.workspace in {"left", "middle"}
    assert all(localize(vito_db, "cylinder", on_border) == first for _ in range(5))
    # on the outer edge of a workspace the pose is still inside (closed polygons)
    assert (
        localize(vito_db, "cylinder", Pose(position=(0.60, -0.38, TABLE + 0.10))).workspace
        == "right"
    )


def test_outside_all_workspaces_names_the_closest(vito_db):
    with pytest.raises(PoseOutsideWorkspaces, match=r"closest: right \(0\.1"):
        localize(vito_db, "cylinder", Pose(position=(0.52, -0.50, TABLE + 0.10)))
    with pytest.raises(PoseOutsideWorkspaces, match="lies in no workspace"):
        localize(vito_db, "cylinder", Pose(position=(0.52, 0.0, 2.0)))


def _about_x(theta):
    return (math.cos(theta / 2), math.sin(theta / 2), 0.0, 0.0)


@settings(max_examples=60, deadline=None)
@given(theta=st.floats(-math.pi, math.pi), roll=st.floats(-math.pi, math.pi), lying=st.booleans())
def test_a_cylinder_rests_as_before_rolled_about_its_axis_or_on_its_other_end(
    vito_db, theta, roll, lying
):
    """The cylinder's symmetry (its database shape): a lying one that rolled about its own
    axis, or an upright one standing on its other end, is in the same resting state. A lying
    cylinder rolled by more than 0.15 rad matched no grasp, so a replan after it rolled on
    placing failed with no_matching_grasp."""
    base = LYING if lying else _quat_mul(_about_x(math.pi), UPRIGHT) if roll > 0 else UPRIGHT
    z = TABLE + (0.035 if lying else 0.10)
    q = _quat_mul(_quat_mul(_about_z(theta), base), _about_z(roll))  # the roll: object z
    state = localize(vito_db, "cylinder", Pose(position=(0.55, -0.25, z), quaternion_wxyz=q))
    assert state.grasp == ("table_lying" if lying else "table_upright")


def test_a_tilted_pose_matches_no_grasp_and_says_how_close(vito_db):
    tilted = _quat_mul((math.cos(0.4), math.sin(0.4), 0.0, 0.0), UPRIGHT)  # 0.8 rad about x
    with pytest.raises(
        NoMatchingGrasp,
        match="table_upright on table in right: up-direction error 0.800 rad, height error 0.000",
    ):
        localize(
            vito_db, "cylinder", Pose(position=(0.52, -0.27, TABLE + 0.10), quaternion_wxyz=tilted)
        )


def test_height_must_match_the_resting_pose(vito_db):
    floating = Pose(position=(0.52, -0.27, TABLE + 0.30))
    with pytest.raises(NoMatchingGrasp, match="height error 0.200"):
        localize(vito_db, "cylinder", floating)
    assert localize(vito_db, "cylinder", floating, Tolerances(height=0.25)).grasp == "table_upright"


def test_unknown_object(vito_db):
    with pytest.raises(UnknownObject, match="known: cylinder"):
        localize(vito_db, "mug", Pose(position=(0.52, 0.0, TABLE + 0.1)))


# A dropped cylinder of `baton demo --trials 30 --seed 4242` came to rest here, lying on the
# table 4 mm outside the middle workspace's polygon (issue 14): recovery must not fail for it.
DROPPED = Pose(position=(0.422, -0.124, 0.735), quaternion_wxyz=LYING)


def test_a_pose_just_outside_a_workspace_is_localised_to_the_nearest(vito_db):
    found = localize_pose(vito_db, "cylinder", DROPPED)
    assert str(found.state) == "table:table_lying:middle"
    assert found.outside_m == pytest.approx(0.004, abs=1e-6)
    inside = localize_pose(
        vito_db, "cylinder", Pose(position=(0.45, 0.0, 0.735), quaternion_wxyz=LYING)
    )
    assert inside.outside_m == 0.0 and inside.state.workspace == "middle"


def test_the_workspace_tolerance_bounds_the_localisation(vito_db):
    with pytest.raises(
        PoseOutsideWorkspaces, match=r"tolerance of 0\.000 m.*closest: middle \(0\.004"
    ):
        localize_pose(vito_db, "cylinder", DROPPED, Tolerances(workspace=0.0))
    with pytest.raises(PoseOutsideWorkspaces, match=r"tolerance of 0\.003 m"):
        localize_pose(vito_db, "cylinder", DROPPED, Tolerances(workspace=0.003))
    far = Pose(position=(0.37, -0.15, 0.735), quaternion_wxyz=LYING)  # 4.2 cm from its corner
    with pytest.raises(PoseOutsideWorkspaces, match="closest: middle"):
        localize_pose(vito_db, "cylinder", far)


def test_localised_outside_but_resting_wrong_says_where(vito_db):
    tilted = Pose(position=DROPPED.position, quaternion_wxyz=(math.cos(0.4), math.sin(0.4), 0, 0))
    with pytest.raises(NoMatchingGrasp, match=r"middle \(0\.004 m outside it, within 0\.020 m\)"):
        localize_pose(vito_db, "cylinder", tilted)


def test_an_absurdly_far_pose_gets_a_short_message() -> None:
    """1e300 m is a request's number, not a reason for a message of 300 digits."""
    from baton.databases import shipped_database
    from baton.schemas.common import Pose
    from baton.schemas.errors import PoseOutsideWorkspaces
    from baton.service.database import read_database
    from baton.service.semantic.localize import localize

    db = read_database(shipped_database("paper_fig4"))
    with pytest.raises(PoseOutsideWorkspaces) as info:
        localize(db, "cylinder", Pose(position=(1e300, 0.0, 0.1)))
    assert "pose at (1e+300, 0.000, 0.100) lies in no workspace" in info.value.message
    assert len(info.value.message) < 400


def test_an_upright_cylinder_stays_upright_beside_an_upside_down_grasp() -> None:
    """Fig. 4 has g1 (upright on the table) and g3 (upside down, BottomTable). With g3
    authored at a yaw, an upright pose matched it through the cylinder's symmetry by a
    rounding error (1.5e-8 rad), ahead of g1 itself, and asking to turn the cylinder over
    gave an empty plan. A grasp that matches as authored comes first."""
    from pathlib import Path

    from baton.service.database.yaml_io import parse_database

    text = (Path(__file__).parents[3] / "baton" / "databases" / "paper_fig4.yaml").read_text()
    upside_down = "quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}\n\n  # Left arm"
    assert upside_down in text
    a = math.radians(20) / 2
    yawed = f"quaternion_wxyz: [0.0, {math.cos(a)!r}, {math.sin(a)!r}, 0.0]}}\n\n  # Left arm"
    db = parse_database(text.replace(upside_down, yawed))
    for tilt in (0.0, 1e-3, 0.01, 0.05):
        q = (math.cos(tilt / 2), math.sin(tilt / 2), 0.0, 0.0)
        pose = Pose(position=(0.55, 0.0, 0.10), quaternion_wxyz=q)
        assert localize(db, "cylinder", pose).grasp == "g1", tilt


def test_a_surface_grasp_without_a_resting_pose_is_said_so(vito_db):
    """Not as an up-direction error of inf rad (an outside trial's hand-written database)."""
    grasps = [
        g.model_copy(update={"object_in_end_effector": None}) if g.id == "table_upright" else g
        for g in vito_db.grasps
    ]
    db = vito_db.model_copy(update={"grasps": grasps})
    tilted = _quat_mul((math.cos(0.4), math.sin(0.4), 0.0, 0.0), UPRIGHT)
    with pytest.raises(NoMatchingGrasp) as info:
        localize(db, "cylinder", Pose(position=(0.52, -0.27, TABLE + 0.10), quaternion_wxyz=tilted))
    assert (
        "table_upright on table (no resting pose): the grasp gives no object_in_end_effector"
        in info.value.message
    )
    assert "inf" not in info.value.message


@pytest.mark.parametrize("scale", [1e6, 1e150, 1e300])
def test_signed_depth_is_exact_at_any_scale(scale):
    """A valid database's finite coordinates may be huge (an outside trial's 1e300 m
    triangle): a point inside was found 9e299 m outside, the squared edge length overflowing."""
    from baton.service.semantic.localize import signed_depth

    triangle = [(scale, 0.0), (-scale, 0.0), (0.0, scale)]
    assert signed_depth(triangle, 0.0, 0.5) == pytest.approx(0.5)
    assert signed_depth(triangle, 0.0, -0.5) == pytest.approx(-0.5)
    # far from the origin, the crossing test's product overflowed too
    assert signed_depth(triangle, 0.1 * scale, 0.01 * scale) == pytest.approx(0.01 * scale)
