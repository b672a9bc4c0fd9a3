"""Rectilinear polygons on a coordinate lattice, as sets of whole cells.

A polygon whose edges are all horizontal or vertical and whose vertices lie on
the lattice is exactly a union of lattice cells: the cells whose centres it
contains.  :func:`polygon_cells` finds them by a scan line per row of cells
(even-odd rule over the vertical edges), in integer arithmetic.

Examples
--------
>>> sorted(polygon_cells([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]))   # an L
[(0, 0), (0, 1), (1, 0)]
>>> to_units([(0.0, 0.0), (1.5, 3.0)], (0.5, 1.0), (0.0, 0.0), 1e-9)
[(0, 0), (3, 3)]
>>> is_rectilinear([(0, 0), (2, 0), (1, 1)])
False
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

__all__ = ["Cell", "is_rectilinear", "polygon_cells", "to_units"]

Cell = tuple[int, int]
Point = tuple[float, float]


def is_rectilinear(polygon: Sequence[tuple[float, float]]) -> bool:
    """Whether every edge of ``polygon`` is horizontal or vertical (and it has at least 4 vertices)."""
    if len(polygon) < 4:
        return False
    for (ax, ay), (bx, by) in zip(polygon, [*polygon[1:], polygon[0]], strict=True):
        if ax != bx and ay != by:
            return False
    return True


def to_units(
    points: Iterable[Point], step: tuple[float, float], origin: Point, eps: float
) -> list[Cell] | None:
    """``points`` in whole lattice steps from ``origin``, or ``None`` if one is off the lattice."""
    gx, gy = step
    ox, oy = origin
    out = []
    for x, y in points:
        ux, uy = round((x - ox) / gx), round((y - oy) / gy)
        if abs(ux * gx + ox - x) > eps or abs(uy * gy + oy - y) > eps:
            return None
        out.append((ux, uy))
    return out


def polygon_cells(polygon: Sequence[Cell]) -> set[Cell]:
    """The cells ``(x, y)`` (cell ``[x, x+1] × [y, y+1]``) inside a rectilinear lattice polygon."""
    if len(polygon) == 4:  # a rectangle
        xs = sorted({x for x, _ in polygon})
        ys = sorted({y for _, y in polygon})
        if len(xs) == len(ys) == 2:
            return {(x, y) for x in range(xs[0], xs[1]) for y in range(ys[0], ys[1])}
    verticals = [
        (ax, min(ay, by), max(ay, by))
        for (ax, ay), (bx, by) in zip(polygon, [*polygon[1:], polygon[0]], strict=True)
        if ax == bx and ay != by
    ]
    if not verticals:
        return set()
    y_lo = min(v[1] for v in verticals)
    y_hi = max(v[2] for v in verticals)
    cells: set[Cell] = set()
    for row in range(y_lo, y_hi):
        xs = sorted(x for x, lo, hi in verticals if lo <= row < hi)
        for a, b in zip(xs[::2], xs[1::2], strict=False):
            cells.update((x, row) for x in range(a, b))
    return cells
