"""The canonical binding checked against a compiled model: every name exists, every arm
actuator drives its joint, every hand control lies in its actuator's ctrlrange, every object
moves freely. Problems come as lines naming the field at fault and what the model has."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence

import mujoco

from baton.schemas.errors import SceneError
from baton.schemas.scene import HandBinding, ObjectBinding, SceneBinding

__all__ = [
    "KINDS",
    "arm_actuator_problems",
    "binding_problems",
    "check_binding",
    "ctrl_problems",
    "element_id",
    "missing",
    "names",
    "object_problems",
]


_KINDS = {
    "site": (mujoco.mjtObj.mjOBJ_SITE, "nsite"),
    "joint": (mujoco.mjtObj.mjOBJ_JOINT, "njnt"),
    "actuator": (mujoco.mjtObj.mjOBJ_ACTUATOR, "nu"),
    "geom": (mujoco.mjtObj.mjOBJ_GEOM, "ngeom"),
    "body": (mujoco.mjtObj.mjOBJ_BODY, "nbody"),
    "keyframe": (mujoco.mjtObj.mjOBJ_KEY, "nkey"),
}
KINDS = tuple(_KINDS)
"""The kinds of named model elements a binding refers to."""


def names(model: mujoco.MjModel, kind: str) -> list[str]:
    """The names of every element of ``kind`` the model has (unnamed ones left out)."""
    obj, count = _KINDS[kind]
    found = (mujoco.mj_id2name(model, obj, i) for i in range(getattr(model, count)))
    return [n for n in found if n]


def element_id(model: mujoco.MjModel, kind: str, name: str) -> int:
    return int(mujoco.mj_name2id(model, _KINDS[kind][0], name))


def missing(model: mujoco.MjModel, kind: str, name: str, where: str) -> str | None:
    """A problem naming what the model has, or None when it has ``name``."""
    if element_id(model, kind, name) >= 0:
        return None
    valid = names(model, kind)
    shown = ", ".join(valid[:40]) + (", ..." if len(valid) > 40 else "")
    plural = "bodies" if kind == "body" else f"{kind}s"
    return f"{where}: {kind} {name!r} is not in the MJCF; {plural}: {shown or 'none'}"


def check_binding(binding: SceneBinding, model: mujoco.MjModel, what: str) -> None:
    """SceneError listing every name of ``binding`` that ``model`` does not have."""
    problems = list(binding_problems(binding, model))
    if problems:
        raise SceneError(f"{what}:\n  " + "\n  ".join(problems))


def binding_problems(binding: SceneBinding, model: mujoco.MjModel) -> Iterator[str]:
    if p := missing(model, "keyframe", binding.home_keyframe, "home_keyframe"):
        yield p
    for ee_id, ee in binding.end_effectors.items():
        where = f"end_effectors.{ee_id}"
        if isinstance(ee, HandBinding):
            yield from _hand_problems(model, ee, where)
        else:
            for kind, name in (("geom", ee.geom), ("site", ee.frame_site)):
                if p := missing(model, kind, name, where):
                    yield p
    yield from object_problems(binding.objects, model)


def _hand_problems(model: mujoco.MjModel, hand: HandBinding, where: str) -> Iterator[str]:
    if p := missing(model, "site", hand.site, where):
        yield p
    for name in hand.arm_joints:
        if p := missing(model, "joint", name, where):
            yield p
        elif int(model.jnt_type[element_id(model, "joint", name)]) not in (
            int(mujoco.mjtJoint.mjJNT_HINGE),
            int(mujoco.mjtJoint.mjJNT_SLIDE),
        ):
            yield f"{where}: arm joint {name!r} must be a hinge or slide joint"
    yield from arm_actuator_problems(model, hand.arm_joints, hand.arm_actuators, where)
    for act in hand.hand.actuators:
        if p := missing(model, "actuator", act, where):
            yield p
    yield from ctrl_problems(model, hand.hand.actuators, hand.hand.open, hand.hand.closed, where)
    for g in hand.finger_geoms:
        if p := missing(model, "geom", g, where):
            yield p


def is_position_servo(m: mujoco.MjModel, a: int) -> bool:
    """An actuator whose force is kp * (ctrl - length): affine bias with a negative slope."""
    return int(m.actuator_biastype[a]) == int(mujoco.mjtBias.mjBIAS_AFFINE) and bool(
        m.actuator_biasprm[a, 1] < 0
    )


def arm_actuator_problems(
    model: mujoco.MjModel, joints: Sequence[str], actuators: Sequence[str], where: str
) -> Iterator[str]:
    """Each named actuator exists and drives its joint (a missing joint is reported elsewhere)."""
    for joint, act in zip(joints, actuators, strict=True):
        if p := missing(model, "actuator", act, where):
            yield p
            continue
        a = element_id(model, "actuator", act)
        j = element_id(model, "joint", joint)
        if j >= 0 and (
            int(model.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT)
            or model.actuator_trnid[a, 0] != j
        ):
            yield f"{where}: arm actuator {act!r} does not drive joint {joint!r}"


def ctrl_problems(
    model: mujoco.MjModel,
    actuators: Sequence[str],
    open_ctrl: Sequence[float],
    closed_ctrl: Sequence[float],
    where: str,
) -> Iterator[str]:
    """Each hand control lies in its actuator's ctrlrange (a missing actuator is skipped)."""
    for act, opened, closed in zip(actuators, open_ctrl, closed_ctrl, strict=True):
        a = element_id(model, "actuator", act)
        if a < 0 or not model.actuator_ctrllimited[a]:
            continue
        lo, hi = model.actuator_ctrlrange[a]
        for label, value in (("open", opened), ("closed", closed)):
            if not lo - 1e-9 <= value <= hi + 1e-9:
                yield (
                    f"{where}: hand {label} ctrl {value} of {act!r} is outside its ctrlrange "
                    f"[{lo}, {hi}]"
                )


def object_problems(
    objects: Mapping[str, ObjectBinding], model: mujoco.MjModel, *, check_geoms: bool = True
) -> Iterator[str]:
    """Problems of the objects' names: a body with a free joint, its geoms (unless
    ``check_geoms`` is false: geoms found on the body, some not named yet)."""
    for obj_id, obj in objects.items():
        where = f"objects.{obj_id}"
        if p := missing(model, "body", obj.body, where):
            yield p
            continue
        body_id = element_id(model, "body", obj.body)
        free = [
            j
            for j in range(
                model.body_jntadr[body_id], model.body_jntadr[body_id] + model.body_jntnum[body_id]
            )
            if int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_FREE)
        ]
        if not free:
            yield f"{where}: body {obj.body!r} has no free joint; an object must move freely"
        for g in obj.geoms if check_geoms else ():
            if p := missing(model, "geom", g, where):
                yield p
            elif model.geom_bodyid[element_id(model, "geom", g)] != body_id:
                yield f"{where}: geom {g!r} does not belong to body {obj.body!r}"
