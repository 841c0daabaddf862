"""The ``--costs`` option of ``baton plan`` and ``baton serve``: ``NAME=VALUE,...`` or a
YAML file holding a mapping of the same names."""

from __future__ import annotations

import argparse
from pathlib import Path

from baton.schemas.costs import CostModel, CostsError, costs_from_mapping, parse_costs

COSTS_HELP = (
    "cost model: NAME=VALUE,... (move, transition, quality_weight or quality; e.g. "
    "quality=0.5,move=1) or a YAML file of the same names; over the database's costs, "
    "field by field"
)


def costs_value(text: str) -> CostModel:
    """An argparse ``type``: the text's cost model (a file when it names one)."""
    path = Path(text)
    try:
        if "=" not in text and path.suffix in {".yaml", ".yml", ".json"}:
            return _from_file(path)
        return parse_costs(text, where=repr(text))  # argparse names the option
    except CostsError as exc:
        raise argparse.ArgumentTypeError(exc.message) from None


def quality_weight_value(text: str) -> float:
    """An argparse ``type`` for ``--quality-weight W``: a cost as ``--costs`` takes one
    (finite, in [0, 1e9]), refused with the value given."""
    try:
        model = parse_costs(f"quality_weight={text}", where=repr(text))
    except CostsError as exc:
        raise argparse.ArgumentTypeError(exc.message) from None
    return model.quality_weight


def _from_file(path: Path) -> CostModel:
    # the database's loader (duplicate keys refused), imported only when a file is given:
    # every ``baton`` command registers this option at start-up
    from baton.service.database.yaml_loader import YamlSyntaxError, parse_yaml

    where = f"file {path}"
    try:
        parsed = parse_yaml(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CostsError(f"{where}: cannot read it ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise CostsError(f"{where}: not UTF-8 text") from None
    except YamlSyntaxError as exc:  # one line, as every CLI error
        at = f" line {exc.line}" if exc.line else ""
        raise CostsError(f"{where}{at}: {' '.join(exc.message.split())}") from None
    if parsed.problems:  # a duplicate key, a tag, a non-finite number: the first one
        problem = parsed.problems[0]
        raise CostsError(f"{where} line {problem.line}: {problem.message}")
    data = parsed.data
    if isinstance(data, dict) and set(data) == {"costs"} and isinstance(data["costs"], dict):
        data = data["costs"]  # a database-style ``costs:`` section
    if not isinstance(data, dict) or not data:
        raise CostsError(
            f"{where}: must hold a mapping of cost names to numbers, e.g. quality: 0.5"
        )
    return costs_from_mapping(data, where=where)


def add_costs_argument(parser: argparse.ArgumentParser | argparse._ArgumentGroup) -> None:
    parser.add_argument("--costs", type=costs_value, default=None, metavar="NAME=V,...|FILE",
                        help=COSTS_HELP)  # fmt: skip
