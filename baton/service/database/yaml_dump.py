"""Write a :class:`~baton.schemas.database.Database` as ``baton-db/1`` YAML that reads back equal.

The text is emitted directly (not through a YAML emitter) so records stay block mappings
and poses, vectors and id lists stay on one line, the way the files are authored. Floats
are written with ``repr`` (shortest round-trip form) in a spelling YAML 1.1 reads as a float.
"""

from __future__ import annotations

import re

from baton.schemas.common import Pose
from baton.schemas.database import (
    BoxShape,
    CylinderShape,
    Database,
    DerivedHeader,
    EndEffectorRecord,
    GraspRecord,
    MeshShape,
    ObjectRecord,
    Parameter,
    SphereShape,
    TransitionRecord,
    WorkspaceRecord,
)

_PLAIN = re.compile(
    r"[A-Za-z][A-Za-z0-9_./-]*"
)  # whole string (fullmatch: "$" allows a trailing newline)
_YAML_WORDS = frozenset(
    ["y", "yes", "n", "no", "true", "false", "on", "off", "null"]
)  # plain scalars YAML would not read as strings


def dump_yaml(db: Database) -> str:
    """``db`` as YAML text; ``read_yaml`` of it gives back an equal database."""
    out = [f"format: {db.format}", f"name: {_str(db.name)}"]
    if db.description is not None:
        out.append(f"description: {_str(db.description)}")
    out.append("objects:")
    out.extend(line for o in db.objects for line in _object(o))
    out.append("end_effectors:")
    out.extend(line for e in db.end_effectors for line in _end_effector(e))
    out.append("workspaces:")
    out.extend(line for w in db.workspaces for line in _workspace(w))
    if db.grasps:
        out.append("grasps:")
        out.extend(line for g in db.grasps for line in _grasp(g))
    else:
        out.append("grasps: []")
    if db.costs is not None:
        fields = db.costs.model_dump(exclude_unset=True)
        out.append("costs:" if fields else "costs: {}")  # a bare "costs:" reads as no section
        out.extend(f"  {k}: {_num(v)}" for k, v in fields.items())
    if db.derived is not None:
        out.extend(_derived(db.derived))
    return "\n".join(out) + "\n"


def _derived(d: DerivedHeader) -> list[str]:
    lines = [
        "derived:",
        f"  tool: {_str(d.tool)}",
        f"  version: {_str(d.version)}",
        f"  scene: {_str(d.scene)}",
        f"  seed: {d.seed}",
        f"  stages: {_ids(d.stages)}",
    ]
    if d.parameters:
        lines.append("  parameters:")
        lines.extend(f"    {_str(k)}: {_scalar(v)}" for k, v in d.parameters.items())
    if d.capability:
        lines.append("  capability:")
        for c in d.capability:
            placement = "" if c.placement is None else f", placement: {_str(c.placement)}"
            lines.append(
                f"    - {{end_effector: {_str(c.end_effector)}, grasp: {_str(c.grasp)}, "
                f"workspace: {_str(c.workspace)}{placement}, fraction: {_num(c.fraction)}, "
                f"samples: {c.samples}}}"
            )
    return lines


def _scalar(value: Parameter) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return _num(value)
    if isinstance(value, str):
        return _str(value)
    return "[" + ", ".join(_scalar(v) for v in value) + "]"


def _record(fields: list[tuple[str, str | None]]) -> list[str]:
    lines = [f"{key}: {value}" if value is not None else f"{key}:" for key, value in fields]
    return ["  - " + lines[0], *("    " + line for line in lines[1:])]


def _object(o: ObjectRecord) -> list[str]:
    fields: list[tuple[str, str | None]] = [("id", _str(o.id))]
    if o.name is not None:
        fields.append(("name", _str(o.name)))
    if o.shape is not None:
        fields.append(("shape", _shape(o.shape)))
    return _record(fields)


def _shape(shape: CylinderShape | BoxShape | SphereShape | MeshShape) -> str:
    if isinstance(shape, CylinderShape):
        return f"{{type: cylinder, radius: {_num(shape.radius)}, height: {_num(shape.height)}}}"
    if isinstance(shape, BoxShape):
        return f"{{type: box, size: {_vec(shape.size)}}}"
    if isinstance(shape, SphereShape):
        return f"{{type: sphere, radius: {_num(shape.radius)}}}"
    return f"{{type: mesh, path: {_str(shape.path)}}}"


def _end_effector(e: EndEffectorRecord) -> list[str]:
    fields: list[tuple[str, str | None]] = [("id", _str(e.id))]
    if e.name is not None:
        fields.append(("name", _str(e.name)))
    fields.append(("movable", "true" if e.movable else "false"))
    fields.append(("workspaces", _ids(e.workspaces)))
    return _record(fields)


def _workspace(w: WorkspaceRecord) -> list[str]:
    fields: list[tuple[str, str | None]] = [("id", _str(w.id))]
    if w.name is not None:
        fields.append(("name", _str(w.name)))
    fields.append(("adjacent", _ids(w.adjacent)))
    if w.polygon is not None:
        fields.append(("polygon", "[" + ", ".join(_vec(v) for v in w.polygon) + "]"))
    if w.z is not None:
        fields.append(("z", _vec(w.z)))
    return _record(fields)


def _grasp(g: GraspRecord) -> list[str]:
    fields: list[tuple[str, str | None]] = [
        ("id", _str(g.id)),
        ("object", _str(g.object)),
        ("end_effector", _str(g.end_effector)),
    ]
    if g.name is not None:
        fields.append(("name", _str(g.name)))
    if g.transitions:
        fields.append(("transitions", "[" + ", ".join(_transition(t) for t in g.transitions) + "]"))
    if g.quality is not None:
        fields.append(("quality", _num(g.quality)))
    lines = _record(fields)
    if g.approach is not None:
        lines.append("    approach:")
        lines.extend(f"      - {_pose(p)}" for p in g.approach)
    if g.object_in_end_effector is not None:
        lines.append(f"    object_in_end_effector: {_pose(g.object_in_end_effector)}")
    if g.hand is not None:
        lines.append(f"    hand: {_vec(g.hand)}")
    return lines


def _transition(t: TransitionRecord) -> str:
    if t.cost == 0.0:
        return _str(t.to)
    return f"{{to: {_str(t.to)}, cost: {_num(t.cost)}}}"


def _pose(p: Pose) -> str:
    return f"{{position: {_vec(p.position)}, quaternion_wxyz: {_vec(p.quaternion_wxyz)}}}"


def _ids(ids: list[str]) -> str:
    return "[" + ", ".join(_str(i) for i in ids) + "]"


def _vec(values: tuple[float, ...] | list[float]) -> str:
    return "[" + ", ".join(_num(v) for v in values) + "]"


def _num(value: float) -> str:
    text = repr(float(value))
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"  # YAML 1.1 reads "1e-05" as a string, "1.0e-05" as a float
        if exponent[0] not in "+-":
            exponent = "+" + exponent
        text = f"{mantissa}e{exponent}"
    return text


def _str(value: str) -> str:
    if _PLAIN.fullmatch(value) and value.lower() not in _YAML_WORDS and not _looks_numeric(value):
        return value
    return _quoted(value)


_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\t": "\\t", "\r": "\\r"}


def _quoted(value: str) -> str:
    """A YAML double-quoted scalar: printable characters as they are, the rest escaped."""
    out = ['"']
    for ch in value:
        code = ord(ch)
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif 0x20 <= code <= 0x7E or 0xA0 <= code <= 0xD7FF or 0xE000 <= code <= 0xFFFD:
            out.append(ch if code not in (0x2028, 0x2029) else f"\\u{code:04x}")
        elif code >= 0x10000:
            out.append(ch)
        elif code <= 0xFF:
            out.append(f"\\x{code:02x}")
        else:
            out.append(f"\\u{code:04x}")
    out.append('"')
    return "".join(out)


def _looks_numeric(value: str) -> bool:
    try:
        float(value.replace("_", ""))
    except ValueError:
        return False
    return True
