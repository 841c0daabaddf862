"""Baton: planning how a robot with several hands moves an object (picks, places, handoffs).

Processes and their packages: ``baton.service`` (the planner, ``baton serve``),
``baton.executor`` (MuJoCo, ``baton execute``), ``baton.viewer`` (Rerun, ``baton viewer``),
``baton.cli`` (the ``baton`` command, the composition root) and ``baton.client`` (the Python
client of a planner). Shared below them: ``baton.schemas`` (every message and record) and
``baton.scenes`` / ``baton.databases`` (shipped data, found by name).
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version
from typing import Any

__all__ = ["package_version"]


def package_version() -> str:
    """The installed distribution's version (one source: the package metadata)."""
    try:
        return version("baton")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


def __getattr__(name: str) -> Any:
    if name == "__version__":
        return package_version()
    raise AttributeError(f"module 'baton' has no attribute {name!r}")
