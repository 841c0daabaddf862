"""Scene bindings: which parts of an MJCF robot model play the database's end-effectors.

A binding (``baton/scenes/<name>/binding.yaml``) names, for every end-effector id of a grasp
database, the MJCF elements that realise it: for a hand, its end-effector site, arm joints
and actuators, hand actuators with their open/closed controls and finger geoms; for a
surface, its geom and the site of its surface frame (origin on the surface, z along the
normal). Objects map to a body (with a free joint) and its geoms. Names are checked against
the MJCF by ``baton.scenes.loader.load_scene``.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from baton.schemas.common import FiniteFloat, Id, Strict

NonEmptyNames = Annotated[list[str], Field(min_length=1)]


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
