"""The demo's experiments: a scene's named experiments (``baton/scenes/<scene>/demo.yaml``,
see ``baton.demo.scene_demo``) and random start/target pairs on any scene.

The paper's two experiments (Sec. VI-B) are the Vito scene's demo file
(``baton/scenes/vito/demo.yaml``) on ``databases/vito_cylinder.yaml``: experiment 1 moves the
upright cylinder from the right workspace to the left one (an aerial handoff), experiment 2
the lying cylinder (the table as temporary support).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from baton.databases import shipped_database
from baton.demo.experiment import Experiment
from baton.demo.resting import RestingPlaces
from baton.demo.scene_demo import load_scene_demo

__all__ = [
    "DEFAULT_DATABASE_NAME",
    "Experiment",
    "default_database",
    "paper_experiments",
    "random_pair",
]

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


def random_pair(rng: np.random.Generator, places: RestingPlaces, *, index: int) -> Experiment:
    """A random start/target pair: the object resting the same way (one of its placements,
    on that placement's surface) in two different workspaces of that surface (within one
    workspace start and target are the same semantic state, and the method, like the
    paper's, has nothing to plan)."""
    placement = places.placements[int(rng.integers(len(places.placements)))]
    workspaces = placement.workspaces
    a, b = rng.choice(len(workspaces), size=2, replace=False)
    start = places.sample(rng, placement, workspaces[int(a)])
    target = places.sample(rng, placement, workspaces[int(b)])
    return Experiment(
        name=f"trial-{index}",
        description=(
            f"random {placement.grasp} pair, {workspaces[int(a)].id} -> {workspaces[int(b)].id}"
        ),
        object=places.object,
        start_pose=start,
        target_pose=target,
    )
