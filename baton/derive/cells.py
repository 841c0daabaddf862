"""IK sampling cells and the process pool that runs them.

A cell is one (hand, grasp, placement, workspace) table-grasp survey or one (giver grasp,
receiver grasp, workspace) handoff survey, run by the planner's own
:class:`~baton.service.geometric.reachability.Reachability` (mink IK with FCL collision
checks). Each cell draws from its own generator seeded by (seed, the cell's key), so the
results do not depend on how the cells are spread over processes. With ``jobs > 1`` the
cells run in a spawn-context process pool whose workers load the scene once; a worker
ignores Ctrl-C, which the parent turns into cancelling every pending cell.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from baton.scenes.loader import Scene, load_scene
from baton.schemas.database import Database
from baton.service.geometric.collision import CollisionWorld
from baton.service.geometric.kinematics import IKSettings, IKSolution, IKSolver
from baton.service.geometric.reachability import Reachability

logger = logging.getLogger(__name__)

Progress = Callable[[str, int, int], None]
"""``progress(stage, done, total)``."""


@dataclass(frozen=True)
class TableCell:
    key: str
    db_json: str
    """A small database: the object, the end-effectors, the workspace, the hand grasp with
    a transition to the one placement."""
    hand: str
    grasp: str
    workspace: str
    positions: int
    rotations: int
    probe: bool = False
    """A quick probe (fewer IK seeds and iterations), for segmenting surfaces."""


@dataclass(frozen=True)
class HandoffCell:
    key: str
    db_json: str
    giver: str
    receiver: str
    workspace: str
    samples: int
    rotations: int


Cell = TableCell | HandoffCell


@dataclass(frozen=True)
class CellResult:
    key: str
    samples: int
    successes: int
    fraction: float
    """Table cells: mean over positions of the feasible share of rotations; handoffs:
    feasible samples over samples."""
    ik_solves: int


class CountingIK(IKSolver):
    """The planner's IK solver, counting its solves (for the IK-solves-per-second figure)."""

    def __init__(self, scene: Scene, settings: IKSettings | None = None) -> None:
        super().__init__(scene, settings)
        self.solves = 0

    def solve(self, *args: object, **kwargs: object) -> IKSolution:  # type: ignore[override]
        self.solves += 1
        return super().solve(*args, **kwargs)  # type: ignore[arg-type]


def cell_rng(seed: int, key: str) -> np.random.Generator:
    digest = hashlib.sha256(key.encode("utf-8")).digest()
    words = [int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4)]
    return np.random.default_rng(np.random.SeedSequence([seed, *words]))


PROBE_IK = IKSettings(seeds=2, max_iterations=30, near_seeds=0)
"""A survey explores: uniform seeds (a motion wants one near the arm; a probe does not)."""


class CellRunner:
    """Runs cells in this process, with one scene, IK solvers and collision world."""

    def __init__(self, scene: Scene, ik_settings: IKSettings, seed: int) -> None:
        self.scene = scene
        self.ik = CountingIK(scene, ik_settings)
        self.probe_ik = CountingIK(scene, PROBE_IK)
        self.world = CollisionWorld(scene)
        self.seed = seed

    def run(self, cell: Cell) -> CellResult:
        db = Database.model_validate_json(cell.db_json)
        ik = self.probe_ik if isinstance(cell, TableCell) and cell.probe else self.ik
        reach = Reachability(self.scene, db, ik=ik, world=self.world, object_id=db.objects[0].id)
        rng = cell_rng(self.seed, cell.key)
        before = ik.solves
        if isinstance(cell, TableCell):
            t = reach.table_grasp_cell(
                cell.hand,
                cell.grasp,
                cell.workspace,
                rng,
                positions=cell.positions,
                rotations=cell.rotations,
            )
            return CellResult(
                cell.key, t.positions, t.reachable, t.rotation_fraction, ik.solves - before
            )
        h = reach.handoff_cell(
            cell.giver,
            cell.receiver,
            cell.workspace,
            rng,
            samples=cell.samples,
            rotations=cell.rotations,
        )
        return CellResult(cell.key, h.samples, h.feasible, h.fraction, self.ik.solves - before)


_runner: CellRunner | None = None


def _init_worker(scene_path: str, ik_settings: IKSettings, seed: int) -> None:
    global _runner
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _runner = CellRunner(load_scene(Path(scene_path)), ik_settings, seed)


def _run_in_worker(cell: Cell) -> CellResult:
    assert _runner is not None, "worker not initialised"
    return _runner.run(cell)


THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


@contextlib.contextmanager
def _single_threaded_children() -> Iterator[None]:
    """Spawned workers get one BLAS/OpenMP thread each: the pool already fills the cores,
    and threaded BLAS on IK's small matrices only contends with the other workers."""
    saved = {k: os.environ.get(k) for k in THREAD_VARIABLES}
    os.environ.update({k: "1" for k in THREAD_VARIABLES})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


class CellPool:
    """Runs batches of cells, in this process (``jobs == 1``) or a process pool."""

    def __init__(self, scene: Scene, ik_settings: IKSettings, seed: int, jobs: int) -> None:
        self.scene, self.ik_settings, self.seed, self.jobs = scene, ik_settings, seed, jobs
        self._local: CellRunner | None = None
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> CellPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def run(
        self, stage: str, cells: Sequence[Cell], progress: Progress | None = None
    ) -> list[CellResult]:
        """Every cell's result, in the order given."""
        if progress:
            progress(stage, 0, len(cells))
        return list(self._results(cells, stage, progress))

    def _results(
        self, cells: Sequence[Cell], stage: str, progress: Progress | None
    ) -> Iterator[CellResult]:
        if self.jobs <= 1 or len(cells) < 2:
            if self._local is None:
                self._local = CellRunner(self.scene, self.ik_settings, self.seed)
            for i, cell in enumerate(cells):
                yield self._local.run(cell)
                if progress:
                    progress(stage, i + 1, len(cells))
            return
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                max_workers=self.jobs,
                mp_context=get_context("spawn"),
                initializer=_init_worker,
                initargs=(str(self.scene.directory), self.ik_settings, self.seed),
            )
        with _single_threaded_children():  # workers start at the first submit
            futures: list[Future[CellResult]] = [
                self._pool.submit(_run_in_worker, c) for c in cells
            ]
        try:
            for done, future in enumerate(futures, start=1):
                result = future.result()
                if progress:
                    progress(stage, done, len(cells))
                yield result
        except BaseException:
            for f in futures:
                f.cancel()
            raise
