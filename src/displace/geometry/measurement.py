"""Distances between convex parts: separation and penetration depth."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .polygon import as_points
from .separating_axes import pack, sat_depth

__all__ = ["disc_blocked_intervals", "distance", "penetration_depth", "point_segment_distances"]


def point_segment_distances(points: ArrayLike, polygon: ArrayLike) -> NDArray[np.float64]:
    """Distance from each point to the boundary of ``polygon``: ``(n,)``.

    Examples
    --------
    >>> point_segment_distances([(0.5, 2), (3, 0)], [(0, 0), (1, 0), (1, 1), (0, 1)]).tolist()
    [1.0, 2.0]
    """
    q = as_points(points)[:, None, :]
    a = as_points(polygon)[None]
    d = np.roll(a, -1, axis=1) - a
    s = np.clip(((q - a) * d).sum(axis=2) / (d * d).sum(axis=2), 0.0, 1.0)
    gap = a + s[..., None] * d - q
    return np.hypot(gap[..., 0], gap[..., 1]).min(axis=1)


def distance(a: ArrayLike, b: ArrayLike) -> float:
    """Euclidean distance between convex polygons; 0 when they touch or overlap.

    Examples
    --------
    >>> square = np.array([(0, 0), (1, 0), (1, 1), (0, 1)])
    >>> distance(square, square + (4, 4)), distance(square, square + (1, 0))
    (4.242640687119285, 0.0)
    """
    pa, pb = as_points(a), as_points(b)
    verts, normals = pack([pa, pb])
    if sat_depth(verts[0], normals[0], verts[1], normals[1]) >= 0.0:
        return 0.0
    # disjoint convex polygons: the closest pair involves a vertex of one of them
    return float(min(point_segment_distances(pa, pb).min(), point_segment_distances(pb, pa).min()))


def penetration_depth(a: ArrayLike, b: ArrayLike) -> float:
    """Shortest translation separating convex polygons' interiors; 0 when they do not overlap.

    Examples
    --------
    >>> square = np.array([(0, 0), (1, 0), (1, 1), (0, 1)])
    >>> penetration_depth(square, square + (0.75, 0.5)), penetration_depth(square, square + 3)
    (0.25, 0.0)
    """
    verts, normals = pack([as_points(a), as_points(b)])
    return max(0.0, float(sat_depth(verts[0], normals[0], verts[1], normals[1])))


def disc_blocked_intervals(
    parts: Sequence[ArrayLike], origin: ArrayLike, direction: ArrayLike, radius: float
) -> NDArray[np.float64]:
    """Where a disc moving along a line meets convex parts: ``(n, 2)`` intervals of ``t``.

    The disc of ``radius`` is centred on ``origin + t·direction`` (``direction`` a
    unit vector); row ``k`` is the open interval of ``t`` on which it comes closer
    than ``radius`` to part ``k``'s interior (``(inf, -inf)`` when it never does).
    The points within ``radius`` of a convex part form a convex set, so its
    intersection with the line is one interval, spanned by the discs around the
    part's vertices and the rectangles along its edges.  A piece that turns about
    its anchor sweeps the disc of its largest vertex distance: where the disc is
    clear, the piece can turn all the way round.

    Examples
    --------
    >>> square = [(4, -1), (6, -1), (6, 1), (4, 1)]
    >>> disc_blocked_intervals([square], (0, 0), (1, 0), 1.0).tolist()   # 3 < t < 7
    [[3.0, 7.0]]
    >>> disc_blocked_intervals([square], (0, 3), (1, 0), 1.0).tolist()   # passes above
    [[inf, -inf]]
    """
    if not len(parts):
        return np.empty((0, 2))
    arrays = [as_points(part) for part in parts]
    counts = np.array([len(v) for v in arrays])
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    v = np.concatenate(arrays) - np.asarray(origin, dtype=float)
    # each vertex's successor in its own part
    nxt = np.arange(len(v)) + 1
    nxt[starts + counts - 1] = starts
    d = np.asarray(direction, dtype=float)
    n = np.array([-d[1], d[0]])
    r2 = radius * radius
    with np.errstate(invalid="ignore", divide="ignore"):
        # discs around the vertices
        u, w = v @ d, v @ n
        half = np.sqrt(np.maximum(r2 - w * w, 0.0))
        near = w * w < r2
        lo = np.where(near, u - half, np.inf)
        hi = np.where(near, u + half, -np.inf)
        # rectangles along the edges: 0 <= (t·d - q)·e <= |e| and |(t·d - q)·m| < radius
        e = v[nxt] - v
        length = np.hypot(e[:, 0], e[:, 1])
        e = e / length[:, None]
        m = np.stack([e[:, 1], -e[:, 0]], axis=1)
        t0 = np.full(len(v), -np.inf)
        t1 = np.full(len(v), np.inf)
        for c0, c1, bound_lo, bound_hi in (
            (-(v * e).sum(axis=1), e @ d, 0.0, length),
            (-(v * m).sum(axis=1), m @ d, -radius, radius),
        ):
            moving = np.abs(c1) > 1e-12
            safe = np.where(moving, c1, 1.0)
            a0, a1 = (bound_lo - c0) / safe, (bound_hi - c0) / safe
            t0 = np.where(moving, np.maximum(t0, np.minimum(a0, a1)), t0)
            t1 = np.where(moving, np.minimum(t1, np.maximum(a0, a1)), t1)
            inside = (bound_lo <= c0) & (c0 <= bound_hi)
            t1 = np.where(moving | inside, t1, -np.inf)
        hit = (t0 < t1) & (length > 0)
        lo = np.minimum(lo, np.where(hit, t0, np.inf))
        hi = np.maximum(hi, np.where(hit, t1, -np.inf))
    return np.stack([np.minimum.reduceat(lo, starts), np.maximum.reduceat(hi, starts)], axis=1)
