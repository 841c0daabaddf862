"""Database derivation (``baton db derive``): grasps, placements, workspaces, reachability
and transitions of a scene's objects, from the MJCF and the scene binding.

Each stage reads and returns a :class:`~baton.schemas.database.Database`, so the CLI can
write YAML between stages; :func:`baton.derive.pipeline.derive` runs them all.
"""
