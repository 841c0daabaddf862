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
