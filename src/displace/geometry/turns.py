"""Rotation sweeps: when does a convex part turning about a centre first dig into another?

Turning A about ``c`` moves each vertex of A on a circle around ``c``; seen from A,
each vertex of B moves on a circle around ``c`` in the opposite sense. The
interiors overlap deeper than ``eps`` exactly when every half-plane gap of the
Minkowski difference exceeds eps (:func:`.separating_axes.gaps`): for each edge of A, some
vertex of B lies more than eps inside its line, and for each edge of B, some
vertex of A does. Each "vertex more than eps inside a line" holds on one arc of
turn angles (closed form), so the blocked angles are an intersection, over the
``2 K`` edges, of unions of ``K`` arcs. The first blocked angle ``t1`` is found
exactly by advancing to the latest "next start" over the edges until every edge
holds (a handful of vectorised steps).

Contact events are the turns where a vertex of one part crosses an edge segment of
the other (closed form too). The answer is the last contact event at or before
``t1``, i.e. the start of the gap between events that first gets deeper than eps
anywhere, not just at one sample. Grazing contacts never get deeper than eps and
do not block.

:class:`TurnedDepth` answers the other question about a turn, for any number of
angles at once: how deep do the parts overlap at each angle (the scan of the
motion layer's "clear" rotations).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .regions import outward_normals
from .separating_axes import TWO_PI, fold, next_index

__all__ = ["TurnedDepth", "circle_hits", "sweep_angle", "sweep_angle_both", "turn_limits"]

Array = NDArray[np.float64]
_SLACK = 1e-12
#: Angular resolution of the first-blocked search (radians): far below any tolerance.
_TINY = 1e-12


def _dot(u: Array, v: Array) -> Array:
    return u[..., 0] * v[..., 0] + u[..., 1] * v[..., 1]


def _cross(u: Array, v: Array) -> Array:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def circle_hits(p: Array, c: Array, q0: Array, q1: Array) -> Array:
    """CCW turns about ``c`` that bring point ``p`` onto segment ``q0 q1``: ``(..., 2)``.

    Angles lie in ``[0, 2 pi)``; ``nan`` where the circle misses the segment.

    Examples
    --------
    >>> hits = circle_hits(np.array([1.0, 0]), np.zeros(2), np.array([-2.0, 0]), np.array([2.0, 0]))
    >>> np.round(hits / np.pi, 12).tolist()   # half a turn reaches (-1, 0); (1, 0) is at 0
    [1.0, 0.0]
    """
    u, f, e = p - c, q0 - c, q1 - q0
    a = _dot(e, e)
    b = _dot(f, e)
    cc = _dot(f, f) - _dot(u, u)
    disc = b * b - a * cc
    disc = np.where((disc < 0) & (disc > -_SLACK * (b * b + np.abs(a * cc))), 0.0, disc)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(disc)
        s = (-b[..., None] + np.array([-1.0, 1.0]) * root[..., None]) / a[..., None]
    valid = (a[..., None] > 0) & (s >= -_SLACK) & (s <= 1 + _SLACK)
    w = f[..., None, :] + s[..., None] * e[..., None, :]
    uu = u[..., None, :]
    angle = np.mod(np.arctan2(_cross(uu, w), _dot(uu, w)), TWO_PI)
    return np.where(valid, angle, np.nan)


def _wrap(angle: Array) -> Array:
    """``angle`` in ``(-2 pi, 2 pi)`` folded into ``[0, 2 pi)``."""
    return np.where(angle < 0.0, angle + TWO_PI, angle)


def _complex(points: Array) -> NDArray[np.complex128]:
    """``(..., 2)`` float points as ``(...)`` complex numbers (a view when contiguous)."""
    return np.ascontiguousarray(points).view(np.complex128)[..., 0]


def turn_limits(
    va: Array, na: Array, vb: Array, nb: Array, centre: Array, eps: float,
    senses: tuple[float, ...] = (1.0, -1.0),
) -> Array:
    """Free turns ``(S, M)`` of packed parts A ``(M, K, 2)`` about ``centre (M, 2)`` past B.

    One row per sense in ``senses`` (+1 CCW, -1 CW); ``inf`` for a free full turn.
    Points are complex numbers below: ``conj(n) * x`` holds ``n . x`` and ``n x x``.
    """
    m, k = va.shape[:2]
    if m == 0:
        return np.full((len(senses), m), np.inf)
    c = _complex(centre)[:, None, None]
    # two sides: A's edges against B's vertices, B's edges against A's vertices
    normal = np.stack([_complex(na), _complex(nb)], axis=1)  # (M, 2, K)
    own = np.stack([_complex(va), _complex(vb)], axis=1) - c  # each edge's polygon, about c
    other = own[:, ::-1]  # the vertices that turn across those edges
    nbar = normal.conj()
    edge = nbar * own  # real: edge k's line (n.x = level0); imag: where it starts along it
    level0 = edge.real[..., None]
    along = edge.imag
    along_end = (nbar * own[:, :, next_index(k)]).imag
    # seen from B, A's vertices turn the same way as A; seen from A, B's turn the other
    # way: conjugating B's side makes "vertex at polar angle phi from the normal,
    # turned by t, sits at rho cos(t - phi) along it" hold on both sides
    z = nbar[..., None] * other[:, :, None, :]  # (M, 2, K edges, K vertices): rho e^(i phi)
    np.conjugate(z[:, 1], out=z[:, 1])
    along[:, 1] *= -1.0
    along_end[:, 1] *= -1.0
    rho2 = (other.real * other.real + other.imag * other.imag)[:, :, None, :]
    # (1) more than eps inside the line: t - phi in (beta, 2 pi - beta), cos beta =
    #     level / rho: an arc starting at phi + beta, 2 (pi - beta) wide
    level = level0 - eps
    sin = np.sqrt(np.maximum(rho2 - level * level, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        width = 2.0 * np.arccos(np.clip(-level / np.sqrt(rho2), -1.0, 1.0))
    far = np.where(width > 0.0, TWO_PI, np.inf)  # width 0 (or nan): never that deep
    # (2) contact: on the edge segment, at t = phi -+ beta0, along the edge at +-s0
    s02 = rho2 - level0 * level0
    s0 = np.sqrt(np.maximum(s02, 0.0))
    lo = np.minimum(along, along_end)[..., None]
    hi = np.maximum(along, along_end)[..., None]
    meets = (s02 >= -_SLACK * (rho2 + level0 * level0)) & (hi > lo)
    slack = _SLACK * (hi - lo)
    lo, hi = lo - slack, hi + slack
    valid = np.stack([meets & (s0 >= lo) & (s0 <= hi), meets & (s0 <= -lo) & (s0 >= -hi)])
    arm = np.empty((3, *z.shape), dtype=np.complex128)  # e^(i beta) rho and e^(+-i beta0) rho
    arm[0].real, arm[0].imag = level, sin
    arm[1].real, arm[1].imag = level0, -s0
    arm[2].real, arm[2].imag = level0, s0
    turned = z * arm  # (3, M, 2, K, K)
    angle = np.arctan2(turned.imag, turned.real)  # CCW: arc starts, hits -, hits +
    # the other sense: arcs (a, a + w) become (-a - w, -a), the end is phi - beta
    back = np.arctan2(-(z.imag * level - z.real * sin), z.real * level + z.imag * sin)
    n_rows = len(senses) * m
    starts, hit_rows = [], []
    for sense in senses:
        if sense > 0:
            starts.append(angle[0])
            hit_rows.append(angle[1:])
        else:
            starts.append(back)
            hit_rows.append(-angle[1:])
    arc_start = _wrap(np.concatenate(starts).reshape(n_rows, 2 * k, k))
    rep = (len(senses), 1, 1, 1, 1)
    arc_width = np.tile(width[None], rep).reshape(n_rows, 2 * k, k)
    arc_far = np.tile(far[None], rep).reshape(n_rows, 2 * k, k)

    # first t1 >= 0 where every edge has some vertex in its arc: advance t to the
    # latest "next start" over the edges until all hold (monotone, exact)
    t = np.zeros(n_rows)
    for _ in range(2 * k * k + 2):
        y = _wrap(t[:, None, None] - arc_start)  # how far into (or past) each arc
        wait = np.where(y < arc_width, 0.0, arc_far - y)
        step = fold(np.minimum, wait, 2).max(axis=1)
        moving = (step > _TINY) & (t < TWO_PI)
        if not moving.any():
            break
        t = np.minimum(np.where(moving, t + step, t), TWO_PI)
    blocked = t < TWO_PI

    hit_t = _wrap(np.stack(hit_rows, axis=1).reshape(2, n_rows, -1))  # (2, rows, 2 K K)
    hit_ok = np.broadcast_to(valid[:, None], (2, len(senses), *valid.shape[1:]))
    before = hit_ok.reshape(2, n_rows, -1) & (hit_t <= t[:, None] + _TINY)
    last = np.where(before, hit_t, 0.0).max(axis=(0, 2))
    return np.where(blocked, last, np.inf).reshape(len(senses), m)


def sweep_angle(
    va: Array, na: Array, vb: Array, nb: Array, centre: Array, sense: float, eps: float
) -> Array:
    """Free turn (radians) of packed parts A about ``centre (M, 2)`` past parts B: ``(M,)``.

    ``va, na, vb, nb`` are ``(M, K, 2)`` packed pairs (see :func:`.separating_axes.pack`),
    ``sense`` is +1 (CCW) or -1 (CW). ``inf`` when the full turn is free; 0 when
    the pair already overlaps or touches and the turn pushes in.

    Examples
    --------
    >>> from displace.geometry.separating_axes import pack
    >>> v, n = pack([[(0, 0), (2, 0), (2, 1), (0, 1)], [(0, 1.5), (2, 1.5), (2, 3), (0, 3)]])
    >>> sweep_angle(v[:1], n[:1], v[1:], n[1:], np.array([[1.0, 0.5]]), 1, 1e-9)
    array([0.64350111])
    """
    return turn_limits(va, na, vb, nb, centre, eps, (1.0 if sense > 0 else -1.0,))[0]


def sweep_angle_both(
    va: Array, na: Array, vb: Array, nb: Array, centre: Array, eps: float
) -> tuple[Array, Array]:
    """:func:`sweep_angle` for both senses at once (the arcs are shared): ``(ccw, cw)``.

    Examples
    --------
    >>> from displace.geometry.separating_axes import pack
    >>> v, n = pack([[(0, 0), (2, 0), (2, 1), (0, 1)], [(0, 1.5), (2, 1.5), (2, 3), (0, 3)]])
    >>> sweep_angle_both(v[:1], n[:1], v[1:], n[1:], np.array([[1.0, 0.5]]), 1e-9)
    (array([0.64350111]), array([0.64350111]))
    """
    ccw, cw = turn_limits(va, na, vb, nb, centre, eps)
    return ccw, cw


class TurnedDepth:
    """Penetration depth of convex parts turned about a centre into fixed convex parts, per angle.

    Turned by ``θ`` about the centre, the moving parts' edge normals turn with
    them while their extents on those normals stay what they were; and every
    projection of one set on the other's normals is ``cos θ · a + sin θ · b`` for
    dot and cross products ``a``, ``b`` computed once.  So one ``(n, 2)`` by
    ``(2, T)`` product per family of axes answers any number of angles: no
    vertices are turned.  The tables are small and built in plain Python (numpy's
    call overhead would dominate); they are laid out so that numpy reduces only
    leading axes, which it does fast.

    ``moving`` and ``fixed`` are convex CCW parts (point sequences); the moving
    ones are given at angle 0.

    Examples
    --------
    A bar 6 long overlaps a post by 0.5; turned upright it is 2 clear of it:

    >>> bar = [[(-3, -0.5), (3, -0.5), (3, 0.5), (-3, 0.5)]]
    >>> post = [[(2.5, -0.5), (3.5, -0.5), (3.5, 0.5), (2.5, 0.5)]]
    >>> TurnedDepth(bar, post, (0.0, 0.0)).depth(np.radians([0.0, 90.0])).round(6).tolist()
    [0.5, -2.0]
    """

    def __init__(
        self,
        moving: Sequence[Sequence[tuple[float, float]]],
        fixed: Sequence[Sequence[tuple[float, float]]],
        centre: tuple[float, float],
    ) -> None:
        cx, cy = centre
        mv = _padded([[(x - cx, y - cy) for x, y in part] for part in moving])
        fv = _padded([[(x - cx, y - cy) for x, y in part] for part in fixed])
        mn, fn = (
            _padded([outward_normals(v) for v in mv]),
            _padded([outward_normals(v) for v in fv]),
        )
        pairs = [(p, q) for p in range(len(mv)) for q in range(len(fv))]
        swapped = [(q, p) for p, q in pairs]
        # the moving normals on the fixed vertices; turning keeps the moving parts'
        # extents on their own normals
        self._on_moving = _dot_cross(mn, fv, pairs, 1.0)
        self._moving_shape = (len(fv[0]), len(mn[0]), len(pairs))
        self._moving_lo, self._moving_hi = _own_extents(mn, mv, [p for p, _ in pairs])
        # the fixed normals on the moving vertices: a fixed normal sees a vertex turned
        # by θ at cos θ·dot - sin θ·cross
        self._on_fixed = _dot_cross(fn, mv, swapped, -1.0)
        self._fixed_shape = (len(mv[0]), len(fn[0]), len(pairs))
        self._fixed_lo, self._fixed_hi = _own_extents(fn, fv, [q for _, q in pairs])

    def depth(self, angles: ArrayLike) -> Array:
        """The deepest overlap of any moving part with any fixed part at each angle (radians).

        Positive where some pair overlaps by that much, negative where all are apart.
        """
        theta = np.asarray(angles, dtype=np.float64).reshape(-1)
        t = len(theta)
        cs = np.array([np.cos(theta), np.sin(theta)])  # (2, T)
        # a moving normal turned by θ sees a fixed vertex at cos θ·dot + sin θ·cross
        on_m = (self._on_moving @ cs).reshape(*self._moving_shape, t)
        own = np.minimum(self._moving_hi, on_m.max(axis=0)) - np.maximum(
            self._moving_lo, on_m.min(axis=0)
        )
        on_f = (self._on_fixed @ cs).reshape(*self._fixed_shape, t)
        theirs = np.minimum(self._fixed_hi, on_f.max(axis=0)) - np.maximum(
            self._fixed_lo, on_f.min(axis=0)
        )
        pair = np.minimum(own.min(axis=0), theirs.min(axis=0))  # (P*Q, T)
        return pair.max(axis=0)


def _padded(rows: list[list[tuple[float, float]]]) -> list[list[tuple[float, float]]]:
    """Rows of points made equally long by repeating each row's last point (changes no extent)."""
    k = max(len(r) for r in rows)
    return [r + [r[-1]] * (k - len(r)) for r in rows]


def _dot_cross(normals: list, verts: list, pairs: list, sign: float) -> Array:
    """``(n·v, sign · n×v)`` for part ``a``'s normals and part ``b``'s vertices of each pair ``(a, b)``.

    Laid out (vertex, normal, pair) and flattened to ``(n, 2)``.
    """
    return np.array(
        [
            (nx * vx + ny * vy, sign * (nx * vy - ny * vx))
            for v in range(len(verts[0]))
            for e in range(len(normals[0]))
            for a, b in pairs
            for (nx, ny), (vx, vy) in ((normals[a][e], verts[b][v]),)
        ]
    ).reshape(-1, 2)


def _own_extents(normals: list, verts: list, parts: list[int]) -> tuple[Array, Array]:
    """Each listed part's min and max on its own normals: ``(normal, len(parts), 1)`` each."""
    proj = [
        [[nx * x + ny * y for x, y in verts[p]] for p in parts for nx, ny in (normals[p][e],)]
        for e in range(len(normals[0]))
    ]
    lo = np.array([[min(r) for r in row] for row in proj])[..., None]
    hi = np.array([[max(r) for r in row] for row in proj])[..., None]
    return lo, hi
