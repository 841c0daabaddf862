"""The grasp databases shipped with Baton (package data), found by name.

``vito_cylinder`` (or ``vito_cylinder.yaml``) names ``baton/databases/vito_cylinder.yaml``
inside the installed package, wherever the working directory is. A path that exists always
wins, so a user's own ``--db`` works relative to the working directory as usual.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["resolve_database_path", "shipped_database", "shipped_databases"]

_SUFFIX = ".yaml"


def _folder() -> Path:
    return Path(str(files(__name__)))


def shipped_databases() -> list[str]:
    """Names of the databases shipped in the package, sorted."""
    return sorted(p.stem for p in _folder().glob(f"*{_SUFFIX}"))


def shipped_database(name: str) -> Path:
    """The path of the shipped database ``name`` (with or without ``.yaml``).

    Raises ``KeyError`` listing the shipped names when there is none of that name.
    """
    stem = name[: -len(_SUFFIX)] if name.endswith(_SUFFIX) else name
    path = _folder() / f"{stem}{_SUFFIX}"
    if "/" in name or "\\" in name or not path.is_file():
        raise KeyError(f"no shipped database {name!r}; shipped: {', '.join(shipped_databases())}")
    return path


def resolve_database_path(path: Path | str) -> Path:
    """``path`` itself when it exists (or names a folder); else the shipped database of that
    bare name; else ``path`` unchanged (its reader reports the missing file)."""
    candidate = Path(path)
    if candidate.exists() or len(candidate.parts) != 1:
        return candidate
    try:
        return shipped_database(str(path))
    except KeyError:
        return candidate
