"""Numbers of the Vito scene (``baton/scenes/vito``) for tests that build poses on its
table by hand. Baton itself takes them from the scene and the database."""

from __future__ import annotations

import math

TABLE_TOP_Z = 0.70
UPRIGHT_Z = TABLE_TOP_Z + 0.10
LYING_Z = TABLE_TOP_Z + 0.035
_H = math.sqrt(0.5)
LYING = (_H, 0.0, _H, 0.0)  # axis along world x
UPRIGHT = (1.0, 0.0, 0.0, 0.0)
