"""``baton plan --db ... --level cartesian`` without ``--scene`` plans on the scene the
database was derived from (its ``derived.scene``), not on Vito whatever the database; one
derived from a user's scene, which the header names but does not locate, is a
``scene_mismatch`` that says to give ``--scene``."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

from baton.databases import shipped_database
from tests.zenoh_util import ROOT, baton_argv

BOX = ["--object", "box", "--start-pose=0.55,0.25,0.775", "--target-pose=0.55,-0.1,0.775"]


def _plan(db: str | Path, *extra: str) -> tuple[int, dict]:  # type: ignore[type-arg]
    done = subprocess.run(
        baton_argv("plan", "--db", str(db), "--level", "cartesian", *BOX, "--json", *extra),
        cwd=ROOT, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    return done.returncode, json.loads(done.stdout)


def test_the_database_names_its_scene() -> None:
    rc, reply = _plan("vito_objects")  # derived on vito_objects; Vito binds no box
    assert rc == 0 and reply["ok"], reply
    assert reply["plan"]["cartesian"]["scene"] == "vito_objects"


def test_a_database_of_a_users_scene_asks_for_its_folder(tmp_path: Path) -> None:
    text = shipped_database("vito_objects").read_text(encoding="utf-8")
    assert "\n  scene: vito_objects\n" in text
    db = tmp_path / "mine.yaml"
    db.write_text(text.replace("\n  scene: vito_objects\n", "\n  scene: my_cell\n"), "utf-8")
    rc, reply = _plan(db)
    assert rc == 1 and reply["error"]["code"] == "scene_mismatch", reply
    assert "derived from scene 'my_cell', which is not a shipped scene" in reply["error"]["message"]
    assert "give its folder with --scene" in reply["error"]["message"]
    rc, reply = _plan(db, "--scene", "vito_objects")  # the folder given: it plans
    assert rc == 0 and reply["ok"], reply
