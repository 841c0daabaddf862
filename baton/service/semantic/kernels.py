"""The compiled A* of :mod:`.astar` (numba), the large-graph search of running services.

Compiled on first use (cached on disk by numba, so later processes load it) and run without
the GIL, so concurrent lanes search in parallel. Importing this module imports numba (about
0.2 s) and the first call loads or compiles the kernel (about 0.4 s from the cache, seconds
without it): :mod:`.search` imports it only when it wants the compiled search.
"""

from __future__ import annotations

from numba import njit

from baton.service.semantic.astar import astar as interpreted

astar = njit(cache=True, nogil=True)(interpreted)
