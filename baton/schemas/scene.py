"""Scene bindings: which parts of an MJCF robot model play the database's end-effectors.

Two families (``contracts/scene-binding.md``):

- the authoring form a user writes (``binding.yaml`` next to the MJCF): :class:`SceneBindingFile`
  with :class:`HandSpec` and :class:`SurfaceSpec`. A tool frame may be a site or a body plus an
  offset, actuators may be named or found from the joints they drive, a surface may be a box or
  mesh geom or a polygon and height, its frame a site, a body plus offset or a pose, the home a
  keyframe or joint values;
- the canonical form the rest of Baton uses: :class:`SceneBinding` with :class:`HandBinding`
  and :class:`SurfaceBinding`, where every frame is a site, every actuator and geom named and the
  home a keyframe. ``baton.scenes.resolve`` turns the first into the second, adding what it needs
  to the model under the reserved prefix ``baton/`` (never editing the MJCF file).

Every canonical binding is also a valid authoring file (the shipped scenes are written so).
Names are checked against the MJCF by ``baton.scenes.loader.load_scene``.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from baton.schemas.common import FiniteFloat, Id, Pose, Strict, Vector3

NonEmptyNames = Annotated[list[str], Field(min_length=1)]

RESERVED_PREFIX = "baton/"
"""Names of the elements the loader adds to a model (sites, geoms, a keyframe, actuator names)
start with this; a model must not use it itself."""


class HandActuation(Strict):
    """The actuators that open and close a hand, and their controls at both ends.

    Closure ``c`` in [0, 1] maps to ``open + c * (closed - open)`` per actuator.
    """

    actuators: NonEmptyNames
    open: list[FiniteFloat]
    closed: list[FiniteFloat]

    @model_validator(mode="after")
    def _one_value_per_actuator(self) -> HandActuation:
        n = len(self.actuators)
        if len(self.open) != n or len(self.closed) != n:
            raise ValueError(
                f"hand has {n} actuators but {len(self.open)} open and {len(self.closed)} "
                "closed values; give one value per actuator"
            )
        return self

    def ctrl(self, closure: float) -> list[float]:
        """Actuator controls for a closure in [0 open, 1 closed]."""
        c = min(1.0, max(0.0, closure))
        return [o + c * (k - o) for o, k in zip(self.open, self.closed, strict=True)]


class HandBinding(Strict):
    """A movable end-effector: an arm ending in a hand."""

    kind: Literal["hand"] = "hand"
    site: str
    """The end-effector frame (see the scene's documentation of its convention)."""
    arm_joints: NonEmptyNames
    """The arm's joints, base to tip; IK moves exactly these."""
    arm_actuators: NonEmptyNames
    """One position actuator per arm joint, in the same order."""
    hand: HandActuation
    finger_geoms: NonEmptyNames
    """Geoms that touch a grasped object (allowed to collide with it)."""

    @model_validator(mode="after")
    def _one_actuator_per_joint(self) -> HandBinding:
        if len(self.arm_actuators) != len(self.arm_joints):
            raise ValueError(
                f"{len(self.arm_joints)} arm joints but {len(self.arm_actuators)} arm actuators; "
                "give one actuator per joint, in the same order"
            )
        return self


class SurfaceBinding(Strict):
    """A non-movable end-effector: a support surface."""

    kind: Literal["surface"] = "surface"
    geom: str
    frame_site: str
    """Site of the surface frame: origin on the surface, z along its outward normal."""


EndEffectorBinding = Annotated[HandBinding | SurfaceBinding, Field(discriminator="kind")]


SymmetryKind = Literal["none", "box", "cylinder", "sphere"]
"""Which frames of an object are the same physical pose (``baton.scenes.symmetry``)."""


class ObjectBinding(Strict):
    body: str
    """A body with a free joint."""
    geoms: NonEmptyNames
    symmetry: SymmetryKind | None = None
    """The object's symmetry; by default that of its one colliding geom (box, cylinder,
    sphere, centred on the body), else none."""


class ObjectSpec(Strict):
    """An object as the binding file may give it: ``geoms`` left out, the colliding geoms of
    its body and the bodies below it (unnamed ones named ``baton/<object>/geom<k>``)."""

    body: str
    """A body with a free joint."""
    geoms: NonEmptyNames | None = None
    symmetry: SymmetryKind | None = None
    """The object's symmetry; by default that of its one colliding geom (box, cylinder,
    sphere, centred on the body), else none."""


class SceneBinding(Strict):
    """The whole binding of one scene."""

    scene: Id
    mjcf: str
    """The MJCF file, relative to the binding's folder."""
    home_keyframe: str = "home"
    end_effectors: dict[Id, EndEffectorBinding]
    objects: dict[Id, ObjectBinding]

    @property
    def hands(self) -> dict[str, HandBinding]:
        return {k: v for k, v in self.end_effectors.items() if isinstance(v, HandBinding)}

    @property
    def surfaces(self) -> dict[str, SurfaceBinding]:
        return {k: v for k, v in self.end_effectors.items() if isinstance(v, SurfaceBinding)}


# ================================================================= the authoring form
class Offset(Pose):
    """A rigid offset: position in metres, orientation as a quaternion (w, x, y, z),
    normalised on validation (a zero quaternion is an error). Defaults to the identity."""

    position: Vector3 = (0.0, 0.0, 0.0)


class BodyFrame(Strict):
    """A frame fixed to a body: the body's frame moved by ``offset`` (in the body frame)."""

    body: str
    offset: Offset = Offset()


class HandActuationSpec(Strict):
    """A hand's actuators, named (``actuators``) or found as the one position actuator driving
    each finger joint (``joints``); exactly one of the two. Controls as in :class:`HandActuation`."""

    actuators: NonEmptyNames | None = None
    joints: NonEmptyNames | None = None
    open: list[FiniteFloat]
    closed: list[FiniteFloat]

    @model_validator(mode="after")
    def _one_kind_one_value_each(self) -> HandActuationSpec:
        named = self.actuators if self.actuators is not None else self.joints
        if (self.actuators is None) == (self.joints is None) or named is None:
            raise ValueError(
                "give exactly one of 'actuators' (actuator names) or 'joints' (finger joints "
                "whose position actuators are found)"
            )
        n = len(named)
        if len(self.open) != n or len(self.closed) != n:
            kind = "actuators" if self.actuators is not None else "joints"
            raise ValueError(
                f"hand has {n} {kind} but {len(self.open)} open and {len(self.closed)} "
                "closed values; give one value per actuator"
            )
        return self


class HandSpec(Strict):
    """A hand as a user writes it."""

    kind: Literal["hand"] = "hand"
    site: str | None = None
    """The tool frame as a site of the model, or"""
    tool: BodyFrame | None = None
    """the tool frame as a body plus an offset (exactly one of ``site`` and ``tool``)."""
    arm_joints: NonEmptyNames
    """The arm's hinge or slide joints, base to tip."""
    arm_actuators: NonEmptyNames | None = None
    """One position actuator per arm joint; by default the one driving each joint."""
    hand: HandActuationSpec
    finger_geoms: NonEmptyNames | None = None
    """Geoms that touch a grasped object; by default the colliding geoms of the bodies the
    finger joints move, else of the bodies below the tool frame's body."""

    @model_validator(mode="after")
    def _one_tool_frame(self) -> HandSpec:
        if (self.site is None) == (self.tool is None):
            raise ValueError(
                "give exactly one tool frame: 'site: NAME' or 'tool: {body: NAME, offset: ...}'"
            )
        if self.arm_actuators is not None and len(self.arm_actuators) != len(self.arm_joints):
            raise ValueError(
                f"{len(self.arm_joints)} arm joints but {len(self.arm_actuators)} arm actuators; "
                "give one actuator per joint, in the same order (or omit arm_actuators)"
            )
        if len(set(self.arm_joints)) != len(self.arm_joints):
            raise ValueError("arm_joints names a joint twice")
        return self


class SurfaceSpec(Strict):
    """A support surface as a user writes it."""

    kind: Literal["surface"] = "surface"
    geom: str | None = None
    """The geom objects rest on (box, mesh or cylinder: its top face from its extent)."""
    polygon: Annotated[list[tuple[FiniteFloat, FiniteFloat]], Field(min_length=3)] | None = None
    """The top face as world (x, y) vertices, in order, at ``height`` (instead of the geom's)."""
    height: FiniteFloat | None = None
    """World z of a polygon's top face."""
    frame_site: str | None = None
    """The surface frame as a site, or"""
    frame: BodyFrame | None = None
    """as a body plus an offset, or"""
    pose: Offset | None = None
    """as a world pose (at most one of the three; default: the top face's centre, world axes)."""

    @model_validator(mode="after")
    def _top_face_and_frame(self) -> SurfaceSpec:
        if self.geom is None and self.polygon is None:
            raise ValueError("give the surface's 'geom', or a 'polygon' and its 'height'")
        if (self.polygon is None) != (self.height is None):
            raise ValueError("'polygon' and 'height' go together: give both or neither")
        if self.polygon is not None and abs(_area(self.polygon)) < 1e-8:
            raise ValueError(
                f"polygon of {len(self.polygon)} points encloses no area; give at least 3 "
                "points, not all on one line"
            )
        frames = [n for n in ("frame_site", "frame", "pose") if getattr(self, n) is not None]
        if len(frames) > 1:
            raise ValueError(f"give at most one surface frame, not {' and '.join(frames)}")
        return self


def _area(polygon: list[tuple[float, float]]) -> float:
    """Signed area (shoelace)."""
    return 0.5 * sum(
        x0 * y1 - x1 * y0
        for (x0, y0), (x1, y1) in zip(polygon, polygon[1:] + polygon[:1], strict=True)
    )


EndEffectorSpec = Annotated[HandSpec | SurfaceSpec, Field(discriminator="kind")]


class SceneBindingFile(Strict):
    """A ``binding.yaml`` as a user writes it."""

    scene: Id
    mjcf: str
    """The MJCF file, relative to the binding's folder (it may ``<include>`` others)."""
    home_keyframe: str | None = None
    """The home configuration as a keyframe of the model, or"""
    home: dict[str, FiniteFloat] | None = None
    """as joint values (joints not named keep their qpos0); at most one of the two. Default:
    the keyframe ``home`` if the model has one, else qpos0."""
    end_effectors: dict[Id, EndEffectorSpec]
    objects: dict[Id, ObjectSpec]

    @model_validator(mode="after")
    def _one_home(self) -> SceneBindingFile:
        if self.home_keyframe is not None and self.home is not None:
            raise ValueError("give at most one of 'home_keyframe' and 'home'")
        return self

    @property
    def hands(self) -> dict[str, HandSpec]:
        return {k: v for k, v in self.end_effectors.items() if isinstance(v, HandSpec)}

    @property
    def surfaces(self) -> dict[str, SurfaceSpec]:
        return {k: v for k, v in self.end_effectors.items() if isinstance(v, SurfaceSpec)}
