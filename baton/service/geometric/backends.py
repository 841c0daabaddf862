"""The collision backends by name: a module of its own, so that settings can name them
without loading MuJoCo, FCL or the scenes (a semantic-only ``baton plan`` never needs them)."""

from __future__ import annotations

from typing import Literal

CollisionBackend = Literal["mujoco", "fcl"]
"""How ``is_valid`` decides: MuJoCo's ``mj_collision`` (fast, margins as true distances) or
python-fcl's inflated primitives (``tests/benchmarks/bench_collision.py`` compares them)."""
COLLISION_BACKENDS: tuple[CollisionBackend, ...] = ("mujoco", "fcl")
