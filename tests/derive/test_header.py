"""The ``derived`` header extends baton-db/1: YAML and SQLite keep it; without it, nothing
changes (same content version as before the header existed)."""

from __future__ import annotations

from pathlib import Path

from baton.databases import shipped_database
from baton.schemas.database import Database
from baton.service.database import (
    compile_database,
    content_version,
    dump_yaml,
    load_database,
    parse_database,
    read_sqlite,
    read_yaml,
)


def _with_header(db: Database) -> Database:
    return Database.model_validate(
        {
            **db.model_dump(exclude={"derived"}),
            "derived": {
                "tool": "baton db derive",
                "version": "0.0.0",
                "scene": "vito",
                "seed": 7,
                "stages": ["grasps", "reachability"],
                "parameters": {
                    "reach.positions": 4,
                    "reach.threshold": 0.5,
                    "flag": True,
                    "name": "yes",
                    "tiny": 1e-05,
                    "list": [0.1, 0.2],
                    "counts": [8, 8],
                },
                "capability": [
                    {
                        "end_effector": "right_hand",
                        "grasp": "right_top",
                        "workspace": "right",
                        "placement": "table_upright",
                        "fraction": 0.75,
                        "samples": 4,
                    },
                    {
                        "end_effector": "left_hand",
                        "grasp": "left_top",
                        "workspace": "left",
                        "fraction": 1.0,
                        "samples": 4,
                    },
                ],
            },
        }
    )


def test_header_survives_yaml_and_sqlite(tmp_path: Path) -> None:
    db = _with_header(read_yaml(shipped_database("vito_cylinder")))
    text = dump_yaml(db)
    again = parse_database(text)
    assert again == db
    assert again.derived is not None and again.derived.parameters["flag"] is True
    assert again.derived.parameters["tiny"] == 1e-05  # a float, not the string "1e-05"
    assert "counts: [8, 8]" in text  # integers stay integers (they were written 8.0)
    source = tmp_path / "d.yaml"
    source.write_text(text)
    compile_database(source, tmp_path / "d.db")
    assert read_sqlite(tmp_path / "d.db") == db
    stored = read_sqlite(tmp_path / "d.db").derived
    assert stored is not None and stored.parameters["counts"] == [8, 8]
    assert all(type(v) is int for v in stored.parameters["counts"])  # type: ignore[union-attr]
    assert load_database(tmp_path / "d.db").version == content_version(db)


def test_no_header_no_change() -> None:
    db = read_yaml(shipped_database("vito_cylinder"))
    assert db.derived is None
    assert "derived" not in dump_yaml(db)
    assert content_version(db) != content_version(_with_header(db))
