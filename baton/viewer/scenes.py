"""Finding the scene to draw: a scene of ``baton/scenes/`` (``vito``) or a bare MJCF file."""

from __future__ import annotations

from pathlib import Path

from baton.schemas.errors import SceneError
from baton.viewer.kinematics import SceneModel


def load_scene(name_or_path: str) -> SceneModel:
    """The scene for drawing.

    A scene name, folder or ``binding.yaml`` loads through ``baton.scenes.loader`` (end-effectors
    drawn at their bound sites, the home keyframe as the reference pose). A path to an
    ``.xml`` file loads the bare MJCF: end-effectors at the site or body of their id, objects
    at the body of their id.
    """
    if name_or_path.endswith(".xml"):
        path = Path(name_or_path)
        if not path.is_file():
            raise SceneError(f"MJCF file {name_or_path!r} does not exist")
        return SceneModel.from_path(path)
    from baton.scenes.loader import load_scene as load_bound_scene

    return SceneModel.from_scene(load_bound_scene(name_or_path))
