"""The workspaces stage's regions: small ones join a neighbour unless they hold the only
cells two hands both reach (outside tester: with --cell 0.1 the two cells arms a and b
both reached joined arm b's region, and the two arms shared no workspace)."""

from __future__ import annotations

from types import SimpleNamespace

from baton.derive.context import WorkspaceParams
from baton.derive.report import Report
from baton.derive.workspaces import _merge_small, _regions


def _merged(signatures: dict[tuple[int, int], frozenset[str]]) -> tuple[list, Report]:
    report = Report()
    ctx = SimpleNamespace(workspace=WorkspaceParams(min_cells=3), report=report)
    return _merge_small(_regions(signatures), signatures, ctx), report  # type: ignore[arg-type]


A, B, AB = frozenset({"a"}), frozenset({"b"}), frozenset({"a", "b"})


def test_the_only_cells_two_hands_share_stay_a_region_of_their_own() -> None:
    row = {(0, 0): A, (0, 1): A, (0, 2): A, (0, 3): AB, (0, 4): AB, (0, 5): B, (0, 6): B}
    row[(0, 7)] = B
    regions, report = _merged(row)
    assert sorted((len(c), sorted(h)) for c, h in regions) == [
        (2, ["a", "b"]),
        (3, ["a"]),
        (3, ["b"]),
    ]
    (kept,) = [e for e in report.entries if e.verdict == "kept"]
    assert kept.reason.endswith("kept: the only cells a and b both reach")


def test_a_small_region_whose_hands_share_another_joins_its_neighbour() -> None:
    """Two cells of a and b beside three more of a and b elsewhere: the pair already
    shares a workspace, so the small one joins its neighbour as before."""
    row = {(0, 0): A, (0, 1): A, (0, 2): A, (0, 3): AB, (0, 4): AB, (0, 5): B, (0, 6): B}
    row |= {(0, 7): B, (2, 0): AB, (2, 1): AB, (2, 2): AB}
    regions, report = _merged(row)
    assert sorted((len(c), sorted(h)) for c, h in regions) == [
        (3, ["a"]),
        (3, ["a", "b"]),
        (5, ["b"]),  # a tie of borders goes to the last signature in order
    ]
    assert not [e for e in report.entries if e.verdict == "kept"]


def _grid(turned: bool):  # type: ignore[no-untyped-def]
    """A 9 x 6 grid of 5 cm cells, its i along the world's x (or, turned, along y)."""
    import numpy as np

    from baton.derive.workspaces import SurfaceGrid
    from baton.transforms import make, rot_z

    T = make(rot_z(np.pi / 2)) if turned else np.eye(4)
    return SurfaceGrid("table", T, (-0.225, -0.15), 0.05, (9, 6))


def _three(a: str, b: str) -> list[tuple[set[tuple[int, int]], frozenset[str]]]:
    """Regions in thirds along the grid's i: hand a's, both hands', hand b's."""
    thirds = [{(i, j) for i in range(k, k + 3) for j in range(6)} for k in (0, 3, 6)]
    return list(zip(thirds, [frozenset({a}), frozenset({a, b}), frozenset({b})], strict=True))


def test_regions_along_x_are_named_by_the_hands_that_reach_them() -> None:
    """Arms facing each other across a table: the regions lie along x, all centred at y = 0,
    and lateral names came out in an arbitrary order (the region one arm alone reaches was
    'middle'; outside tester)."""
    from baton.derive.workspaces import _names

    regions = _three("left_hand", "right_hand")
    assert _names(_grid(turned=False), regions, "table", many=False) == [
        "left_hand_only",
        "shared",
        "right_hand_only",
    ]
    assert _names(_grid(turned=False), regions[::-1], "table", many=True) == [
        "table_right_hand_only",
        "table_shared",
        "table_left_hand_only",
    ]


def test_regions_across_the_robot_keep_their_lateral_names() -> None:
    """Laid out along y (the robot's left at +y), as every shipped scene's: left to right."""
    from baton.derive.workspaces import _names

    regions = _three("right_hand", "left_hand")  # the grid's i runs along +y: right first
    assert _names(_grid(turned=True), regions, "table", many=False) == ["right", "middle", "left"]
