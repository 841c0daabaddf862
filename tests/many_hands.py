"""Three and four hands: the four-arm cell (``scenes/vito_pair``) with all its hands, or
three of them (a database without ``b_left_hand``, B's outer hand)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from baton.databases import shipped_database
from baton.schemas.common import Pose

FOUR_HANDS = ("a_right_hand", "a_left_hand", "b_right_hand", "b_left_hand")
"""The hands from -y to +y."""
DROPPED = "b_left_hand"
THREE_HANDS = FOUR_HANDS[:3]

START = Pose(position=(0.60, -1.00, 0.80))
"""Upright at the -y end of the table (w7): only a_right_hand reaches it."""
TARGET_FOUR = Pose(position=(0.60, 1.00, 0.80))
"""Upright at the +y end (w1): only b_left_hand reaches it."""
TARGET_THREE = Pose(position=(0.50, 0.60, 0.80))
"""Upright in w2, which of the three hands only b_right_hand reaches."""


def three_hand_database(folder: Path) -> Path:
    """``vito_pair.yaml`` without ``b_left_hand``, its grasps and every transition to them."""
    doc: dict[str, Any] = yaml.safe_load(shipped_database("vito_pair").read_text())
    dropped = {g["id"] for g in doc["grasps"] if g["end_effector"] == DROPPED}
    doc["name"] = "vito_pair_three_hands"
    doc["end_effectors"] = [e for e in doc["end_effectors"] if e["id"] != DROPPED]
    doc["grasps"] = [g for g in doc["grasps"] if g["id"] not in dropped]
    for g in doc["grasps"]:
        g["transitions"] = [
            t for t in g["transitions"] if (t["to"] if isinstance(t, dict) else t) not in dropped
        ]
    doc.pop("derived", None)
    path = folder / "vito_pair_three_hands.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path
