"""The transitions stage says how to get handoffs for an object several hands grasp but
none hands over (outside testers: a box grasped at its faces' centres, a cylinder grasped
from one side only; nothing said why there was no handoff)."""

from __future__ import annotations

from collections import defaultdict
from types import SimpleNamespace

from baton.databases import shipped_database
from baton.derive.report import Report
from baton.derive.transitions import _handoff_hint, _report_unhanded
from baton.service.database import load_database


def _hints(keep_handoffs: bool) -> list[str]:
    db = load_database(shipped_database("vito_cylinder")).db
    movable = {e.id: e.movable for e in db.end_effectors}
    of = {g.id: g.end_effector for g in db.grasps}
    arcs: dict[str, dict[str, float]] = defaultdict(dict)
    for g in db.grasps:
        for t in g.transitions:
            if keep_handoffs or not (movable[of[g.id]] and movable[of[t.to]]):
                arcs[g.id][t.to] = t.cost
    report = Report()
    _report_unhanded(SimpleNamespace(report=report), db, arcs, movable)  # type: ignore[arg-type]
    return [e.reason for e in report.entries if e.item == "cylinder"]


def test_a_cylinder_without_a_handoff_points_to_angles() -> None:
    (hint,) = _hints(keep_handoffs=False)
    assert hint.startswith("no handoff of this cylinder (the handoffs dropped say why)")
    assert "--angles 2 or more" in hint


def test_a_cylinder_handed_over_gets_no_hint() -> None:
    assert _hints(keep_handoffs=True) == []


def test_the_hint_names_only_an_option_the_derivation_did_not_use() -> None:
    """An outside trial derived with --angles 2 and was told to derive with --angles 2: the
    hint is read from the grasps kept (their ids say the options used)."""
    one_direction = ["left_top", "left_side_0", "right_side_1", "right_base"]
    assert "--angles 2 or more" in (_handoff_hint("cylinder", one_direction) or "")
    several = ["left_side_0_a0", "left_side_0_a1", "right_side_0_a1", "left_top"]
    assert _handoff_hint("cylinder", several) is None
    assert _handoff_hint("sphere", ["left_side_a0", "right_side_a1"]) is None
    assert "--angles 2 or more" in (_handoff_hint("sphere", ["left_side", "right_top"]) or "")
    no_side = _handoff_hint("cylinder", ["left_top", "right_base"])
    assert no_side is not None and no_side.startswith("no side grasp of it is left")
    assert "--box-positions 3" in (_handoff_hint("box", ["left_x_from_py"]) or "")
    assert _handoff_hint("box", ["left_x_from_py_z0", "right_x_from_my_z2"]) is None
