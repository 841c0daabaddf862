"""``baton db``: import, export, check, synthesise and draw grasp databases.

Exit codes: 0 ok, 2 invalid input (a bad or invalid database file, every problem printed
to stderr as ``FILE:LINE: record ...: message``), 1 any other failure.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from baton.cli.derive_cli import register_derive

EXIT_OK, EXIT_FAILURE, EXIT_INVALID = 0, 1, 2


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "db",
        help="grasp databases: import YAML to SQLite, export, check, synthesise, draw the graph",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="db_command", metavar="SUBCOMMAND", required=True)

    p = sub.add_parser("import", help="compile a YAML database into SQLite (all or nothing)")
    p.add_argument("source", type=Path, help="the YAML database (DB.yaml)")
    p.add_argument("-o", "--output", type=Path, required=True, help="the SQLite file (DB.db)")
    p.set_defaults(func=_guarded(_import))

    p = sub.add_parser("export", help="write a database (SQLite or YAML) as YAML")
    p.add_argument("source", type=Path, help="DB.db or DB.yaml")
    p.add_argument("-o", "--output", type=Path, help="the YAML file (default: stdout)")
    p.set_defaults(func=_guarded(_export))

    p = sub.add_parser("check", help="validate a database and print what it holds")
    p.add_argument("source", type=Path, help="DB.yaml or DB.db")
    p.set_defaults(func=_guarded(_check))

    p = sub.add_parser("synth", help="write a synthetic database (benchmarks, scaling tests)")
    p.add_argument("--arms", type=int, default=2, help="movable end-effectors (default 2)")
    p.add_argument("--surfaces", type=int, default=1, help="non-movable ones (default 1)")
    p.add_argument("--grid", type=int, nargs=2, default=(3, 1), metavar=("NX", "NY"))
    p.add_argument("--grasps", type=int, default=3, help="grasps per end-effector and object")
    p.add_argument("--density", type=float, default=0.5, help="transition probability")
    p.add_argument("--objects", type=int, default=1)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("-o", "--output", type=Path, required=True, help="FILE.yaml or FILE.db")
    p.set_defaults(func=_guarded(_synth))

    p = sub.add_parser("graph", help="draw an object's state graph (like the paper's Fig. 5)")
    p.add_argument("source", type=Path, help="DB.yaml or DB.db")
    p.add_argument("--object", required=True, help="object id")
    p.add_argument("-o", "--output", type=Path, required=True, help="graph.svg, .png, .pdf or .dot")
    p.add_argument("--plan-from", metavar="E:G:W", help="highlight the cheapest plan from here")
    p.add_argument("--plan-to", metavar="E:G:W", help="... to here")
    p.add_argument("--max-nodes", type=int, default=2000, help="refuse larger graphs")
    p.set_defaults(func=_guarded(_graph))
    register_derive(sub, _guarded)  # baton/cli/derive_cli.py


def _guarded(command: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """Run ``command``, turning Baton errors into exit 2 (input) or 1 (other failures)."""

    def run(args: argparse.Namespace) -> int:
        from baton.schemas.errors import REQUEST_ERROR_CODES, BatonError, DatabaseError, SceneError

        said = f"baton db {getattr(args, 'db_command', None) or ''}".rstrip() + ": error:"
        try:
            return command(args)
        except (DatabaseError, SceneError) as exc:
            print(f"{said} {exc}", file=sys.stderr)
            return EXIT_INVALID
        except BatonError as exc:
            print(f"{said} {exc}", file=sys.stderr)
            return EXIT_INVALID if exc.code in REQUEST_ERROR_CODES else EXIT_FAILURE
        except BrokenPipeError:
            raise  # the reader went away: main() stops quietly
        except OSError as exc:
            print(f"{said} {exc}", file=sys.stderr)
            return EXIT_FAILURE

    return run


def _import(args: argparse.Namespace) -> int:
    from baton.service.database import compile_database

    db = compile_database(args.source, args.output)
    print(f"wrote {args.output}: {_one_line(db)}")
    return EXIT_OK


def _export(args: argparse.Namespace) -> int:
    from baton.schemas.errors import DatabaseError
    from baton.service.database import YAML_SUFFIXES, dump_yaml, read_database
    from baton.service.database.atomic import write_bytes_atomically

    to_file = args.output is not None and str(args.output) != "-"
    if to_file and Path(args.output).suffix.lower() not in YAML_SUFFIXES:
        raise DatabaseError(
            f"{args.output}: the output of db export is YAML ({', '.join(YAML_SUFFIXES)}, or - "
            "for stdout); db import writes SQLite"
        )
    db = read_database(args.source)
    text = dump_yaml(db)
    if args.output is None or str(args.output) == "-":
        sys.stdout.write(text)
    else:
        write_bytes_atomically(args.output, text.encode("utf-8"))
        print(f"wrote {args.output}")
        _mesh_notes(db, Path(args.source), Path(args.output))
    return EXIT_OK


def _mesh_notes(db: Any, source: Path, output: Path) -> None:
    """Mesh paths are relative to the YAML file: an export elsewhere needs its meshes there."""
    folder = output.resolve().parent
    for obj in db.objects:
        path = getattr(obj.shape, "path", None)
        if path is None or (folder / path).is_file():
            continue
        print(
            f"note: object {obj.id!r} is the mesh {path!r}, relative to the YAML file: copy it "
            f"to {folder / path} before importing {output}",
            file=sys.stderr,
        )


def _check(args: argparse.Namespace) -> int:
    from baton.service.database import load_database
    from baton.service.database.stats import database_counts

    loaded = load_database(args.source)
    db = loaded.db
    counts = database_counts(db)
    print(f"{args.source}: ok, database {db.name!r} (version {loaded.version[:12]})")
    print(
        f"  objects {counts.objects}, end-effectors {counts.end_effectors}, "
        f"workspaces {counts.workspaces}, grasps {counts.grasps}, "
        f"transitions {counts.transitions}, reachability {counts.reachability}, "
        f"adjacent pairs {counts.adjacent_pairs}"
    )
    for g in counts.graphs:
        print(
            f"  object {g.object_id}: {g.grasps} grasps, {g.states} states, {g.arcs} arcs "
            f"({g.move_arcs} move, {g.transition_arcs} transition)"
        )
    return EXIT_OK


def _synth(args: argparse.Namespace) -> int:
    from baton.cli.progress import progress
    from baton.schemas.errors import DatabaseError
    from baton.service.database import SQLITE_SUFFIXES, YAML_SUFFIXES, dump_yaml, write_sqlite
    from baton.service.database.atomic import write_bytes_atomically
    from baton.service.database.synth import synthesize

    suffix = args.output.suffix.lower()
    if suffix not in SQLITE_SUFFIXES + YAML_SUFFIXES:
        allowed = ", ".join(SQLITE_SUFFIXES + YAML_SUFFIXES)
        raise DatabaseError(f"{args.output}: unknown database file type; allowed: {allowed}")
    with progress("baton db synth", 2) as bar:
        try:
            db = synthesize(
                args.arms,
                args.surfaces,
                tuple(args.grid),
                args.grasps,
                args.density,
                args.seed,
                objects=args.objects,
            )
        except ValueError as exc:
            raise DatabaseError(f"cannot synthesise: {exc}") from None
        bar.advance(1, f"synthesised {len(db.grasps)} grasps; writing {args.output}")
        if suffix in SQLITE_SUFFIXES:
            write_sqlite(db, args.output)
        else:
            write_bytes_atomically(args.output, dump_yaml(db).encode("utf-8"))
        bar.advance(1, "written")
    print(f"wrote {args.output}: {_one_line(db)}")
    return EXIT_OK


def _graph(args: argparse.Namespace) -> int:
    from baton.cli.graph_picture import draw_state_graph

    return draw_state_graph(args)


def _one_line(db: Any) -> str:
    transitions = sum(len(g.transitions) for g in db.grasps)
    return (
        f"{len(db.objects)} objects, {len(db.end_effectors)} end-effectors, "
        f"{len(db.workspaces)} workspaces, {len(db.grasps)} grasps, {transitions} transitions"
    )
