"""The ``baton`` command: the composition root of Baton.

Each subcommand lives in its own module under ``baton/cli/commands/`` and exposes
``register(subparsers)``, which adds its parser and sets ``func`` (taking the parsed
arguments, returning the exit code). Modules are discovered here, so adding a command
touches no shared file; they import their heavy dependencies inside ``func`` only, so
``baton`` starts fast.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import pkgutil
import sys
from collections.abc import Sequence

from baton import package_version
from baton.cli import commands
from baton.cli.environment import warn_unknown_variables
from baton.cli.log_format import SafeFormatter
from baton.schemas.errors import REQUEST_ERROR_CODES, BatonError, DatabaseError, SceneError
from baton.settings import SettingsError

log = logging.getLogger("baton")

EXIT_BROKEN_PIPE = 141
"""What a shell reports for a command its pipe's reader closed on (128 + SIGPIPE)."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="baton",
        description="Plan how a robot with several hands moves an object: picks, places, handoffs.",
    )
    parser.add_argument("--version", action="version", version=f"baton {package_version()}")
    parser.add_argument(
        "--log-level",
        default="WARNING",
        choices=["DEBUG", "INFO", "WARNING", "ERROR"],
        help="logging level on stderr (default: WARNING)",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(sub)
    return parser


POSE_OPTIONS = ("--start-pose", "--target-pose")
"""Options whose value is a list of numbers, which may start with a minus sign."""


def _attach_negative_values(argv: Sequence[str]) -> list[str]:
    """``--target-pose -0.3,0,0.8`` as ``--target-pose=-0.3,0,0.8``: argparse takes a value
    that starts with '-' for an option unless it is one plain negative number."""
    out: list[str] = []
    tokens = list(argv)
    i = 0
    while i < len(tokens):
        token = tokens[i]
        following = tokens[i + 1] if i + 1 < len(tokens) else ""
        if (
            token in POSE_OPTIONS
            and len(following) > 1
            and following[0] == "-"
            and following[1] in "0123456789."
        ):
            out.append(f"{token}={following}")
            i += 2
            continue
        out.append(token)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_attach_negative_values(sys.argv[1:] if argv is None else argv))
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(SafeFormatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    logging.basicConfig(level=getattr(logging, args.log_level), handlers=[handler])
    warn_unknown_variables(os.environ)
    try:
        return int(args.func(args))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # The reader went away (``baton ... | head``): stop quietly, as a piped tool does.
        # Python would flush stdout again at exit and print a traceback: point it at null.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except BatonError as exc:
        # A domain error is the user's to read, in one line: never a traceback.
        print(f"baton {args.command}: error: {exc.message}", file=sys.stderr)
        user_error = isinstance(exc, DatabaseError | SceneError | SettingsError)
        return 2 if user_error or exc.code in REQUEST_ERROR_CODES else 1


if __name__ == "__main__":
    sys.exit(main())
