"""How fast the Vito scene simulates: ``python -m tests.benchmarks.scene_step``."""

from __future__ import annotations

import time

import mujoco

from baton.scenes.loader import load_scene


def main() -> None:
    scene = load_scene("vito")
    model = scene.model
    data = scene.make_data()
    steps = 20_000
    best = 0.0
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(steps):
            mujoco.mj_step(model, data)
        best = max(best, steps / (time.perf_counter() - start))
    print(f"vito scene: nq={model.nq} nv={model.nv} nu={model.nu} ngeom={model.ngeom}")
    print(
        f"mj_step at home (timestep {model.opt.timestep} s): {best:,.0f} steps/s "
        f"({best * model.opt.timestep:,.0f}x real time)"
    )


if __name__ == "__main__":
    main()
