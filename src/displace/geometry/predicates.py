"""Overlap predicates: touching is not overlap, penetration deeper than eps is."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .contact import eps_of
from .polygon import as_points
from .separating_axes import pack, repad, sat_depth
from .shape import Shape
from .tolerance import Tolerance

__all__ = [
    "convex_overlap",
    "deepest_triangle",
    "grid_in_polygon",
    "point_in_polygon",
    "shapes_overlap",
]


def convex_overlap(a: ArrayLike, b: ArrayLike, tol: Tolerance | float) -> bool:
    """Whether convex polygons overlap: penetration deeper than eps along every axis.

    Examples
    --------
    >>> square = np.array([(0, 0), (1, 0), (1, 1), (0, 1)])
    >>> convex_overlap(square, square + (1, 0), Tolerance(1e-9))   # shared edge
    False
    >>> convex_overlap(square, square + (0.5, 0.5), Tolerance(1e-9))
    True
    """
    verts, normals = pack([as_points(a), as_points(b)])
    return bool(sat_depth(verts[0], normals[0], verts[1], normals[1]) > eps_of(tol))


def _boxes_apart(a: Shape, b: Shape, eps: float) -> bool:
    (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) = a.bounds, b.bounds
    return ax1 <= bx0 + eps or bx1 <= ax0 + eps or ay1 <= by0 + eps or by1 <= ay0 + eps


def shapes_overlap(a: Shape, b: Shape, tol: Tolerance | float) -> bool:
    """Whether any part of ``a`` overlaps any part of ``b`` (box, then circle broad phase).

    Examples
    --------
    >>> ell = Shape.from_polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)])
    >>> notch = Shape.from_polygon([(1, 1), (2, 1), (2, 2), (1, 2)])
    >>> shapes_overlap(ell, notch, Tolerance(1e-9)), shapes_overlap(ell, ell, Tolerance(1e-9))
    (False, True)
    """
    eps = eps_of(tol)
    if _boxes_apart(a, b, eps):
        return False
    ia, ib = np.divmod(np.arange(len(a.parts) * len(b.parts)), len(b.parts))
    near = np.hypot(*(a.centres[ia] - b.centres[ib]).T) < a.radii[ia] + b.radii[ib] - eps
    if not near.any():
        return False
    k = max(a.vertices.shape[1], b.vertices.shape[1])
    va, na = repad(a.vertices, a.normals, k)
    vb, nb = repad(b.vertices, b.normals, k)
    ia, ib = ia[near], ib[near]
    return bool((sat_depth(va[ia], na[ia], vb[ib], nb[ib]) > eps).any())


def point_in_polygon(point: ArrayLike, polygon: ArrayLike, eps: float = 0.0) -> bool:
    """Whether ``point`` lies in the closed simple polygon (or within ``eps`` of its boundary).

    Examples
    --------
    >>> ell = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    >>> point_in_polygon((0.5, 1.5), ell), point_in_polygon((1.5, 1.5), ell)
    (True, False)
    >>> point_in_polygon((1, 1.5), ell)   # on the boundary
    True
    """
    p = as_points(polygon)
    x, y = np.asarray(point, dtype=np.float64)
    a, b = p, np.roll(p, -1, axis=0)
    d = b - a
    # distance to each edge segment: closed boundary counts as inside
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / (d * d).sum(axis=1), 0, 1)
    gap = np.hypot(a[:, 0] + s * d[:, 0] - x, a[:, 1] + s * d[:, 1] - y)
    if np.nanmin(gap) <= eps:
        return True
    # crossing number of a rightward ray
    straddle = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = a[:, 0] + (y - a[:, 1]) * d[:, 0] / d[:, 1]
    return bool(np.count_nonzero(straddle & (x_cross > x)) % 2)


def grid_in_polygon(xs: ArrayLike, ys: ArrayLike, polygon: ArrayLike) -> NDArray[np.bool_]:
    """Whether each grid point ``(xs[j], ys[i])`` lies inside the simple polygon: ``(len(ys), len(xs))``.

    Scanlines with the even-odd rule: each point counts the edges its row crosses
    left of it.  Points on the boundary may fall
    either way.

    Examples
    --------
    >>> ell = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    >>> grid_in_polygon([0.5, 1.5], [0.5, 1.5], ell).astype(int).tolist()
    [[1, 1], [1, 0]]
    """
    gx = np.asarray(xs, dtype=np.float64)
    gy = np.asarray(ys, dtype=np.float64)
    a = as_points(polygon)
    b = np.roll(a, -1, axis=0)
    y = gy[:, None]
    straddles = (a[None, :, 1] > y) != (b[None, :, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = a[None, :, 0] + (y - a[None, :, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    # each crossing counts for the points from the first one at or right of it: mark
    # that point, and a running sum along each row counts the crossings left of a point
    order = np.argsort(gx, kind="stable")
    first = np.searchsorted(gx[order], np.where(straddles, cross, np.inf), side="left")
    nx = len(gx)
    rows = np.arange(len(gy))[:, None] * (nx + 1)
    marks = np.bincount((rows + first).ravel(), minlength=len(gy) * (nx + 1))
    left = np.cumsum(marks.reshape(len(gy), nx + 1)[:, :nx], axis=1)
    out = np.empty(left.shape, dtype=bool)
    out[:, order] = left % 2 == 1
    return out


def deepest_triangle(triangles: ArrayLike, point: ArrayLike) -> int:
    """The CCW triangle ``(n, 3, 2)`` that holds ``point`` most deeply (or is least far from it).

    Depth is the least signed distance from ``point`` to a triangle's edge lines
    (positive inside), so a point just outside every triangle, by rounding, still
    finds its nearest one.

    Examples
    --------
    >>> tris = [[(0, 0), (1, 0), (0, 1)], [(1, 0), (1, 1), (0, 1)]]
    >>> deepest_triangle(tris, (0.9, 0.8)), deepest_triangle(tris, (-0.1, 0.2))
    (1, 0)
    """
    a = np.asarray(triangles, dtype=np.float64)
    p = np.asarray(point, dtype=np.float64)
    e = a[:, [1, 2, 0]] - a
    length = np.maximum(np.hypot(e[..., 0], e[..., 1]), 1e-300)
    side = (e[..., 0] * (p[1] - a[..., 1]) - e[..., 1] * (p[0] - a[..., 0])) / length
    return int(np.argmax(side.min(axis=1)))
