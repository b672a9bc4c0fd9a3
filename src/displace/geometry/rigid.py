"""The rigid motion of the plane: a turn about a point, then a translation.

Every placement in displace goes through :func:`cos_sin`: a piece at a pose (the
riddle layer), a kernel shape (:meth:`.shape.Shape.transformed`), a polygon
(:func:`.polygon.transformed`) and the plain-Python parts of the corridor test.
Turns are in degrees, as poses are, so that a quarter turn is exact: ``cos 90°``
is 0, not ``6e-17``, and a square turned by 90° keeps integer corners.

Examples
--------
>>> cos_sin(90.0), cos_sin(-180.0), [round(v, 12) for v in cos_sin(30.0)]
((0.0, 1.0), (-1.0, 0.0), [0.866025403784, 0.5])
>>> placed([(1.0, 0.0), (2.0, 0.0)], about=(1.0, 0.0), degrees=90.0, to=(5.0, 5.0))
[(5.0, 5.0), (5.0, 6.0)]
"""

from __future__ import annotations

import math
from collections.abc import Sequence

__all__ = ["cos_sin", "placed"]

_QUARTERS = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))


def cos_sin(degrees: float) -> tuple[float, float]:
    """Cosine and sine of a counter-clockwise turn by ``degrees``; exact at multiples of 90°.

    Other angles give ``math.cos`` and ``math.sin`` of ``math.radians(degrees)``
    (no reduction modulo 360: callers that want one reduce first).

    Examples
    --------
    >>> cos_sin(270.0), cos_sin(-90.0)
    ((0.0, -1.0), (0.0, -1.0))
    """
    quarter = degrees / 90.0
    if quarter == int(quarter):
        return _QUARTERS[int(quarter) % 4]
    r = math.radians(degrees)
    return math.cos(r), math.sin(r)


def placed(
    points: Sequence[tuple[float, float]],
    about: tuple[float, float],
    degrees: float,
    to: tuple[float, float],
) -> list[tuple[float, float]]:
    """``points`` turned by ``degrees`` about ``about``, then moved so that ``about`` lands on ``to``.

    Plain Python floats (a few vertices: faster than numpy).  ``+ 0.0`` turns a
    negative zero into zero, so exact placements print without a sign.

    Examples
    --------
    >>> placed([(0.0, 0.0), (2.0, 1.0)], about=(0.0, 0.0), degrees=180.0, to=(0.0, 0.0))
    [(0.0, 0.0), (-2.0, -1.0)]
    """
    c, s = cos_sin(degrees)
    ax, ay = about
    tx, ty = to
    return [
        (tx + c * (px - ax) - s * (py - ay) + 0.0, ty + s * (px - ax) + c * (py - ay) + 0.0)
        for px, py in points
    ]
