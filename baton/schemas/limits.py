"""Upper bounds on every message that comes from the network.

Each bound is checked by the schemas on validation (pydantic ``max_length``, ``le`` and
validators), after the node's payload-size check and before anything is allocated from the
message's values (an executor resamples a trajectory at its physics rate, so an unbounded
``times`` is an unbounded allocation). A message over a bound is an ``invalid_request`` (for
requests) or an observation error (for ``execution/state``), naming the bound.
"""

from __future__ import annotations

MAX_ID_LENGTH = 128
"""Request ids, plan ids, executor and planner ids (characters)."""
MAX_NAME_LENGTH = 128
"""MJCF joint and actuator names, end-effector ids of dictionaries (characters)."""
MAX_MESSAGE_LENGTH = 2048
"""Free-text fields (event messages, error messages, details)."""
MAX_JOINTS = 64
"""Joints in a trajectory, a start configuration or a state message."""
MAX_WAYPOINTS = 20_000
"""Waypoints in one step's trajectory."""
MAX_STEPS = 512
"""Steps in one cartesian plan (and object poses: one per semantic state)."""
MAX_STEP_DURATION_S = 300.0
"""Largest trajectory time within one step (seconds from the start of the step)."""
MAX_PLAN_DURATION_S = 1800.0
"""Sum of the step durations of one cartesian plan (seconds)."""
MAX_OBJECTS = 64
"""Objects in one state message or reset request."""
MAX_HANDS = 16
"""Hands in one state message or step."""
MAX_ARCS = 10_000
"""Arcs a request excludes, or a plan reports as filtered."""
