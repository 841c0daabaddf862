"""What an object looks like when drawn at a pose: its MJCF body's geoms, else its database shape."""

from __future__ import annotations

from baton.schemas.database import BoxShape, CylinderShape, Shape, SphereShape
from baton.viewer.kinematics import GeomSpec, SceneModel

_IDENTITY = (1.0, 0.0, 0.0, 0.0)
_ORIGIN = (0.0, 0.0, 0.0)
_GREY = (0.6, 0.6, 0.6, 1.0)


def shape_geoms(object_id: str, shape: Shape | None) -> list[GeomSpec]:
    """Geoms for a database shape, centred on the object frame (meshes are not drawn)."""
    if isinstance(shape, CylinderShape):
        size = (shape.radius, shape.height / 2, 0.0)
        return [GeomSpec(object_id, object_id, "cylinder", size, _ORIGIN, _IDENTITY, _GREY)]
    if isinstance(shape, BoxShape):
        half = (shape.size[0] / 2, shape.size[1] / 2, shape.size[2] / 2)
        return [GeomSpec(object_id, object_id, "box", half, _ORIGIN, _IDENTITY, _GREY)]
    if isinstance(shape, SphereShape):
        size = (shape.radius, 0.0, 0.0)
        return [GeomSpec(object_id, object_id, "sphere", size, _ORIGIN, _IDENTITY, _GREY)]
    return []


def object_geoms(object_id: str, scene: SceneModel | None, shape: Shape | None) -> list[GeomSpec]:
    """The object's geoms in its own frame: from the scene when it has the object's body."""
    if scene is not None:
        body = scene.object_body(object_id)
        if body is not None:
            geoms = scene.geoms([body])
            if geoms:
                return geoms
    return shape_geoms(object_id, shape)
