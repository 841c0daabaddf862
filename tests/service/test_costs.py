"""The cost model's layers: a database's ``costs:`` section, a service's ``--costs`` and a
request's ``costs``, field by field; a low-quality grasp is avoided when a better one of
similar length exists."""

from __future__ import annotations

import hashlib
import json
import subprocess
from pathlib import Path

import pytest

from baton.schemas.costs import CostModel, CostsError, layered, parse_costs
from baton.schemas.wire import PlanRequest
from baton.service.database import (
    canonical,
    compile_database,
    content_version,
    dump_yaml,
    load_database,
    parse_database,
    read_yaml,
)
from baton.service.planner import Planner
from baton.settings import SettingsError, load_one
from tests.zenoh_util import ROOT, SERVE_READY, baton_argv, endpoint, free_port, running

# One hand picks the box from the table in w1, carries it to w2 and places it. It may hold
# it by a poor grasp (quality 0.2) or by a good one (0.9) whose pick costs 0.1 more: the
# plans are equally long (pick, move, place), the poor grasp's 0.1 cheaper.
DATABASE = """\
format: baton-db/1
name: two-grasps
objects:
  - {id: box}
end_effectors:
  - {id: table, movable: false, workspaces: [w1, w2]}
  - {id: hand, movable: true, workspaces: [w1, w2]}
workspaces:
  - {id: w1, adjacent: [w2]}
  - {id: w2}
grasps:
  - id: on_table
    object: box
    end_effector: table
    transitions: [poor, {to: good, cost: 0.1}]
  - {id: poor, object: box, end_effector: hand, quality: 0.2, transitions: [on_table]}
  - {id: good, object: box, end_effector: hand, quality: 0.9, transitions: [on_table]}
"""
START = {"end_effector": "table", "grasp": "on_table", "workspace": "w1"}
TARGET = {"end_effector": "table", "grasp": "on_table", "workspace": "w2"}


def _write(tmp_path: Path, costs: str = "") -> Path:
    path = tmp_path / "two_grasps.yaml"
    path.write_text(DATABASE + costs, encoding="utf-8")
    return path


def _held(planner: Planner, costs: dict[str, float] | None = None) -> tuple[str, float]:
    reply = planner.plan(
        PlanRequest.model_validate(
            {"object": "box", "start": {"state": START}, "target": {"state": TARGET}}
            | ({"costs": costs} if costs is not None else {})
        )
    )
    assert reply.ok and reply.plan is not None, reply.error
    held = {s.grasp for s in reply.plan.states} - {"on_table"}
    assert len(held) == 1 and len(reply.plan.states) == 4, reply.plan.states
    return held.pop(), reply.plan.cost


def test_the_quality_weight_avoids_the_poor_grasp_of_similar_length(tmp_path: Path) -> None:
    planner = Planner.from_path(_write(tmp_path))
    assert _held(planner) == ("poor", 5.0)  # pick 2, move 1, place 2
    grasp, cost = _held(planner, {"quality_weight": 1.0})
    assert grasp == "good" and cost == pytest.approx(5.0 + 0.1 + 0.1)  # 1 - 0.9 on the pick
    # a weight too small to pay for the good grasp's extra 0.1 keeps the poor one
    assert _held(planner, {"quality_weight": 0.1})[0] == "poor"


def test_the_database_default_and_its_overrides(tmp_path: Path) -> None:
    path = _write(tmp_path, "costs:\n  quality_weight: 1.0\n")
    db = read_yaml(path)
    assert db.costs == CostModel(quality_weight=1.0)
    planner = Planner.from_path(path)
    assert planner.info().costs == CostModel(quality_weight=1.0)
    (tmp_path / "plain").mkdir()
    assert Planner.from_path(_write(tmp_path / "plain")).info().costs is None
    assert _held(planner)[0] == "good"
    assert _held(planner, {"quality_weight": 0.0})[0] == "poor"
    # a request that sets only `move` keeps the database's quality weight
    grasp, cost = _held(planner, {"move": 3.0})
    assert grasp == "good" and cost == pytest.approx(2.1 + 0.1 + 3.0 + 2.0)
    # the service's costs override the database's, a request's the service's
    service = Planner.from_path(path, costs=CostModel(quality_weight=0.0))
    assert _held(service)[0] == "poor"
    assert _held(service, {"quality_weight": 2.0})[0] == "good"


def test_database_costs_survive_sqlite_and_old_databases_hash_as_before(tmp_path: Path) -> None:
    plain = read_yaml(_write(tmp_path))
    with_costs = plain.model_copy(update={"costs": CostModel(quality_weight=0.5)})
    assert content_version(with_costs) != content_version(plain)
    # a database without costs hashes as one written before the field existed
    text = canonical(plain).model_dump_json(exclude={"costs", "derived"})
    assert content_version(plain) == hashlib.sha256(text.encode()).hexdigest()

    yaml_path = _write(tmp_path, "costs: {quality_weight: 0.5, move: 1.5}\n")
    db_path = tmp_path / "two.db"
    compile_database(yaml_path, db_path)
    loaded = load_database(db_path).db
    assert loaded.costs is not None
    assert loaded.costs.model_dump(exclude_unset=True) == {"move": 1.5, "quality_weight": 0.5}
    assert load_database(db_path).version == load_database(yaml_path).version
    exported = dump_yaml(loaded)
    assert "costs:\n  move: 1.5\n  quality_weight: 0.5\n" in exported
    assert parse_database(exported) == loaded


def test_bad_database_costs_are_a_clear_error(tmp_path: Path) -> None:
    from baton.schemas.errors import DatabaseError

    with pytest.raises(DatabaseError, match=r"costs.*quality.*allowed keys: .*quality_weight"):
        read_yaml(_write(tmp_path, "costs: {quality: 1.0}\n"))
    with pytest.raises(DatabaseError, match=r"costs\.move"):
        read_yaml(_write(tmp_path, "costs: {move: -1}\n"))


def test_parse_costs() -> None:
    costs = parse_costs("quality=0.5, move=2")
    assert costs.model_dump(exclude_unset=True) == {"quality_weight": 0.5, "move": 2.0}
    assert costs.transition == 2.0
    for text, message in [
        ("speed=1", r"unknown cost 'speed'; known: move, transition, quality_weight"),
        ("move", r"'move' is not NAME=VALUE"),
        ("move=fast", r"'move' must be a number, got 'fast'"),
        ("move=-1", r"move=-1.0.*greater than or equal to 0"),
        ("move=inf", r"move=inf"),
        ("quality=1,quality_weight=2", r"'quality_weight' given twice"),
        ("", r"no costs given"),
    ]:
        with pytest.raises(CostsError, match=message):
            parse_costs(text)


def test_layers_merge_field_by_field() -> None:
    assert layered(None, None) is None
    merged = layered(CostModel(move=3.0), None, CostModel(quality_weight=1.0))
    assert merged == CostModel(move=3.0, transition=2.0, quality_weight=1.0)
    assert layered(CostModel(move=3.0), CostModel(move=0.5)) == CostModel(move=0.5)


def test_the_node_setting_reads_text_mappings_and_rejects_bad_values(tmp_path: Path) -> None:
    from baton.service.node import NodeSettings

    db = _write(tmp_path)
    flags = {"db": str(db)}
    text = load_one(NodeSettings, flags=flags, environ={"BATON_COSTS": "quality=1"})
    assert text.costs == CostModel(quality_weight=1.0)
    settings = tmp_path / "settings.yaml"
    settings.write_text("costs: {move: 2, quality: 0.5}\n", encoding="utf-8")
    mapping = load_one(NodeSettings, flags=flags, environ={}, settings_file=settings)
    assert mapping.costs == CostModel(move=2.0, quality_weight=0.5)
    with pytest.raises(SettingsError, match=r"costs.*unknown cost 'speed'"):
        load_one(NodeSettings, flags=flags, environ={"BATON_COSTS": "speed=1"})
    settings.write_text('costs: {move: "2"}\n', encoding="utf-8")  # a string, not a number
    with pytest.raises(SettingsError, match=r"cost 'move' must be a number, got '2'"):
        load_one(NodeSettings, flags=flags, environ={}, settings_file=settings)


def _plan_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        baton_argv("plan", "--object", "box", "--start", "table:on_table:w1",
                   "--target", "table:on_table:w2", "--json", *args),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip


def _cli_grasp(done: subprocess.CompletedProcess[str]) -> str:
    assert done.returncode == 0, done.stderr
    states = json.loads(done.stdout)["plan"]["states"]
    return next(s["grasp"] for s in states if s["grasp"] != "on_table")


def test_baton_plan_costs_option(tmp_path: Path) -> None:
    db = str(_write(tmp_path, "costs:\n  quality_weight: 1.0\n"))
    assert _cli_grasp(_plan_cli("--db", db)) == "good"  # the database's default
    assert _cli_grasp(_plan_cli("--db", db, "--costs", "quality=0")) == "poor"
    assert _cli_grasp(_plan_cli("--db", db, "--quality-weight", "0")) == "poor"  # the alias
    file = tmp_path / "costs.yaml"
    file.write_text("costs:\n  quality_weight: 0.0\n", encoding="utf-8")
    assert _cli_grasp(_plan_cli("--db", db, "--costs", str(file))) == "poor"

    bad = _plan_cli("--db", db, "--costs", "quality=-1")
    assert bad.returncode == 2 and not bad.stdout
    assert "argument --costs: 'quality=-1': cost quality_weight=-1.0" in bad.stderr
    big = _plan_cli("--db", db, "--quality-weight", "1e10")  # the value said, as --costs does
    assert big.returncode == 2 and not big.stdout
    assert "argument --quality-weight: '1e10': cost quality_weight=10000000000.0" in big.stderr
    both = _plan_cli("--db", db, "--costs", "move=1", "--quality-weight", "1")
    assert both.returncode == 2 and "not allowed with argument" in both.stderr


def test_a_costs_file_with_a_repeated_key_or_bad_yaml_is_a_usage_error(tmp_path: Path) -> None:
    """As in a database file, a key given twice is an error, not the last one silently."""
    db = str(_write(tmp_path))
    file = tmp_path / "costs.yaml"
    for text, message in [
        ("move: 1\nmove: 2\n", "line 2: duplicate key 'move' (first at line 1)"),
        ("move: [1\n", "line 2: invalid YAML"),
        ("move: .nan\n", "line 1: number must be finite"),
        # a quoted number is a string, refused as the database's costs refuse it
        ('transition: "1"\n', ": cost 'transition' must be a number, got '1'"),
    ]:
        file.write_text(text, encoding="utf-8")
        bad = _plan_cli("--db", db, "--costs", str(file))
        assert bad.returncode == 2 and not bad.stdout, bad.stderr
        assert f"argument --costs: file {file}{'' if message[0] == ':' else ' '}{message}" in (
            bad.stderr
        )
        assert "Traceback" not in bad.stderr


def test_a_request_s_partial_costs_cross_the_wire_as_partial() -> None:
    """Only the fields a request sets are sent: the other side layers them over its own."""
    request = PlanRequest.model_validate(
        {"object": "box", "target": {"state": TARGET}, "costs": {"move": 3.0}}
    )
    sent = json.loads(request.model_dump_json(exclude_none=True))
    assert sent["costs"] == {"move": 3.0}
    received = PlanRequest.model_validate_json(request.model_dump_json())
    assert received.costs is not None and received.costs.model_fields_set == {"move"}
    assert layered(CostModel(quality_weight=1.0), received.costs) == CostModel(
        move=3.0, quality_weight=1.0
    )


def test_a_served_request_setting_one_cost_keeps_the_database_s_others(tmp_path: Path) -> None:
    """Over Zenoh (``baton plan --connect``, the Python client): ``--costs move=3`` keeps the
    database's quality weight, as in-process; it was reset to the contract's 0 on the way."""
    db = _write(tmp_path, "costs:\n  quality_weight: 1.0\n")
    port = free_port()
    with running(
        baton_argv("serve", "--db", str(db), "--listen", endpoint(port)), ready=SERVE_READY
    ):
        served = _plan_cli("--connect", endpoint(port), "--costs", "move=3")
    local = _plan_cli("--db", str(db), "--costs", "move=3")
    assert served.returncode == 0 and local.returncode == 0, served.stderr + local.stderr
    plans = [json.loads(done.stdout)["plan"] for done in (served, local)]
    assert plans[0]["cost"] == plans[1]["cost"] == pytest.approx(2.1 + 0.1 + 3.0 + 2.0)
    assert {s["grasp"] for s in plans[0]["states"]} == {"on_table", "good"}


def test_baton_serve_costs_option(tmp_path: Path) -> None:
    """A real ``baton serve --costs`` over the database's own costs, asked by ``baton plan``."""
    db = _write(tmp_path, "costs:\n  quality_weight: 1.0\n")
    port = free_port()
    argv = baton_argv("serve", "--db", str(db), "--listen", endpoint(port), "--costs", "quality=0")
    with running(argv, ready=SERVE_READY):
        connect = ("--connect", endpoint(port))
        assert _cli_grasp(_plan_cli(*connect)) == "poor"  # the service's costs win
        assert _cli_grasp(_plan_cli(*connect, "--costs", "quality=1")) == "good"
        info = subprocess.run(
            baton_argv("info", *connect), cwd=ROOT, capture_output=True, text=True,
            timeout=60, check=False,
        )  # fmt: skip
        assert info.returncode == 0, info.stderr
        assert (
            "costs: move 1, transition 2, quality_weight 0 (requests may override)" in info.stdout
        )
    bad = subprocess.run(
        baton_argv("serve", "--db", str(db), "--costs", "speed=1"),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert bad.returncode == 2 and "unknown cost 'speed'" in bad.stderr


def test_an_empty_costs_section_survives_export(tmp_path: Path) -> None:
    """``costs: {}`` (the contract's defaults, said explicitly) hashes apart from no section;
    the export wrote a bare ``costs:``, which reads as no section."""
    db = read_yaml(_write(tmp_path, "costs: {}\n"))
    assert db.costs is not None
    exported = dump_yaml(db)
    assert "costs: {}\n" in exported
    again = parse_database(exported)
    assert again == db and content_version(again) == content_version(db)


def test_the_graph_of_a_service_costs_its_arcs_as_its_plans_do(fig4_path: Path) -> None:
    """A service run with ``--costs move=3`` drew move arcs at 1 in its graph (trial)."""
    planner = Planner.from_path(fig4_path, costs=CostModel(move=3.0, transition=5.0))
    arcs = planner.graph("cylinder").arcs
    assert {a.cost for a in arcs if a.kind == "move"} == {3.0}
    assert {a.cost for a in arcs if a.kind != "move"} >= {5.0}
    plain = Planner.from_path(fig4_path).graph("cylinder").arcs
    assert {a.cost for a in plain if a.kind == "move"} == {1.0}
