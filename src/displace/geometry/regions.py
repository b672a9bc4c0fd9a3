"""Regions made of a few small convex polygons, in plain Python floats: boxes, sweeps, overlap.

A :class:`Region` is a list of convex CCW :class:`Part` s and the box around them:
a piece's convex parts at a pose, a wall, or the area a piece sweeps sliding
along a polyline (:func:`swept_region`).  :func:`overlaps` says whether two
regions' interiors meet deeper than a tolerance, by boxes first and then by
separating axes on each pair of parts.  A part's axes are its *oblique* edge
normals only: the box test has already tried x and y.

A box is ``(x0, y0, x1, y1)``, the kernel's one layout of bounds (as
:func:`.polygon.bounds` and :attr:`.shape.Shape.bounds`): a plain tuple, because
the corridor test builds and unpacks thousands of them per search and CPython
unpacks plain tuples fastest.  Plain Python on a handful of small polygons beats
numpy's call overhead; the corridor test of the motion layer
(:mod:`displace.motion.corridors`) runs on these.  The vectorised kernels for
whole scenes are in :mod:`.separating_axes`.

Examples
--------
>>> square = Region.of([[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]])
>>> lane = swept_region([[(2.0, 0.5), (3.0, 0.5), (3.0, 1.5), (2.0, 1.5)]], [(-3.0, 0.0)])
>>> lane.box
(-1.0, 0.5, 3.0, 1.5)
>>> overlaps(lane, square, 1e-9), overlaps(lane, Region.of([[(0, 1.5), (1, 1.5), (1, 2)]]), 1e-9)
(True, False)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from .constructive import edge_lines
from .polygon import signed_area

__all__ = [
    "Box",
    "Part",
    "Region",
    "box_extended",
    "box_of",
    "boxes_meet",
    "boxes_union",
    "inward_half_planes",
    "leave_distance",
    "outward_normals",
    "overlaps",
    "parts_overlap",
    "reaches_outside",
    "swept_hull",
    "swept_region",
]

Point = tuple[float, float]
#: ``(x0, y0, x1, y1)``: an axis-aligned box
Box = tuple[float, float, float, float]


def box_of(points: Sequence[Point]) -> Box:
    """The box around ``points``.

    >>> box_of([(1, 2), (3, -1)])
    (1, -1, 3, 2)
    """
    xs = [x for x, _ in points]
    ys = [y for _, y in points]
    return min(xs), min(ys), max(xs), max(ys)


def boxes_union(boxes: Sequence[Box]) -> Box:
    """The box around ``boxes`` (the one box itself when there is one).

    >>> boxes_union([(0, 0, 1, 1), (2, -1, 3, 0)])
    (0, -1, 3, 1)
    """
    if len(boxes) == 1:
        return boxes[0]
    return (
        min(b[0] for b in boxes),
        min(b[1] for b in boxes),
        max(b[2] for b in boxes),
        max(b[3] for b in boxes),
    )


def boxes_meet(a: Box, b: Box, eps: float) -> bool:
    """Whether two boxes overlap deeper than ``eps`` along both axes.

    >>> boxes_meet((0, 0, 1, 1), (1, 0, 2, 1), 1e-9), boxes_meet((0, 0, 1, 1), (0.5, 0.5, 2, 2), 1e-9)
    (False, True)
    """
    return min(a[2], b[2]) - max(a[0], b[0]) > eps and min(a[3], b[3]) - max(a[1], b[1]) > eps


def box_extended(box: Box, axis: int, by: float) -> Box:
    """A box stretched by ``by`` (signed) along ``axis``: what a slide of its contents sweeps.

    >>> box_extended((0, 0, 1, 1), 0, -2.0), box_extended((0, 0, 1, 1), 1, 0.5)
    ((-2.0, 0, 1, 1), (0, 0, 1, 1.5))
    """
    x0, y0, x1, y1 = box
    if axis == 0:
        return (x0, y0, x1 + by, y1) if by > 0 else (x0 + by, y0, x1, y1)
    return (x0, y0, x1, y1 + by) if by > 0 else (x0, y0 + by, x1, y1)


@dataclass(slots=True, eq=False)
class Part:
    """A convex CCW polygon as plain floats, ready for separating-axis tests.

    ``axes`` are the unit outward normals of the edges that are neither
    horizontal nor vertical (a box test tries x and y first), ``extents`` the
    part's ``(min, max)`` projection on each, ``box`` its bounding box.  Build one
    with :meth:`of`.  Never changed once built (not ``frozen`` only because a
    frozen dataclass is several times slower to build, and the corridor test
    builds thousands).

    Examples
    --------
    >>> tri = Part.of([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    >>> tri.axes, tri.extents, tri.box
    ([(0.7071067811865475, 0.7071067811865475)], [(0.0, 0.7071067811865475)], (0.0, 0.0, 1.0, 1.0))
    """

    points: Sequence[Point]
    axes: Sequence[Point]
    extents: Sequence[tuple[float, float]]
    box: Box

    @classmethod
    def of(cls, points: Sequence[Point]) -> Part:
        """The part of a convex CCW polygon, with its axes, extents and box."""
        axes = outward_normals(points, oblique_only=True)
        return cls(points, axes, _extents(points, axes) if axes else (), box_of(points))

    @classmethod
    def of_box(cls, box: Box) -> Part:
        """A box as a part (it has no oblique axes).

        >>> Part.of_box((0, 0, 1, 1)).points
        ((0, 0), (1, 0), (1, 1), (0, 1))
        """
        x0, y0, x1, y1 = box
        return cls(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), (), (), box)


@dataclass(slots=True, eq=False)
class Region:
    """Convex parts and the box around them; never changed once built (as :class:`Part`)."""

    parts: Sequence[Part]
    box: Box

    @classmethod
    def of(cls, parts: Iterable[Sequence[Point]]) -> Region:
        """The region of convex CCW point lists.

        >>> Region.of([[(0, 0), (1, 0), (1, 1)], [(2, 0), (3, 0), (3, 1)]]).box
        (0, 0, 3, 1)
        """
        made = [Part.of(pts) for pts in parts]
        return cls(made, boxes_union([p.box for p in made]))

    @classmethod
    def of_boxes(cls, boxes: Sequence[Box]) -> Region:
        """Boxes as a region (parts without oblique axes).

        >>> Region.of_boxes([(0, 0, 1, 1)]).parts[0].points
        ((0, 0), (1, 0), (1, 1), (0, 1))
        """
        return cls([Part.of_box(b) for b in boxes], boxes_union(boxes))


def outward_normals(poly: Sequence[Point], oblique_only: bool = False) -> list[Point]:
    """Unit outward normals of a convex CCW polygon's edges, as plain tuples.

    Zero-length edges have none.  With ``oblique_only`` the axis-parallel edges are
    left out too: a test that has already compared bounding boxes has tried the x
    and y axes.

    >>> outward_normals([(0, 0), (1, 0), (0, 1)])
    [(0.0, -1.0), (0.7071067811865475, 0.7071067811865475), (-1.0, 0.0)]
    >>> outward_normals([(0, 0), (1, 0), (0, 1)], oblique_only=True)
    [(0.7071067811865475, 0.7071067811865475)]
    """
    out = []
    n = len(poly)
    for k in range(n):
        (x0, y0), (x1, y1) = poly[k], poly[(k + 1) % n]
        if (x0 == x1 and y0 == y1) or (oblique_only and (x0 == x1 or y0 == y1)):
            continue
        length = math.hypot(x1 - x0, y1 - y0)
        out.append(((y1 - y0) / length, (x0 - x1) / length))
    return out


def _extents(poly: Sequence[Point], axes: Sequence[Point]) -> list[tuple[float, float]]:
    """The polygon's (min, max) projection on each of the axes."""
    out = []
    for nx, ny in axes:
        proj = [nx * x + ny * y for x, y in poly]
        out.append((min(proj), max(proj)))
    return out


def swept_hull(poly: Sequence[Point], vx: float, vy: float) -> list[Point]:
    """The region a convex CCW polygon sweeps translating by ``(vx, vy)``: a convex CCW polygon.

    Its hull with its translate, in one pass: the edges facing away from the motion
    stay, those facing it move along, and where the two kinds meet the vertex
    appears at both ends (so collinear vertices may stay).

    >>> swept_hull([(0, 0), (1, 0), (1, 1), (0, 1)], 2, 0)
    [(0, 0), (1, 0), (3, 0), (3, 1), (1, 1), (0, 1)]
    """
    n = len(poly)
    ahead = [
        (poly[(k + 1) % n][1] - poly[k][1]) * vx - (poly[(k + 1) % n][0] - poly[k][0]) * vy > 0
        for k in range(n)
    ]
    out = []
    for k, (x, y) in enumerate(poly):
        moved = (x + vx, y + vy)
        incoming, outgoing = ahead[k - 1], ahead[k]
        if incoming and outgoing:
            out.append(moved)
        elif not incoming and not outgoing:
            out.append((x, y))
        elif outgoing:
            out += [(x, y), moved]
        else:
            out += [moved, (x, y)]
    return out


def swept_region(parts: Sequence[Sequence[Point]], legs: Sequence[Point]) -> Region:
    """The region convex parts sweep along a polyline of translations ``legs``.

    Each part at the start of each leg, swept along it (:func:`swept_hull`).

    >>> swept_region([[(0, 0), (1, 0), (1, 1), (0, 1)]], [(2, 0), (0, 3)]).box
    (0, 0, 3, 4.0)
    """
    out = []
    ox = oy = 0.0
    for vx, vy in legs:
        for pts in parts:
            start = [(x + ox, y + oy) for x, y in pts] if ox or oy else pts
            out.append(Part.of(swept_hull(start, vx, vy)))
        ox, oy = ox + vx, oy + vy
    return Region(out, boxes_union([part.box for part in out]))


def overlaps(a: Region, b: Region, eps: float) -> bool:
    """Whether any part of ``a`` and any part of ``b`` overlap deeper than ``eps``.

    Boxes first (the regions', then the parts'), then separating axes.
    """
    ax0, ay0, ax1, ay1 = a.box
    bx0, by0, bx1, by1 = b.box
    if ax1 - bx0 <= eps or bx1 - ax0 <= eps or ay1 - by0 <= eps or by1 - ay0 <= eps:
        return False
    parts_a = a.parts
    for pb in b.parts:
        bx0, by0, bx1, by1 = pb.box
        for pa in parts_a:
            ax0, ay0, ax1, ay1 = pa.box
            if ax1 - bx0 <= eps or bx1 - ax0 <= eps or ay1 - by0 <= eps or by1 - ay0 <= eps:
                continue
            if _separating_axes_overlap(pa.points, pa.axes, pa.extents, pb.points, pb.axes, eps):
                return True
    return False


def parts_overlap(a: Part, b: Part, eps: float) -> bool:
    """Whether two convex parts overlap deeper than ``eps`` (boxes, then separating axes).

    >>> square = Part.of([(0, 0), (2, 0), (2, 2), (0, 2)])
    >>> parts_overlap(square, Part.of([(1.5, 1.5), (3, 3), (1.5, 3)]), 1e-9)
    True
    >>> parts_overlap(square, Part.of([(2, 1), (3, 0), (3, 2)]), 1e-9)   # a touching corner
    False
    """
    return overlaps(Region((a,), a.box), Region((b,), b.box), eps)


def _separating_axes_overlap(
    pa: Sequence[Point],
    na: Sequence[Point],
    ea: Sequence[tuple[float, float]],
    pb: Sequence[Point],
    nb: Sequence[Point],
    eps: float,
) -> bool:
    """Separating axes on two parts' oblique axes ``na``, ``nb`` (their boxes overlap).

    ``ea`` holds A's own extents on its axes; B's axes go first when there are fewer of them: any separating axis ends the
    test.
    """
    b_first = len(nb) < len(na)
    if b_first and _apart_on(nb, pa, pb, eps):
        return False
    for (nx, ny), (a_lo, a_hi) in zip(na, ea, strict=True):
        proj = [nx * x + ny * y for x, y in pb]
        if min(a_hi, max(proj)) - max(a_lo, min(proj)) <= eps:
            return False
    return b_first or not _apart_on(nb, pa, pb, eps)


def _apart_on(axes: Sequence[Point], pa: Sequence[Point], pb: Sequence[Point], eps: float) -> bool:
    """Whether the projections of A and B overlap by at most ``eps`` on one of ``axes``."""
    for nx, ny in axes:
        a = [nx * x + ny * y for x, y in pa]
        b = [nx * x + ny * y for x, y in pb]
        if min(max(a), max(b)) - max(min(a), min(b)) <= eps:
            return True
    return False


def inward_half_planes(polygon: Sequence[Point]) -> list[tuple[float, float, float]]:
    """Each edge of a convex polygon (either orientation) as its inside ``(nx, ny, c)``:
    the points with ``nx·x + ny·y >= c``.

    >>> inward_half_planes([(0, 0), (2, 0), (2, 2), (0, 2)])[0]
    (-0.0, 1.0, 0.0)
    """
    pts = [(float(x), float(y)) for x, y in polygon]
    if signed_area(pts) < 0:
        pts.reverse()
    points, directions = edge_lines(pts)  # the interior lies left of each line
    return [
        (-dy, dx, -dy * px + dx * py)
        for (px, py), (dx, dy) in zip(points.tolist(), directions.tolist(), strict=True)
    ]


def reaches_outside(
    region: Region, planes: Sequence[tuple[float, float, float]], eps: float
) -> bool:
    """Whether a part of ``region`` reaches deeper than ``eps`` outside the half-planes' intersection.

    >>> inside = inward_half_planes([(0, 0), (4, 0), (4, 4), (0, 4)])
    >>> reaches_outside(Region.of([[(3, 1), (5, 1), (5, 2)]]), inside, 1e-9)
    True
    """
    for part in region.parts:
        x0, y0, x1, y1 = part.box
        for nx, ny, c in planes:
            # the part's box inside the edge's half-plane is enough; else test the hull itself
            if nx * (x0 if nx > 0 else x1) + ny * (y0 if ny > 0 else y1) >= c - eps:
                continue
            if min(nx * x + ny * y for x, y in part.points) < c - eps:
                return True
    return False


def leave_distance(
    region: Sequence[Box], body: Sequence[Box], axis: int, sign: float, eps: float
) -> float:
    """How far a body must slide along ``sign`` × ``axis`` to be clear of a region.

    Both are given as their parts' boxes: every region part whose extent across
    the slide overlaps a body part's must end up behind it; measured on boxes, so
    never less than the true distance.

    >>> leave_distance([(0, 0, 10, 1)], [(4, 0.5, 5, 2)], axis=1, sign=1.0, eps=1e-9)
    0.5
    """
    across = 1 - axis
    need = 0.0
    for box in body:
        b_lo, b_hi = box[across], box[across + 2]
        b_back = box[axis] if sign > 0 else -box[axis + 2]
        for c in region:
            if min(b_hi, c[across + 2]) - max(b_lo, c[across]) <= eps:
                continue
            need = max(need, (c[axis + 2] if sign > 0 else -c[axis]) - b_back)
    return need
