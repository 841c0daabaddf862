"""Object shapes read from the scene's MJCF: the object's geom as a database shape.

An object is derivable when the scene binds it to one geom, a box, cylinder or sphere at
its body's origin (the object frame is the MJCF body frame). Anything else is refused
with a clear error before any long computation.
"""

from __future__ import annotations

import numpy as np

from baton.scenes.geom_shape import GeomShape as Shape
from baton.scenes.geom_shape import geom_shape, geom_type_name
from baton.scenes.loader import Scene
from baton.scenes.symmetry import Symmetry
from baton.schemas.database import ObjectRecord
from baton.schemas.errors import SceneError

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
    shape = geom_shape(model, gid)
    if shape is None:  # said first: moving the geom would not help (outside trial)
        raise SceneError(
            f"object {object_id!r} has a {geom_type_name(model, gid)} geom; derivation "
            f"supports {', '.join(SUPPORTED)}"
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
    derived, bound = Symmetry.of_shape(shape.type), scene.index.symmetry(object_id)
    if derived != bound:  # the planner would refuse the database after every IK stage
        others = [scene.geom_label(g) for g in scene.colliding_object_geoms(object_id) if g != gid]
        why = (
            f"its body's other colliding geoms ({', '.join(others)}) give it symmetry {bound.kind}"
            if others and scene.binding.objects[object_id].symmetry is None
            else f"the binding declares symmetry {bound.kind}"
        )
        fix = (
            "derivation takes objects of one geom: remove the others from the MJCF (or make "
            "them non-colliding), or write its database by hand"
            if others
            else f"set the binding's symmetry to {derived.kind}, or leave it out"
        )
        raise SceneError(
            f"object {object_id!r}: its geom {binding.geoms[0]!r} makes it a {shape.type} "
            f"(symmetry {derived.kind}), but {why}; {fix}"
        )
    return shape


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
