"""The viewer node on a real Zenoh session (loopback): what is published ends up in the .rrd."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator

import pytest
import zenoh

from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionEvent, ExecutionState
from baton.viewer.node import ViewerNode, ViewerSettings
from baton.viewer.recorder import Recorder
from tests.viewer.conftest import finish
from tests.viewer.geometry import assert_paths_end_at_end_effector_poses
from tests.viewer.loopback import (
    config,
    endpoint,
    free_port,
    planner_node,
    wait_for_token,
    wait_until,
)
from tests.viewer.plans import publication, with_cartesian
from tests.viewer.rrd import read_recording
from tests.vito_poses import experiment_request

PREFIX = "viewertest"


@pytest.fixture
def sessions() -> Iterator[tuple[zenoh.Session, zenoh.Session]]:
    """(viewer's session listening on a free port, a peer connected to it)."""
    port = free_port()
    with zenoh.open(config(listen=[endpoint(port)])) as viewer_side:
        with zenoh.open(config(connect=[endpoint(port)])) as other:
            yield viewer_side, other


def _states(n: int, t0: float) -> list[ExecutionState]:
    return [
        ExecutionState(
            sim_time=0.01 * k,
            wall_time=t0 + 0.01 * k,
            joint_names=["right_j1", "right_j2"],
            joint_positions=[0.01 * k, -0.01 * k],
            hands={"right_hand": 0.5},
            objects={"cylinder": Pose(position=(0.5, -0.3, 0.8))},
        )
        for k in range(n)
    ]


def test_everything_published_is_logged_and_malformed_messages_are_skipped(
    sessions, recording, two_arms, vito_planner, vito_path
) -> None:
    viewer_side, other = sessions
    rec, path = recording
    recorder = Recorder(rec, scene=two_arms)
    node = ViewerNode(viewer_side, recorder, ViewerSettings(prefix=PREFIX))
    with planner_node(other, vito_path, PREFIX) as planner, node:
        wait_for_token(other, f"{PREFIX}/alive/viewer/*")
        plan = with_cartesian(vito_planner.plan(experiment_request(0)).plan)
        pub = publication(plan, version=planner.loaded.database_version)
        block = zenoh.CongestionControl.BLOCK
        other.put(f"{PREFIX}/plans/cartesian", pub.model_dump_json(), congestion_control=block)
        for state in _states(20, time.time()):
            other.put(
                f"{PREFIX}/execution/state", state.model_dump_json(), congestion_control=block
            )
        other.put(
            f"{PREFIX}/execution/events",
            ExecutionEvent(kind="step_failed", step_index=1, message="slipped").model_dump_json(),
            congestion_control=block,
        )
        # Malformed: not JSON, JSON of the wrong shape, a state with a non-finite number.
        other.put(f"{PREFIX}/plans/semantic", b"{not json", congestion_control=block)
        other.put(
            f"{PREFIX}/execution/events", json.dumps({"kind": "nope"}), congestion_control=block
        )
        other.put(
            f"{PREFIX}/execution/state",
            json.dumps(
                {
                    "sim_time": 1.0,
                    "wall_time": 1.0,
                    "joint_names": ["a"],
                    "joint_positions": ["x"],
                    "hands": {},
                    "objects": {},
                }
            ),
            congestion_control=block,
        )
        # A valid message after the bad ones is still logged.
        other.put(
            f"{PREFIX}/execution/events",
            ExecutionEvent(kind="plan_done").model_dump_json(),
            congestion_control=block,
        )
        wait_until(lambda: node.stats.received >= 26, what="all messages received")
    finish(rec)
    assert node.stats.malformed == 3 and node.stats.errors == 0
    assert node.stats.states_dropped == 0
    r = read_recording(path)
    assert len(r.last("/graph/cylinder/moves", "GraphNodes:node_ids")) == 18
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [str(s) for s in plan.states]
    steps = plan.cartesian.steps
    strips = r.last("/world/plans/cylinder/end_effector_paths/right_hand", "LineStrips3D:strips")
    assert [len(s) for s in strips] == [
        len(s.trajectory.times) for s in steps if "right_hand" in s.end_effectors
    ]
    assert_paths_end_at_end_effector_poses(r, plan.cartesian, ["left_hand", "right_hand"])
    assert len(r.rows("/joints/right_j1", "Scalars:scalars")) == 20
    assert [v[0] for v in r.rows("/log/events", "TextLog:level")] == ["ERROR", "INFO"]
    notes = [v[0] for v in r.rows("/log/viewer", "TextLog:text")]
    skipped = [n for n in notes if n.startswith("skipped a malformed message")]
    assert len(skipped) == 3
    assert {n.split(" on ")[1].split(":")[0] for n in skipped} == {
        f"{PREFIX}/plans/semantic",
        f"{PREFIX}/execution/events",
        f"{PREFIX}/execution/state",
    }
    presence = [v[0] for v in r.rows("/log/presence", "TextLog:text")]
    assert f"{PREFIX}/alive/planner/p1 joined" in presence
    assert any("serves database 'vito_cylinder'" in p for p in presence)
    assert "vito_cylinder" in r.last("/info/service", "TextDocument:text")[0]
    assert recorder.stats.graphs == {"cylinder": 18}  # fetched from the planner node


class SlowRecorder(Recorder):
    """Rerun that cannot keep up: every batch of robot state takes 50 ms to log."""

    def on_states(self, states):  # type: ignore[no-untyped-def]
        time.sleep(0.05)
        super().on_states(states)


def test_state_frames_are_dropped_when_rerun_is_slow_and_events_never_are(
    sessions, recording
) -> None:
    viewer_side, other = sessions
    rec, path = recording
    settings = ViewerSettings(prefix=PREFIX, state_queue_size=4, drop_report_interval_s=0.05)
    node = ViewerNode(viewer_side, SlowRecorder(rec), settings, query_planner=False)
    n_states, n_events = 300, 30
    with node:
        wait_for_token(other, f"{PREFIX}/alive/viewer/*")
        block = zenoh.CongestionControl.BLOCK
        states = _states(n_states, time.time())
        for k, state in enumerate(states):
            other.put(
                f"{PREFIX}/execution/state", state.model_dump_json(), congestion_control=block
            )
            if k % 10 == 0:
                event = ExecutionEvent(kind="step_started", step_index=k // 10)
                other.put(
                    f"{PREFIX}/execution/events", event.model_dump_json(), congestion_control=block
                )
        wait_until(lambda: node.stats.received >= n_states + n_events, what="all messages received")
    finish(rec)
    assert node.stats.states_dropped > 0
    assert node.recorder.stats.state_frames + node.stats.states_dropped == n_states
    assert node.recorder.stats.events == n_events
    r = read_recording(path)
    assert len(r.rows("/log/events", "TextLog:text")) == n_events
    assert len(r.rows("/joints/right_j1", "Scalars:scalars")) == node.recorder.stats.state_frames
    notes = [v[0] for v in r.rows("/log/viewer", "TextLog:text")]
    dropped = [int(n.split()[1]) for n in notes if n.startswith("dropped ")]
    assert sum(dropped) == node.stats.states_dropped


def test_frames_of_an_idle_cell_are_not_logged_again(sessions, recording) -> None:
    """An idle executor publishes the same state 30 times a second: only frames in which
    something moved (a joint, a hand, an object, by more than 1e-6) are logged, so an idle
    cell's recording stops growing; the status counts the others."""
    viewer_side, other = sessions
    rec, path = recording
    node = ViewerNode(
        viewer_side, Recorder(rec), ViewerSettings(prefix=PREFIX), query_planner=False
    )
    moving = _states(10, time.time())
    idle = [moving[-1].model_copy(update={"sim_time": 1.0 + 0.01 * k}) for k in range(40)]
    jitter = idle[-1].model_copy(
        update={"sim_time": 2.0, "joint_positions": [p + 1e-8 for p in idle[-1].joint_positions]}
    )
    nudged = idle[-1].model_copy(
        update={"sim_time": 2.1, "objects": {"cylinder": Pose(position=(0.5, -0.3, 0.81))}}
    )
    sent = [*moving, *idle, jitter, nudged]
    with node:
        wait_for_token(other, f"{PREFIX}/alive/viewer/*")
        block = zenoh.CongestionControl.BLOCK
        for state in sent:
            other.put(
                f"{PREFIX}/execution/state", state.model_dump_json(), congestion_control=block
            )
        wait_until(lambda: node.stats.received >= len(sent), what="all states received")
        wait_until(lambda: node.status().pending == 0, what="all states handled")
        status = node.status()
    finish(rec)
    assert (status.state_frames, status.state_frames_unchanged) == (11, 41)
    r = read_recording(path)
    assert len(r.rows("/joints/right_j1", "Scalars:scalars")) == 11


def test_embedded_viewer_records_what_its_own_process_publishes(tmp_path, vito_planner) -> None:
    from baton.viewer.embedded import embedded_viewer
    from baton.viewer.output import Output

    rrd = tmp_path / "demo.rrd"
    plan = vito_planner.plan(experiment_request(1)).plan
    with zenoh.open(config()) as session:
        output = Output("save", path=rrd)
        with embedded_viewer(
            session, output, prefix=PREFIX, scene="vito", graph_source=vito_planner.graph
        ) as node:
            session.put(f"{PREFIX}/plans/semantic", publication(plan).model_dump_json())
            wait_until(lambda: node.status().plans == 1, what="plan logged")
    r = read_recording(rrd)
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [str(s) for s in plan.states]
    assert "/world/scene/right_link7" in r.entity_paths()
