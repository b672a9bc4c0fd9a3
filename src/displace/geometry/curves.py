"""Curves as polygon vertices within a chord error: Bézier curves and circular or elliptical arcs.

A drawn outline (an SVG path) is made of lines, Bézier curves and elliptical arcs;
a riddle's outlines are polygons.  :func:`flatten_cubic` subdivides a cubic Bézier
until both control points lie within the chord error of the chord: the curve lies in
the convex hull of its control points, so every point of it is then within the error
of the chord.  :func:`arc_steps` is the number of equal steps that keeps an arc of
radius ``R`` within the error: a step of angle ``θ`` strays ``R (1 - cos(θ / 2))`` (the
sagitta) from its chord.

Examples
--------
>>> flatten_cubic((0, 0), (1, 0), (2, 0), (3, 0), 0.1)    # a straight curve: one chord
[(3, 0)]
>>> arc_steps(radius=10.0, sweep_degrees=90.0, chord_error=0.01)
18
"""

from __future__ import annotations

import math

__all__ = ["arc_steps", "flatten_cubic", "flatten_quadratic"]

Point = tuple[float, float]

_MAX_DEPTH = 18  # subdivision depth: 2**18 pieces at most, far beyond any vertex limit


def flatten_cubic(p0: Point, c1: Point, c2: Point, p3: Point, err: float) -> list[Point]:
    """A cubic Bézier as vertices after ``p0`` up to ``p3``, every point of it within ``err``.

    >>> len(flatten_cubic((0, 0), (0, 1), (1, 1), (1, 0), 0.001))
    32
    """
    out: list[Point] = []
    stack = [(p0, c1, c2, p3, 0)]
    while stack:
        a, b, c, d, depth = stack.pop()
        if depth >= _MAX_DEPTH or max(_off_chord(b, a, d), _off_chord(c, a, d)) <= err:
            out.append(d)
            continue
        ab, bc, cd = _mid(a, b), _mid(b, c), _mid(c, d)
        abc, bcd = _mid(ab, bc), _mid(bc, cd)
        m = _mid(abc, bcd)
        stack.append((m, bcd, cd, d, depth + 1))  # the second half, drawn after the first
        stack.append((a, ab, abc, m, depth + 1))
    return out


def flatten_quadratic(p0: Point, c: Point, p2: Point, err: float) -> list[Point]:
    """A quadratic Bézier (raised to the cubic it is) as vertices after ``p0`` up to ``p2``.

    >>> flatten_quadratic((0, 0), (1, 0), (2, 0), 0.1)
    [(2, 0)]
    """
    c1 = (p0[0] + 2 / 3 * (c[0] - p0[0]), p0[1] + 2 / 3 * (c[1] - p0[1]))
    c2 = (p2[0] + 2 / 3 * (c[0] - p2[0]), p2[1] + 2 / 3 * (c[1] - p2[1]))
    return flatten_cubic(p0, c1, c2, p2, err)


def arc_steps(radius: float, sweep_degrees: float, chord_error: float) -> int:
    """How many equal steps keep an arc of ``radius`` within ``chord_error`` of its chords.

    An error as large as the radius allows quarter-turn steps.

    >>> arc_steps(1.0, 360.0, 2.0)
    4
    """
    if 0.0 < chord_error < radius:
        step = 2.0 * math.acos(1.0 - chord_error / radius)
    else:
        step = math.pi / 2
    return max(1, math.ceil(math.radians(abs(sweep_degrees)) / step - 1e-9))


def _mid(p: Point, q: Point) -> Point:
    return ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)


def _off_chord(p: Point, a: Point, b: Point) -> float:
    """Distance from ``p`` to the segment ``a``–``b``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    dd = dx * dx + dy * dy
    t = 0.0 if dd == 0.0 else min(1.0, max(0.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / dd))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)
