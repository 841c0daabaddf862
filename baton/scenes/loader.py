"""Load a scene: its binding YAML and MJCF model, every name checked against the model.

Scenes live in ``baton/scenes/<name>/`` (``binding.yaml`` next to the MJCF file it names).
``load_scene("vito")`` finds ``baton/scenes/vito/binding.yaml``; a path to a folder or to a
binding file works too. The user's binding is resolved to the canonical one
(``baton.scenes.resolve``, ``contracts/scene-binding.md``): every process that loads a scene
gets the same compiled model (``Scene.model``, or :meth:`Scene.fresh_model` for a copy of its
own), never the MJCF file compiled again by itself.
"""

from __future__ import annotations

import copy
import logging
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property
from importlib.resources import files
from pathlib import Path

import mujoco
import numpy as np

from baton.scenes.checks import check_binding
from baton.scenes.geom_shape import geom_shape, geom_type_name, shape_sizes
from baton.scenes.index import SceneIndex
from baton.scenes.resolve import SurfaceTop, parse_mjcf, resolve_binding
from baton.scenes.symmetry import Symmetry
from baton.schemas.database import Database
from baton.schemas.errors import SceneError, SceneMismatch
from baton.schemas.scene import HandBinding, SceneBinding, SceneBindingFile, SurfaceBinding
from baton.schemas.yaml_file import load_model_file

logger = logging.getLogger(__name__)


def scenes_dir() -> Path:
    """The folder of the shipped scenes inside the installed package."""
    return Path(str(files(__package__ or "baton.scenes")))


BINDING_FILE = "binding.yaml"


@dataclass(frozen=True)
class Scene:
    """A validated scene: binding, files, and the compiled MuJoCo model (read-only).

    ``binding`` is the canonical binding (every frame a site, every actuator named, the home a
    keyframe) the rest of Baton uses; ``user_binding`` what the binding file says (for
    messages and ``baton scene check``); ``model`` the MJCF with what the canonical binding
    needs added under ``baton/`` (``added`` names it)."""

    name: str
    binding: SceneBinding
    directory: Path
    mjcf_path: Path
    model: mujoco.MjModel = field(repr=False, compare=False)
    user_binding: SceneBindingFile | None = field(default=None, repr=False, compare=False)
    tops: dict[str, SurfaceTop] = field(default_factory=dict, repr=False, compare=False)
    """Each surface's top face in the world (outline and height)."""
    added: tuple[str, ...] = ()
    """Names of the elements the loader added to the model (under ``baton/``)."""

    def fresh_model(self) -> mujoco.MjModel:
        """A copy of :attr:`model` of the caller's own (the executor changes options)."""
        return copy.copy(self.model)

    @cached_property
    def index(self) -> SceneIndex:
        """Every address into the model, resolved once (``baton.scenes.index``)."""
        return SceneIndex(self.model, self.binding, name=self.name)

    def home_qpos(self) -> np.ndarray:
        """Joint positions of the home keyframe (a copy, length ``model.nq``)."""
        return self.index.home_qpos.copy()

    def make_data(self) -> mujoco.MjData:
        """A fresh ``MjData`` reset to the home keyframe, with ``mj_forward`` done."""
        data = mujoco.MjData(self.model)
        mujoco.mj_resetDataKeyframe(self.model, data, self.model.key(self.binding.home_keyframe).id)
        mujoco.mj_forward(self.model, data)
        return data

    def hand(self, end_effector: str) -> HandBinding:
        """The binding of a hand (SceneError listing the hands)."""
        self.index.hand(end_effector)
        return self.binding.hands[end_effector]

    def surface(self, end_effector: str) -> SurfaceBinding:
        """The binding of a surface (SceneError listing the surfaces)."""
        self.index.surface(end_effector)
        return self.binding.surfaces[end_effector]

    def check_database(self, db: Database) -> None:
        """Raise SceneError unless every end-effector and object of ``db`` is bound here,
        hands to movable end-effectors and surfaces to non-movable ones."""
        problems: list[str] = []
        bound = self.binding.end_effectors
        unbound = [ee.id for ee in db.end_effectors if ee.id not in bound]
        problems += _not_bound("end-effector", unbound, db.name, bound)
        for ee in db.end_effectors:
            b = bound.get(ee.id)
            if b is None:
                continue
            if ee.movable != isinstance(b, HandBinding):
                want = "a hand" if ee.movable else "a surface"
                problems.append(
                    f"end-effector {ee.id!r} is {'' if ee.movable else 'non-'}movable "
                    f"and must be bound to {want}, not a {b.kind}"
                )
        missing_objects = [o.id for o in db.objects if o.id not in self.binding.objects]
        problems += _not_bound("object", missing_objects, db.name, self.binding.objects)
        for obj in db.objects:
            if obj.id not in self.binding.objects:
                continue
            if obj.shape is not None:
                planner = Symmetry.of_shape(obj.shape.type)
                scene = self.index.symmetry(obj.id)
                if planner != scene:
                    problems.append(
                        f"object {obj.id!r} is a {obj.shape.type} in database {db.name!r} "
                        f"(symmetry {planner.kind}) but has symmetry {scene.kind} in the scene; "
                        "set the binding's symmetry or fix the shape"
                    )
        if problems:
            raise SceneMismatch(
                f"scene {self.name!r} does not fit database {db.name!r}: " + "; ".join(problems)
            )

    def shape_mismatches(self, db: Database) -> list[str]:
        """Objects whose shape in ``db`` is not the scene's geom (another type, or sizes more
        than :data:`SHAPE_TOLERANCE_M` apart): plans rest and grasp the database's shape,
        the executor simulates the geom (outside trial: a capsule planned as a cylinder stood
        on its round end, reported a success). Only objects with one colliding geom, centred
        and aligned on the body, of a type a shape can be, are compared."""
        out = []
        model = self.model
        for obj in db.objects:
            if obj.shape is None or obj.shape.type == "mesh" or obj.id not in self.binding.objects:
                continue
            geoms = [
                g
                for g in self.index.object(obj.id).bound_geoms
                if int(model.geom_contype[g]) or int(model.geom_conaffinity[g])
            ]
            if len(geoms) != 1:
                continue
            g = geoms[0]
            if not (
                np.allclose(model.geom_pos[g], 0.0, atol=1e-6)
                and np.allclose(model.geom_quat[g], [1.0, 0.0, 0.0, 0.0], atol=1e-6)
            ):
                continue
            kind = geom_type_name(model, g)
            geom = geom_shape(model, g)
            mine = None if geom is None else shape_sizes(geom)
            theirs = shape_sizes(obj.shape)
            if (
                kind != obj.shape.type
                or mine is None
                or not np.allclose(mine, theirs, atol=SHAPE_TOLERANCE_M)
            ):
                said = ", ".join(f"{1e3 * v:.0f}" for v in theirs)
                seen = ", ".join(f"{1e3 * v:.0f}" for v in mine) if mine is not None else ""
                out.append(
                    f"object {obj.id!r} is a {obj.shape.type} ({said} mm) in database "
                    f"{db.name!r} but a {kind} geom{f' ({seen} mm)' if seen else ''} in scene "
                    f"{self.name!r}: plans rest and grasp the database's shape, the executor "
                    "simulates the scene's; make them agree"
                )
        return out

    def colliding_object_geoms(self, object_id: str) -> list[int]:
        """The geoms of the object's body that collide (``contype`` or ``conaffinity``
        non-zero), bound or not, in id order."""
        m = self.model
        return [
            g
            for g in sorted(self.index.object(object_id).geoms)
            if int(m.geom_contype[g]) or int(m.geom_conaffinity[g])
        ]

    def geom_label(self, g: int) -> str:
        """Geom ``g``'s name, or ``#g`` for an unnamed one."""
        return str(mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"#{g}")

    def object_geom_warnings(self) -> list[str]:
        """Objects bound to fewer geoms than collide on their body, and objects declared
        more symmetric than those geoms are: the planner ignores a geom the binding leaves
        out (fingers and other objects pass through it) while the simulation collides it,
        and treats turned poses as one (outside trial: a mug bound to its body only had its
        handle closed on by a finger, and its target turned 45 degrees about z)."""
        model, out, name = self.model, [], self.geom_label
        for object_id in sorted(self.binding.objects):
            obj = self.index.object(object_id)
            colliding = self.colliding_object_geoms(object_id)
            left_out = [g for g in colliding if g not in obj.bound_geoms]
            if left_out:
                out.append(
                    f"object {object_id!r}: geoms {', '.join(name(g) for g in left_out)} of "
                    f"its body collide in the simulation but are not in the binding's geoms "
                    f"[{', '.join(name(g) for g in obj.bound_geoms)}]: the planner does not "
                    "see them (fingers and other objects may pass through them); add them "
                    "to geoms, or leave geoms out to take every colliding geom"
                )
            shaped = Symmetry.of_geoms(model, colliding)
            if not _within(obj.symmetry.kind, shaped.kind):
                out.append(
                    f"object {object_id!r}: the binding declares symmetry "
                    f"{obj.symmetry.kind} but its colliding geoms "
                    f"({', '.join(name(g) for g in colliding)}) have symmetry {shaped.kind}: "
                    "the planner and the monitor take a turned pose for the one asked (a "
                    "target may be reached turned); declare "
                    + (
                        "symmetry none (or leave it out)"
                        if shaped.kind == "none"
                        else f"symmetry {shaped.kind} or none"
                    )
                )
        return out


_BOX_IN = ("box", "cylinder")
"""A box's half turns about its axes are turns of a cylinder (about its axis and a diameter)."""


def _within(declared: str, shaped: str) -> bool:
    """Every turn of symmetry ``declared`` is one of ``shaped`` (a box's half turns are a
    cylinder's; a sphere has every turn): declaring less than the geoms have is safe."""
    return declared in ("none", shaped) or shaped == "sphere" or (declared, shaped) == _BOX_IN


SHAPE_TOLERANCE_M = 0.002
"""A database shape's sizes may differ from its scene geom's by this much (metres)."""


def _not_bound(kind: str, ids: list[str], db_name: str, bound: Iterable[str]) -> list[str]:
    """One problem naming every ``kind`` of the database the scene does not bind, and what
    it binds (said once), or none."""
    if not ids:
        return []
    many = len(ids) > 1
    return [
        f"{kind}{'s' if many else ''} {', '.join(map(repr, ids))} of database {db_name!r} "
        f"{'are' if many else 'is'} not bound; bound: {', '.join(sorted(bound))}"
    ]


def available_scenes() -> list[str]:
    """Names of the scenes shipped in ``baton/scenes/``."""
    return sorted(p.parent.name for p in scenes_dir().glob(f"*/{BINDING_FILE}"))


def _binding_path(name_or_path: str | Path) -> Path:
    path = Path(name_or_path)
    if path.is_dir() and (path / BINDING_FILE).is_file():
        return path / BINDING_FILE
    if path.is_file():
        return path
    candidate = scenes_dir() / str(name_or_path) / BINDING_FILE
    if isinstance(name_or_path, str) and "/" not in name_or_path and candidate.is_file():
        return candidate  # a shipped scene (a folder of that name without a binding is not one)
    if path.is_dir():
        raise SceneError(
            f"folder {str(name_or_path)!r} has no {BINDING_FILE}; a scene folder holds its "
            f"binding next to its MJCF; known scenes: {', '.join(available_scenes()) or 'none'}"
        )
    raise SceneError(
        f"scene {str(name_or_path)!r} not found (neither a scene name nor a folder or binding "
        f"file); known scenes: {', '.join(available_scenes()) or 'none'}"
    )


def load_scene(name_or_path: str | Path) -> Scene:
    """Load and validate a scene; raise SceneError naming every problem and the valid names."""
    binding_path = _binding_path(name_or_path)
    # The messages name the fields and lines at fault, never the file's contents.
    user = load_model_file(
        binding_path, SceneBindingFile, what="scene binding", error=SceneError, root="binding"
    )

    directory = binding_path.parent
    mjcf_path = (directory / user.mjcf).resolve()
    if not mjcf_path.is_file():
        raise SceneError(f"scene binding {binding_path} names MJCF {user.mjcf!r}, not found")
    what = f"scene binding {binding_path} does not match its MJCF {user.mjcf}"
    resolved = resolve_binding(user, parse_mjcf(mjcf_path), what)
    check_binding(resolved.binding, resolved.model, what)
    logger.debug("loaded scene %s from %s", user.scene, mjcf_path)
    return Scene(
        user.scene,
        resolved.binding,
        directory,
        mjcf_path,
        resolved.model,
        user_binding=user,
        tops=resolved.tops,
        added=resolved.added,
    )


def bind_model(model: mujoco.MjModel, binding: SceneBinding) -> SceneIndex:
    """The index of a model compiled elsewhere (a test world from an XML string), with every
    name of ``binding`` checked as :func:`load_scene` checks a shipped scene's."""
    check_binding(binding, model, f"scene binding {binding.scene!r} does not match its model")
    return SceneIndex(model, binding)
