"""A scene's demo experiments: ``baton/scenes/<scene>/demo.yaml``.

```yaml
database: vito_pair          # a shipped database name, or a path relative to this file
experiments:
  - name: experiment-1
    description: "upright cylinder from A's outer hand to B's outer hand"
    object: cylinder
    start:  {position: [0.6, -1.0, 0.8], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.6, 1.0, 0.8], quaternion_wxyz: [1, 0, 0, 0]}
```

``baton demo --scene S`` runs S's experiments on this database (``baton/demo/scene_demo.py``
loads the file and checks it against the scene and the database).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field, StringConstraints, model_validator

from baton.schemas.common import Id, Pose, Strict

__all__ = ["DemoExperiment", "DemoFile"]

Text = Annotated[str, StringConstraints(min_length=1, max_length=500, strip_whitespace=True)]


class DemoExperiment(Strict):
    """One experiment: move ``object`` from its ``start`` pose to its ``target`` pose."""

    name: Id
    description: Text
    object: Id
    start: Pose
    target: Pose


class DemoFile(Strict):
    """A scene's demo file: its default database and its experiments, run in this order."""

    database: Annotated[str, StringConstraints(min_length=1, max_length=1000)]
    """A shipped database name (``vito_cylinder``) or a path relative to the demo file."""
    experiments: Annotated[list[DemoExperiment], Field(min_length=1, max_length=100)]

    @model_validator(mode="after")
    def _unique_names(self) -> DemoFile:
        seen: set[str] = set()
        for e in self.experiments:
            if e.name in seen:
                raise ValueError(f"experiment name {e.name!r} appears twice; names are unique")
            seen.add(e.name)
        return self
