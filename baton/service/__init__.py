"""Baton's planner: database, semantic graph and search, geometric planning, Zenoh node."""

__version__ = "0.1.0"
