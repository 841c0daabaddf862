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


_SHAPE_TYPES = frozenset(
    int(t)
    for t in (
        mujoco.mjtGeom.mjGEOM_CYLINDER,
        mujoco.mjtGeom.mjGEOM_BOX,
        mujoco.mjtGeom.mjGEOM_SPHERE,
    )
)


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
    if kind not in _SHAPE_TYPES:  # said first: moving the geom would not help (outside trial)
        name = mujoco.mjtGeom(kind).name.removeprefix("mjGEOM_").lower()
        raise SceneError(
            f"object {object_id!r} has a {name} geom; derivation supports {', '.join(SUPPORTED)}"
        )
    moved = not np.allclose(model.geom_pos[gid], 0.0, atol=1e-9)
    turned = not np.allclose(model.geom_quat[gid], [1.0, 0.0, 0.0, 0.0], atol=1e-9)
    if moved or turned:
        how = " and ".join(w for w, b in (("offset", moved), ("turned", turned)) if b)
        raise SceneError(
            f"object {object_id!r}: geom {binding.geoms[0]!r} is {how} from its body frame "
            "(its pos/quat); derivation needs the geom at the body's origin, axes aligned: put "
            "the pose on the body instead"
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
    records, refused = [], []
    for oid in ids:
        try:
            shape = object_shape(scene, oid)
        except SceneError as exc:  # every object's said at once, not the first's only
            refused.append((oid, exc.message))
            continue
        records.append(ObjectRecord(id=oid, name=oid.replace("_", " ").title(), shape=shape))
    if refused:
        others = ", ".join(r.id for r in records)
        hint = f"; --objects {others.replace(', ', ' ')} derives the others" if others else ""
        raise SceneError("; ".join(message for _, message in refused) + hint)
    return records
