"""The viewer's logging, without Zenoh: schema objects in, a recording read back out."""

from __future__ import annotations

import time

import mujoco
import numpy as np
import pytest

from baton.schemas.cartesian import FilteredArc
from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionEvent, ExecutionState
from baton.viewer import colors
from baton.viewer.recorder import Recorder
from tests.viewer.conftest import finish
from tests.viewer.geometry import (
    assert_bodies_where_the_model_puts_them,
    assert_paths_end_at_end_effector_poses,
)
from tests.viewer.plans import publication, with_cartesian
from tests.viewer.rrd import read_recording
from tests.vito_poses import experiment_request


def _plan(planner, index=0):
    reply = planner.plan(experiment_request(index))
    assert reply.ok, reply.error
    return reply.plan


def test_scene_has_every_body_and_geom(recording, two_arms, two_arms_path) -> None:
    rec, path = recording
    Recorder(rec, scene=two_arms).start()
    finish(rec)
    r = read_recording(path)
    for geom in two_arms.geoms():
        assert f"/world/scene/{geom.body}/{geom.name}" in r.entity_paths()
    assert r.rows("/world/scene/table/table_top", "Boxes3D:half_sizes") == [
        [pytest.approx([0.4, 0.6, 0.35])]
    ]
    assert r.rows("/world/scene/left_link1/left_link1_geom", "Capsules3D:radii")
    model = mujoco.MjModel.from_xml_path(str(two_arms_path))
    bodies = [model.body(b).name for b in range(1, model.nbody)]
    assert_bodies_where_the_model_puts_them(r, model, model.qpos0, bodies)
    # Fixed bodies are static; moving ones start at the viewer's wall time, not on sim_time
    # (a viewer started mid-execution showed the home pose from sim time 0: outside trial)
    assert r.timelines("/world/scene/table") == set()
    assert "wall_time" in r.timelines("/world/scene/left_link1")
    assert "sim_time" not in r.timelines("/world/scene/left_link1")
    assert r.blueprints == 1


def test_graph_nodes_are_the_database_states_and_the_plan_is_highlighted(
    recording, vito_planner
) -> None:
    rec, path = recording
    recorder = Recorder(rec, graph_source=vito_planner.graph)
    plan = _plan(vito_planner)
    filtered = FilteredArc(source=plan.states[1], target=plan.states[2], reason="ik", detail="x")
    plan = plan.model_copy(update={"filtered_arcs": [filtered]})
    recorder.on_plan(publication(plan), wall_time=1000.0)
    finish(rec)
    r = read_recording(path)
    graph = vito_planner.graph_of("cylinder")
    arcs = list(graph.arcs())
    moves = [a for a in arcs if a[2] == "move"]
    transitions = [a for a in arcs if a[2] == "transition"]
    assert len(r.last("/graph/cylinder/moves", "GraphNodes:node_ids")) == graph.num_states == 18
    assert len(r.last("/graph/cylinder/transitions", "GraphNodes:node_ids")) == graph.num_states
    assert len(r.last("/graph/cylinder/moves", "GraphEdges:edges")) == len(moves) // 2
    assert len(r.last("/graph/cylinder/transitions", "GraphEdges:edges")) == len(transitions)
    plan_nodes = r.last("/graph/cylinder/plan", "GraphNodes:node_ids")
    assert plan_nodes == [str(s) for s in plan.states]
    assert len(r.last("/graph/cylinder/plan", "GraphEdges:edges")) == len(plan.states) - 1
    # the start blue and the target red, as in the 3D view (both were blue: outside trial)
    node_colors = r.last("/graph/cylinder/plan", "GraphNodes:colors")
    start, target = colors.START, colors.TARGET
    packed = [(c >> 24 & 255, c >> 16 & 255, c >> 8 & 255, c & 255) for c in node_colors]
    assert packed[0] == start and packed[-1] == target
    assert r.last("/graph/cylinder/filtered", "GraphEdges:edges") == [
        {"first": str(plan.states[1]), "second": str(plan.states[2])}
    ]
    # The graph brought the workspaces' geometry along: one polygon per workspace.
    assert r.under("/world/workspaces") == {
        "/world/workspaces/left",
        "/world/workspaces/middle",
        "/world/workspaces/right",
    }
    bottom, _top = r.last("/world/workspaces/left", "LineStrips3D:strips")
    assert (
        len(bottom) == 5
        and bottom[0] == bottom[-1]
        and bottom[0][2] == pytest.approx(0.70, abs=0.005)
    )
    texts = [t[0] for t in r.rows("/log/plans", "TextLog:text")]
    assert texts[0].startswith("semantic plan r1 for 'cylinder': cost 8, 6 states, 5 actions")
    assert any("handoff" in t for t in texts)


def test_cartesian_plan_draws_poses_paths_and_steps(recording, two_arms, vito_planner) -> None:
    rec, path = recording
    recorder = Recorder(rec, scene=two_arms, graph_source=vito_planner.graph)
    recorder.start()
    plan = with_cartesian(_plan(vito_planner))
    recorder.on_plan(publication(plan), wall_time=1000.0)
    finish(rec)
    r = read_recording(path)
    cartesian = plan.cartesian
    root = "/world/plans/cylinder"
    for k in range(len(cartesian.object_poses)):
        assert f"{root}/object_poses/{k}/cylinder_geom" in r.entity_paths()
    colors = [
        r.last(f"{root}/object_poses/{k}/cylinder_geom", "Cylinders3D:colors")[0]
        for k in (0, len(cartesian.object_poses) - 1)
    ]
    assert colors[0] != colors[1]  # start blue, target red
    for hand in ("left_hand", "right_hand"):
        strips = r.last(f"{root}/end_effector_paths/{hand}", "LineStrips3D:strips")
        expected = [len(s.trajectory.times) for s in cartesian.steps if hand in s.end_effectors]
        assert [len(s) for s in strips] == expected
    assert_paths_end_at_end_effector_poses(r, cartesian, ["left_hand", "right_hand"])
    steps = [t[0] for t in r.rows("/log/plans", "TextLog:text") if t[0].startswith("  step")]
    assert len(steps) == len(cartesian.steps)
    summary = recorder.stats.last_cartesian
    assert summary is not None and summary.steps == len(cartesian.steps)


def test_a_new_plan_replaces_the_last_one_on_the_graph(recording, vito_planner) -> None:
    rec, path = recording
    recorder = Recorder(rec, graph_source=vito_planner.graph)
    first, second = _plan(vito_planner, 0), _plan(vito_planner, 1)
    recorder.on_plan(publication(first), wall_time=1000.0)
    recorder.on_plan(publication(second, request_id="r2"), wall_time=1001.0)
    finish(rec)
    r = read_recording(path)
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [str(s) for s in second.states]
    assert recorder.stats.graphs == {"cylinder": 18}


def test_a_plan_is_on_sim_time_from_when_it_arrived(recording, two_arms, vito_planner) -> None:
    """Replayed on sim_time, as the README suggests, the robot moved with no plan shown: the
    plan, its graph path and its log lines were on wall_time only (outside trial)."""
    rec, path = recording
    recorder = Recorder(rec, scene=two_arms, graph_source=vito_planner.graph)
    recorder.start()
    recorder.on_states(_states(50))  # the executor's clock at 0.49 s
    recorder.on_plan(publication(with_cartesian(_plan(vito_planner))), wall_time=1000.0)
    finish(rec)
    r = read_recording(path)
    for entity in ("/graph/cylinder/plan", "/log/plans", "/world/plans/cylinder/object_poses/0"):
        assert r.times(entity, "sim_time") and min(r.times(entity, "sim_time")) == (
            pytest.approx(0.49)
        ), entity


def test_a_semantic_plan_takes_the_last_cartesian_one_out_of_3d(recording, vito_planner) -> None:
    """The graph showed the new semantic plan while the 3D view kept the old cartesian one
    (outside trial)."""
    rec, path = recording
    recorder = Recorder(rec, graph_source=vito_planner.graph)
    recorder.on_plan(publication(with_cartesian(_plan(vito_planner, 0))), wall_time=1000.0)
    recorder.on_plan(publication(_plan(vito_planner, 1), request_id="r2"), wall_time=1001.0)
    finish(rec)
    r = read_recording(path)
    # the plan's root holds only its clears: when drawn, and when the semantic plan came
    assert r.rows("/world/plans/cylinder", "Clear:is_recursive") == [[True], [True]]
    times = r.times("/world/plans/cylinder", "wall_time")
    assert times == [pytest.approx(1000.0), pytest.approx(1001.0)]  # drawn, then taken out


def _states(n: int) -> list[ExecutionState]:
    names = ["left_j1", "left_j2", "right_j1", "unknown_joint"]
    return [
        ExecutionState(
            sim_time=0.01 * k,
            wall_time=time.time() + 10.0 + 0.01 * k,
            joint_names=names,
            joint_positions=[0.01 * k, 0.0, -0.01 * k, 1.0],
            hands={"left_hand": 0.0, "right_hand": min(1.0, 0.02 * k)},
            objects={"cylinder": Pose(position=(0.5, -0.3 + 0.001 * k, 0.8))},
        )
        for k in range(n)
    ]


def test_execution_states_move_links_and_plot_joints(recording, two_arms) -> None:
    rec, path = recording
    recorder = Recorder(rec, scene=two_arms)
    recorder.start()
    recorder.on_states(_states(30))
    recorder.on_states(_states(50)[30:])
    finish(rec)
    r = read_recording(path)
    assert len(r.rows("/joints/left_j1", "Scalars:scalars")) == 50
    assert len(r.rows("/joints/unknown_joint", "Scalars:scalars")) == 50  # plotted, not drawn
    assert len(r.rows("/hands/right_hand", "Scalars:scalars")) == 50
    # one reference pose at sim time 0, then one pose per frame
    assert len(r.rows("/world/scene/left_link3", "Transform3D:translation")) == 1 + 50
    translations = r.rows("/world/scene/cylinder", "Transform3D:translation")
    assert len(translations) == 1 + 50
    assert translations[-1] == [pytest.approx([0.5, -0.3 + 0.049, 0.8])]
    link = r.rows("/world/scene/left_link3", "Transform3D:translation")
    assert not np.allclose(link[-1], link[0])  # the shoulder turned


def test_events_are_logged_with_failures_in_red(recording) -> None:
    rec, path = recording
    recorder = Recorder(rec)
    recorder.on_event(
        ExecutionEvent(kind="step_started", step_index=0, sim_time=0.5), wall_time=3000.0
    )
    recorder.on_event(
        ExecutionEvent(
            kind="step_failed",
            reason="slipped",
            step_index=2,
            step_kind="lift",
            sim_time=1.5,
            message="object slipped",
            object_pose=Pose(position=(0.5, 0.0, 0.75)),
        ),
        wall_time=3001.0,
    )
    recorder.on_event(ExecutionEvent(kind="replan_requested", sim_time=1.6), wall_time=3002.0)
    finish(rec)
    r = read_recording(path)
    levels = [v[0] for v in r.rows("/log/events", "TextLog:level")]
    assert levels == ["INFO", "ERROR", "WARN"]
    texts = [v[0] for v in r.rows("/log/events", "TextLog:text")]
    assert texts[1] == "step failed (slipped) [step 3 (lift)]: object slipped"
    assert r.last("/world/events/failures", "Points3D:positions") == [
        pytest.approx([0.5, 0.0, 0.75])
    ]
    assert {"sim_time", "wall_time"} <= r.timelines("/log/events")


def test_a_database_gives_workspaces_before_any_plan(recording, vito_db) -> None:
    rec, path = recording
    Recorder(rec, database=vito_db).start()
    finish(rec)
    r = read_recording(path)
    assert len(r.under("/world/workspaces")) == 3
    assert r.last("/world/workspaces/middle", "LineStrips3D:labels")[0] == "Middle"


def test_a_plan_published_semantic_then_cartesian_is_listed_once(recording, vito_planner) -> None:
    rec, path = recording
    recorder = Recorder(rec, graph_source=vito_planner.graph)
    plan = with_cartesian(_plan(vito_planner))
    semantic = publication(plan.model_copy(update={"cartesian": None}))
    recorder.on_plan(semantic.model_copy(update={"level": "cartesian"}), wall_time=1000.0)
    recorder.on_plan(publication(plan), wall_time=1000.1)
    finish(rec)
    r = read_recording(path)
    texts = [t[0] for t in r.rows("/log/plans", "TextLog:text")]
    assert sum(1 for t in texts if t.startswith("cartesian plan r1")) == 1
    assert sum(1 for t in texts if t.startswith("  step")) == len(plan.cartesian.steps)
    assert recorder.stats.plans == 1 and recorder.stats.cartesian_plans == 1


def test_graphs_of_two_objects_sit_side_by_side(recording) -> None:
    from baton.service.database.synth import synthesize
    from baton.service.planner import Planner

    db = synthesize(
        arms=2, surfaces=1, grid=(1, 3), grasps_per_end_effector=2,
        transition_density=0.5, seed=1, objects=2,
    )  # fmt: skip
    planner = Planner(db, version="synth")
    rec, path = recording
    recorder = Recorder(rec)
    a, b = (o.id for o in db.objects)
    recorder.show_graph(planner.graph(a))
    recorder.show_graph(planner.graph(b))
    recorder.show_graph(planner.graph(a))  # shown again (a reload): same place
    finish(rec)
    r = read_recording(path)
    xs = {o: [p[0] for p in r.last(f"/graph/{o}/moves", "GraphNodes:positions")] for o in (a, b)}
    assert max(xs[a]) < min(xs[b])
    assert len(r.last(f"/graph/{b}/moves", "GraphNodes:node_ids")) == planner.graph_of(b).num_states


def test_an_executor_reset_starts_a_new_episode_on_sim_time(recording, two_arms) -> None:
    rec, path = recording
    recorder = Recorder(rec, scene=two_arms)
    first, second = _states(30), _states(20)  # the second restarts at sim time 0
    recorder.on_states(first)
    recorder.on_event(ExecutionEvent(kind="plan_done", sim_time=0.29), wall_time=time.time())
    recorder.on_states(second[:5])
    recorder.on_event(ExecutionEvent(kind="plan_accepted"), wall_time=time.time())  # no time
    recorder.on_states(second[5:])
    finish(rec)
    r = read_recording(path)
    sim_times = r.times("/joints/left_j1", "sim_time")
    assert len({round(t, 6) for t in sim_times}) == 50  # the episodes do not overlap
    notes = [t[0] for t in r.rows("/log/viewer", "TextLog:text")]
    assert any("clock restarted" in n and "episode 2" in n for n in notes)
    event_times = r.times("/log/events", "sim_time")
    assert event_times == sorted(event_times) and event_times[1] > 0.29 + 0.9


def test_each_objects_row_headers_are_left_of_its_own_graph(recording) -> None:
    """Three objects' graphs side by side had every row header at the first one's left,
    one on top of another (outside trial, vito_objects)."""
    from baton.databases import shipped_database
    from baton.service.planner import Planner
    from baton.viewer.graph import COLUMN_SPACING

    rec, path = recording
    planner = Planner.from_path(shipped_database("vito_objects"))
    recorder = Recorder(rec)
    for obj in ("box", "cylinder", "sphere"):
        recorder.show_graph(planner.graph(obj))
    finish(rec)
    r = read_recording(path)
    lefts = []
    for obj in ("box", "cylinder", "sphere"):
        nodes = r.rows(f"/graph/{obj}/moves", "GraphNodes:positions")[0]
        legend = r.rows(f"/graph/{obj}/legend", "GraphNodes:positions")[0]
        graph_left = min(p[0] for p in nodes)
        row_x = {p[0] for p in legend if p[1] >= 0}  # the rows; the columns sit above
        assert len(row_x) == 1, obj
        assert row_x.pop() == pytest.approx(graph_left - 0.6 * COLUMN_SPACING), obj
        lefts.append(graph_left)
    assert lefts == sorted(lefts) and len(set(lefts)) == 3


def test_a_planner_s_info_draws_its_graphs_before_any_plan(recording, vito_planner) -> None:
    """A viewer started after the plan, or restarted, drew no graph and no workspaces until
    the next plan (outside trial): the planner's info, asked when it appears, draws them."""
    rec, path = recording
    recorder = Recorder(rec, graph_source=vito_planner.graph)
    recorder.on_service_info(vito_planner.info(), wall_time=1000.0)
    finish(rec)
    r = read_recording(path)
    assert recorder.stats.graphs == {"cylinder": 18}
    assert r.rows("/graph/cylinder/moves", "GraphNodes:node_ids")
    assert any(p.startswith("/world/workspaces") for p in r.entity_paths())
