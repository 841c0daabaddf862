"""Object shapes read from the scene's MJCF: the object's geom as a database shape.

An object is derivable when the scene binds it to one geom, a box, cylinder or sphere at
its body's origin (the object frame is the MJCF body frame). Anything else is refused
with a clear error before any long computation.
"""

from __future__ import annotations

import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.database import BoxShape, CylinderShape, ObjectRecord, SphereShape
from baton.schemas.errors import SceneError

Shape = BoxShape | CylinderShape | SphereShape

SUPPORTED = ("box", "cylinder", "sphere")


def object_shape(scene: Scene, object_id: str) -> Shape:
    """The shape of ``object_id`` from its MJCF geom (sizes in metres, full lengths)."""
    binding = scene.binding.objects.get(object_id)
    if binding is None:
        raise SceneError(
            f"scene {scene.name!r} has no object {object_id!r}; "
            f"objects: {', '.join(sorted(scene.binding.objects)) or '(none)'}"
        )
    if len(binding.geoms) != 1:
        raise SceneError(
            f"object {object_id!r} has {len(binding.geoms)} geoms; derivation needs one "
            f"geom of type {', '.join(SUPPORTED)}"
        )
    model = scene.model
    gid = model.geom(binding.geoms[0]).id
    kind = int(model.geom_type[gid])
    size = [float(v) for v in model.geom_size[gid]]
    if not (
        np.allclose(model.geom_pos[gid], 0.0, atol=1e-9)
        and np.allclose(model.geom_quat[gid], [1.0, 0.0, 0.0, 0.0], atol=1e-9)
    ):
        raise SceneError(
            f"object {object_id!r}: geom {binding.geoms[0]!r} is offset from its body frame; "
            "derivation needs the geom at the body origin"
        )
    if kind == int(mujoco.mjtGeom.mjGEOM_CYLINDER):
        return CylinderShape(type="cylinder", radius=size[0], height=2 * size[1])
    if kind == int(mujoco.mjtGeom.mjGEOM_BOX):
        return BoxShape(type="box", size=(2 * size[0], 2 * size[1], 2 * size[2]))
    if kind == int(mujoco.mjtGeom.mjGEOM_SPHERE):
        return SphereShape(type="sphere", radius=size[0])
    name = mujoco.mjtGeom(kind).name.removeprefix("mjGEOM_").lower()
    raise SceneError(
        f"object {object_id!r} has a {name} geom; derivation supports {', '.join(SUPPORTED)}"
    )


def object_records(scene: Scene, object_ids: list[str] | None) -> list[ObjectRecord]:
    """The objects to derive (default: every object the scene binds), each with its shape."""
    ids = object_ids or sorted(scene.binding.objects)
    if not ids:
        raise SceneError(f"scene {scene.name!r} binds no objects")
    twice = sorted({o for o in ids if ids.count(o) > 1})
    if twice:
        raise SceneError(f"--objects: {', '.join(twice)} given more than once")
    return [
        ObjectRecord(id=oid, name=oid.replace("_", " ").title(), shape=object_shape(scene, oid))
        for oid in ids
    ]
