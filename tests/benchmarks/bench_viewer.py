"""Viewer benchmark (issue 6): how fast the viewer logs what Baton publishes.

    python -m tests.benchmarks.bench_viewer [--frames 3000] [--batch 50]

1. Robot state into Rerun (``Recorder.on_states``) with the Vito scene: forward kinematics of
   every frame and one ``send_columns`` per link, per joint and per object; frames per second.
2. The whole viewer node on Zenoh (loopback), default settings: a peer publishes state
   frames (congestion control BLOCK) in one burst as fast as it can, then paced at
   ``--rate`` per second (the executor publishes 30 per simulated second, so 1000/s is a
   simulation running 33x faster than real time); frames received, logged and dropped.
3. The semantic graph of a large synthetic database (4 arms, 2 surfaces, 8x8 workspaces,
   100 grasps per end-effector: 25,600 states, ~372,000 arcs): time to log it.

Everything is recorded to temporary .rrd files (no viewer attached).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import rerun as rr
import zenoh

from baton.cli.progress import progress
from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionState
from baton.viewer.node import ViewerNode, ViewerSettings
from baton.viewer.recorder import Recorder
from baton.viewer.scenes import load_scene
from baton.zenoh_config import loopback_config
from tests.zenoh_util import endpoint, free_port


def vito_states(n: int, t0: float) -> list[ExecutionState]:
    scene = load_scene("vito")
    names = list(scene.joint_names)
    home = scene.default_qpos()
    cols, adrs = scene.qpos_columns(names)
    base = home[adrs]
    rng = np.random.default_rng(0)
    wiggle = rng.normal(0.0, 0.05, size=(n, len(names)))
    return [
        ExecutionState(
            sim_time=0.002 * k,
            wall_time=t0 + 0.002 * k,
            joint_names=names,
            joint_positions=(base + wiggle[k]).tolist(),
            hands={"left_hand": 0.0, "right_hand": 1.0},
            objects={"cylinder": Pose(position=(0.55, -0.25, 0.8 + 1e-4 * k))},
        )
        for k in range(n)
    ]


def recording(path: Path) -> rr.RecordingStream:
    rec = rr.RecordingStream("baton-bench")
    rec.save(path)
    return rec


def bench_recorder(frames: int, batch: int, tmp: Path) -> None:
    states = vito_states(frames, time.time())
    rec = recording(tmp / "recorder.rrd")
    scene = load_scene("vito")
    recorder = Recorder(rec, scene=scene)
    recorder.start()
    t0 = time.perf_counter()
    for i in range(0, frames, batch):
        recorder.on_states(states[i : i + batch])
    log_s = time.perf_counter() - t0
    rec.flush()
    total_s = time.perf_counter() - t0
    rec.disconnect()
    n_joints = len(states[0].joint_names)
    print(
        f"recorder: {frames} Vito state frames ({n_joints} joints, "
        f"{len(scene.moving_bodies)} moving links) in batches of {batch}: "
        f"{frames / log_s:,.0f} frames/s logged, {frames / total_s:,.0f} frames/s incl. flush"
    )


def bench_node(frames: int, tmp: Path, rate: float | None) -> None:
    states = [s.model_dump_json().encode() for s in vito_states(frames, time.time())]
    port = free_port()
    rec = recording(tmp / "node.rrd")
    with (
        zenoh.open(loopback_config(listen=[endpoint(port)])) as viewer_side,
        zenoh.open(loopback_config(connect=[endpoint(port)])) as publisher_side,
    ):
        recorder = Recorder(rec, scene=load_scene("vito"))
        node = ViewerNode(
            viewer_side, recorder, ViewerSettings(prefix="bench"), query_planner=False
        )
        with node:
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:
                if list(publisher_side.liveliness().get("bench/alive/viewer/*", timeout=1.0)):
                    break
            pub = publisher_side.declare_publisher(
                "bench/execution/state", congestion_control=zenoh.CongestionControl.BLOCK
            )
            t0 = time.perf_counter()
            for k, payload in enumerate(states):
                if rate is not None:
                    ahead = t0 + k / rate - time.perf_counter()
                    if ahead > 0:
                        time.sleep(ahead)
                pub.put(payload)
            publish_s = time.perf_counter() - t0
            while node.stats.received < frames and time.perf_counter() - t0 < 60:
                time.sleep(0.01)
            while node.status().pending and time.perf_counter() - t0 < 120:
                time.sleep(0.01)
            done_s = time.perf_counter() - t0
            pub.undeclare()
    rec.flush()
    rec.disconnect()
    s = node.stats
    how = "in one burst" if rate is None else f"paced at {rate:,.0f}/s"
    print(
        f"node ({how}): {frames} frames published in {publish_s:.2f} s "
        f"({frames / publish_s:,.0f}/s); received {s.states_received}, "
        f"logged {recorder.stats.state_frames}, dropped {s.states_dropped} "
        f"({100 * s.states_dropped / max(1, s.states_received):.1f}%); all handled after "
        f"{done_s:.2f} s ({frames / done_s:,.0f} frames/s end to end)"
    )


def bench_graph(tmp: Path) -> None:
    from baton.service.database.synth import synthesize
    from baton.service.planner import Planner

    db = synthesize(
        arms=4, surfaces=2, grid=(8, 8), grasps_per_end_effector=100,
        transition_density=0.05, seed=1,
    )  # fmt: skip
    planner = Planner(db, version="bench")
    t0 = time.perf_counter()
    info = planner.graph(db.objects[0].id)
    info_s = time.perf_counter() - t0
    rec = recording(tmp / "graph.rrd")
    recorder = Recorder(rec)
    t0 = time.perf_counter()
    recorder.show_graph(info)
    log_s = time.perf_counter() - t0
    rec.flush()
    flush_s = time.perf_counter() - t0
    rec.disconnect()
    size_mb = (tmp / "graph.rrd").stat().st_size / 1e6
    print(
        f"graph: {len(info.nodes):,} states, {len(info.arcs):,} arcs: GraphInfo {info_s:.2f} s, "
        f"logged in {log_s:.2f} s ({flush_s:.2f} s incl. flush), {size_mb:.1f} MB of .rrd"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=3000)
    parser.add_argument("--batch", type=int, default=50)
    parser.add_argument("--rate", type=float, default=1000.0, help="paced publication rate")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as d, progress("bench_viewer parts", 4) as bar:
        tmp = Path(d)
        bench_recorder(args.frames, args.batch, tmp)
        bar.advance(1, "recorder")
        bench_node(args.frames, tmp, None)
        bar.advance(1, "node, burst")
        bench_node(args.frames, tmp, args.rate)
        bar.advance(1, "node, paced")
        bench_graph(tmp)
        bar.advance(1, "graph")


if __name__ == "__main__":
    main()
