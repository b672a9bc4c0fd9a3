"""The coordinate lattice of a riddle: the greatest step every coordinate is a multiple of.

Axis-aligned sliding-block puzzles live on such a lattice, and then the lattice
points are every place where stopping a slide can matter (the ``lattice`` slide
stop, :class:`~displace.motion.sliding_blocks.SlidingBlockGenerator`).

Examples
--------
>>> from displace.riddle.io import load
>>> riddle_lattice(load("thesis/obstacles-2"))
(1.0, 0.5)
>>> riddle_lattice(load("intro/rings")) is None   # arcs: no common step
True
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from fractions import Fraction
from functools import reduce

from ..riddle.riddle import Riddle

__all__ = ["absolute_lattice", "coordinate_lattice", "points_lattice", "riddle_lattice"]


def coordinate_lattice(values: Sequence[float], max_denominator: int = 1000) -> float | None:
    """The greatest step ``g`` with every value a multiple of ``g`` (``None`` if there is none).

    >>> coordinate_lattice([0, 1.5, 4, 10]), coordinate_lattice([0, 4, 6.0])
    (0.5, 2.0)
    >>> coordinate_lattice([0, math.pi]) is None
    True
    """
    if all(float(v).is_integer() for v in values):  # whole numbers (Rush Hour): no fractions
        g = math.gcd(*(int(v) for v in values))
        return float(g) if g else None
    fracs = []
    for v in values:
        f = Fraction(v).limit_denominator(max_denominator)
        if abs(float(f) - v) > 1e-9 * max(1.0, abs(v)):
            return None
        fracs.append(f)
    den = reduce(math.lcm, (f.denominator for f in fracs), 1)
    ints = [int(f * den) for f in fracs]
    g = reduce(math.gcd, ints, 0)
    return g / den if g else None


def points_lattice(points: Iterable[tuple[float, float]]) -> tuple[float, float] | None:
    """The lattice ``(gx, gy)`` of the points' x and y coordinates (``None`` if either has none).

    >>> points_lattice([(0, 0), (3, 1.5), (6, 0.5)])
    (3.0, 0.5)
    """
    pts = list(points)
    gx = coordinate_lattice([x for x, _ in pts])
    gy = coordinate_lattice([y for _, y in pts])
    return None if gx is None or gy is None else (gx, gy)


def _vertices(riddle: Riddle) -> list[tuple[float, float]]:
    pts = list(riddle.border) + [q for w in riddle.walls for q in w.polygon]
    return pts + [q for p in riddle.pieces for q in p.polygon]


def riddle_lattice(riddle: Riddle) -> tuple[float, float] | None:
    """The lattice of every vertex and every target offset (a target is reached by translation).

    ``None`` when the coordinates share no common step.
    """
    offsets = []
    for t in riddle.targets:
        ax, ay = riddle.piece(t.piece).anchor
        offsets.append((t.anchor[0] - ax, t.anchor[1] - ay))
    return points_lattice(_vertices(riddle) + offsets)


def absolute_lattice(riddle: Riddle) -> tuple[float, float] | None:
    """The lattice of every vertex and every target anchor itself (not its offset).

    The stricter test a sliding-block puzzle's cells need: the targets on the lattice too.

    >>> from displace.riddle.io import load
    >>> absolute_lattice(load("puzzles/klotski"))
    (1.0, 1.0)
    """
    return points_lattice(_vertices(riddle) + [t.anchor for t in riddle.targets])
