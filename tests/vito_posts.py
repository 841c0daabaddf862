"""Vito with a static post put near its left hand: a user's scene with a fixture close to
the robot at home (collision checking and ``baton scene check`` tests)."""

from __future__ import annotations

import shutil
from pathlib import Path

import mujoco
import numpy as np

from baton.scenes.loader import Scene, load_scene

VITO = Path(__file__).resolve().parents[1] / "baton" / "scenes" / "vito"


def left_hand_geoms(scene: Scene) -> list[int]:
    """The colliding geoms of Vito's left hand and arm."""
    m = scene.model
    return [
        g
        for g in range(m.ngeom)
        if scene.index.body_names[int(m.geom_bodyid[g])].startswith("left_")
        and (m.geom_contype[g] or m.geom_conaffinity[g])
    ]


def _with_post(tmp_path: Path, centre: np.ndarray, radius: float) -> Path:
    folder = tmp_path / f"vito_post_{radius:.6f}"
    shutil.copytree(VITO, folder)
    xml = folder / "scene.xml"
    text = xml.read_text()
    x, y, z = centre
    post = f'<geom name="post" type="sphere" size="{radius}" pos="{x} {y} {z}"/>'
    assert text.count("<worldbody>") == 1
    xml.write_text(text.replace("<worldbody>", f"<worldbody>\n    {post}", 1))
    return folder


def vito_with_post_near_left_hand(tmp_path: Path, gap: float) -> Path:
    """A copy of the Vito scene folder with a static sphere ``post`` 12 cm below the left
    tool frame, ``gap`` metres (MuJoCo's distance) from the hand's nearest geom at home."""
    vito = load_scene("vito")
    centre = vito.make_data().site_xpos[vito.model.site("left_ee").id] + np.array([0, 0, -0.12])
    probe_radius = 0.02
    probe = load_scene(_with_post(tmp_path, centre, probe_radius))
    data = probe.make_data()
    mujoco.mj_forward(probe.model, data)
    post, fromto = probe.model.geom("post").id, np.zeros(6)
    nearest = min(
        mujoco.mj_geomDistance(probe.model, data, g, post, 1.0, fromto)
        for g in left_hand_geoms(probe)
    )
    assert nearest > 0.0, "the probe post must be clear of the hand at home"
    return _with_post(tmp_path, centre, probe_radius + nearest - gap)
