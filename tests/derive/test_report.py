"""The derive report as text: items dropped for one reason on one line unless ``-v``."""

from __future__ import annotations

from baton.derive.report import Report


def test_items_dropped_for_one_reason_share_a_line_unless_verbose() -> None:
    """A three-arm cell printed 3,498 lines of 'dropped ...', most of them a few reasons
    (outside trial)."""
    report = Report()
    for i in range(5):
        report.drop("grasps", f"arm_a/g{i}", "width 120 mm outside the gripper's 18-108 mm")
    report.drop("grasps", "arm_b/g9", "width 130 mm outside the gripper's 18-108 mm")
    report.keep("grasps", "arm_a/g5", "quality 0.80")
    lines = report.to_text().splitlines()
    assert lines == [
        "grasps: kept 1, dropped 6",
        "  dropped 5: width 120 mm outside the gripper's 18-108 mm (arm_a/g0, arm_a/g1, "
        "arm_a/g2 and 2 more; -v lists all)",
        "  dropped arm_b/g9: width 130 mm outside the gripper's 18-108 mm",
    ]
    verbose = report.to_text(verbose=True).splitlines()
    assert len(verbose) == 1 + 7 and verbose[-1] == "  kept    arm_a/g5: quality 0.80"
    assert "  dropped arm_a/g3: width 120 mm outside the gripper's 18-108 mm" in verbose


def test_a_gripper_sunk_into_a_surface_reads_into_not_a_negative_distance() -> None:
    """'gripper -55 mm from table' read as jargon (outside trial)."""
    from baton.derive.reachability import _gap

    assert _gap(-0.055) == "55 mm into"
    assert _gap(0.005) == "5 mm from"
