"""The transitions stage says when an object resting some way in some workspace can never
be picked up there nor put there: a hand's side grasps dropped for missing one workspace
left a lying cylinder on one side of a table with no hand to pick it, and 17 of 52 random
pairs were skipped, the derivation silent about it (URDF trial)."""

from __future__ import annotations

from types import SimpleNamespace

from baton.databases import shipped_database
from baton.derive.report import Report
from baton.derive.transitions import _report_stranded_rests, stranded_rests
from baton.schemas.database import Database
from baton.service.database import load_database


def _with_far_workspace() -> Database:
    """vito_cylinder with a table workspace 'far' that no hand reaches."""
    db = load_database(shipped_database("vito_cylinder")).db
    far = {
        "id": "far",
        "name": "Far",
        "polygon": [(1.2, -0.2), (1.5, -0.2), (1.5, 0.2), (1.2, 0.2)],
        "z": (0.70, 1.30),
        "adjacent": [],
    }
    ees = [
        {**e.model_dump(), "workspaces": [*e.workspaces, "far"]}
        if e.id == "table"
        else e.model_dump()
        for e in db.end_effectors
    ]
    workspaces = [w.model_dump() for w in db.workspaces] + [far]
    return Database.model_validate(
        {**db.model_dump(), "workspaces": workspaces, "end_effectors": ees}
    )


def test_a_rest_no_hand_reaches_is_said() -> None:
    db = _with_far_workspace()
    (stranded,) = stranded_rests(db).values()
    assert {(s.grasp, s.workspace) for s in stranded} == {
        ("table_upright", "far"),
        ("table_lying", "far"),
    }
    report = Report()
    _report_stranded_rests(SimpleNamespace(report=report), db)  # type: ignore[arg-type]
    (said,) = [e.reason for e in report.entries if e.item == "cylinder"]
    assert said.startswith("2 of its resting states no hand picks it from or places it in")
    assert "table_upright in far" in said and "plans from or to" in said


def test_the_shipped_databases_strand_no_rest() -> None:
    for name in ("vito_cylinder", "vito_objects", "vito_pair", "twin6_cylinder"):
        assert stranded_rests(load_database(shipped_database(name)).db) == {}, name
