"""Convex parts packed into padded arrays, and the vectorised separating-axis kernels.

A stack of ``P`` convex CCW polygons with at most ``K`` vertices becomes two
``(P, K, 2)`` arrays: vertices (short polygons repeat their last vertex) and unit
outward edge normals (edge ``k`` runs from vertex ``k`` to ``k + 1``; a padding
edge has zero length and repeats the closing edge's normal, which changes no
projection). Every kernel below works on any leading batch shape, so pairwise and
scene-wide queries share one implementation.

For convex polygons the edge normals of both are the only separating axes that
matter, and the minimum interval overlap over them is the penetration depth. More
precisely, the Minkowski difference ``A - B`` has exactly the edge normals of ``A``
and the negated edge normals of ``B``; its support in those directions, ``hA(n) -
min_B n`` and ``hB(m) - min_A m``, are the ``2 K`` half-plane "gaps" a slide or a
turn has to close (:func:`gaps`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "TWO_PI",
    "axis_limits",
    "fold",
    "gaps",
    "gaps_soa",
    "pack",
    "projections",
    "repad",
    "rotated",
    "sat_depth",
    "slide_limits",
    "sweep_entry",
]

Array = NDArray[np.float64]
TWO_PI = 2.0 * np.pi
_NEXT: dict[int, NDArray[np.intp]] = {}


def next_index(k: int) -> NDArray[np.intp]:
    """``[1, 2, ..., k - 1, 0]``: the next vertex of each packed vertex (cached)."""
    idx = _NEXT.get(k)
    if idx is None:
        idx = _NEXT[k] = np.roll(np.arange(k), -1)
    return idx


def fold(ufunc: np.ufunc, x: Array, axis: int) -> Array:
    """``ufunc.reduce(x, axis)``, as elementwise operations on slices when the axis is short.

    numpy reduces a short inner axis element by element; for the few vertices or
    axes of a convex part, combining whole slices is several times faster.

    Examples
    --------
    >>> fold(np.minimum, np.array([[3.0, 1.0, 2.0], [0.0, 5.0, 4.0]]), axis=-1).tolist()
    [1.0, 0.0]
    """
    n = x.shape[axis]
    if n > 16 or n == 0:
        return ufunc.reduce(x, axis=axis)
    if axis == 0:
        out = x[0]
        for i in range(1, n):
            out = ufunc(out, x[i])
        return out
    moved = np.moveaxis(x, axis, 0)
    out = moved[0]
    for i in range(1, n):
        out = ufunc(out, moved[i])
    return out


def edge_normals(verts: Array) -> Array:
    """Unit outward normals of packed CCW vertices ``(..., K, 2)`` (padding: closing normal)."""
    edge = verts[..., next_index(verts.shape[-2]), :] - verts  # padding edges have zero length
    length = np.hypot(edge[..., 0], edge[..., 1])
    normals = np.empty_like(edge)
    with np.errstate(divide="ignore", invalid="ignore"):
        normals[..., 0] = edge[..., 1] / length
        normals[..., 1] = -edge[..., 0] / length
    short = length == 0.0
    if short.any():
        normals[short] = np.broadcast_to(normals[..., -1:, :], normals.shape)[short]
    return normals


def pack(parts: Sequence[ArrayLike], k: int | None = None) -> tuple[Array, Array]:
    """Pad convex CCW parts to ``k`` vertices: ``(vertices, normals)``, each ``(P, k, 2)``.

    Examples
    --------
    >>> v, n = pack([[(0, 0), (1, 0), (0, 1)]], k=4)
    >>> v[0].tolist()
    [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]]
    >>> n[0].round(3).tolist()
    [[0.0, -1.0], [0.707, 0.707], [-1.0, -0.0], [-1.0, -0.0]]
    """
    arrays = [np.asarray(p, dtype=np.float64) for p in parts]
    k = max((len(p) for p in arrays), default=3) if k is None else k
    if all(len(p) == k for p in arrays):
        verts = np.array(arrays, dtype=np.float64).reshape(len(arrays), k, 2)
    else:
        verts = np.empty((len(arrays), k, 2))
        for i, p in enumerate(arrays):
            verts[i, : len(p)] = p
            verts[i, len(p) :] = p[-1]
    return verts, edge_normals(verts)


def projections(verts: Array, axes: Array) -> tuple[Array, Array]:
    """Min and max of ``verts (..., K, 2)`` projected on ``axes (..., M, 2)``: ``(..., M)``.

    Examples
    --------
    >>> lo, hi = projections(np.array([[0.0, 0], [2, 1]]), np.array([[1.0, 0], [0, 1]]))
    >>> lo.tolist(), hi.tolist()
    ([0.0, 0.0], [2.0, 1.0])
    """
    proj = axes @ np.swapaxes(verts, -1, -2)
    return fold(np.minimum, proj, -1), fold(np.maximum, proj, -1)


def sat_depth(va: Array, na: Array, vb: Array, nb: Array) -> Array:
    """Penetration depth of packed convex pairs (negative: separation along an axis).

    Examples
    --------
    >>> v, n = pack([[(0, 0), (2, 0), (2, 2), (0, 2)], [(1.5, 0), (3, 0), (3, 2), (1.5, 2)]])
    >>> float(sat_depth(v[0], n[0], v[1], n[1]))
    0.5
    """
    axes = np.concatenate([na, nb], axis=-2)
    a_lo, a_hi = projections(va, axes)
    b_lo, b_hi = projections(vb, axes)
    return fold(np.minimum, np.minimum(a_hi, b_hi) - np.maximum(a_lo, b_lo), -1)


def gaps(va: Array, na: Array, vb: Array, nb: Array) -> Array:
    """Support of the Minkowski difference ``A - B`` on its ``2 K`` edge normals: ``(..., 2K)``.

    The first ``K`` are on A's normals (``max_A n - min_B n``), the last ``K`` on
    B's negated normals (``max_B m - min_A m``). The interiors overlap deeper than
    ``d`` exactly when every gap exceeds ``d``; the smallest gap is the penetration
    depth (negative: separated).

    Examples
    --------
    >>> v, n = pack([[(0, 0), (2, 0), (2, 2), (0, 2)], [(1.5, 0), (3, 0), (3, 2), (1.5, 2)]])
    >>> gaps(v[0], n[0], v[1], n[1]).tolist()
    [2.0, 0.5, 2.0, 3.0, 2.0, 3.0, 2.0, 0.5]
    """
    # elementwise, not matmul: batched 2 x K products are far slower through BLAS
    ax, ay = na[..., 0], na[..., 1]
    bx, by = nb[..., 0], nb[..., 1]
    own_a = ax * va[..., 0] + ay * va[..., 1]  # edge k's line: the max of A on its normal k
    own_b = bx * vb[..., 0] + by * vb[..., 1]
    b_on_a = fold(
        np.minimum, ax[..., None] * vb[..., None, :, 0] + ay[..., None] * vb[..., None, :, 1], -1
    )
    a_on_b = fold(
        np.minimum, bx[..., None] * va[..., None, :, 0] + by[..., None] * va[..., None, :, 1], -1
    )
    return np.concatenate([own_a - b_on_a, own_b - a_on_b], axis=-1)


def slide_limits(g: Array, speed: Array, eps: float) -> Array:
    """Free travel from half-plane gaps ``g (H, ...)`` closing at ``speed (H, ..., D)``.

    Moving by ``t`` changes gap ``h`` to ``g[h] + t * speed[h]``; the pieces
    penetrate deeper than ``eps`` while every gap exceeds eps. Returns ``(..., D)``;
    see :func:`sweep_entry` for the rule. ``speed`` must have no negative zeros.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / speed  # speed 0: +inf, so (eps - g) * inv is all or nothing
        ahead = speed >= 0.0
        t = (eps - g)[..., None] * inv
        enter = np.where(ahead, t, -np.inf).max(axis=0)
        leave = np.where(ahead, np.inf, t).min(axis=0)
        contact = np.where(ahead, (-g)[..., None] * inv, -np.inf).max(axis=0)  # eps = 0
    blocked = (enter < leave) & (leave > 0.0)
    # steep approach (penetration speed > 1/2): stop at contact; grazing: creep up to eps
    steep = contact >= enter - 2.0 * eps
    stop = np.maximum(np.where(steep, contact, enter - eps), 0.0)
    return np.where(blocked, stop, np.inf)


def rotated(points: Array, angle: Array, centre: Array | None = None) -> Array:
    """Rotate ``points (..., K, 2)`` CCW by ``angle (...)`` about ``centre (..., 2)``.

    Without a centre the points are directions (normals) and rotate about the origin.

    Examples
    --------
    >>> rotated(np.array([[2.0, 1.0]]), np.array(np.pi), np.array([1.0, 1.0])).round(12)
    array([[0., 1.]])
    """
    cos, sin = np.cos(angle)[..., None], np.sin(angle)[..., None]
    rel = points if centre is None else points - centre[..., None, :]
    out = np.stack(
        [cos * rel[..., 0] - sin * rel[..., 1], sin * rel[..., 0] + cos * rel[..., 1]], axis=-1
    )
    return out if centre is None else out + centre[..., None, :]


def sweep_entry(va: Array, na: Array, vb: Array, nb: Array, directions: Array, eps: float) -> Array:
    """Free travel of packed parts A along unit ``directions`` past parts B: ``(..., D)``.

    ``directions`` is ``(D, 2)``, shared by all pairs, or ``(..., D, 2)``, per pair.

    A ray cast of the origin through the Minkowski difference ``A - B``, whose
    supporting half-planes are exactly the edge normals of A and the negated edge
    normals of B (:func:`gaps`): each half-plane allows an interval of travel ``t``;
    the pieces penetrate deeper than ``eps`` during the intersection ``(enter,
    exit)`` of those intervals. When that is non-empty and ahead, the travel stops
    at first contact when the approach is steep (depth grows faster than half the
    travel), else at ``enter - eps``: a grazing approach may creep up to ``eps``
    deep (which still counts as touching), so slides along nearly parallel walls
    stay possible. Already overlapping (deeper than eps) gives 0; never blocked
    gives ``inf``. Parts are assumed wider than ``2 eps`` in every direction.

    Examples
    --------
    >>> v, n = pack([[(0, 0), (1, 0), (1, 1), (0, 1)], [(3, 0), (4, 0), (4, 1), (3, 1)]])
    >>> sweep_entry(v[0], n[0], v[1], n[1], np.array([[1.0, 0], [0, 1]]), 1e-9).tolist()
    [2.0, inf]
    """
    g = gaps(va, na, vb, nb)  # (..., 2K)
    axes = np.concatenate([na, -nb], axis=-2)  # moving A by t d grows gap h by t axes[h].d
    speed = axes @ np.swapaxes(directions, -1, -2) + 0.0  # (..., 2K, D); + 0.0: no -0.0
    # half-plane axis first, for the reductions
    return slide_limits(np.moveaxis(g, -1, 0), np.moveaxis(speed, -2, 0), eps)


def repad(verts: Array, normals: Array, k: int) -> tuple[Array, Array]:
    """Packed ``(P, K, 2)`` arrays padded further to ``k >= K`` vertices.

    Examples
    --------
    >>> v, n = pack([[(0, 0), (1, 0), (0, 1)]])
    >>> repad(v, n, 5)[0].shape
    (1, 5, 2)
    """
    extra = k - verts.shape[1]
    if extra <= 0:
        return verts, normals
    return (
        np.concatenate([verts, np.repeat(verts[:, -1:], extra, axis=1)], axis=1),
        np.concatenate([normals, np.repeat(normals[:, -1:], extra, axis=1)], axis=1),
    )


def gaps_soa(va: Array, na: Array, vb: Array, nb: Array) -> Array:
    """:func:`gaps` for ``(2, K, pairs)`` arrays: ``(2K, pairs)``."""
    own_a = na[0] * va[0] + na[1] * va[1]  # (K, pairs): edge k's line, the max on n_k
    own_b = nb[0] * vb[0] + nb[1] * vb[1]
    b_on_a = na[0][:, None] * vb[0][None] + na[1][:, None] * vb[1][None]  # (K, K, pairs)
    a_on_b = nb[0][:, None] * va[0][None] + nb[1][:, None] * va[1][None]
    b_on_a = fold(np.minimum, b_on_a.transpose(1, 0, 2), 0)
    a_on_b = fold(np.minimum, a_on_b.transpose(1, 0, 2), 0)
    return np.concatenate([own_a - b_on_a, own_b - a_on_b])


def axis_limits(g: Array, axes: Array, eps: float) -> Array:
    """:func:`slide_limits` along +x, -x, +y, -y: ``(4, pairs)``, two axes both ways.

    ``g (H, pairs)`` are the half-plane gaps, ``axes (2, H, pairs)`` their normals'
    coordinates (no negative zeros). Along ``-d`` every speed flips, so the lower
    bounds of ``d`` are the upper bounds of ``-d``, negated. A half-plane that does
    not move (speed 0, ``1 / speed = +inf``) bounds ``d`` from below and ``-d`` from
    above by ``+-inf`` (``nan`` for a tie), which blocks neither or both.
    """
    m = g.shape[1]
    both = np.empty((2, *axes.shape))  # (eps, 0) x (x, y) x H x pairs
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.divide(1.0, axes)  # 1 / speed along +x and +y
        np.multiply(eps - g, inv, out=both[0])
        np.multiply(-g, inv, out=both[1])
    ahead = inv >= 0.0
    # lower bounds along +d: enter (eps) and contact (0); upper bounds: leave, -contact(-d)
    bounds = np.empty((3, 2, 2, m))  # enter / contact / leave, x / y, +d / -d
    np.max(np.where(ahead, both, -np.inf), axis=2, out=bounds[:2, :, 0])
    np.min(np.where(ahead, np.inf, both), axis=2, out=bounds[:2, :, 1])
    bounds[2, :, 0] = bounds[0, :, 1]  # leave along +d
    np.negative(bounds[:2, :, 1], out=bounds[:2, :, 1])  # -d: enter -leave(+d), contact
    np.negative(bounds[0, :, 0], out=bounds[2, :, 1])  # leave along -d: -enter(+d)
    enter, contact, leave = bounds.reshape(3, 4, m)  # rows in AXIS_DIRECTIONS order
    blocked = (enter < leave) & (leave > 0.0)
    steep = contact >= enter - 2.0 * eps
    stop = np.maximum(np.where(steep, contact, enter - eps), 0.0)
    return np.where(blocked, stop, np.inf)
