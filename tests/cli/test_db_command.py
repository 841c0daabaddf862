"""``baton db ...`` end to end: real files, the real ``dot`` program, subprocesses for exit codes."""

from __future__ import annotations

import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from itertools import pairwise
from pathlib import Path

import pytest

from baton.cli.graph_picture import build_dot, merge_arcs
from baton.cli.main import main
from baton.schemas.common import State
from baton.schemas.database import Database
from baton.service.database import read_database, read_yaml
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import shortest_path

ROOT = Path(__file__).resolve().parents[3]
SVG = "{http://www.w3.org/2000/svg}"


def _baton(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_import_check_export(fig4_path: Path, tmp_path: Path) -> None:
    compiled, exported = tmp_path / "fig4.db", tmp_path / "fig4.yaml"
    result = _baton("db", "import", str(fig4_path), "-o", str(compiled))
    assert result.returncode == 0, result.stderr
    assert "9 grasps, 32 transitions" in result.stdout
    result = _baton("db", "check", str(compiled))
    assert result.returncode == 0, result.stderr
    assert "object cylinder: 9 grasps, 21 states, 64 arcs (12 move, 52 transition)" in result.stdout
    assert _baton("db", "export", str(compiled), "-o", str(exported)).returncode == 0
    assert read_yaml(exported) == read_yaml(fig4_path)
    stdout = _baton("db", "export", str(compiled))
    assert stdout.returncode == 0 and stdout.stdout == exported.read_text()


def test_check_reports_problems_exit_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: baton-db/1\nname: x\nobjects: []\nend_effectors: []\nworkspaces: []\n")
    result = _baton("db", "check", str(bad))
    assert result.returncode == 2
    assert f"{bad}:3: objects: List should have at least 1 item" in result.stderr
    assert f"{bad}:4: end_effectors:" in result.stderr


def test_usage_errors(fig4_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["db", "import", str(fig4_path), "-o", str(tmp_path / "out.yaml")]) == 2
    assert main(["db", "check", str(tmp_path / "nope.db")]) == 2
    assert main(["db", "synth", "--grid", "0", "1", "-o", str(tmp_path / "s.db")]) == 2
    assert main(["db", "export", str(fig4_path), "-o", str(tmp_path / "out.db")]) == 2  # YAML
    capsys.readouterr()
    assert main(["db", "check", str(tmp_path)]) == 2
    assert f"{tmp_path} is a folder; give a database file" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("suffix", [".yaml", ".db"])
def test_synth(tmp_path: Path, suffix: str) -> None:
    out = tmp_path / f"synth{suffix}"
    args = [
        "--arms",
        "3",
        "--surfaces",
        "1",
        "--grid",
        "4",
        "2",
        "--grasps",
        "5",
        "--density",
        "0.2",
    ]
    assert main(["db", "synth", *args, "--seed", "9", "-o", str(out)]) == 0
    db = read_database(out)
    assert len(db.grasps) == 20 and len(db.workspaces) == 8


def test_graph_dot_structure(fig4: Database) -> None:
    graph = SemanticGraph.build(fig4, "cylinder")
    source = build_dot(fig4, graph).source
    nodes = re.findall(r"^\s*n\d+ \[", source, flags=re.M)
    edges = re.findall(r"^\s*n\d+ -> n\d+ .*$", source, flags=re.M)
    merged = merge_arcs(graph.arcs())
    assert len(nodes) == 21
    assert len(edges) == len(merged)
    # 12 move arcs are 6 adjacent pairs drawn once each, dashed; transitions solid.
    assert sum("style=dashed" in e for e in edges) == 6
    assert sum("style=solid" in e for e in edges) == len(merged) - 6
    directed = sum(1 if not e.both_ways else 2 for e in merged)
    assert directed == graph.num_arcs == 64
    assert source.count("cluster_w") == 3


def test_graph_plan_highlight(fig4: Database) -> None:
    graph = SemanticGraph.build(fig4, "cylinder")
    path = list(shortest_path(graph, 0, graph.num_states - 1).nodes)
    source = build_dot(fig4, graph, path).source
    assert source.count("fillcolor=royalblue") == 2
    red_edges = [line for line in source.splitlines() if "->" in line and "color=red" in line]
    assert len(red_edges) == len(path) - 1
    # every arc is still drawn: an arrow each way of a two-way pair the plan uses one way of
    arrows = 0
    for line in source.splitlines():
        if "->" in line:
            arrows += 2 if "dir=both" in line else 1
    assert arrows == graph.num_arcs


def test_graph_svg_via_cli(fig4_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "fig5.svg"
    result = _baton(
        "db", "graph", str(fig4_path), "--object", "cylinder", "-o", str(out),
        "--plan-from", "e1:g1:w1", "--plan-to", "e1:g3:w3",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "plan cost 8:" in result.stdout
    svg = ET.parse(out).getroot()
    groups = [g for g in svg.iter(f"{SVG}g")]
    assert sum(g.get("class") == "node" for g in groups) == 21
    edges = [g for g in groups if g.get("class") == "edge"]
    graph = SemanticGraph.build(read_yaml(fig4_path), "cylinder")
    merged = merge_arcs(graph.arcs())
    ends = [graph.index_of(State.parse(s)) for s in ("e1:g1:w1", "e1:g3:w3")]
    steps = list(pairwise(shortest_path(graph, *ends).nodes))
    two_way = {frozenset((e.source, e.target)) for e in merged if e.both_ways}
    # a two-way pair the plan takes one way of is drawn as two arrows, the plan's in red
    split = sum(frozenset(step) in two_way for step in steps)
    assert split > 0 and len(edges) == len(merged) + split
    dashed = [e for e in edges if any("stroke-dasharray" in p.attrib for p in e.iter(f"{SVG}path"))]
    assert len(dashed) == 6 + sum(
        frozenset(step) in two_way and graph.state(step[0]).grasp == graph.state(step[1]).grasp
        for step in steps
    )


def test_graph_errors(fig4_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "g.svg"
    common = ["db", "graph", str(fig4_path), "-o", str(out)]
    assert main([*common, "--object", "pot"]) == 2
    assert main([*common, "--object", "cylinder", "--plan-from", "e1:g1:w1"]) == 2
    assert (
        main([*common, "--object", "cylinder", "--plan-from", "e1:g1:w9", "--plan-to", "e1:g3:w3"])
        == 2
    )
    assert main([*common, "--object", "cylinder", "--max-nodes", "5"]) == 2
    assert (
        main(["db", "graph", str(fig4_path), "--object", "cylinder", "-o", str(tmp_path / "g.txt")])
        == 2
    )
    assert not out.exists()


def test_an_export_elsewhere_says_where_its_meshes_must_go(tmp_path: Path) -> None:
    """Mesh paths are relative to the YAML file: a trial's export into another folder could
    not be imported again, and nothing said why."""
    from tests.service.database.corpus import BASE

    (tmp_path / "src" / "meshes").mkdir(parents=True)
    (tmp_path / "src" / "meshes" / "pot.stl").write_text("solid pot\nendsolid pot\n")
    box = "shape: {type: box, size: [0.05, 0.05, 0.1]}"
    assert BASE.count(box) == 1
    (tmp_path / "src" / "db.yaml").write_text(
        BASE.replace(box, "shape: {type: mesh, path: meshes/pot.stl}")
    )
    (tmp_path / "out").mkdir()
    out = tmp_path / "out" / "db.yaml"
    result = _baton("db", "export", str(tmp_path / "src" / "db.yaml"), "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert (
        f"note: object 'box' is the mesh 'meshes/pot.stl', relative to the YAML file: copy it "
        f"to {tmp_path / 'out' / 'meshes' / 'pot.stl'}" in result.stderr
    )
    beside = _baton(
        "db",
        "export",
        str(tmp_path / "src" / "db.yaml"),
        "-o",
        str(tmp_path / "src" / "again.yaml"),
    )
    assert beside.returncode == 0 and "note:" not in beside.stderr
