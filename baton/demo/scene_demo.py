"""Load a scene's demo experiments, ``baton/scenes/<scene>/demo.yaml`` (``baton.schemas.demo``).

``load_scene_demo("vito_pair")`` reads the file next to the scene's binding, resolves its
database (a shipped name, or a path relative to the demo file) and checks every experiment
against the database: its object must be one of the database's objects. A missing or
malformed file, an unknown database or object is a :class:`DemoError` naming the file, the
field and what is allowed.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from baton.databases import shipped_database, shipped_databases
from baton.demo.experiment import Experiment
from baton.scenes.loader import available_scenes, load_scene
from baton.schemas.database import Database
from baton.schemas.demo import DemoFile
from baton.schemas.errors import DemoError
from baton.schemas.yaml_file import load_model_file

__all__ = ["DEMO_FILE", "SceneDemo", "load_scene_demo", "scenes_with_demos"]

DEMO_FILE = "demo.yaml"


@dataclass(frozen=True)
class SceneDemo:
    """A scene's demo: where it was read, its database's path and its experiments."""

    scene: str
    path: Path
    database: Path
    experiments: tuple[Experiment, ...]

    def check_objects(self, db: Database) -> None:
        """DemoError unless every experiment's object is an object of ``db``."""
        objects = sorted(o.id for o in db.objects)
        for e in self.experiments:
            if e.object not in objects:
                raise DemoError(
                    f"{self.path}: experiment {e.name!r} moves object {e.object!r}, which "
                    f"database {db.name!r} does not have; its objects: {', '.join(objects)}"
                )


def scenes_with_demos() -> list[str]:
    """The shipped scenes that have a demo file."""
    return [s for s in available_scenes() if (load_scene(s).directory / DEMO_FILE).is_file()]


def _resolve_database(value: str, path: Path) -> Path:
    relative = path.parent / value
    if relative.is_file():
        return relative
    try:
        return shipped_database(value)
    except KeyError:
        raise DemoError(
            f"{path}: database {value!r} is neither a shipped database nor a file relative to "
            f"the demo file; shipped: {', '.join(shipped_databases())}"
        ) from None


def parse_demo_file(path: Path) -> DemoFile:
    """Read and validate one demo file (DemoError naming the fields at fault)."""
    return load_model_file(path, DemoFile, what="demo file", error=DemoError, root="file")


def load_scene_demo(scene: str | Path, *, database: Path | None = None) -> SceneDemo:
    """The demo of a scene (a shipped name or a folder): DemoError if it has none.
    ``database``: the database to run its experiments on instead of the one the file names
    (which then need not exist)."""
    loaded = load_scene(scene)
    path = loaded.directory / DEMO_FILE
    if not path.is_file():
        raise DemoError(
            f"scene {loaded.name!r} has no {DEMO_FILE} (looked for {path}); give --db with "
            "--start-pose/--target-pose or --trials, or use a scene with a demo: "
            f"{', '.join(scenes_with_demos()) or 'none'}"
        )
    demo = parse_demo_file(path)
    experiments = tuple(
        Experiment(e.name, e.description, e.object, e.start, e.target) for e in demo.experiments
    )
    db = database if database is not None else _resolve_database(demo.database, path)
    return SceneDemo(loaded.name, path, db, experiments)
