"""The grasp database (format ``baton-db/1``, ``contracts/db-yaml.md``) as pydantic models.

Record-level rules are field validators. Rules that span records (unique ids, dangling
references, transition rules) are in :func:`reference_problems`, which returns every
problem with the location of the offending value, so an importer can point at the line.
"""

from __future__ import annotations

import posixpath
from collections.abc import Iterator
from pathlib import PurePosixPath
from typing import Annotated, Any, Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from baton.schemas.common import (
    Cost,
    FiniteFloat,
    Id,
    Pose,
    Positive,
    Strict,
    UnitInterval,
    Vector2,
    Vector3,
)
from baton.schemas.costs import CostModel
from baton.schemas.known import did_you_mean, listed

FORMAT = "baton-db/1"

Loc = tuple[str | int, ...]


# ---------------------------------------------------------------- objects
class CylinderShape(Strict):
    type: Literal["cylinder"]
    radius: Positive
    height: Positive


class BoxShape(Strict):
    type: Literal["box"]
    size: Vector3

    @field_validator("size")
    @classmethod
    def _positive(cls, size: tuple[float, float, float]) -> tuple[float, float, float]:
        if min(size) <= 0.0:
            raise ValueError(f"box size must be positive in every axis, got {list(size)}")
        return size


class SphereShape(Strict):
    type: Literal["sphere"]
    radius: Positive


class MeshShape(Strict):
    type: Literal["mesh"]
    path: str

    @field_validator("path")
    @classmethod
    def _relative_inside(cls, path: str) -> str:
        if not path.strip():
            raise ValueError("mesh path is empty; give the mesh file relative to the YAML file")
        p = PurePosixPath(path.replace("\\", "/"))
        inside = posixpath.normpath(str(p))
        if p.is_absolute() or ":" in path or inside == ".." or inside.startswith("../"):
            raise ValueError(
                f"mesh path {path!r} must be relative to the YAML file's folder and never escape it"
            )
        return path


Shape = Annotated[CylinderShape | BoxShape | SphereShape | MeshShape, Field(discriminator="type")]


class ObjectRecord(Strict):
    id: Id
    name: str | None = None
    shape: Shape | None = None


# ---------------------------------------------------------------- end-effectors
class EndEffectorRecord(Strict):
    id: Id
    name: str | None = None
    movable: bool
    workspaces: list[Id] = Field(default_factory=list)


# ---------------------------------------------------------------- workspaces
def _segments_cross(a: Vector2, b: Vector2, c: Vector2, d: Vector2) -> bool:
    """True when closed segments ab and cd intersect."""

    def orient(p: Vector2, q: Vector2, r: Vector2) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    def on_segment(p: Vector2, q: Vector2, r: Vector2) -> bool:
        return min(p[0], r[0]) <= q[0] <= max(p[0], r[0]) and min(p[1], r[1]) <= q[1] <= max(
            p[1], r[1]
        )

    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True  # a proper crossing
    return (
        (o1 == 0 and on_segment(a, c, b))
        or (o2 == 0 and on_segment(a, d, b))
        or (o3 == 0 and on_segment(c, a, d))
        or (o4 == 0 and on_segment(c, b, d))
    )


def polygon_is_simple(polygon: list[Vector2]) -> bool:
    """True when no two non-adjacent edges of the closed polygon touch."""
    n = len(polygon)
    edges = [(polygon[i], polygon[(i + 1) % n]) for i in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue  # neighbouring edges share a vertex by construction
            if _segments_cross(edges[i][0], edges[i][1], edges[j][0], edges[j][1]):
                return False
    return True


def polygon_area(polygon: list[Vector2]) -> float:
    """Signed area (shoelace), positive for counter-clockwise vertex order."""
    n = len(polygon)
    return 0.5 * sum(
        polygon[i][0] * polygon[(i + 1) % n][1] - polygon[(i + 1) % n][0] * polygon[i][1]
        for i in range(n)
    )


class WorkspaceRecord(Strict):
    id: Id
    name: str | None = None
    adjacent: list[Id] = Field(default_factory=list)
    polygon: list[Vector2] | None = None
    z: tuple[FiniteFloat, FiniteFloat] | None = None

    @field_validator("polygon")
    @classmethod
    def _simple_polygon(cls, polygon: list[Vector2] | None) -> list[Vector2] | None:
        if polygon is None:
            return None
        if len(polygon) < 3:
            raise ValueError(f"polygon needs at least 3 vertices, got {len(polygon)}")
        if len(set(polygon)) != len(polygon):
            raise ValueError("polygon repeats a vertex")
        if not polygon_is_simple(polygon):
            raise ValueError("polygon self-intersects (edges cross); give the vertices in order")
        if abs(polygon_area(polygon)) < 1e-12:
            raise ValueError("polygon has zero area")
        return polygon

    @field_validator("z")
    @classmethod
    def _ordered_band(cls, z: tuple[float, float] | None) -> tuple[float, float] | None:
        if z is not None and z[0] > z[1]:
            raise ValueError(f"z band [z_min, z_max] has z_min > z_max: {list(z)}")
        return z

    @model_validator(mode="after")
    def _both_or_neither(self) -> WorkspaceRecord:
        if (self.polygon is None) != (self.z is None):
            raise ValueError("give both 'polygon' and 'z' for a geometric workspace, or neither")
        return self

    @property
    def has_geometry(self) -> bool:
        return self.polygon is not None and self.z is not None


# ---------------------------------------------------------------- grasps
class TransitionRecord(Strict):
    """An allowed grasp transition ``this grasp -> to``; ``cost`` adds to the default."""

    to: Id
    cost: Cost = 0.0


def _transition_from_short_form(value: Any) -> Any:
    if isinstance(value, str):
        return {"to": value}
    return value


class GraspRecord(Strict):
    id: Id
    object: Id
    end_effector: Id
    name: str | None = None
    transitions: list[TransitionRecord] = Field(default_factory=list)
    quality: Annotated[float, Field(gt=0.0, le=1.0)] | None = None
    approach: list[Pose] | None = None
    object_in_end_effector: Pose | None = None
    hand: list[UnitInterval] | None = None

    @field_validator("transitions", mode="before")
    @classmethod
    def _short_forms(cls, value: Any) -> Any:
        if isinstance(value, list):
            return [_transition_from_short_form(v) for v in value]
        return value

    @field_validator("approach")
    @classmethod
    def _non_empty(cls, approach: list[Pose] | None) -> list[Pose] | None:
        if approach is not None and not approach:
            raise ValueError("approach needs at least one pose (the grasp pose last)")
        return approach

    @field_validator("hand")
    @classmethod
    def _hand_non_empty(cls, hand: list[float] | None) -> list[float] | None:
        if hand is not None and not hand:
            raise ValueError("hand closure needs at least one value; omit 'hand' for none")
        return hand


# ---------------------------------------------------------------- derivation header
Parameter = float | int | str | bool | list[int] | list[float] | list[str]


class CapabilityRecord(Strict):
    """One cell of a derived capability map: the IK success fraction of a hand's grasp
    over the object poses sampled in a workspace."""

    end_effector: Id
    grasp: Id
    workspace: Id
    placement: Id | None = None
    """The surface grasp the object rested in (None: a summary over placements)."""
    fraction: UnitInterval
    samples: Annotated[int, Field(ge=0)]


class DerivedHeader(Strict):
    """How a database was derived (``baton db derive``): informative, never planned on."""

    tool: str
    version: str
    scene: str
    seed: int
    stages: list[str] = Field(default_factory=list)
    parameters: dict[str, Parameter] = Field(default_factory=dict)
    capability: list[CapabilityRecord] = Field(default_factory=list)


# ---------------------------------------------------------------- the document
class Database(Strict):
    """A whole grasp database, as authored in YAML and stored in SQLite."""

    format: Literal["baton-db/1"]
    name: Id
    description: str | None = None
    objects: Annotated[list[ObjectRecord], Field(min_length=1)]
    end_effectors: Annotated[list[EndEffectorRecord], Field(min_length=1)]
    workspaces: Annotated[list[WorkspaceRecord], Field(min_length=1)]
    grasps: list[GraspRecord] = Field(default_factory=list)
    costs: CostModel | None = None
    """The database's default cost model (fields not given keep the contract's); a
    service's ``--costs`` and a request's ``costs`` override it field by field."""
    derived: DerivedHeader | None = None

    @model_validator(mode="after")
    def _references(self, info: ValidationInfo) -> Database:
        if info.context and info.context.get("skip_references"):
            return self
        problems = list(reference_problems(self))
        if problems:
            raise ValueError(
                "; ".join(f"{'.'.join(str(p) for p in loc)}: {msg}" for loc, msg in problems)
            )
        return self


def _duplicates(table: str, ids: list[str]) -> Iterator[tuple[Loc, str]]:
    seen: dict[str, int] = {}
    for i, rid in enumerate(ids):
        if rid in seen:
            yield (table, i, "id"), f"duplicate id {rid!r} in {table} (first at index {seen[rid]})"
        else:
            seen[rid] = i


def _known(kind: str, ids: dict[str, Any] | set[str], given: str) -> str:
    names = sorted(i for i in ids if not i.startswith("\0"))  # not the stand-ins of bad records
    if not names:
        return f"no {kind} defined"
    return did_you_mean(given, names) + f"known {kind}: {listed(names)}"


def reference_problems(db: Database) -> Iterator[tuple[Loc, str]]:
    """Every cross-record problem of ``db``, with the location of the offending value."""
    yield from _duplicates("objects", [o.id for o in db.objects])
    yield from _duplicates("end_effectors", [e.id for e in db.end_effectors])
    yield from _duplicates("workspaces", [w.id for w in db.workspaces])
    yield from _duplicates("grasps", [g.id for g in db.grasps])

    objects = {o.id for o in db.objects}
    # First definition wins, so a duplicate id is reported once, not again as a mismatch.
    end_effectors = {e.id: e for e in reversed(db.end_effectors)}
    workspaces = {w.id for w in db.workspaces}
    grasps = {g.id: g for g in reversed(db.grasps)}

    for i, ee in enumerate(db.end_effectors):
        for j, wid in enumerate(ee.workspaces):
            if wid not in workspaces:
                yield (
                    ("end_effectors", i, "workspaces", j),
                    f"end-effector {ee.id!r} reaches unknown workspace {wid!r}; "
                    + _known("workspaces", workspaces, wid),
                )
        first_at: dict[str, int] = {}
        for j, wid in enumerate(ee.workspaces):
            first = first_at.setdefault(wid, j)
            if first != j:
                yield (
                    ("end_effectors", i, "workspaces", j),
                    f"end-effector {ee.id!r} lists workspace {wid!r} twice: "
                    f"workspaces[{first}] and workspaces[{j}]",
                )

    for i, ws in enumerate(db.workspaces):
        for j, wid in enumerate(ws.adjacent):
            if wid not in workspaces:
                yield (
                    ("workspaces", i, "adjacent", j),
                    f"workspace {ws.id!r} is adjacent to unknown workspace {wid!r}; "
                    + _known("workspaces", workspaces, wid),
                )
            elif wid == ws.id:
                yield (
                    ("workspaces", i, "adjacent", j),
                    f"workspace {ws.id!r} lists itself as adjacent",
                )

    for i, g in enumerate(db.grasps):
        if g.object not in objects:
            yield (
                ("grasps", i, "object"),
                f"grasp {g.id!r} is for unknown object {g.object!r}; "
                + _known("objects", objects, g.object),
            )
        if g.end_effector not in end_effectors:
            yield (
                ("grasps", i, "end_effector"),
                f"grasp {g.id!r} is for unknown end-effector {g.end_effector!r}; "
                + _known("end-effectors", end_effectors, g.end_effector),
            )
        seen_targets: dict[str, int] = {}
        for j, t in enumerate(g.transitions):
            loc: Loc = ("grasps", i, "transitions", j)
            first = seen_targets.setdefault(t.to, j)
            if first != j:
                yield (
                    loc,
                    f"grasp {g.id!r} lists the transition to {t.to!r} twice: "
                    f"transitions[{first}] and transitions[{j}]",
                )
            target = grasps.get(t.to)
            if target is None:
                yield (
                    loc,
                    f"grasp {g.id!r} has a transition to unknown grasp {t.to!r}; "
                    + _known("grasps", grasps, t.to),
                )
                continue
            if target.object != g.object and {g.object, target.object} <= objects:
                # (an unknown object is reported once, at its grasp, not again per transition)
                yield (
                    loc,
                    (
                        f"transition {g.id!r} -> {t.to!r} joins grasps of different objects "
                        f"({g.object!r} and {target.object!r}); transitions stay within one object"
                    ),
                )
            if target.end_effector == g.end_effector:
                yield (
                    loc,
                    (
                        f"transition {g.id!r} -> {t.to!r} stays within end-effector {g.end_effector!r}; "
                        "a transition passes the object to another end-effector"
                    ),
                )
            src_ee, dst_ee = (
                end_effectors.get(g.end_effector),
                end_effectors.get(target.end_effector),
            )
            if (
                src_ee is not None
                and dst_ee is not None
                and not src_ee.movable
                and not dst_ee.movable
            ):
                yield (
                    loc,
                    (
                        f"transition {g.id!r} -> {t.to!r} joins two non-movable end-effectors "
                        f"({src_ee.id!r}, {dst_ee.id!r}); surfaces cannot pass an object to each other"
                    ),
                )


Primitive = Literal["pick", "place", "handoff"]


def primitive_of(giver_movable: bool, receiver_movable: bool) -> Primitive:
    """The interaction primitive of a transition, from the two end-effectors' movable flags."""
    if giver_movable and receiver_movable:
        return "handoff"
    if giver_movable:
        return "place"
    if receiver_movable:
        return "pick"
    raise ValueError("two non-movable end-effectors cannot pass an object to each other")
