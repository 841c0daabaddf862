"""The planner's composition root inside the service: a database file and a scene name in,
a :class:`~baton.service.planner.Planner` with its geometric stage injected out.

The facade (``planner.py``) and the geometric stage (``geometric/stage.py``) do not import
each other; this module wires them, for ``baton serve`` (the node's planner factory) and
``baton plan --db``.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from pathlib import Path

from baton.schemas.costs import CostModel
from baton.schemas.database import Database
from baton.schemas.errors import SceneMismatch
from baton.service.database import load_database
from baton.service.geometric.settings import GeometricSettings
from baton.service.planner import Planner

__all__ = ["build_planner", "planner_factory"]


def build_planner(
    db_path: Path | str,
    scene: str | None,
    geometric: GeometricSettings | None = None,
    costs: CostModel | None = None,
    *,
    scene_of_database: bool = False,
    warm: bool = True,
) -> Planner:
    """Load the database; with a ``scene``, build the geometric stage for it (``geometric``
    settings: motion planner, budgets, margins, backtracking rounds). ``costs``: the
    service's cost model, over the database's own ``costs`` field by field.
    ``scene_of_database``: with no ``scene``, the one the database was derived from (its
    ``derived.scene``, a shipped scene), else ``DEFAULT_SCENE``. ``warm``: as
    :class:`Planner`'s (False for a process that plans once)."""
    geometric = geometric or GeometricSettings()
    loaded = load_database(Path(db_path))
    if scene is None and scene_of_database:
        scene = default_scene(loaded.db, db_path)
    cartesian = None
    if scene is not None:
        from baton.service.geometric.stage import build_cartesian_stage

        cartesian = build_cartesian_stage(loaded.db, scene, geometric)
    return Planner(
        loaded.db,
        version=loaded.version,
        path=loaded.path,
        cartesian=cartesian,
        max_rounds=geometric.max_rounds,
        costs=costs,
        warm=warm,
    )


def default_scene(db: Database, where: Path | str) -> str:
    """The scene a database was derived from when it is a shipped one; ``DEFAULT_SCENE`` for
    a database with no derived header; a SceneMismatch for one derived from a user's scene,
    whose folder the header does not record."""
    from baton.scenes.loader import available_scenes
    from baton.settings import DEFAULT_SCENE

    named = db.derived.scene if db.derived is not None else None
    if named is None:
        return DEFAULT_SCENE
    if named not in available_scenes():
        raise SceneMismatch(
            f"database {where} was derived from scene {named!r}, which is not a shipped scene; "
            f"give its folder with --scene (shipped: {', '.join(available_scenes())})"
        )
    return named


def planner_factory(
    geometric: GeometricSettings | None = None, costs: CostModel | None = None
) -> Callable[[Path, str | None], Planner]:
    """A node's planner factory ``(path, scene) -> Planner`` with these geometric settings
    and cost model."""
    return partial(build_planner, geometric=geometric, costs=costs)
