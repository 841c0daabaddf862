"""Load a scene: its binding YAML and MJCF model, every name checked against the model.

Scenes live in ``baton/scenes/<name>/`` (``binding.yaml`` next to the MJCF file it names).
``load_scene("vito")`` finds ``baton/scenes/vito/binding.yaml``; a path to a folder or to a
binding file works too.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from importlib.resources import files
from pathlib import Path

import mujoco
import numpy as np
import pydantic
import yaml

from baton.scenes.index import SceneIndex
from baton.scenes.symmetry import Symmetry
from baton.schemas.database import Database
from baton.schemas.errors import SceneError, SceneMismatch
from baton.schemas.scene import HandBinding, SceneBinding, SurfaceBinding

logger = logging.getLogger(__name__)


def scenes_dir() -> Path:
    """The folder of the shipped scenes inside the installed package."""
    return Path(str(files(__package__ or "baton.scenes")))


BINDING_FILE = "binding.yaml"


@dataclass(frozen=True)
class Scene:
    """A validated scene: binding, files, and the compiled MuJoCo model (read-only)."""

    name: str
    binding: SceneBinding
    directory: Path
    mjcf_path: Path
    model: mujoco.MjModel = field(repr=False, compare=False)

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
        for ee in db.end_effectors:
            b = bound.get(ee.id)
            if b is None:
                problems.append(
                    f"end-effector {ee.id!r} of database {db.name!r} is not bound; "
                    f"bound: {', '.join(sorted(bound))}"
                )
            elif ee.movable != isinstance(b, HandBinding):
                want = "a hand" if ee.movable else "a surface"
                problems.append(
                    f"end-effector {ee.id!r} is {'' if ee.movable else 'non-'}movable "
                    f"and must be bound to {want}, not a {b.kind}"
                )
        for obj in db.objects:
            if obj.id not in self.binding.objects:
                problems.append(
                    f"object {obj.id!r} of database {db.name!r} is not bound; "
                    f"bound: {', '.join(sorted(self.binding.objects))}"
                )
            elif obj.shape is not None:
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


def available_scenes() -> list[str]:
    """Names of the scenes shipped in ``baton/scenes/``."""
    return sorted(p.parent.name for p in scenes_dir().glob(f"*/{BINDING_FILE}"))


def _binding_path(name_or_path: str | Path) -> Path:
    path = Path(name_or_path)
    if path.is_dir():
        return path / BINDING_FILE
    if path.is_file():
        return path
    candidate = scenes_dir() / str(name_or_path) / BINDING_FILE
    if isinstance(name_or_path, str) and "/" not in name_or_path and candidate.is_file():
        return candidate
    raise SceneError(
        f"scene {str(name_or_path)!r} not found (neither a scene name nor a folder or binding "
        f"file); known scenes: {', '.join(available_scenes()) or 'none'}"
    )


def load_scene(name_or_path: str | Path) -> Scene:
    """Load and validate a scene; raise SceneError naming every problem and the valid names."""
    binding_path = _binding_path(name_or_path)
    try:
        raw = yaml.safe_load(binding_path.read_text(encoding="utf-8"))
        binding = SceneBinding.model_validate(raw)
    # The messages name the fields and lines at fault, never the file's contents.
    except OSError as exc:
        raise SceneError(f"cannot read scene binding {binding_path}: {exc.strerror}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise SceneError(f"scene binding {binding_path} is not valid YAML{where}") from exc
    except pydantic.ValidationError as exc:
        faults = "; ".join(
            f"{'.'.join(str(p) for p in e['loc']) or 'binding'}: {e['msg']}"
            for e in exc.errors(include_input=False)[:5]
        )
        raise SceneError(f"invalid scene binding {binding_path}: {faults}") from exc

    directory = binding_path.parent
    mjcf_path = (directory / binding.mjcf).resolve()
    if not mjcf_path.is_file():
        raise SceneError(f"scene binding {binding_path} names MJCF {binding.mjcf!r}, not found")
    try:
        model = mujoco.MjModel.from_xml_path(str(mjcf_path))
    except ValueError as exc:
        raise SceneError(f"MJCF {mjcf_path} does not load: {exc}") from exc

    check_binding(binding, model, f"scene binding {binding_path} does not match {mjcf_path.name}")
    logger.debug("loaded scene %s from %s", binding.scene, mjcf_path)
    return Scene(binding.scene, binding, directory, mjcf_path, model)


def bind_model(model: mujoco.MjModel, binding: SceneBinding) -> SceneIndex:
    """The index of a model compiled elsewhere (a test world from an XML string), with every
    name of ``binding`` checked as :func:`load_scene` checks a shipped scene's."""
    check_binding(binding, model, f"scene binding {binding.scene!r} does not match its model")
    return SceneIndex(model, binding)


# ---------------------------------------------------------------- validation against the MJCF
def check_binding(binding: SceneBinding, model: mujoco.MjModel, what: str) -> None:
    """SceneError listing every name of ``binding`` that ``model`` does not have."""
    problems = list(_binding_problems(binding, model))
    if problems:
        raise SceneError(f"{what}:\n  " + "\n  ".join(problems))


_KINDS = {
    "site": (mujoco.mjtObj.mjOBJ_SITE, "nsite"),
    "joint": (mujoco.mjtObj.mjOBJ_JOINT, "njnt"),
    "actuator": (mujoco.mjtObj.mjOBJ_ACTUATOR, "nu"),
    "geom": (mujoco.mjtObj.mjOBJ_GEOM, "ngeom"),
    "body": (mujoco.mjtObj.mjOBJ_BODY, "nbody"),
    "keyframe": (mujoco.mjtObj.mjOBJ_KEY, "nkey"),
}


def _names(model: mujoco.MjModel, kind: str) -> list[str]:
    obj, count = _KINDS[kind]
    names = (mujoco.mj_id2name(model, obj, i) for i in range(getattr(model, count)))
    return [n for n in names if n]


def _id(model: mujoco.MjModel, kind: str, name: str) -> int:
    return int(mujoco.mj_name2id(model, _KINDS[kind][0], name))


def _missing(model: mujoco.MjModel, kind: str, name: str, where: str) -> str | None:
    if _id(model, kind, name) >= 0:
        return None
    valid = _names(model, kind)
    shown = ", ".join(valid[:40]) + (", ..." if len(valid) > 40 else "")
    return f"{where}: {kind} {name!r} is not in the MJCF; {kind}s: {shown}"


def _binding_problems(binding: SceneBinding, model: mujoco.MjModel) -> Iterator[str]:
    if p := _missing(model, "keyframe", binding.home_keyframe, "home_keyframe"):
        yield p
    for ee_id, ee in binding.end_effectors.items():
        where = f"end_effectors.{ee_id}"
        if isinstance(ee, HandBinding):
            yield from _hand_problems(model, ee, where)
        else:
            for kind, name in (("geom", ee.geom), ("site", ee.frame_site)):
                if p := _missing(model, kind, name, where):
                    yield p
    for obj_id, obj in binding.objects.items():
        where = f"objects.{obj_id}"
        if p := _missing(model, "body", obj.body, where):
            yield p
            continue
        body_id = _id(model, "body", obj.body)
        free = [
            j
            for j in range(
                model.body_jntadr[body_id], model.body_jntadr[body_id] + model.body_jntnum[body_id]
            )
            if int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_FREE)
        ]
        if not free:
            yield f"{where}: body {obj.body!r} has no free joint; an object must move freely"
        for g in obj.geoms:
            if p := _missing(model, "geom", g, where):
                yield p
            elif model.geom_bodyid[_id(model, "geom", g)] != body_id:
                yield f"{where}: geom {g!r} does not belong to body {obj.body!r}"


def _hand_problems(model: mujoco.MjModel, hand: HandBinding, where: str) -> Iterator[str]:
    if p := _missing(model, "site", hand.site, where):
        yield p
    for name in hand.arm_joints:
        if p := _missing(model, "joint", name, where):
            yield p
        elif int(model.jnt_type[_id(model, "joint", name)]) not in (
            int(mujoco.mjtJoint.mjJNT_HINGE),
            int(mujoco.mjtJoint.mjJNT_SLIDE),
        ):
            yield f"{where}: arm joint {name!r} must be a hinge or slide joint"
    for joint, act in zip(hand.arm_joints, hand.arm_actuators, strict=True):
        if p := _missing(model, "actuator", act, where):
            yield p
            continue
        a = _id(model, "actuator", act)
        j = _id(model, "joint", joint)
        if j >= 0 and (
            int(model.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT)
            or model.actuator_trnid[a, 0] != j
        ):
            yield f"{where}: arm actuator {act!r} does not drive joint {joint!r}"
    for i, act in enumerate(hand.hand.actuators):
        if p := _missing(model, "actuator", act, where):
            yield p
            continue
        a = _id(model, "actuator", act)
        if model.actuator_ctrllimited[a]:
            lo, hi = model.actuator_ctrlrange[a]
            for label, value in (("open", hand.hand.open[i]), ("closed", hand.hand.closed[i])):
                if not lo - 1e-9 <= value <= hi + 1e-9:
                    yield f"{where}: hand {label} ctrl {value} of {act!r} is outside its ctrlrange [{lo}, {hi}]"
    for g in hand.finger_geoms:
        if p := _missing(model, "geom", g, where):
            yield p
