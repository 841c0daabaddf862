"""The executor's simulation of a named scene (``baton/scenes/<name>``), built from its binding."""

from __future__ import annotations

from baton.executor.sim import Simulation
from baton.scenes.index import SceneIndex
from baton.scenes.loader import load_scene


def load_simulation(name: str) -> Simulation:
    """A fresh simulation of scene ``name`` (or a scene folder / binding file path) at its
    home keyframe (raises SceneError)."""
    scene = load_scene(name)
    # a model of our own: the executor changes options (auto-reset off) and must not share;
    # a copy of the loader's, which holds what the binding added to the MJCF
    model = scene.fresh_model()
    return Simulation(model, SceneIndex(model, scene.binding, name=scene.name))
