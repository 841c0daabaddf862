"""The transitions stage says when an object can never change the way it rests: a small
box whose side grasps all touched the table was picked from above only, and a trial drew
27 of 37 pairs no plan joins, the derivation silent about it (outside tester)."""

from __future__ import annotations

from collections import defaultdict
from types import SimpleNamespace

from baton.databases import shipped_database
from baton.derive.report import Report
from baton.derive.transitions import _report_unjoined_rests
from baton.service.database import load_database


def _said(keep: str) -> list[str]:
    """The report on vito_objects' box with only the transitions that ``keep`` allows."""
    db = load_database(shipped_database("vito_objects")).db
    movable = {e.id: e.movable for e in db.end_effectors}
    arcs: dict[str, dict[str, float]] = defaultdict(dict)
    for g in db.grasps:
        for t in g.transitions:
            if keep == "all" or "_z_" in g.id or "_z_" in t.to:  # top grasps of the box only
                arcs[g.id][t.to] = t.cost
    report = Report()
    _report_unjoined_rests(SimpleNamespace(report=report), db, arcs, movable)  # type: ignore[arg-type]
    return [e.reason for e in report.entries if e.item == "box" and e.verdict == "dropped"]


def test_a_box_picked_from_above_only_is_said_to_keep_its_resting_face() -> None:
    db = load_database(shipped_database("vito_objects")).db
    box = [g.id for g in db.grasps if g.object == "box"]
    assert not any("_z_" in g for g in box), "vito_objects' box has no top grasps"
    (said,) = _said("top")  # no transitions at all for the box: every face on its own
    assert said.startswith("its 6 resting grasps fall into 6 groups that no chain of grasps joins")
    assert "box.table_face_mz; box.table_face_pz" in said
    assert "no plan takes it from resting as one group says to resting as another" in said


def test_a_box_that_can_be_turned_gets_nothing_said() -> None:
    assert _said("all") == []
