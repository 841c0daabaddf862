"""``baton demo``: the paper's experiments, end to end, on the embedded defaults."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "demo",
        help="run the paper's experiments (planner on the Vito cylinder database)",
        description="Plans the paper's experiment 1 (aerial handoff) and 2 (table as support).",
    )
    p.add_argument("--db", default=None, help="database (default: databases/vito_cylinder.yaml)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON document")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from clients.cli.demo_runner import run_demo

    return run_demo(args)
