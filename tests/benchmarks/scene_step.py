"""How fast the Vito scene simulates with the robot moving:
``python -m tests.benchmarks.scene_step [--runs 3] [--steps 20000] [--check]``.

Each run starts at the home keyframe and drives every actuator along its own sine around its
home command (30 % of its control range, 0.5 Hz, phases spread), so the arms sweep through
their workspace, touch each other and the table, and the contact solver works as it does in
execution. The real-time factor is over ALL runs (total simulated time / total wall time),
with the slowest and fastest run beside it. Floor (the execution floor of ``bench_demo``,
issues 4 and 15): real-time factor >= 3x, which sets the exit code. ``--check``: 1 run of
5,000 steps.
"""

from __future__ import annotations

import argparse
import sys
import time

import mujoco
import numpy as np

from baton.cli.progress import progress
from baton.scenes.loader import load_scene
from tests.benchmarks.floors import Floor, report_floors

RTF_FLOOR = 3.0
AMPLITUDE_SHARE = 0.3
FREQUENCY_HZ = 0.5


def _run(scene, steps: int) -> tuple[float, float, float]:  # type: ignore[no-untyped-def]
    """(simulated s, wall s, largest joint excursion from home in rad) of one moving run."""
    model = scene.model
    data = scene.make_data()
    home_q = data.qpos.copy()
    home_ctrl = data.ctrl.copy()
    lo, hi = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]
    amplitude = AMPLITUDE_SHARE * (hi - lo) / 2
    phase = np.linspace(0.0, 2 * np.pi, model.nu, endpoint=False)
    dt = model.opt.timestep
    excursion = 0.0
    started = time.perf_counter()
    for k in range(steps):
        target = home_ctrl + amplitude * np.sin(2 * np.pi * FREQUENCY_HZ * k * dt + phase)
        data.ctrl[:] = np.clip(target, lo, hi)
        mujoco.mj_step(model, data)
        if k % 500 == 0:
            excursion = max(excursion, float(np.max(np.abs(data.qpos - home_q))))
    wall = time.perf_counter() - started
    return steps * dt, wall, excursion


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--check", action="store_true", help="1 run of 5,000 steps; floor")
    args = parser.parse_args(argv)
    runs, steps = (1, 5_000) if args.check else (args.runs, args.steps)
    scene = load_scene("vito")
    model = scene.model
    results = []
    with progress("scene_step runs", runs) as bar:
        for _ in range(runs):
            results.append(_run(scene, steps))
            bar.advance(1)
    sim = sum(r[0] for r in results)
    wall = sum(r[1] for r in results)
    factors = [r[0] / r[1] for r in results]
    print(f"vito scene: nq={model.nq} nv={model.nv} nu={model.nu} ngeom={model.ngeom}")
    print(
        f"mj_step with the robot moving (timestep {model.opt.timestep} s), {runs} run(s) of "
        f"{steps} steps: {runs * steps / wall:,.0f} steps/s over all runs = "
        f"{sim / wall:,.1f}x real time (runs: slowest {min(factors):,.1f}x, "
        f"fastest {max(factors):,.1f}x); largest joint excursion from home "
        f"{max(r[2] for r in results):.2f} rad"
    )
    return report_floors(
        [Floor("real-time factor, all runs, moving", sim / wall, ">=", RTF_FLOOR, "{:.1f}")]
    )


if __name__ == "__main__":
    sys.exit(main())
