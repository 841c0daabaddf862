"""The contracts in contracts/ name everything the code puts on the wire: every error code
of ``ErrorCode`` and every key expression ``Keys`` builds appears in contracts/wire.md."""

from __future__ import annotations

import inspect
import re
import typing
from pathlib import Path

import pytest

from baton.schemas.errors import ErrorCode
from baton.schemas.keys import Keys, Service

ROOT = Path(__file__).resolve().parents[1]
WIRE = ROOT / "contracts" / "wire.md"
NOT_KEYS = {"planner_id_of": "parses a token key, builds none"}


def _wire() -> str:
    return WIRE.read_text(encoding="utf-8")


def _built_keys() -> dict[str, str]:
    """Every key of ``Keys(prefix="PREFIX")``: properties as they are, methods called with
    ``<id>`` for an id and with every ``Service`` for a service."""
    keys = Keys(prefix="PREFIX")
    built: dict[str, str] = {}
    for name, member in inspect.getmembers(Keys):
        if name.startswith("_") or name in NOT_KEYS:
            continue
        if isinstance(member, property):
            built[name] = getattr(keys, name)
        elif inspect.isfunction(member):
            hints = typing.get_type_hints(member)
            params = [p for p in inspect.signature(member).parameters if p != "self"]
            if any(hints.get(p) is Service for p in params):
                for service in typing.get_args(Service):
                    args = [service if hints.get(p) is Service else "<id>" for p in params]
                    built[f"{name}({service})"] = getattr(keys, name)(*args)
            else:
                built[name] = getattr(keys, name)(*["<id>"] * len(params))
    return built


def test_the_key_inventory_is_not_empty():
    built = _built_keys()
    assert {"plan", "info", "execution_events", "replica(graph)", "alive_planner"} <= set(built)
    assert built["alive_planner"] == "PREFIX/alive/planner/<id>"


@pytest.mark.parametrize("name", sorted(_built_keys()))
def test_every_key_is_in_the_wire_contract(name: str):
    key = _built_keys()[name]
    assert f"`{key}`" in _wire(), f"Keys.{name} builds {key!r}, which contracts/wire.md lacks"


@pytest.mark.parametrize("code", typing.get_args(ErrorCode))
def test_every_error_code_is_in_the_wire_contract(code: str):
    listed = re.search(r"Error codes, at least:(.*?)\n\n", _wire(), flags=re.S)
    assert listed, "contracts/wire.md has no 'Error codes, at least:' list"
    assert f"`{code}`" in listed.group(1), f"error code {code!r} is not in contracts/wire.md"


# ---------------------------------------------------------------- the scene binding
SCENE_BINDING = ROOT / "contracts" / "scene-binding.md"


def _binding_models() -> list[type]:
    from baton.schemas import scene

    return [
        scene.SceneBindingFile,
        scene.HandSpec,
        scene.HandActuationSpec,
        scene.BodyFrame,
        scene.Offset,
        scene.SurfaceSpec,
        scene.ObjectBinding,
        scene.SceneBinding,
        scene.HandBinding,
        scene.HandActuation,
        scene.SurfaceBinding,
    ]


def _binding_fields() -> list[str]:
    return sorted(
        {f"{m.__name__}.{name}" for m in _binding_models() for name in m.model_fields}  # type: ignore[attr-defined]
    )


def test_the_binding_field_inventory_is_not_empty():
    fields = _binding_fields()
    assert {"HandSpec.tool", "SurfaceSpec.polygon", "SceneBindingFile.home"} <= set(fields)


@pytest.mark.parametrize("qualified", _binding_fields())
def test_every_binding_field_is_in_the_scene_binding_contract(qualified: str):
    """Each field appears as a YAML key (``name:``) in the contract's examples or as ``name``."""
    name = qualified.split(".", 1)[1]
    text = SCENE_BINDING.read_text(encoding="utf-8")
    assert re.search(rf"(^|[\s{{,]){re.escape(name)}:", text, flags=re.M) or f"`{name}`" in text, (
        f"{qualified} is not documented in contracts/scene-binding.md"
    )


def test_the_reserved_prefix_and_the_symmetries_are_in_the_contract():
    from baton.schemas.scene import RESERVED_PREFIX, SymmetryKind

    text = SCENE_BINDING.read_text(encoding="utf-8")
    assert f"`{RESERVED_PREFIX}`" in text
    for kind in typing.get_args(SymmetryKind):
        assert kind in text
    from baton.scenes import resolve

    for kind in resolve.TOP_FACE_GEOM_NAMES:
        assert kind in text, f"surface geom type {kind!r} is not in the contract"
