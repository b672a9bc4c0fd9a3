"""Rotation windows: the anchor positions from which a turn is free all the way.

Turning a piece from angle ``a`` to ``b`` about its anchor at ``p`` is free when
``p`` lies outside the C-obstacles of every angle in between. Two sets inside that
window are computed here, both conservative (every point of them is a window
point), and any point the planner picks is still checked with the kernel's exact
free turn before it is used:

* :func:`disc_region`: where the disc the piece sweeps about its anchor (radius:
  its farthest vertex) is clear of everything, so any turn is free there. The
  walls and pieces grown by that radius (GEOS buffers; the radius is enlarged so
  the buffers' chords lie outside the true circles).
* :func:`turn_window`: the free regions at angles sampled from ``a`` to ``b`` in
  steps of ``s``, intersected, and eroded by the *sagitta bound*
  ``delta = 2 R sin(s / 4)``: every angle in between is within ``s / 2`` of a
  sample, and turning by ``t`` moves no point of the piece farther than
  ``2 R sin(t / 2)``, so the C-obstacle at any angle in between lies within
  ``delta`` of the C-obstacle at the nearest sample.

Examples
--------
>>> from displace.riddle.io import load
>>> from displace.cspace.space import PieceSpace
>>> r = load("thesis/rotation")
>>> space = PieceSpace(r, "O")
>>> disc = disc_region(space, r.start_state())
>>> disc.contains(shapely.Point(7.5, 5.0))     # O (1 x 6) turns freely where it is
True
>>> round(sagitta(2.0, 4.0), 6)      # radius 2, samples 4 degrees apart
0.06981
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import shapely

from ..riddle.pose import Pose
from .space import united

if TYPE_CHECKING:
    from .space import PieceSpace

__all__ = ["disc_region", "sagitta", "turn_window", "window_point"]

Point = tuple[float, float]

_QUAD_SEGS = 8
#: A buffer puts its vertices on the circle; growing by radius / cos(pi / (4 q)) puts its chords outside.
_CHORD = 1.0 / math.cos(math.pi / (4 * _QUAD_SEGS))


def sagitta(radius: float, step: float) -> float:
    """How far (length) a C-obstacle can move between angle samples ``step`` degrees apart.

    ``2 R sin(step / 4)``: an angle in between is within ``step / 2`` of a sample.

    Examples
    --------
    >>> round(sagitta(1.0, 360.0), 6)
    2.0
    """
    return 2.0 * radius * math.sin(math.radians(step) / 4.0)


def disc_region(space: PieceSpace, state: Sequence[Pose]) -> shapely.Geometry:
    """Anchor positions where the piece may turn by any angle: its turning disc is clear of everything."""
    r = space.radius * _CHORD + 2.0 * space.eps
    border = shapely.Polygon(space.riddle.border)
    walls = [shapely.Polygon(w.polygon) for w in space.riddle.walls]
    others = [space.other_polygon(j, pose) for j, pose in enumerate(state) if j != space.index]
    inside = border.buffer(-r, quad_segs=_QUAD_SEGS)
    if not walls and not others:
        return inside
    grown = united(
        shapely.buffer(np.array([*walls, *others], dtype=object), r, quad_segs=_QUAD_SEGS)
    )
    return shapely.difference(inside, grown)


def turn_window(
    space: PieceSpace, state: Sequence[Pose], a: float, b: float, *, step: float = 1.0
) -> shapely.Geometry:
    """Anchor positions from which turning from ``a`` to ``b`` (through the angles between) is free.

    Conservative: the free regions at angles at most ``step`` apart, intersected and
    eroded by the sagitta bound (see the module docstring).
    """
    n = max(1, math.ceil(abs(b - a) / step - 1e-9))
    samples = np.linspace(a, b, n + 1)
    region = space.free(state, float(samples[0])).region
    for angle in samples[1:]:
        if region.is_empty:
            return region
        region = shapely.intersection(region, space.free(state, float(angle)).region)
    delta = sagitta(space.radius, abs(b - a) / n) * _CHORD + space.eps
    return region.buffer(-delta, quad_segs=_QUAD_SEGS) if not region.is_empty else region


def window_point(
    space: PieceSpace,
    state: Sequence[Pose],
    window: shapely.Geometry,
    near: Point,
    a: float,
    b: float,
) -> Point | None:
    """A point of ``window`` near ``near`` from which the kernel confirms the turn ``a`` -> ``b``.

    Tried in order: ``near`` itself, the window's point nearest to it pulled a little
    inside, and the window's representative point.
    """
    if window.is_empty:
        return None
    candidates: list[Point] = []
    here = shapely.Point(near)
    if window.covers(here):
        candidates.append((float(near[0]), float(near[1])))
    inner = window.buffer(-0.25 * max(space.eps, 1e-3 * _size(window)), quad_segs=2)
    for region in (inner, window):
        if not region.is_empty:
            p = shapely.get_coordinates(shapely.shortest_line(region, here))[0]
            candidates.append((float(p[0]), float(p[1])))
    rep = window.representative_point()
    candidates.append((rep.x, rep.y))
    turn = b - a
    for x, y in candidates:
        if space.turn_ok(state, Pose(x, y, a), turn):
            return (x, y)
    return None


def _size(geometry: shapely.Geometry) -> float:
    x0, y0, x1, y1 = geometry.bounds
    return min(x1 - x0, y1 - y0)
