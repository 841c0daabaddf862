"""Finding the scene to draw: a scene of ``baton/scenes/`` (``vito``) or a bare MJCF file
(``--scene``, the local user's choice); a scene named by the network: shipped names only."""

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


def load_shipped_scene(name: str) -> SceneModel:
    """A scene named by the network (``ServiceInfo.scene`` from whoever answers
    ``PREFIX/info``): only a scene shipped in ``baton/scenes/`` by its bare name, never a path.

    Raises :class:`SceneError` listing the shipped names otherwise; the message never holds
    anything read from disk (the name is shown shortened, as the peer gave it).
    """
    from baton.scenes.loader import available_scenes
    from baton.scenes.loader import load_scene as load_bound_scene

    shipped = available_scenes()
    if name not in shipped:
        shown = name if len(name) <= 64 else name[:61] + "..."
        raise SceneError(
            f"scene {shown!r} is not a shipped scene; the viewer draws only {', '.join(shipped)} "
            "(or the --scene it was started with)"
        )
    return SceneModel.from_scene(load_bound_scene(name))
