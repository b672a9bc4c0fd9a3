"""Congruence of polygons: the rigid motion (turn, then shift) that carries one onto another.

A drawn target outline is the drawn piece moved somewhere else; :func:`rigid_match`
recovers that motion.  Both polygons are normalised (counter-clockwise, no repeated or
collinear vertices), so a different starting vertex, orientation or extra collinear
points do not matter.  With as many vertices on both sides, every cyclic pairing of
vertices is scored at once by circular cross-correlation (an FFT of the vertices as
complex numbers); otherwise both boundaries are resampled at equal arc-length steps
and paired the same way.  Reflections are not rigid motions: a mirror image does not
match.

The reported ``distance`` is the largest distance from a vertex of either polygon (the
first one moved) to the other's boundary: zero for an exact match, and about the
largest misplacement otherwise.

Examples
--------
>>> square = [(0, 0), (2, 0), (2, 1), (0, 1)]
>>> m = rigid_match(square, [(5, 5), (5, 7), (4, 7), (4, 5)])   # turned a quarter, moved
>>> round(m.angle, 9), [round(v, 9) for v in m.translation], m.distance < 1e-12
(90.0, [5.0, 5.0], True)
>>> rigid_match(square, [(0, 0), (3, 0), (3, 1), (0, 1)]).distance   # not congruent
0.5
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .measurement import point_segment_distances
from .polygon import centroid, normalized
from .rigid import cos_sin

__all__ = ["RigidMatch", "motion_distance", "rigid_match", "turned_match"]

_RESAMPLED = (64, 4096)  # fewest and most arc-length samples when vertex counts differ
_CHUNK = 256  # rows of the vertex-to-boundary distance computed at once


class RigidMatch(NamedTuple):
    """Turn ``angle`` (degrees, counter-clockwise, about the origin), then shift by ``translation``."""

    angle: float
    translation: tuple[float, float]
    distance: float

    def apply(self, point: tuple[float, float]) -> tuple[float, float]:
        """Where the motion takes ``point``.

        >>> RigidMatch(90.0, (1.0, 0.0), 0.0).apply((1.0, 0.0))
        (1.0, 1.0)
        """
        c, s = cos_sin(self.angle)
        x, y = point
        return (c * x - s * y + self.translation[0], s * x + c * y + self.translation[1])


def rigid_match(a: ArrayLike, b: ArrayLike, tol: float = 0.0) -> RigidMatch:
    """The rigid motion carrying polygon ``a`` onto polygon ``b``.

    Among the distinct fits within ``tol`` (``distance <= tol``) the one with the
    smallest turn is returned, so a square matched to itself turns by 0°, not 90°
    (a tie: counter-clockwise); when none is within ``tol``, the closest one found.
    A dense outline fits at many neighbouring vertex pairings: they are one fit, whose
    turn is its best pairing's, so a generous ``tol`` does not pull the turn towards 0°.

    Examples
    --------
    >>> sq = [(0, 0), (1, 0), (1, 1), (0, 1)]
    >>> rigid_match(sq, [(3, 0), (4, 0), (4, 1), (3, 1)], tol=1e-9).angle
    0.0
    """
    pa, pb = normalized(a), normalized(b)
    if len(pa) == len(pb):
        za, zb = _complex(pa), _complex(pb)
    else:
        n = min(max(_RESAMPLED[0], 4 * max(len(pa), len(pb))), _RESAMPLED[1])
        za, zb = _complex(_resample(pa, n)), _complex(_resample(pb, n))
    ma, mb = za.mean(), zb.mean()
    ca, cb = za - ma, zb - mb
    # corr[s] = sum_i conj(ca_i) * cb_(i+s): the best turn pairing vertex i with i + s
    corr = np.fft.ifft(np.conj(np.fft.fft(ca)) * np.fft.fft(cb))
    energy = float(np.vdot(ca, ca).real + np.vdot(cb, cb).real)
    rms = np.sqrt(np.maximum(energy - 2.0 * np.abs(corr), 0.0) / len(ca))
    turns = np.angle(corr)
    # the rms from the correlation loses precision to cancellation: a little slack, then exact checks
    slack = 1e-6 * math.sqrt(energy / len(ca))
    close = np.flatnonzero(rms <= tol + slack)
    reach = float(np.abs(ca).max()) or 1.0  # a turn by t radians moves a vertex up to reach * t
    best: RigidMatch | None = None
    for s in [*_representatives(close, turns, rms, tol / reach, 0.05 * tol + slack),
              int(np.argmin(rms))]:  # fmt: skip
        rot = complex(np.exp(1j * turns[s]))
        shift = complex(mb - rot * ma)
        match = RigidMatch(
            _degrees(float(turns[s])),
            (shift.real, shift.imag),
            _distance(pa, pb, rot, shift),
        )
        if match.distance <= tol:
            return match
        if best is None or match.distance < best.distance:
            best = match
    assert best is not None
    return best


def _representatives(
    close: NDArray[np.intp], turns: NDArray[np.float64], rms: NDArray[np.float64],
    spread: float, near: float,
) -> list[int]:
    """One pairing per distinct fit, the fits in order of their smallest turn.

    Pairings whose turns lie within ``spread`` radians of each other (a chain of them,
    round the circle) are one fit: a dense outline matches at many neighbouring
    pairings.  A fit's pairing is the one of smallest turn among those within ``near``
    of the fit's best rms, so a fit is not biased towards 0° by the tolerance, while a
    circle (all equally good) still turns by 0°.
    """
    if not len(close):
        return []
    by_turn = close[np.argsort(turns[close], kind="stable")]
    t = turns[by_turn]
    cuts = np.flatnonzero(np.diff(t) > spread) + 1
    chains = [list(c) for c in np.split(by_turn, cuts)]
    if len(chains) > 1 and t[0] + 2 * math.pi - t[-1] <= spread:
        chains[0] = chains.pop() + chains[0]  # the last chain runs on past 180° into the first
    reps = []
    for chain in chains:
        c = np.asarray(chain)
        good = c[rms[c] <= rms[c].min() + near]
        reps.append(int(good[np.argmin(np.abs(turns[good]))]))
    return sorted(reps, key=lambda k: (abs(turns[k]), -turns[k]))  # a tie: counter-clockwise


def motion_distance(a: ArrayLike, b: ArrayLike, angle: float, translation: ArrayLike) -> float:
    """How far polygon ``a``, turned by ``angle`` degrees about the origin and shifted, is from ``b``.

    The largest distance from a vertex of either polygon to the other's boundary.

    >>> motion_distance([(0, 0), (1, 0), (1, 1), (0, 1)], [(2, 0), (3, 0), (3, 1), (2, 1)], 0, (2, 0))
    0.0
    """
    rot = complex(*cos_sin(angle))
    tx, ty = np.asarray(translation, dtype=float)
    return _distance(normalized(a), normalized(b), rot, complex(tx, ty))


def turned_match(a: ArrayLike, b: ArrayLike, degrees: float) -> RigidMatch:
    """Polygon ``a`` turned by ``degrees`` about the origin and shifted centroid onto ``b``'s.

    For a turn that is given, not searched for (a target drawn with its angle stated).

    >>> turned_match([(0, 0), (2, 0), (2, 1), (0, 1)], [(5, 5), (5, 7), (4, 7), (4, 5)], 90.0)
    RigidMatch(angle=90.0, translation=(5.0, 5.0), distance=0.0)
    """
    c, s = cos_sin(degrees)
    (px, py), (qx, qy) = centroid(a), centroid(b)
    shift = (float(qx - (c * px - s * py)), float(qy - (s * px + c * py)))
    return RigidMatch(degrees, shift, motion_distance(a, b, degrees, shift))


def _complex(points: NDArray[np.float64]) -> NDArray[np.complex128]:
    return points[:, 0] + 1j * points[:, 1]


def _resample(points: NDArray[np.float64], n: int) -> NDArray[np.float64]:
    """``n`` points at equal arc-length steps along the closed boundary, from vertex 0."""
    closed = np.vstack([points, points[:1]])
    seg = np.hypot(*np.diff(closed, axis=0).T)
    at = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.arange(n) * (at[-1] / n)
    return np.column_stack([np.interp(s, at, closed[:, 0]), np.interp(s, at, closed[:, 1])])


def _distance(pa: NDArray, pb: NDArray, rot: complex, shift: complex) -> float:
    """Largest vertex-to-boundary distance, both ways, after moving ``pa``."""
    z = _complex(pa) * rot + shift
    moved = np.column_stack([z.real, z.imag])
    worst = 0.0
    for pts, poly in ((moved, pb), (pb, moved)):
        for k in range(0, len(pts), _CHUNK):
            worst = max(worst, float(point_segment_distances(pts[k : k + _CHUNK], poly).max()))
    return worst


def _degrees(radians: float) -> float:
    d = math.degrees(radians)
    return 180.0 if d <= -180.0 else d + 0.0
