"""Numbers of the Vito scene (``baton/scenes/vito``) for tests that build poses on its
table by hand. Baton itself takes them from the scene and the database."""

from __future__ import annotations

import math

from baton.demo.experiments import paper_experiments
from baton.schemas.wire import Endpoint, PlanRequest

TABLE_TOP_Z = 0.70
UPRIGHT_Z = TABLE_TOP_Z + 0.10
LYING_Z = TABLE_TOP_Z + 0.035
_H = math.sqrt(0.5)
LYING = (_H, 0.0, _H, 0.0)  # axis along world x
UPRIGHT = (1.0, 0.0, 0.0, 0.0)


def experiment_request(index: int, **fields: object) -> PlanRequest:
    """The request of the paper's experiment ``index`` (0: aerial handoff, 1: lying), from
    its start pose to its target pose, with ``fields`` (e.g. ``level="cartesian"``)."""
    exp = paper_experiments()[index]
    return PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        **fields,  # type: ignore[arg-type]
    )
