"""The executor's simulation of a named scene (``baton/scenes/<name>``), built from its binding."""

from __future__ import annotations

import mujoco

from baton.executor.sim import Simulation
from baton.scenes.index import SceneIndex
from baton.scenes.loader import load_scene


def load_simulation(name: str) -> Simulation:
    """A fresh simulation of scene ``name`` (or a scene folder / binding file path) at its
    home keyframe (raises SceneError)."""
    scene = load_scene(name)
    # a model of our own: the executor changes options (auto-reset off) and must not share
    model = mujoco.MjModel.from_xml_path(str(scene.mjcf_path))
    return Simulation(model, SceneIndex(model, scene.binding, name=scene.name))
