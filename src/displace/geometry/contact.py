"""Exact contact: how far can a part slide, or turn, before it digs into another?

Pairwise functions take convex CCW vertex arrays (or :class:`Polygon`); the
``shape_*`` versions take :class:`Shape` unions of convex parts and return the
minimum over part pairs that survive a bounding-circle broad phase. All of them
share the vectorised kernels in :mod:`.separating_axes` (slides) and :mod:`.turns` (turns).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .polygon import Polygon, as_points
from .separating_axes import pack, repad, sweep_entry
from .shape import Shape
from .tolerance import Tolerance
from .turns import sweep_angle

__all__ = [
    "eps_of",
    "free_angle",
    "free_travel",
    "shape_free_angle",
    "shape_free_travel",
    "unit",
]

Array = NDArray[np.float64]


def eps_of(tol: Tolerance | float) -> float:
    """The absolute length ``eps`` of a :class:`Tolerance` (or a bare float).

    Examples
    --------
    >>> eps_of(Tolerance(1e-6)), eps_of(0.5)
    (1e-06, 0.5)
    """
    return tol.eps if isinstance(tol, Tolerance) else float(tol)


def unit(direction: ArrayLike) -> Array:
    """``direction`` scaled to length 1.

    Examples
    --------
    >>> unit((3, 4)).tolist()
    [0.6, 0.8]
    """
    d = np.asarray(direction, dtype=np.float64)
    length = float(np.hypot(d[0], d[1]))
    if length == 0.0:
        raise ValueError("direction must be non-zero")
    return d / length


def _points(polygon: ArrayLike | Polygon) -> Array:
    return polygon.points if isinstance(polygon, Polygon) else as_points(polygon)


def free_travel(
    a: ArrayLike | Polygon, b: ArrayLike | Polygon, direction: ArrayLike, tol: Tolerance | float
) -> float:
    """How far convex ``a`` can slide along ``direction`` before its interior meets ``b``'s.

    ``inf`` when never blocked; 0 when touching and the direction pushes in, or
    when already overlapping; a slide along a shared edge is free. See
    :func:`.separating_axes.sweep_entry` for the exact rule.

    Examples
    --------
    >>> square = np.array([(0, 0), (1, 0), (1, 1), (0, 1)])
    >>> tol = Tolerance(1e-9)
    >>> free_travel(square, square + (3, 0.5), (1, 0), tol)
    2.0
    >>> free_travel(square, square + (1, 0), (0, 1), tol)   # sliding along a shared edge
    inf
    >>> free_travel(square, square + (1, 0), (1, 0), tol)   # touching, pushing in
    0.0
    """
    verts, normals = pack([_points(a), _points(b)])
    d = unit(direction)[None]
    return float(sweep_entry(verts[0], normals[0], verts[1], normals[1], d, eps_of(tol))[0])


def free_angle(
    a: ArrayLike | Polygon,
    b: ArrayLike | Polygon,
    centre: ArrayLike,
    sense: int,
    tol: Tolerance | float,
) -> float:
    """How far (radians) convex ``a`` can turn about ``centre`` before its interior meets ``b``'s.

    ``sense`` is +1 for counter-clockwise, -1 for clockwise; ``centre`` may lie
    outside ``a``. ``inf`` when the full turn is free. See :mod:`.turns`.

    Examples
    --------
    >>> bar = [(-2, -0.1), (2, -0.1), (2, 0.1), (-2, 0.1)]
    >>> post = [(0.9, 1), (1.1, 1), (1.1, 3), (0.9, 3)]
    >>> round(free_angle(bar, post, (0, 0), +1, Tolerance(1e-9)), 6)   # post corner meets top edge
    0.670497
    >>> free_angle(bar, [(5, 5), (6, 5), (6, 6)], (0, 0), -1, Tolerance(1e-9))
    inf
    """
    verts, normals = pack([_points(a), _points(b)])
    c = np.asarray(centre, dtype=np.float64)[None]
    return float(
        sweep_angle(verts[:1], normals[:1], verts[1:], normals[1:], c, sense, eps_of(tol))[0]
    )


def _pair_arrays(a: Shape, b: Shape, ia: NDArray, ib: NDArray) -> tuple[Array, ...]:
    k = max(a.vertices.shape[1], b.vertices.shape[1])
    va, na = repad(a.vertices, a.normals, k)
    vb, nb = repad(b.vertices, b.normals, k)
    return va[ia], na[ia], vb[ib], nb[ib]


def shape_free_travel(a: Shape, b: Shape, direction: ArrayLike, tol: Tolerance | float) -> float:
    """:func:`free_travel` for shapes: the minimum over part pairs in ``a``'s swept strip.

    Examples
    --------
    >>> ell = Shape.from_polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)])
    >>> block = Shape.from_polygon([(1.5, 1.5), (2.5, 1.5), (2.5, 2.5), (1.5, 2.5)])
    >>> round(shape_free_travel(block, ell, (-1, 0), Tolerance(1e-9)), 12)   # into the notch
    0.5
    """
    eps = eps_of(tol)
    d = unit(direction)
    ia, ib = np.divmod(np.arange(len(a.parts) * len(b.parts)), len(b.parts))
    rel = b.centres[ib] - a.centres[ia]
    reach = a.radii[ia] + b.radii[ib] + eps
    ahead = (np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]) < reach) & (rel @ d > -reach)
    if not ahead.any():
        return float("inf")
    va, na, vb, nb = _pair_arrays(a, b, ia[ahead], ib[ahead])
    return float(sweep_entry(va, na, vb, nb, d[None], eps).min())


def shape_free_angle(
    a: Shape, b: Shape, centre: ArrayLike, sense: int, tol: Tolerance | float
) -> float:
    """:func:`free_angle` for shapes: the minimum over part pairs within ``a``'s swept disc.

    Examples
    --------
    >>> bar = Shape.from_polygon([(-2, -0.1), (2, -0.1), (2, 0.1), (-2, 0.1)])
    >>> post = Shape.from_polygon([(0.9, 1), (1.1, 1), (1.1, 3), (0.9, 3)])
    >>> round(shape_free_angle(bar, post, (0, 0), +1, Tolerance(1e-9)), 6)
    0.670497
    """
    eps = eps_of(tol)
    c = np.asarray(centre, dtype=np.float64)
    ia, ib = np.divmod(np.arange(len(a.parts) * len(b.parts)), len(b.parts))
    # each part of a sweeps the disc around c of radius (its farthest vertex)
    swept = np.hypot(*(a.vertices - c).transpose(2, 0, 1)).max(axis=1)
    near = np.hypot(*(b.centres[ib] - c).T) < swept[ia] + b.radii[ib] + eps
    if not near.any():
        return float("inf")
    va, na, vb, nb = _pair_arrays(a, b, ia[near], ib[near])
    centres = np.broadcast_to(c, (len(va), 2))
    return float(sweep_angle(va, na, vb, nb, centres, sense, eps).min())
