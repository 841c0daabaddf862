"""The outline of a set of grid cells as a simple polygon (grid-corner coordinates)."""

from __future__ import annotations

Cell = tuple[int, int]
Corner = tuple[int, int]


def cell_outline(cells: set[Cell]) -> list[Corner] | None:
    """Counter-clockwise outline of a 4-connected set of cells, collinear corners removed;
    None when the set has a hole or two cells touch only at a corner (no simple outline)."""
    edges: dict[Corner, Corner] = {}
    count = 0
    for i, j in cells:
        for start, end, neighbour in (
            ((i, j), (i + 1, j), (i, j - 1)),
            ((i + 1, j), (i + 1, j + 1), (i + 1, j)),
            ((i + 1, j + 1), (i, j + 1), (i, j + 1)),
            ((i, j + 1), (i, j), (i - 1, j)),
        ):
            if neighbour in cells:
                continue
            if start in edges:
                return None  # a pinch: two boundary edges leave one corner
            edges[start] = end
            count += 1
    if not edges:
        return None
    first = min(edges)
    loop = [first]
    corner = edges[first]
    while corner != first:
        loop.append(corner)
        corner = edges[corner]
        if len(loop) > count:
            return None
    if len(loop) != count:
        return None  # a hole: more boundary than the outer loop
    return _drop_collinear(loop)


def _drop_collinear(loop: list[Corner]) -> list[Corner]:
    out = []
    n = len(loop)
    for k in range(n):
        a, b, c = loop[k - 1], loop[k], loop[(k + 1) % n]
        if (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0:
            out.append(b)
    return out
