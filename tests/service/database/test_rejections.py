"""Every rejection rule of the YAML contract: the exact problem text, and nothing written."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from baton.schemas.errors import DatabaseError
from baton.service.database import DatabaseProblems, compile_database, parse_database, read_yaml
from tests.service.database.corpus import BASE, CASES, Case, expected_problem, mutate

ROOT = Path(__file__).resolve().parents[3]
OLD_CONTENT = b"an existing output file that must survive a failed import"


def test_base_is_valid(tmp_path: Path) -> None:
    db = parse_database(BASE)
    assert [g.id for g in db.grasps] == ["g1", "g2", "g3", "g4", "b1"]
    compile_database(_write(tmp_path, BASE), tmp_path / "ok.db")
    assert (tmp_path / "ok.db").is_file()


def test_exponents_written_as_users_write_them_are_numbers() -> None:
    """YAML 1.2 floats that PyYAML (YAML 1.1) reads as strings: ``5e-1``, ``1.0e9``, ``35E-3``
    (now that no string is taken for a number, they must not be strings)."""
    text = BASE.replace("{to: g3, cost: 0.5}", "{to: g3, cost: 5e-1}")
    text = text.replace("radius: 0.035", "radius: 35E-3").replace("quality: 0.9", "quality: 9.0e-1")
    assert text != BASE
    db = parse_database(text)
    assert db.grasps[1].transitions[1].cost == 0.5  # type: ignore[union-attr]
    assert db.grasps[1].quality == 0.9
    assert db.objects[0].shape.radius == 0.035  # type: ignore[union-attr]
    assert (
        parse_database(text.replace("cost: 5e-1", "cost: 1e9")).grasps[1].transitions[1].cost == 1e9
    )  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("written", "read"),
    [("010", 10.0), ("0o17", 15.0), ("0x10", 16.0), ("+.5", 0.5), ("2E-3", 0.002), ("7", 7.0)],
)
def test_numbers_read_as_yaml_1_2_writes_them(written: str, read: float) -> None:
    """YAML 1.1 (PyYAML) reads 010 as octal 8 and 0o17 as a string; the contract's YAML 1.2
    reads decimal 10 and octal 15."""
    text = BASE.replace("{to: g3, cost: 0.5}", f"{{to: g3, cost: {written}}}")
    assert parse_database(text).grasps[1].transitions[1].cost == read  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("written", "read"),
    [("2024-05-01", "2024-05-01"), ("=", "="), ("<<", "<<"), ("!!str 5", "5"), ("!!str x", "x")],
)
def test_words_yaml_1_1_tags_are_strings(written: str, read: str) -> None:
    """YAML 1.1 (PyYAML) tags 2024-05-01 a timestamp, = a value and << a merge, which the
    import refused as tags; in YAML 1.2 they are strings. An explicit !!str is a string."""
    text = BASE.replace("name: corpus\n", f"name: corpus\ndescription: {written}\n")
    assert parse_database(text).description == read


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_rejected_with_line_and_record(case: Case, tmp_path: Path) -> None:
    text = mutate(case)
    source = _write(tmp_path, text)
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(source)
    shown = [str(p) for p in info.value.problems]
    assert expected_problem(case, text, str(source)) in "\n".join(shown), shown
    if case.name != "empty_objects":  # there, grasps' objects dangle too (and are reported)
        assert len(shown) == 1, shown  # one rule broken, one problem
    assert str(info.value).count("\n") == len(shown)


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_failed_import_writes_nothing(case: Case, tmp_path: Path) -> None:
    source = _write(tmp_path, mutate(case))
    fresh, existing = tmp_path / "fresh.db", tmp_path / "existing.db"
    existing.write_bytes(OLD_CONTENT)
    for output in (fresh, existing):
        with pytest.raises(DatabaseError):
            compile_database(source, output)
    assert not fresh.exists()
    assert existing.read_bytes() == OLD_CONTENT
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "existing.db"]


CLI_CASES = [
    c
    for c in CASES
    if c.name
    in {"duplicate_yaml_key", "dangling_grasp", "non_finite_nan", "alias_bomb", "integer_too_long"}
]


@pytest.mark.parametrize("case", CLI_CASES, ids=[c.name for c in CLI_CASES])
def test_cli_import_rejects(case: Case, tmp_path: Path) -> None:
    text = mutate(case)
    source = _write(tmp_path, text)
    existing = tmp_path / "existing.db"
    existing.write_bytes(OLD_CONTENT)
    for output in (tmp_path / "fresh.db", existing):
        result = _baton("db", "import", str(source), "-o", str(output))
        assert result.returncode == 2, result.stderr
        assert expected_problem(case, text, str(source)) in result.stderr
    assert not (tmp_path / "fresh.db").exists()
    assert existing.read_bytes() == OLD_CONTENT


def test_all_problems_reported_at_once(tmp_path: Path) -> None:
    text = BASE.replace("radius: 0.035", "radius: -1.0").replace(
        "transitions: [g2, g4]", "transitions: [g2, g42]"
    )
    text = text.replace(
        "    movable: true\n    workspaces: [w2]\n", "    movable: 3\n    workspaces: [w2]\n"
    )
    text = text.replace(
        "    movable: true\n    workspaces: [w1, w2]\n", "    movable: true\n    workspaces: [w9]\n"
    )
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(_write(tmp_path, text))
    messages = [p.message for p in info.value.problems]
    assert any("greater than 0" in m for m in messages), messages
    assert any("unknown grasp 'g42'" in m for m in messages), messages
    assert any("unknown workspace 'w9'" in m for m in messages), messages
    assert any("valid boolean" in m for m in messages), messages


def test_a_record_without_an_id_is_not_listed_among_the_known_ids(tmp_path: Path) -> None:
    """A grasp whose id is null stands in for the cross-record checks, but the lists of
    known ids shown to the user have only real ids."""
    text = BASE.replace("  - id: g4\n", "  - id: null\n").replace("[g2, g4]", "[g2, g9]")
    assert text.count("id: null") == 1 and "g9" in text
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(_write(tmp_path, text))
    shown = str(info.value)
    assert "unknown grasp 'g9'; known grasps: b1, g1, g2, g3\n" in shown + "\n", shown
    assert "\0" not in shown and "invalid-" not in shown, shown


def test_problems_of_invalid_records_do_not_cascade(tmp_path: Path) -> None:
    # g4 is invalid (bad quality); transitions to it must not be reported as dangling.
    text = BASE.replace("    end_effector: shelf\n", "    end_effector: shelf\n    quality: 7\n")
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(_write(tmp_path, text))
    assert [p.record_id for p in info.value.problems] == ["g4"]


def test_mesh_symlink_escaping_folder(tmp_path: Path) -> None:
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "pot.stl").write_text("solid pot\nendsolid pot\n")
    folder = tmp_path / "db"
    folder.mkdir()
    os.symlink(outside, folder / "meshes")
    text = BASE.replace(
        "shape: {type: box, size: [0.05, 0.05, 0.1]}", "shape: {type: mesh, path: meshes/pot.stl}"
    )
    source = folder / "bad.yaml"
    source.write_text(text)
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(source)
    assert "outside the YAML file's folder" in str(info.value)
    assert "record objects[1] id=box: shape.path:" in str(info.value)


def test_mesh_inside_folder_accepted(tmp_path: Path) -> None:
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "pot.stl").write_text("solid pot\nendsolid pot\n")
    text = BASE.replace(
        "shape: {type: box, size: [0.05, 0.05, 0.1]}", "shape: {type: mesh, path: meshes/pot.stl}"
    )
    db = read_yaml(_write(tmp_path, text))
    assert db.objects[1].shape is not None and db.objects[1].shape.type == "mesh"
    # a path that goes up and comes back into the folder stays inside it (a trial's was refused)
    again = text.replace("path: meshes/pot.stl", "path: meshes/../meshes/pot.stl")
    assert read_yaml(_write(tmp_path, again)).objects[1].shape.path == "meshes/../meshes/pot.stl"  # type: ignore[union-attr]
    folder = text.replace("path: meshes/pot.stl", "path: meshes")
    with pytest.raises(DatabaseProblems, match="mesh path 'meshes' is a folder, not a file"):
        read_yaml(_write(tmp_path, folder))


def test_a_mesh_problem_names_no_host_path(tmp_path: Path) -> None:
    """A service's reload error is on the wire (ServiceInfo.reload.last_error): a missing
    mesh named the folder it was looked for in, an absolute path of the host (trial)."""
    text = BASE.replace(
        "shape: {type: box, size: [0.05, 0.05, 0.1]}", "shape: {type: mesh, path: meshes/pot.stl}"
    )
    with pytest.raises(DatabaseProblems) as info:
        read_yaml(_write(tmp_path, text))
    (problem,) = info.value.problems
    assert str(tmp_path) not in problem.message


def test_not_utf8_and_missing_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"format: \xff\xfe\n")
    with pytest.raises(DatabaseError, match="not UTF-8"):
        read_yaml(bad)
    with pytest.raises(DatabaseError, match="no such database file"):
        read_yaml(tmp_path / "missing.yaml")


def _write(folder: Path, text: str) -> Path:
    path = folder / "bad.yaml"
    path.write_text(text)
    return path


def _baton(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "baton.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )


def test_an_output_that_is_a_folder_is_refused_and_left_alone(tmp_path: Path) -> None:
    folder = tmp_path / "out.db"
    folder.mkdir()
    (folder / "keep").write_text("mine")
    source = _write(tmp_path, BASE)
    result = _baton("db", "import", str(source), "-o", str(folder))
    assert result.returncode == 2, result.stderr
    assert f"{folder}: is a folder; give the path of the file to write" in result.stderr
    assert [p.name for p in folder.iterdir()] == ["keep"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "out.db"]
