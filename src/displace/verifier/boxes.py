"""Bounding boxes: the exact test that clears a slide or a start without building its polygons.

Every polygon a slide sweeps lies inside one box: the moving piece's bounding
box before the slide joined with the one after it.  Every obstacle lies inside
its own bounding box.  When the sweep's box shares no area with any obstacle's
box (touching is sharing none) and lies inside a rectangular border, no polygon
of the sweep can overlap an obstacle, or reach past the border, by any area: the
shapely replay (:meth:`.obstacles.Obstacles.hits`) would find nothing to judge.
So the verifier asks :meth:`Boxes.clear` first and builds shapely geometry only
for what this cannot clear; every overlap it reports, and every figure in it,
comes from the shapely replay.  On Rush Hour boards (rectangles sliding along an
axis among rectangular walls, always touching, never overlapping) every move is
cleared here.

The boxes are made from the very floats the shapely replay uses: a piece's
corners from :func:`displace.riddle.pose.place` (which its convex parts go
through too), and the slid corners by the same one addition each, so a box
holds the swept polygons exactly, not within a rounding.

Examples
--------
>>> square = bounds([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
>>> walls = Boxes((0.0, 0.0, 6.0, 6.0), [bounds([(3.0, 0.0), (4.0, 0.0), (4.0, 1.0), (3.0, 1.0)])])
>>> walls.clear(slid(square, 2.0, 0.0), [])     # slides up to the wall and touches it
True
>>> walls.clear(slid(square, 2.5, 0.0), [])     # into it: the shapely replay must judge
False
>>> walls.clear(slid(square, 0.0, 5.5), [])     # past the border
False
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from itertools import chain

__all__ = ["Box", "Boxes", "bounds", "rectangle", "slid"]

Box = tuple[float, float, float, float]
"""``(xmin, ymin, xmax, ymax)``."""


def bounds(points: Iterable[tuple[float, float]]) -> Box:
    """The bounding box of ``points``.

    >>> bounds([(1.0, 2.0), (-1.0, 5.0), (0.0, 0.0)])
    (-1.0, 0.0, 1.0, 5.0)
    """
    xs, ys = zip(*points, strict=True)
    return (min(xs), min(ys), max(xs), max(ys))


def slid(box: Box, dx: float, dy: float) -> Box:
    """The box holding ``box`` and its translate by ``(dx, dy)``: all that a slide sweeps.

    >>> slid((0.0, 0.0, 1.0, 1.0), -2.0, 0.5)
    (-2.0, 0.0, 1.0, 1.5)
    """
    x0, y0, x1, y1 = box
    return (min(x0, x0 + dx), min(y0, y0 + dy), max(x1, x1 + dx), max(y1, y1 + dy))


def rectangle(polygon: Sequence[tuple[float, float]]) -> Box | None:
    """The box of ``polygon`` when the polygon is that box (its four corners in turn), else ``None``.

    >>> rectangle([(0, 0), (6, 0), (6, 6), (0, 6)])
    (0, 0, 6, 6)
    >>> rectangle([(0, 0), (6, 0), (6, 6), (3, 6), (0, 3)]) is None
    True
    """
    if len(polygon) != 4:
        return None
    box = bounds(polygon)
    x0, y0, x1, y1 = box
    corners = {(x0, y0), (x1, y0), (x1, y1), (x0, y1)}
    if not (x0 < x1 and y0 < y1) or {(x, y) for x, y in polygon} != corners:
        return None
    # consecutive corners share a side (no bow tie)
    if any(
        p[0] != q[0] and p[1] != q[1]
        for p, q in zip(polygon, (*polygon[1:], polygon[0]), strict=True)
    ):
        return None
    return box


class Boxes:
    """A riddle's border (when it is a rectangle) and its walls' bounding boxes."""

    __slots__ = ("border", "walls")

    def __init__(self, border: Box | None, walls: Sequence[Box]) -> None:
        #: the border when it is an axis-aligned rectangle, else ``None`` (nothing is cleared)
        self.border = border
        self.walls = tuple(walls)

    @classmethod
    def of(
        cls, border: Sequence[tuple[float, float]], walls: Iterable[Sequence[tuple[float, float]]]
    ) -> Boxes:
        """The boxes of a border polygon and of wall polygons."""
        return cls(rectangle(border), [bounds(w) for w in walls])

    def clear(self, box: Box, others: Iterable[Box]) -> bool:
        """Whether ``box`` lies inside the border and shares no area with a wall or any of ``others``.

        ``False`` says nothing either way: the shapely replay decides.
        """
        border = self.border
        x0, y0, x1, y1 = box
        # written so that a NaN clears nothing
        if border is None or not (
            border[0] <= x0 and border[1] <= y0 and x1 <= border[2] and y1 <= border[3]
        ):
            return False
        return all(
            x1 <= b[0] or b[2] <= x0 or y1 <= b[1] or b[3] <= y0 for b in chain(self.walls, others)
        )
