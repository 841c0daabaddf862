"""``baton schemas export``: write the JSON Schemas of Baton's messages."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("schemas", help="export the JSON Schemas of Baton's messages")
    p.add_argument("action", choices=["export"])
    p.add_argument("-o", "--out", default=None, help="folder (default: schemas/json)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baton.schemas.export import DEFAULT_DIR, export

    for path in export(Path(args.out) if args.out else DEFAULT_DIR):
        print(path)
    return 0
