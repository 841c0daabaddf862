"""Candidate object poses need the workspace's geometry; a database without it is a
GeometricFailure naming the workspace, not an assertion."""

from __future__ import annotations

import numpy as np
import pytest

from baton.schemas.common import Pose
from baton.schemas.database import WorkspaceRecord
from baton.schemas.errors import GeometricFailure
from baton.service.geometric import candidates as cand

SQUARE = [(0.0, 0.0), (0.4, 0.0), (0.4, 0.4), (0.0, 0.4)]
REST = Pose(position=(0.0, 0.0, 0.05))


def test_a_workspace_without_geometry_is_a_geometric_failure():
    ws = WorkspaceRecord(id="w9")  # a semantic-only workspace: neither polygon nor z
    rng = np.random.default_rng(0)
    with pytest.raises(GeometricFailure, match="workspace 'w9' has no polygon"):
        cand.surface_poses(ws, REST, rng, cand.CandidateSettings())
    with pytest.raises(GeometricFailure, match="w9"):
        cand.on_surface(ws, REST, 0.1, 0.1, 0.0)


def test_poses_rest_on_the_surface_inside_the_polygon():
    ws = WorkspaceRecord(id="w1", polygon=SQUARE, z=(0.1, 0.6))
    poses = cand.surface_poses(ws, REST, np.random.default_rng(3), cand.CandidateSettings())
    assert poses
    for T in poses:
        assert T[2, 3] == pytest.approx(0.15)
        assert 0.0 <= T[0, 3] <= 0.4 and 0.0 <= T[1, 3] <= 0.4
    assert tuple(poses[0][:2, 3]) == pytest.approx(cand.polygon_centroid(SQUARE))
