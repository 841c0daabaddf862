"""The demo's experiments: a scene's named experiments (``baton/scenes/<scene>/demo.yaml``,
see ``baton.demo.scene_demo``) and random start/target pairs on any scene.

The paper's two experiments (Sec. VI-B) are the Vito scene's demo file
(``baton/scenes/vito/demo.yaml``) on ``databases/vito_cylinder.yaml``: experiment 1 moves the
upright cylinder from the right workspace to the left one (an aerial handoff), experiment 2
the lying cylinder (the table as temporary support).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from baton.databases import shipped_database
from baton.demo.experiment import Experiment
from baton.demo.resting import RestingPlaces
from baton.demo.scene_demo import load_scene_demo
from baton.schemas.errors import DemoError
from baton.service.semantic.localize import Tolerances

__all__ = [
    "DEFAULT_DATABASE_NAME",
    "Experiment",
    "default_database",
    "paper_experiments",
    "random_pair",
]

SAME_PLACE_M = Tolerances().height
"""A target drawn this close to its start in the start's state is the same place (the
planner's localisation tolerance, 3 cm: a cylinder turned about its axis there is where it
was, and its plan empty), and is drawn again."""
SAME_PLACE_REDRAWS = 20

DEFAULT_DATABASE_NAME = "vito_cylinder"
"""The shipped database of the paper's experiments (``baton/databases/vito_cylinder.yaml``)."""
PAPER_SCENE = "vito"
"""The scene whose demo file holds the paper's experiments."""


def default_database() -> Path:
    """The path of the experiments' database inside the installed package."""
    return shipped_database(DEFAULT_DATABASE_NAME)


def paper_experiments() -> list[Experiment]:
    """The paper's two experiments, from ``baton/scenes/vito/demo.yaml``."""
    return list(load_scene_demo(PAPER_SCENE).experiments)


def random_pair(
    rng: np.random.Generator, places: RestingPlaces, *, index: int, same_face: bool = True
) -> Experiment:
    """A random start/target pair of resting poses (``places``: the database's placements,
    each on its surface).

    ``same_face``: the object rests the same way at both ends (one placement) in two
    different workspaces of its surface (within one workspace start and target would be the
    same semantic state); otherwise each end draws its own placement and workspace, so the
    object may have to be turned onto another face, or moved to another surface, and when
    both draws are one state the object still moves within it."""
    if same_face:
        pool = [p for p in places.placements if len(p.workspaces) >= 2]
        if not pool:
            raise DemoError(
                f"object {places.object!r} rests on no surface with two workspaces: pairs of "
                "one face (--faces same) need two; --faces any draws each end on its own"
            )
        start_placement = pool[int(rng.integers(len(pool)))]
        target_placement = start_placement
        a, b = rng.choice(len(start_placement.workspaces), size=2, replace=False)
    else:
        start_placement = places.placements[int(rng.integers(len(places.placements)))]
        target_placement = places.placements[int(rng.integers(len(places.placements)))]
        a = rng.integers(len(start_placement.workspaces))
        b = rng.integers(len(target_placement.workspaces))
    ws_a, ws_b = start_placement.workspaces[int(a)], target_placement.workspaces[int(b)]
    start = places.sample(rng, start_placement, ws_a)
    target = places.sample(rng, target_placement, ws_b)
    for _ in range(SAME_PLACE_REDRAWS):  # one state, a few cm apart: no pair, nothing to do
        apart = math.dist(start.position, target.position) > SAME_PLACE_M
        if apart or start_placement is not target_placement or ws_a is not ws_b:
            break
        target = places.sample(rng, target_placement, ws_b)
    if start_placement is target_placement:
        description = f"random {start_placement.grasp} pair, {ws_a.id} -> {ws_b.id}"
    else:
        description = (
            f"random pair, {start_placement.grasp} in {ws_a.id} -> "
            f"{target_placement.grasp} in {ws_b.id}"
        )
    return Experiment(
        name=f"trial-{index}",
        description=description,
        object=places.object,
        start_pose=start,
        target_pose=target,
    )
