"""Read one YAML file into a schema model, with errors that name the file, the line or the
fields at fault, and never the file's contents (scene bindings, demo files)."""

from __future__ import annotations

from pathlib import Path
from typing import TypeVar

import pydantic
import yaml

from baton.schemas.errors import BatonError

M = TypeVar("M", bound=pydantic.BaseModel)

_SHOWN_FAULTS = 5


def load_model_file(
    path: Path, cls: type[M], *, what: str, error: type[BatonError], root: str
) -> M:
    """``cls`` validated from the YAML file at ``path``; ``error`` (a BatonError class) for
    an unreadable file, invalid YAML (with its line) or invalid fields (the first few, by
    their dotted location; ``root`` names the whole document)."""
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
        return cls.model_validate(raw)
    except OSError as exc:
        raise error(f"cannot read {what} {path}: {exc.strerror}") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise error(f"{what} {path} is not valid YAML{where}") from exc
    except pydantic.ValidationError as exc:
        faults = "; ".join(
            f"{'.'.join(str(p) for p in e['loc']) or root}: {e['msg']}"
            for e in exc.errors(include_input=False)[:_SHOWN_FAULTS]
        )
        raise error(f"invalid {what} {path}: {faults}") from exc
