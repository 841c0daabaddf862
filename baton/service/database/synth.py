"""Synthetic grasp databases of any size, for benchmarks and scaling tests.

Workspaces are an ``nx`` x ``ny`` grid of rectangular cells on a table (4-neighbour
adjacency, polygons and a height band each). Arm ``k`` reaches a band of grid columns;
the bands overlap so neighbouring arms share workspaces (where handoffs happen); every
surface reaches the whole grid. Each end-effector has ``grasps_per_end_effector`` grasps per
object with geometry; each grasp may pass the object to each grasp of another
end-effector of the same object with probability ``transition_density`` (never surface to
surface). Everything random comes from one seeded ``numpy.random.Generator``.

The "large" benchmark database, ``synthesize(4, 2, (8, 8), 100, 0.05, seed)``, has 25,600
states and about 375,000 arcs for its object.
"""

from __future__ import annotations

import math

import numpy as np

from baton.schemas.common import Pose
from baton.schemas.database import (
    FORMAT,
    CylinderShape,
    Database,
    EndEffectorRecord,
    GraspRecord,
    ObjectRecord,
    TransitionRecord,
    WorkspaceRecord,
)

CELL = 0.1
"""Side of a grid cell, metres."""
ORIGIN = (0.3, -0.4)
"""World x, y of the grid's corner."""
RADIUS, HEIGHT = 0.035, 0.2
"""Size of every synthetic object (a cylinder)."""


def synthesize(
    arms: int,
    surfaces: int,
    grid: tuple[int, int],
    grasps_per_end_effector: int,
    transition_density: float,
    seed: int,
    objects: int = 1,
) -> Database:
    """A valid synthetic database (see the module docstring)."""
    nx, ny = grid
    if arms < 0 or surfaces < 0 or arms + surfaces < 1:
        raise ValueError(f"need at least one end-effector, got {arms} arms and {surfaces} surfaces")
    if nx < 1 or ny < 1 or objects < 1 or grasps_per_end_effector < 0:
        raise ValueError("grid sides, objects must be >= 1 and grasps >= 0")
    if not 0.0 <= transition_density <= 1.0:
        raise ValueError(f"transition density must be in [0, 1], got {transition_density}")
    rng = np.random.default_rng(seed)
    workspaces = _workspaces(nx, ny)
    end_effectors = [
        EndEffectorRecord(
            id=f"arm{k}", name=f"Arm {k}", movable=True, workspaces=_arm_reach(k, arms, nx, ny)
        )
        for k in range(arms)
    ] + [
        EndEffectorRecord(
            id=f"surface{k}",
            name=f"Surface {k}",
            movable=False,
            workspaces=[w.id for w in workspaces],
        )
        for k in range(surfaces)
    ]
    object_records = [
        ObjectRecord(
            id=f"object{o}",
            name=f"Object {o}",
            shape=CylinderShape(type="cylinder", radius=RADIUS, height=HEIGHT),
        )
        for o in range(objects)
    ]
    grasps: list[GraspRecord] = []
    for obj in object_records:
        grasps.extend(
            _object_grasps(obj.id, end_effectors, grasps_per_end_effector, transition_density, rng)
        )
    return Database(
        format=FORMAT,
        name=f"synth-a{arms}-s{surfaces}-{nx}x{ny}-g{grasps_per_end_effector}",
        description=(
            f"synthetic: {arms} arms, {surfaces} surfaces, {nx}x{ny} workspaces, "
            f"{grasps_per_end_effector} grasps per end-effector and object, "
            f"transition density {transition_density}, seed {seed}"
        ),
        objects=object_records,
        end_effectors=end_effectors,
        workspaces=workspaces,
        grasps=grasps,
    )


def _ws_id(i: int, j: int) -> str:
    return f"w{i}_{j}"


def _workspaces(nx: int, ny: int) -> list[WorkspaceRecord]:
    out = []
    for i in range(nx):
        for j in range(ny):
            x0, y0 = ORIGIN[0] + i * CELL, ORIGIN[1] + j * CELL
            x1, y1 = x0 + CELL, y0 + CELL
            adjacent = [
                _ws_id(a, b)
                for a, b in ((i - 1, j), (i, j - 1), (i, j + 1), (i + 1, j))  # workspace order
                if 0 <= a < nx and 0 <= b < ny
            ]
            out.append(
                WorkspaceRecord(
                    id=_ws_id(i, j),
                    name=f"cell {i},{j}",
                    adjacent=adjacent,
                    polygon=[
                        (round(x0, 6), round(y0, 6)),
                        (round(x1, 6), round(y0, 6)),
                        (round(x1, 6), round(y1, 6)),
                        (round(x0, 6), round(y1, 6)),
                    ],
                    z=(0.0, 0.5),
                )
            )
    return out


def _arm_reach(k: int, arms: int, nx: int, ny: int) -> list[str]:
    """Arm ``k`` reaches a band of columns; bands spread evenly over the grid and overlap."""
    # Half the columns each (a little more for two arms, so they still share some).
    width = nx if arms == 1 else min(nx, math.ceil(nx / 2) + (1 if arms == 2 and nx > 2 else 0))
    start = round(k * (nx - width) / (arms - 1)) if arms > 1 else 0
    return [_ws_id(i, j) for i in range(start, start + width) for j in range(ny)]


def _object_grasps(
    object_id: str,
    end_effectors: list[EndEffectorRecord],
    per_ee: int,
    density: float,
    rng: np.random.Generator,
) -> list[GraspRecord]:
    ids = [[f"{object_id}.{e.id}.g{n}" for n in range(per_ee)] for e in end_effectors]
    grasps = []
    for k, ee in enumerate(end_effectors):
        targets = [
            gid
            for m, other in enumerate(end_effectors)
            if m != k and (ee.movable or other.movable)
            for gid in ids[m]
        ]
        for n in range(per_ee):
            chosen = np.nonzero(rng.random(len(targets)) < density)[0]
            with_cost = rng.random(chosen.size) < 0.3
            costs = np.where(with_cost, np.round(rng.random(chosen.size), 3), 0.0)
            transitions = [
                TransitionRecord(to=targets[c], cost=float(cost))
                for c, cost in zip(chosen.tolist(), costs.tolist(), strict=True)
            ]
            grasps.append(
                GraspRecord(
                    id=ids[k][n],
                    object=object_id,
                    end_effector=ee.id,
                    name=f"{ee.id} grasp {n}",
                    transitions=transitions,
                    quality=float(np.round(rng.uniform(0.5, 1.0), 3)),
                    **(_hand_geometry(rng) if ee.movable else _resting_geometry(rng)),
                )
            )
    return grasps


def _quaternion_z_towards(direction: np.ndarray) -> tuple[float, float, float, float]:
    """A unit quaternion (w, x, y, z) turning +z onto the unit vector ``direction``."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, direction)
    s, c = np.linalg.norm(axis), float(np.dot(z, direction))
    if s < 1e-9:
        return (1.0, 0.0, 0.0, 0.0) if c > 0 else (0.0, 1.0, 0.0, 0.0)
    half = math.atan2(s, c) / 2
    axis = axis / s * math.sin(half)
    return (math.cos(half), float(axis[0]), float(axis[1]), float(axis[2]))


def _hand_geometry(rng: np.random.Generator) -> dict[str, object]:
    """Approach along a random direction onto the cylinder, pre-grasp then grasp."""
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    q = _quaternion_z_towards(-direction)  # the hand's z axis points at the object
    pre, grasp = direction * 0.2, direction * (RADIUS + 0.03)
    w, x, y, z = q
    inverse = (w, -x, -y, -z)
    # Object in hand = inverse of hand in object: the object lies along the hand's +z.
    object_in_hand = Pose(
        position=(0.0, 0.0, float(np.linalg.norm(grasp))), quaternion_wxyz=inverse
    )
    return {
        "approach": [
            Pose(position=tuple(float(v) for v in pre), quaternion_wxyz=q),
            Pose(position=tuple(float(v) for v in grasp), quaternion_wxyz=q),
        ],
        "object_in_end_effector": object_in_hand,
        "hand": [0.0, 0.5, 1.0],
    }


def _resting_geometry(rng: np.random.Generator) -> dict[str, object]:
    """A resting pose on the surface: upright, upside down or lying, turned about z."""
    kind = int(rng.integers(3))
    yaw = float(rng.uniform(-math.pi, math.pi))
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    if kind == 0:
        q, height = (cy, 0.0, 0.0, sy), HEIGHT / 2
    elif kind == 1:
        q, height = (0.0, cy, sy, 0.0), HEIGHT / 2  # yaw * (pi about x)
    else:
        h = math.sqrt(0.5)
        q, height = (h * cy, h * cy, h * sy, h * sy), RADIUS  # yaw * (pi/2 about x)
    return {"object_in_end_effector": Pose(position=(0.0, 0.0, height), quaternion_wxyz=q)}
