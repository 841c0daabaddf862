"""``baton db derive``: derive a whole database from a scene, or one stage of it.

    baton db derive --scene vito -o vito.yaml              # every stage
    baton db derive grasps --scene vito -o 1.yaml          # the skeleton and the grasps
    baton db derive placements 1.yaml -o 2.yaml            # ... then stage by stage,
    baton db derive workspaces 2.yaml -o 3.yaml            # editing in between if wanted
    baton db derive reachability 3.yaml -o 4.yaml
    baton db derive transitions 4.yaml -o vito.yaml

Deterministic for a given ``--seed``; ``--jobs`` processes share the IK sampling. Progress
goes to stderr (a bar on a terminal, plain lines otherwise); the report of what was kept
and dropped, and why, to stdout (``--json`` for JSON). The output is written only when the
derivation completes (atomically); Ctrl-C stops it and writes nothing. Exit 0 on success,
2 for bad input (unknown scene or object, an unsupported shape, no grasp fits), 130 when
interrupted.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

STAGE_NAMES = ("grasps", "placements", "workspaces", "reachability", "transitions")


def _common(suppress: bool) -> argparse.ArgumentParser:
    """The options of ``derive`` and of each stage; ``suppress``: a stage's, which leave out
    what was not given after the stage's name (argparse would set a stage's defaults over
    options given before it: ``baton db derive --scene X grasps``)."""
    from baton.cli.costs_arg import costs_value

    common = argparse.ArgumentParser(add_help=False)

    def d(value: Any) -> Any:
        return argparse.SUPPRESS if suppress else value

    common.add_argument(
        "--scene", default=d(None), help="scene name or folder (stages: default the input's)"
    )
    common.add_argument("--seed", type=int, default=d(0), help="random seed (default 0)")
    common.add_argument(
        "--jobs",
        type=int,
        default=d(None),
        help="processes for the IK sampling (default: up to 2, the cores)",
    )
    common.add_argument(
        "--json", action="store_true", default=d(False), help="print the report as JSON"
    )
    common.add_argument(
        "-v", "--verbose", action="store_true", default=d(False), help="list kept items too"
    )
    common.add_argument(
        "-o", "--output", type=Path, default=d(None), help="the YAML file to write (required)"
    )
    common.add_argument(
        "--costs",
        type=costs_value,
        default=d(None),
        metavar="NAME=V,...|FILE",
        help="write this default cost model into the database's costs: section (e.g. "
        "quality=1: plans avoid low-quality grasps unless a request says otherwise)",
    )
    g = common.add_argument_group("grasps")
    g.add_argument(
        "--side-heights",
        type=int,
        default=d(3),
        help="side grasp heights of a cylinder (default 3; a box is grasped at its faces' centres)",
    )
    g.add_argument(
        "--box-positions",
        type=int,
        default=d(None),
        help="grasps along each face of a box (default 1: its centre; 3 leaves room beside a "
        "grasp for another hand's, for handoffs)",
    )
    g.add_argument(
        "--side-band", type=float, default=d(0.3), help="of a cylinder's half-height (default 0.3)"
    )
    g.add_argument(
        "--angles",
        type=int,
        default=d(1),
        help="side approach directions of a cylinder or a sphere (default 1; a box is approached "
        "from each face)",
    )
    g.add_argument(
        "--symmetric", type=int, default=d(1), help="copies about the z axis (default 1)"
    )
    g.add_argument("--pregrasp", type=float, default=d(0.12), help="pre-grasp distance, m")
    g.add_argument(
        "--mirror",
        default=d(None),
        metavar="FROM:TO",
        help="TO's grasps are FROM's mirrored about the plane bisecting the two hands at home",
    )
    w = common.add_argument_group("workspaces")
    w.add_argument("--cell", type=float, default=d(0.08), help="grid cell size, m (default 0.08)")
    w.add_argument("--height", type=float, default=d(0.6), help="workspace height band, m")
    w.add_argument("--cell-rotations", type=int, default=d(4), help="rotations per cell probe")
    w.add_argument("--min-cells", type=int, default=d(3), help="smallest region kept (cells)")
    r = common.add_argument_group("reachability and transitions")
    r.add_argument("--positions", type=int, default=d(6), help="object positions per cell")
    r.add_argument("--rotations", type=int, default=d(2), help="rotations per position")
    r.add_argument("--threshold", type=float, default=d(0.5), help="share of positions to keep")
    r.add_argument("--margin", type=float, default=d(0.01), help="gripper clearance kept, m")
    r.add_argument("--handoff-samples", type=int, default=d(3), help="poses per handoff cell")
    r.add_argument("--handoff-rotations", type=int, default=d(6), help="rotations per handoff pose")

    return common


def register_derive(sub: Any, guard: Callable[[Callable[[argparse.Namespace], int]], Any]) -> None:
    """Add ``derive`` (and its stage subcommands) to the ``baton db`` subparsers."""
    common = _common(suppress=False)
    p = sub.add_parser(
        "derive",
        parents=[common],
        help="derive a database from a scene: grasps, placements, workspaces, reachability, transitions",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--objects", nargs="+", metavar="ID", help="objects (default: every bound one)")
    p.add_argument("--name", help="database name (default: the output file's stem)")
    p.set_defaults(func=guard(_derive_all), stage=None)
    stages = p.add_subparsers(dest="stage", metavar="STAGE")
    staged = _common(suppress=True)
    for name in STAGE_NAMES:
        s = stages.add_parser(name, parents=[staged], help=f"run the {name} stage only")
        if name == "grasps":
            s.add_argument("source", type=Path, nargs="?", help="input YAML (default: the scene)")
            s.add_argument("--objects", nargs="+", metavar="ID", default=argparse.SUPPRESS)
            s.add_argument(
                "--name",
                default=argparse.SUPPRESS,
                help="database name (default: the output file's stem)",
            )
        else:
            s.add_argument("source", type=Path, help="the input YAML (the previous stage's)")
            s.add_argument(
                "--name",
                default=argparse.SUPPRESS,
                help="rename the database (default: the input's name)",
            )
        s.set_defaults(func=guard(_derive_stage), stage=name)


def _derive_all(args: argparse.Namespace) -> int:
    single_threaded_blas()
    from baton.derive.pipeline import derive

    def body(ctx: Any) -> Any:
        return derive(ctx, args.objects, args.name or _name(args.output))

    return _run(args, args.scene or "vito", body)


def _derive_stage(args: argparse.Namespace) -> int:
    single_threaded_blas()
    from baton.derive.pipeline import STAGES, start
    from baton.scenes.loader import available_scenes
    from baton.schemas.errors import DatabaseError, SceneError
    from baton.service.database import read_database

    source = None
    if args.source is not None:
        source = read_database(args.source)  # a file, or a shipped database by name
    scene = args.scene or (source.derived.scene if source and source.derived else None)
    if scene is None:
        raise DatabaseError(f"{args.source}: no derived header naming its scene; give --scene")
    if args.scene is None and scene not in available_scenes() and not Path(scene).exists():
        # the header records the binding's id, not where the user's scene folder is
        raise SceneError(
            f"{args.source} was derived from scene {scene!r}, which is not a shipped scene; "
            f"give its folder (or binding file) with --scene, as for the first stage; "
            f"shipped scenes: {', '.join(available_scenes()) or 'none'}"
        )

    def body(ctx: Any) -> Any:
        db = source
        if db is not None:
            ctx.scene.check_database(db)  # every end-effector and object bound, before any IK
        else:
            db = start(ctx, getattr(args, "objects", None), args.name or _name(args.output))
        out = STAGES[args.stage](ctx, db)
        if source is not None and args.name:
            out = out.model_copy(update={"name": args.name})
        return out

    return _run(args, scene, body)


def _contents(db: Any) -> str:
    """What a derived database holds, its transitions told apart: a pick and its place are
    one entry of the report, written both ways."""
    movable = {e.id: e.movable for e in db.end_effectors}
    of = {g.id: g.end_effector for g in db.grasps}
    handoffs = places = 0
    for g in db.grasps:
        for t in g.transitions:
            if movable.get(of[g.id]) and movable.get(of.get(t.to, "")):
                handoffs += 1
            else:
                places += 1
    total = handoffs + places
    split = (
        f" ({places // 2} picks and their places, each written both ways, {handoffs} handoffs)"
        if total
        else ""
    )
    return f"{len(db.grasps)} grasps, {total} transitions{split}, {len(db.workspaces)} workspaces"


def _name(path: Path) -> str:
    stem = "".join(c if c.isalnum() or c in "_.-" else "_" for c in path.stem)
    return stem if stem[:1].isalpha() else f"db_{stem}"


def default_jobs() -> int:
    """Both cores, up to two processes (measured with single-threaded BLAS, load average
    3.2 from other work on 2 cores: 8.5 s with two, 13.9 s with one)."""
    return max(1, min(2, os.cpu_count() or 1))


def single_threaded_blas() -> None:
    """IK solves small systems: threaded BLAS only adds contention (one process: 12.9 s
    instead of 17.4 s for the Vito derivation; two workers: 8.5 s instead of 19.7 s).
    Effective while numpy is not yet imported; spawned workers inherit it."""
    if "numpy" not in sys.modules:
        for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(name, "1")


def _run(args: argparse.Namespace, scene_name: str, body: Callable[[Any], Any]) -> int:
    from baton.derive.cells import CellPool
    from baton.derive.context import (
        DERIVE_IK,
        Context,
        HandoffParams,
        ReachParams,
        WorkspaceParams,
    )
    from baton.derive.grasps import GraspParams
    from baton.derive.report import Report
    from baton.scenes.loader import load_scene
    from baton.schemas.errors import SceneError
    from baton.service.database import dump_yaml, parse_database
    from baton.service.database.atomic import write_bytes_atomically

    if args.output is None:
        raise SceneError("give the output file: -o DB.yaml")
    if args.jobs is None:
        args.jobs = default_jobs()
    if args.jobs < 1:
        raise SceneError(f"--jobs must be at least 1, got {args.jobs}")
    if not args.output.parent.is_dir():
        raise SceneError(f"{args.output}: the folder {args.output.parent} does not exist")
    scene = load_scene(scene_name)
    grasp = GraspParams(
        side_heights=args.side_heights,
        side_band=args.side_band,
        box_positions=args.box_positions,
        angles=args.angles,
        symmetric=args.symmetric,
        pregrasp=args.pregrasp,
        mirror=args.mirror,
    )
    workspace = WorkspaceParams(
        cell=args.cell,
        height=args.height,
        rotations=args.cell_rotations,
        min_cells=args.min_cells,
    )
    reach = ReachParams(
        positions=args.positions,
        rotations=args.rotations,
        threshold=args.threshold,
        margin=args.margin,
    )
    handoff = HandoffParams(samples=args.handoff_samples, rotations=args.handoff_rotations)
    report = Report()
    started = time.perf_counter()
    try:
        with _Progress() as progress, CellPool(scene, DERIVE_IK, args.seed, args.jobs) as pool:
            ctx = Context(
                scene=scene,
                seed=args.seed,
                pool=pool,
                report=report,
                progress=progress,
                grasp=grasp,
                workspace=workspace,
                reach=reach,
                handoff=handoff,
            )
            db = body(ctx)
    except KeyboardInterrupt:
        print(f"interrupted: nothing written to {args.output}", file=sys.stderr)
        raise
    report.timings.setdefault("total", time.perf_counter() - started)
    if args.costs is not None:
        db = db.model_copy(update={"costs": args.costs})
    text = dump_yaml(db)
    parse_database(text, file=str(args.output))  # what we write reads back
    write_bytes_atomically(args.output, text.encode("utf-8"))
    if args.json:
        print(report.to_json())
    else:
        print(report.to_text(verbose=args.verbose))
        print(f"wrote {args.output}: {_contents(db)}")
    return 0


class _Progress:
    """Progress per stage on stderr: a tqdm bar on a terminal, plain lines otherwise."""

    def __init__(self) -> None:
        self._bars: dict[str, Any] = {}
        self._tty = sys.stderr.isatty()
        self._last: dict[str, int] = {}

    def __enter__(self) -> _Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        for bar in self._bars.values():
            bar.close()

    def __call__(self, stage: str, done: int, total: int) -> None:
        if self._tty:
            from tqdm import tqdm

            bar = self._bars.get(stage)
            if bar is None:
                bar = self._bars[stage] = tqdm(
                    total=total, desc=stage, unit="cell", file=sys.stderr
                )
            bar.update(done - bar.n)
            return
        step = max(1, total // 4)
        if done == total or done - self._last.get(stage, -step) >= step:
            self._last[stage] = done
            print(f"{stage}: {done}/{total} cells", file=sys.stderr, flush=True)
