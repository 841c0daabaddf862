"""Finding the scene to draw: a name under ``scenes/`` (``vito``) or a path to an MJCF file."""

from __future__ import annotations

from pathlib import Path

from clients.viewer.kinematics import SceneModel
from schemas.errors import SceneError

SCENES_DIR = Path(__file__).resolve().parents[2] / "scenes"


def known_scenes() -> list[str]:
    if not SCENES_DIR.is_dir():
        return []
    return sorted(p.parent.name for p in SCENES_DIR.glob("*/scene.xml"))


def scene_path(name_or_path: str) -> Path:
    """``scenes/<name>/scene.xml`` for a scene name, or the given MJCF file."""
    candidate = Path(name_or_path)
    if candidate.suffix == ".xml":
        if not candidate.is_file():
            raise SceneError(f"MJCF file {name_or_path!r} does not exist")
        return candidate
    path = SCENES_DIR / name_or_path / "scene.xml"
    if not path.is_file():
        known = ", ".join(known_scenes()) or "none"
        raise SceneError(
            f"unknown scene {name_or_path!r}; known scenes: {known} (or give an .xml path)"
        )
    return path


def load_scene(name_or_path: str) -> SceneModel:
    """The scene for drawing. End-effectors are drawn at the site (or body) of their id and
    objects at the body of their id."""
    return SceneModel.from_path(scene_path(name_or_path))
