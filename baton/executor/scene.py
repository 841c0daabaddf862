"""The executor's simulation of a named scene (``baton/scenes/<name>``), built from its binding."""

from __future__ import annotations

import mujoco

from baton.executor.rig import HandSpec, ObjectSpec, Rig, SurfaceSpec, build_rig
from baton.executor.sim import Simulation
from baton.scenes.loader import Scene, load_scene


def rig_of(scene: Scene, model: mujoco.MjModel) -> Rig:
    b = scene.binding
    hands = [
        HandSpec(
            end_effector=ee,
            site=h.site,
            arm_joints=tuple(h.arm_joints),
            actuators=tuple(h.hand.actuators),
            ctrl_open=tuple(h.hand.open),
            ctrl_closed=tuple(h.hand.closed),
            finger_geoms=tuple(h.finger_geoms),
        )
        for ee, h in sorted(b.hands.items())
    ]
    surfaces = [SurfaceSpec(ee, s.geom) for ee, s in sorted(b.surfaces.items())]
    objects = [ObjectSpec(o, ob.body) for o, ob in sorted(b.objects.items())]
    return build_rig(model, hands, surfaces, objects, keyframe=b.home_keyframe)


def load_simulation(name: str) -> Simulation:
    """A fresh simulation of scene ``name`` (or a scene folder / binding file path) at its
    home keyframe (raises SceneError)."""
    scene = load_scene(name)
    # a model of our own: the executor changes options (auto-reset off) and must not share
    model = mujoco.MjModel.from_xml_path(str(scene.mjcf_path))
    return Simulation(model, rig_of(scene, model), scene_name=scene.name)
