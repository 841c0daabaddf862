"""``baton viewer``: everything Baton publishes, logged to Rerun.

Layers, each usable on its own:

- logging functions, one module per concern, taking schema objects and a
  ``rerun.RecordingStream``: ``scene`` (the MJCF's primitives posed by ``kinematics``),
  ``workspaces``, ``graph`` (the semantic graph, Fig. 5-8), ``plans`` (action lists, object
  poses, end-effector paths), ``execution`` (robot state over simulation time, events),
  ``presence``; ``blueprint`` lays them out, ``timelines`` names ``wall_time``/``sim_time``;
- ``recorder.Recorder``: the viewer without Zenoh (schema objects in, Rerun out);
- ``node.ViewerNode``: the Zenoh subscriber feeding a recorder from one logging thread;
- ``output``: where the recording goes (spawn, .rrd, served web viewer, running viewer);
- ``embedded.embedded_viewer``: a viewer inside another process (``baton demo``).
"""
