"""Outlines of curved and composite shapes as simple polygons (arcs, slotted rings, half discs,
unions of boxes), and the bottoms of an outline's recesses.

Curves become inscribed polygons: ``segments`` is the number of sides a *full*
circle would have, and an arc keeps its exact end points, so a curved boundary
lies at most ``r·(1 − cos(π/segments))`` inside its circle.  The riddle builders
(``scripts/showcase_riddles.py``, the riddle generator) draw with these.

Examples
--------
>>> len(arc_points(0, 0, 1, 0, 360, 16))   # a full circle: 16 sides, the end repeats the start
17
>>> ring = slotted_ring(0, 0, 2, 3, 1, 90, 16)
>>> len(ring) > 16, min(y for _, y in ring) == -3.0
(True, True)
>>> union_outline([(0, 0, 2, 1), (0, 1, 1, 2)])   # an L of two boxes
[(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from numpy.typing import NDArray

from .polygon import signed_area
from .rigid import placed

__all__ = ["arc_points", "half_disc", "recess_bottoms", "slotted_ring", "union_outline"]

Point = tuple[float, float]


def arc_points(
    cx: float, cy: float, r: float, start: float, end: float, segments: int
) -> list[Point]:
    """Points on the circle from angle ``start`` to ``end`` (degrees, either sense), inclusive.

    Between the exact end points come the points at the multiples of ``360/segments``
    strictly inside the arc, so a full circle has ``segments`` sides.

    Examples
    --------
    >>> [tuple(round(v, 9) for v in p) for p in arc_points(0, 0, 1, 0, 90, 4)]
    [(1.0, 0.0), (0.0, 1.0)]
    """
    step = 360.0 / segments
    pts = [start]
    if end > start:
        k = math.floor(start / step + 1e-9) + 1
        while k * step < end - 1e-9:
            pts.append(k * step)
            k += 1
    else:
        k = math.ceil(start / step - 1e-9) - 1
        while k * step > end + 1e-9:
            pts.append(k * step)
            k -= 1
    pts.append(end)
    return [(cx + r * math.cos(math.radians(a)), cy + r * math.sin(math.radians(a))) for a in pts]


def slotted_ring(
    cx: float, cy: float, r_in: float, r_out: float, slot: float, facing: float, segments: int
) -> list[Point]:
    """An annulus about ``(cx, cy)`` with a straight slot of width ``slot`` cut towards ``facing``°.

    The slot has parallel sides (a piece narrower than ``slot`` passes it along the
    slot's direction).  The ring is built with its slot up (90°) and turned.

    Examples
    --------
    >>> ring = slotted_ring(0, 0, 1, 2, 0.5, 0, 8)   # the slot facing right
    >>> max(x for x, _ in ring) < 2.0 and min(x for x, _ in ring) == -2.0
    True
    """
    half = slot / 2.0
    a_out = math.degrees(math.acos(half / r_out))  # right slot edge on the outer circle
    a_in = math.degrees(math.acos(half / r_in))
    outer = arc_points(0.0, 0.0, r_out, 180.0 - a_out, 360.0 + a_out, segments)
    inner = arc_points(0.0, 0.0, r_in, 360.0 + a_in, 180.0 - a_in, segments)
    return placed(outer + inner, (0.0, 0.0), facing - 90.0, (cx, cy))


def half_disc(cx: float, cy: float, r: float, segments: int) -> list[Point]:
    """A half disc with its flat side up, centred on ``(cx, cy)`` (the flat side's midpoint).

    Examples
    --------
    >>> [tuple(round(v, 9) + 0.0 for v in p) for p in half_disc(0, 0, 1, 4)]
    [(-1.0, 0.0), (0.0, -1.0), (1.0, 0.0)]
    """
    return arc_points(cx, cy, r, 180.0, 360.0, segments)


def union_outline(rects: Iterable[tuple[float, float, float, float]]) -> list[Point]:
    """The outline (counter-clockwise, from its lowest-leftmost corner) of a union of boxes.

    Boxes are ``(x0, y0, x1, y1)``.  The union must be simply connected and must
    not touch itself at a single corner (a ``ValueError`` says so); the boxes are
    rasterised on the grid of their own coordinates and the covered cells' outer
    edges are chained into one polygon, without the vertices in the middle of
    straight runs.

    Examples
    --------
    >>> union_outline([(0, 0, 1, 1), (1, 0, 2, 1), (1, 1, 2, 2)])
    [(0, 0), (2, 0), (2, 2), (1, 2), (1, 1), (0, 1)]
    """
    rects = list(rects)
    xs = sorted({v for r in rects for v in (r[0], r[2])})
    ys = sorted({v for r in rects for v in (r[1], r[3])})

    def covered(i: int, j: int) -> bool:
        if not (0 <= i < len(xs) - 1 and 0 <= j < len(ys) - 1):
            return False
        mx, my = (xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2
        return any(x0 < mx < x1 and y0 < my < y1 for x0, y0, x1, y1 in rects)

    edges: dict[Point, Point] = {}

    def add(a: Point, b: Point) -> None:
        if a in edges:
            raise ValueError(f"the union touches itself at {a}")
        edges[a] = b

    for i in range(len(xs) - 1):
        for j in range(len(ys) - 1):
            if not covered(i, j):
                continue
            p00, p10 = (xs[i], ys[j]), (xs[i + 1], ys[j])
            p11, p01 = (xs[i + 1], ys[j + 1]), (xs[i], ys[j + 1])
            if not covered(i, j - 1):
                add(p00, p10)
            if not covered(i + 1, j):
                add(p10, p11)
            if not covered(i, j + 1):
                add(p11, p01)
            if not covered(i - 1, j):
                add(p01, p00)
    start = min(edges)
    ring = [start]
    while (nxt := edges[ring[-1]]) != start:
        ring.append(nxt)
    if len(ring) != len(edges):
        raise ValueError("the union of the boxes is not simply connected")
    out = []
    n = len(ring)
    for k, (x, y) in enumerate(ring):
        (px, py), (qx, qy) = ring[k - 1], ring[(k + 1) % n]
        if (x - px) * (qy - y) - (y - py) * (qx - x) != 0:
            out.append((x, y))
    return out


def recess_bottoms(
    outlines: Sequence[tuple[Sequence[Point], bool]],
) -> dict[tuple[int, int], NDArray[np.float64]]:
    """Deepest points of the recesses in outlines, by (axis, side): ``(n, 2)`` arrays.

    Each outline comes with whether the free space is inside it (a border) or
    outside (a wall, a piece).  A recess bottom towards ``side`` (±1) along ``axis``
    is a vertex that reaches farther that way than both its neighbours and at
    which the free space is convex — it lies in a pocket of the object.

    Examples
    --------
    >>> cup = [(0, 0), (4, 0), (4, 3), (3, 3), (2, 1), (1, 3), (0, 3)]   # a wall with a V pocket
    >>> recess_bottoms([(cup, False)])[(1, -1)].tolist()   # the pocket's bottom, reached downwards
    [[2.0, 1.0]]
    """
    found: dict[tuple[int, int], list[Point]] = {
        (a, side): [] for a in (0, 1) for side in (1, -1)
    }
    for outline, free_inside in outlines:
        pts = list(outline)
        ccw = signed_area(pts) > 0
        n = len(pts)
        for k, v in enumerate(pts):
            u, w = pts[k - 1], pts[(k + 1) % n]
            turn = (v[0] - u[0]) * (w[1] - v[1]) - (v[1] - u[1]) * (w[0] - v[0])
            free_convex = (turn > 0) == (ccw == free_inside)
            if turn == 0 or not free_convex:
                continue
            for a in (0, 1):
                for side in (1, -1):
                    if v[a] * side > u[a] * side and v[a] * side > w[a] * side:
                        found[(a, side)].append(v)
    return {k: np.array(v, dtype=float).reshape(-1, 2) for k, v in found.items()}
