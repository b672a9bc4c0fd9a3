"""Convex parts of a piece and the regions they sweep, built with shapely (GEOS).

A piece is split into convex parts once (itself when convex, else the triangles of
a constrained Delaunay triangulation).  A slide of a convex part sweeps exactly the
convex hull of the part and its translate; a rotation is sampled so finely that the
arc of the farthest vertex deviates from its chords by less than ``eps / 4``, and
each pair of consecutive samples contributes the hull of the two placements.

Examples
--------
>>> parts = convex_parts([(0, 0), (2, 0), (2, 2), (1, 2), (1, 1), (0, 1)])  # an L
>>> parts.shape
(4, 3, 2)
>>> float(sum(h.area for h in slide_hulls(convex_parts([(0, 0), (1, 0), (1, 1), (0, 1)]), 2, 0)))
3.0
>>> hulls = turn_hulls(convex_parts([(0, 0), (1, 0), (1, 1), (0, 1)]), (0.0, 0.0), 90.0, 1e-3)
>>> import shapely
>>> round(shapely.union_all(hulls).area, 2)  # quarter of a disc of radius sqrt(2), plus the square
2.57
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely
from numpy.typing import NDArray

from ..riddle.pose import Pose, place

__all__ = [
    "TURN_CHUNK",
    "TURN_CHUNK_EDGES",
    "convex_parts",
    "parts_at",
    "slide_hulls",
    "turn_chunks",
    "turn_hulls",
    "turn_samples",
]

#: samples per chunk of a long turn: bounds the memory and the time of one check
TURN_CHUNK = 500
#: edges of parts per chunk (samples × parts × edges): a piece of many edges takes fewer samples
TURN_CHUNK_EDGES = 40_000

Point = tuple[float, float]
Parts = NDArray[np.float64]  # shape (parts, vertices per part, 2)


def convex_parts(polygon: Sequence[Point]) -> Parts:
    """Split a simple polygon into convex parts of equal vertex count.

    A convex polygon is its own single part; otherwise the parts are the triangles
    of GEOS's constrained Delaunay triangulation of the polygon.

    Examples
    --------
    >>> convex_parts([(0, 0), (1, 0), (1, 1)]).shape
    (1, 3, 2)
    """
    poly = shapely.Polygon(polygon)
    hull = poly.convex_hull
    if hull.area - poly.area <= 1e-12 * max(hull.area, 1.0):
        return np.asarray(poly.exterior.coords[:-1], dtype=float)[None, :, :]
    triangles = shapely.get_parts(shapely.constrained_delaunay_triangles(poly))
    return np.stack([np.asarray(t.exterior.coords[:-1], dtype=float) for t in triangles])


def parts_at(parts: Parts, anchor0: Point, angle0: float, pose: Pose) -> Parts:
    """The start-pose ``parts`` of a piece moved to ``pose`` (the model's rigid motion).

    Examples
    --------
    >>> parts_at(convex_parts([(0, 0), (1, 0), (1, 1)]), (0, 0), 0.0, Pose(5, 0, 0)).tolist()
    [[[5.0, 0.0], [6.0, 0.0], [6.0, 1.0]]]
    """
    flat = place([tuple(p) for p in parts.reshape(-1, 2)], anchor0, angle0, pose)
    return np.asarray(flat, dtype=float).reshape(parts.shape)


def _hulls(points: NDArray[np.float64]) -> NDArray[np.object_]:
    """Convex hull of each point set in an ``(n, m, 2)`` array."""
    return shapely.convex_hull(shapely.multipoints(points))


def slide_hulls(parts: Parts, dx: float, dy: float) -> NDArray[np.object_]:
    """The region each convex part sweeps when translated by ``(dx, dy)``.

    Examples
    --------
    >>> [h.bounds for h in slide_hulls(convex_parts([(0, 0), (1, 0), (1, 1), (0, 1)]), 0, -2)]
    [(0.0, -2.0, 1.0, 1.0)]
    """
    moved = parts + np.array([dx, dy], dtype=float)
    return _hulls(np.concatenate([parts, moved], axis=1))


def turn_samples(radius: float, degrees: float, eps: float) -> int:
    """How many equal steps a turn by ``degrees`` needs so that its sagitta stays below eps/4.

    The sagitta of a step ``d`` at ``radius`` is ``radius * (1 - cos(d / 2))``.  A turn
    of 360 degrees or more sweeps the full circle, so it is sampled as one.

    Examples
    --------
    >>> turn_samples(3.0, 90.0, 1e-5), turn_samples(3.0, 720.0, 1e-5) == turn_samples(3.0, 360.0, 1e-5)
    (609, True)
    """
    sweep = math.radians(min(abs(degrees), 360.0))
    if radius <= 0.0 or sweep == 0.0:
        return 1
    ratio = eps / (4.0 * radius)
    step = 2.0 * math.acos(1.0 - ratio) if ratio < 1.0 else math.pi
    step = min(step, math.pi / 16.0)
    return max(1, math.ceil(sweep / step))


def turn_chunks(
    parts: Parts, centre: Point, degrees: float, eps: float
) -> list[tuple[float, float]]:
    """A turn cut into ``(start, degrees)`` pieces of at most :data:`TURN_CHUNK` samples each.

    A piece of many edges takes fewer samples per chunk, at most
    :data:`TURN_CHUNK_EDGES` edges turned in all, each a polygon of the cover
    (a bar of 2,000 vertices: one chunk of 500 samples was a million polygons,
    built and checked in GEOS calls that ran past the deadline).  Checked one after the
    other, the pieces cover the same sweep at the same resolution; no piece is a
    full turn unless the whole turn is.  No parts: nothing to check.

    Examples
    --------
    >>> square = convex_parts([(1, 0), (2, 0), (2, 1), (1, 1)])
    >>> turn_chunks(square, (0.0, 0.0), 90.0, 1e-3)
    [(0.0, 90.0)]
    >>> len(turn_chunks(square, (0.0, 0.0), 90.0, 1e-9))   # 52,523 samples
    106
    >>> len(turn_chunks(np.repeat(square, 2500, axis=0), (0.0, 0.0), 90.0, 1e-3))  # 53 samples
    14
    """
    if len(parts) == 0:
        return []
    radius = float(np.sqrt(((parts - np.asarray(centre, dtype=float)) ** 2).sum(axis=-1)).max())
    per_chunk = min(TURN_CHUNK, max(1, TURN_CHUNK_EDGES // (parts.shape[0] * parts.shape[1])))
    k = max(1, math.ceil(turn_samples(radius, degrees, eps) / per_chunk))
    return [(j * degrees / k, degrees / k) for j in range(k)]


def turn_hulls(parts: Parts, centre: Point, degrees: float, eps: float) -> NDArray[np.object_]:
    """Polygons covering the region the convex ``parts`` sweep turning about ``centre``.

    The turn is cut into ``n`` sampled steps (:func:`turn_samples`).  A point is
    swept either because it lies in a part at some sample, or because an edge
    passes over it between two samples; so the cover is every part at every sample
    plus, for each step, the quadrilateral between each edge's two positions.  Each
    edge is first split at the foot of the perpendicular from the centre: then its
    points' distances to the centre grow monotonically along it, the quadrilateral
    is simple, and it differs from the exact edge sweep only by the arcs'
    sagittas (below ``eps / 4``).  (Hulls of whole parts at consecutive samples
    would not do: a long part pivoting along a neighbour's edge would seem to cut
    into it by the step angle times its length.)

    Examples
    --------
    >>> import shapely
    >>> cover = turn_hulls(convex_parts([(1, 0), (2, 0), (2, 1), (1, 1)]), (0, 0), 90.0, 1e-3)
    >>> round(float(shapely.union_all(cover).area), 2)   # quarter annulus r = 1..sqrt(5), plus one square
    4.14
    """
    c = np.asarray(centre, dtype=float)
    rel = parts - c
    radius = float(np.sqrt((rel**2).sum(axis=-1)).max())
    sweep = min(abs(degrees), 360.0) * (1.0 if degrees >= 0 else -1.0)
    n = turn_samples(radius, degrees, eps)
    angles = np.radians(np.linspace(0.0, sweep, n + 1))
    cos, sin = np.cos(angles), np.sin(angles)

    def turn(points: NDArray[np.float64]) -> NDArray[np.float64]:
        """``points`` (..., 2) relative to the centre, at every sample: (n + 1, ..., 2)."""
        x, y = points[..., 0], points[..., 1]
        shape = (-1,) + (1,) * x.ndim
        co, si = cos.reshape(shape), sin.reshape(shape)
        return np.stack([c[0] + co * x - si * y, c[1] + si * x + co * y], axis=-1)

    poses = turn(rel).reshape(-1, rel.shape[1], 2)  # every part at every sample
    a = rel.reshape(-1, 2)
    b = np.roll(rel, -1, axis=1).reshape(-1, 2)
    d = b - a
    length2 = (d**2).sum(axis=1)
    t = np.where(length2 > 0, -(a * d).sum(axis=1) / np.where(length2 > 0, length2, 1.0), 0.0)
    inside = (t > 0.0) & (t < 1.0)
    foot = a + t[:, None] * d
    starts = np.concatenate([a[~inside], a[inside], foot[inside]])
    ends = np.concatenate([b[~inside], foot[inside], b[inside]])
    s0, s1 = turn(starts), turn(ends)  # (n + 1, edges, 2)
    quads = np.stack([s0[:-1], s1[:-1], s1[1:], s0[1:]], axis=2).reshape(-1, 4, 2)
    return np.concatenate([shapely.polygons(poses), shapely.polygons(quads)])
