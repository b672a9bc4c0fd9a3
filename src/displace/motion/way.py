"""Which objects stand in the way of a targeted piece to its target.

A way is a polyline of the piece's anchor from its pose to its target: the
straight segment, or — for a piece that slides along x and y only, to a target
off both axes through its anchor — the two L-shaped ways along the axes (x
first or y first).  Its corridor is the union of
the convex hulls of each of the piece's parts at the two ends of each leg; an
object blocks when its interior meets that corridor (separating axes with the
riddle's tolerance).  The blockers heuristic counts these objects on the best
way, and the move generator's "clear" rotations turn an obstacle until it no
longer blocks the straight way (one :class:`~displace.geometry.packed.TurnedDepth`
scan over all angles).  A blocker's *exits* are its slides out of the corridor
that only walls, the border and the targeted piece itself could stop: none
means the walls pin it, and the pieces standing in its exits are in the way
too (:meth:`WayCheck.exit_blockers`).  Pure Python on a few small polygons beats
numpy's call overhead here, and results are cached per pose pair, so moving one
obstacle re-checks one pair.

Examples
--------
>>> from displace.model.io import load_riddle
>>> from displace.motion.world import World
>>> r = load_riddle("thesis/obstacles-2")
>>> way = WayCheck(World(r), {0: r.targets[0]})
>>> sorted(way.blockers(r.start_state(), 0)[0])   # O1 and O2 stand in M's straight way
[1, 2]
>>> for n, legs, pieces, walls in way.ways(r.start_state(), 0):   # M moves freely: straight
...     print(n, legs, sorted(pieces), walls)
0 1 [1, 2] 0
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np

from ..geometry.constructive import edge_lines
from ..geometry.packed import TurnedDepth, outward_normals
from ..geometry.polygon import signed_area
from ..model.riddle import Target
from .world import State, World

__all__ = ["WayCheck"]

_UNSEEN = object()  # a cache miss, told apart from a cached None


class WayCheck:
    """Which objects block a targeted piece's ways to its target.

    Way 0 is the straight one; ways 1 and 2 are the L-shaped ones (x first, y
    first); :meth:`way_ids` says which a piece takes.  Pure Python on a few small
    polygons beats numpy's call overhead here, and results are cached per pose
    pair, so moving one obstacle re-checks one pair.
    """

    def __init__(self, world: World, targets: dict[int, Target]) -> None:
        self.world = world
        self.targets = targets
        self.eps = world.eps
        self._corridors: dict[tuple, tuple[list, tuple] | None] = {}
        self._turned: dict[tuple, TurnedDepth] = {}
        self._bodies: dict[tuple, tuple[list, tuple]] = {}
        self._pairs: dict[tuple, bool] = {}
        self._walls_cache: dict[tuple, int] = {}
        self._exits: dict[tuple, list] = {}
        # the outside of a convex border is tested edge by edge, of any other as wall parts
        border = world.riddle.border
        self._border_planes = _inward_planes(border) if world.convex_border else None
        outside = () if self._border_planes is not None else world.static[len(world.walls) :]
        self._walls = [_convex_parts_of(w) for w in (*world.walls, *outside)]
        self._local = [
            [
                [(float(x) - p.anchor[0], float(y) - p.anchor[1]) for x, y in part]
                for part in shape.parts
            ]
            for p, shape in zip(world.riddle.pieces, world.start_shapes, strict=True)
        ]

    def way_ids(self, state: State, i: int) -> tuple[int, ...]:
        """The ways piece ``i`` takes to its target in fewest moves (none when it is there).

        The straight way (0) when the target lies on an axis through the anchor or
        the piece moves freely; else, for a piece that slides along x and y, the
        two L-shaped ways (1: x first, 2: y first).
        """
        p, t = state[i], self.targets[i]
        vx, vy = t.anchor[0] - p.x, t.anchor[1] - p.y
        if math.hypot(vx, vy) <= self.eps:
            return ()
        piece = self.world.riddle.pieces[i]
        axial = abs(vx) <= self.eps or abs(vy) <= self.eps
        if axial or "xy" in piece.moves or not (piece.can_slide_x and piece.can_slide_y):
            return (0,)
        return (1, 2)

    def _legs(self, state: State, i: int, way: int) -> list[tuple[float, float]]:
        """The anchor's polyline along ``way``: its pose, its corner (L-ways), its target."""
        p, (tx, ty) = state[i], self.targets[i].anchor
        if way == 0:
            return [(p.x, p.y), (tx, ty)]
        corner = (tx, p.y) if way == 1 else (p.x, ty)
        return [(p.x, p.y), corner, (tx, ty)]

    def _corridor(self, state: State, i: int, way: int = 0) -> tuple[list, tuple] | None:
        """Way ``way``'s corridor from piece ``i``'s pose (cached; ``None`` at the target)."""
        p = state[i]
        key = (i, p, way)
        hit = self._corridors.get(key, _UNSEEN)
        if hit is _UNSEEN:
            if (
                math.hypot(self.targets[i].anchor[0] - p.x, self.targets[i].anchor[1] - p.y)
                <= self.eps
            ):
                self._corridors[key] = None
                return None
            start = [part[0] for part in self._body(i, p)[0]]
            legs = self._legs(state, i, way)
            hit = _sweep(
                start, [(bx - ax, by - ay) for (ax, ay), (bx, by) in itertools.pairwise(legs)]
            )
            if len(self._corridors) > 100_000:
                self._corridors.clear()
            self._corridors[key] = hit
        return hit

    def _body(self, j: int, pose) -> tuple[list, tuple]:
        """Piece ``j``'s convex parts at ``pose`` as Python tuples (no kernel shape needed).

        Normals are filled in on first use by :func:`_meets`, after the cheap box test.
        """
        key = (j, pose)
        hit = self._bodies.get(key)
        if hit is None:
            piece = self.world.riddle.pieces[j]
            turn = math.radians(pose.angle - piece.angle)
            c, s = math.cos(turn), math.sin(turn)
            parts = []
            for local in self._local[j]:
                pts = [(pose.x + c * x - s * y, pose.y + s * x + c * y) for x, y in local]
                parts.append([pts, None, _bbox(pts)])
            hit = (parts, _union_box([box for _, _, box in parts]))
            if len(self._bodies) > 200_000:
                self._bodies.clear()
            self._bodies[key] = hit
        return hit

    def blocks(self, state: State, i: int, j: int, way: int = 0) -> bool:
        """Whether piece ``j`` meets way ``way`` (default: the straight one) of targeted piece ``i``."""
        corridor = self._corridor(state, i, way)
        return corridor is not None and self._meets_piece(corridor, state, i, j, way)

    def _meets_piece(self, corridor: tuple, state: State, i: int, j: int, way: int) -> bool:
        key = (i, state[i], way, j, state[j])
        hit = self._pairs.get(key)
        if hit is None:
            # the disc about the anchor that holds the piece at any angle: a cheap first test
            q, r, (x0, y0, x1, y1) = state[j], self.world.radius(j) + self.eps, corridor[1]
            if q.x + r <= x0 or q.x - r >= x1 or q.y + r <= y0 or q.y - r >= y1:
                hit = False
            else:
                hit = _meets(corridor, self._body(j, q), self.eps)
            if len(self._pairs) > 500_000:
                self._pairs.clear()
            self._pairs[key] = hit
        return hit

    def blockers(self, state: State, i: int, way: int = 0) -> tuple[frozenset[int], int]:
        """(indices of the pieces in the way, number of wall parts in it — walls or the outside)."""
        corridor = self._corridor(state, i, way)
        if corridor is None:
            return frozenset(), 0
        meets = self._meets_piece
        pieces = frozenset(
            [j for j in range(len(state)) if j != i and meets(corridor, state, i, j, way)]
        )
        key = (i, state[i], way)
        walls = self._walls_cache.get(key)
        if walls is None:
            walls = self._walls_cache[key] = self._walls_met(corridor)
        return pieces, walls

    def _walls_met(self, region: tuple[list, tuple]) -> int:
        """How many wall parts a swept region meets, the outside of the border counting as one or more."""
        walls = sum(_meets(region, w, self.eps) for w in self._walls)
        if self._border_planes is not None:  # a convex border: stay inside its edges
            walls += _leaves(region, self._border_planes, self.eps)
        return walls

    def blocks_turned(self, state: State, i: int, j: int, turns: Sequence[float]) -> np.ndarray:
        """For each turn (degrees) of piece ``j`` about its anchor, whether it still blocks way 0 of ``i``.

        One vectorised separating-axes test over all the turns at once (the
        scan of the ``clear`` rotations).
        """
        corridor = self._corridor(state, i, 0)
        if corridor is None or not len(turns):
            return np.zeros(len(turns), dtype=bool)
        piece, pose = self.world.riddle.pieces[j], state[j]
        key = (i, state[i], j, pose.x, pose.y)
        turned = self._turned.get(key)
        if turned is None:
            if len(self._turned) > 10_000:
                self._turned.clear()
            moving = [[(x + pose.x, y + pose.y) for x, y in part] for part in self._local[j]]
            fixed = [part[0] for part in corridor[0]]
            turned = self._turned[key] = TurnedDepth(moving, fixed, (pose.x, pose.y))
        angles = np.radians(pose.angle - piece.angle + np.asarray(turns, dtype=float))
        return turned.depth(angles) > self.eps

    def slides_out(self, state: State, i: int, j: int, way: int = 0) -> bool:
        """Whether piece ``j`` can leave way ``way`` of piece ``i`` in one straight slide.

        Only the walls, the border and piece ``i`` itself, where it stands, count
        here (other pieces may still move away; see :meth:`exits`), and a piece
        that cannot slide is given the benefit of the doubt (a turn may clear the
        way).
        """
        exits = self.exits(state, i, j, way)
        return exits is None or bool(exits)

    def exits(
        self, state: State, i: int, j: int, way: int = 0
    ) -> list[tuple[float, float, float, float]] | None:
        """The boxes of the regions piece ``j`` sweeps leaving way ``way`` of piece ``i``, one per free slide.

        A slide along an axis ``j`` slides on is free when no wall, no border and
        not piece ``i`` (where it stands) stops it; ``None`` for a piece that
        cannot slide.  The distance to leave is measured per axis, on the parts'
        boxes: never less than the true one.  The parts' stretched boxes are tried
        first (they hold the swept region, and are it for axis-aligned
        rectangles); the swept region itself is built only when they meet
        something.  Cached per pose pair.
        """
        piece = self.world.riddle.pieces[j]
        axes = [a for a, ok in ((0, piece.can_slide_x), (1, piece.can_slide_y)) if ok]
        if not axes:
            return None
        key = (i, state[i], way, j, state[j])
        hit = self._exits.get(key)
        if hit is None:
            corridor = [part[3] for part in self._corridor(state, i, way)[0]]
            body = self._body(j, state[j])[0]
            boxes = [part[2] for part in body]
            mover = self._body(i, state[i])
            # axis-aligned rectangles sweep exactly their stretched boxes
            rectangles = all(
                len(part[0]) == 4 and not outward_normals(part[0], oblique_only=True)
                for part in body
            )
            hit = []
            for axis, sign in itertools.product(axes, (1.0, -1.0)):
                need = sign * _leave_distance(corridor, boxes, axis, sign, self.eps)
                region = _box_region([_extended(box, axis, need) for box in boxes])
                if self._walls_met(region) or _meets(region, mover, self.eps):
                    if rectangles:
                        continue
                    shift = (need, 0.0) if axis == 0 else (0.0, need)
                    swept = _sweep([part[0] for part in body], [shift])
                    if self._walls_met(swept) or _meets(swept, mover, self.eps):
                        continue
                hit.append(region[1])
            if len(self._exits) > 500_000:
                self._exits.clear()
            self._exits[key] = hit
        return hit

    def exit_blockers(self, state: State, i: int, j: int, way: int = 0) -> frozenset[int]:
        """The other pieces that may stand in the way of piece ``j``'s :meth:`exits` from way ``way`` of ``i``.

        Every piece whose box meets an exit's box: a superset, cheap.
        """
        return frozenset(
            k
            for k in range(len(state))
            if k != i
            and k != j
            and any(
                _boxes_meet(box, self._body(k, state[k])[1], self.eps)
                for box in self.exits(state, i, j, way) or ()
            )
        )

    def ways(self, state: State, i: int) -> list[tuple[int, int, frozenset[int], int]]:
        """Piece ``i``'s ways (:meth:`way_ids`) as (way, legs, pieces in it, wall parts in it)."""
        return [
            (way, 1 if way == 0 else 2, *self.blockers(state, i, way))
            for way in self.way_ids(state, i)
        ]


def _extended(box: tuple[float, float, float, float], axis: int, by: float) -> tuple:
    """A box stretched by ``by`` (signed) along ``axis``: the box a slide of its contents sweeps."""
    x0, y0, x1, y1 = box
    if axis == 0:
        return (x0, y0, x1 + by, y1) if by > 0 else (x0 + by, y0, x1, y1)
    return (x0, y0, x1, y1 + by) if by > 0 else (x0, y0 + by, x1, y1)


def _box_region(boxes: list[tuple[float, float, float, float]]) -> tuple[list, tuple]:
    """Boxes as a region for :func:`_meets`: parts with no oblique normals."""
    parts = [
        ([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], [], [], (x0, y0, x1, y1))
        for x0, y0, x1, y1 in boxes
    ]
    return parts, _union_box(boxes)


def _boxes_meet(a: tuple, b: tuple, eps: float) -> bool:
    """Whether two boxes overlap deeper than ``eps`` along both axes."""
    return min(a[2], b[2]) - max(a[0], b[0]) > eps and min(a[3], b[3]) - max(a[1], b[1]) > eps


def _leave_distance(corridor: list, body: list, axis: int, sign: float, eps: float) -> float:
    """How far a body must slide along ``sign`` × ``axis`` to be clear of a corridor.

    Both are given as their parts' boxes: every corridor part whose extent across
    the slide overlaps a body part's must end up behind it; measured on boxes, so
    never less than the true distance.
    """
    across = 1 - axis
    need = 0.0
    for box in body:
        b_lo, b_hi = box[across], box[across + 2]
        b_back = box[axis] if sign > 0 else -box[axis + 2]
        for c in corridor:
            if min(b_hi, c[across + 2]) - max(b_lo, c[across]) <= eps:
                continue
            need = max(need, (c[axis + 2] if sign > 0 else -c[axis]) - b_back)
    return need


def _sweep(
    parts: list[list[tuple[float, float]]], legs: list[tuple[float, float]]
) -> tuple[list, tuple]:
    """The region convex parts sweep along a polyline of translations, as parts and a box.

    Each part at the start of each leg, swept along it: a convex hull with its
    oblique normals and its extents on them (see :func:`_meets`).
    """
    out = []
    ox = oy = 0.0
    for vx, vy in legs:
        for pts in parts:
            start = [(x + ox, y + oy) for x, y in pts] if ox or oy else pts
            hull = _swept(start, vx, vy)
            normals = outward_normals(hull, oblique_only=True)
            out.append((hull, normals, _extents(hull, normals), _bbox(hull)))
        ox, oy = ox + vx, oy + vy
    return out, _union_box([part[3] for part in out])


def _convex_parts_of(shape) -> tuple[list, tuple]:
    parts = []
    for part in shape.parts:
        pts = [(float(x), float(y)) for x, y in part]
        parts.append([pts, outward_normals(pts, oblique_only=True), _bbox(pts)])
    return parts, shape.bounds


def _union_box(boxes: list[tuple[float, float, float, float]]) -> tuple[float, float, float, float]:
    if len(boxes) == 1:
        return boxes[0]
    return (
        min(b[0] for b in boxes),
        min(b[1] for b in boxes),
        max(b[2] for b in boxes),
        max(b[3] for b in boxes),
    )


def _bbox(points: list[tuple[float, float]]) -> tuple[float, float, float, float]:
    xs = [x for x, _ in points]
    ys = [y for _, y in points]
    return min(xs), min(ys), max(xs), max(ys)


def _swept(poly: list[tuple[float, float]], vx: float, vy: float) -> list[tuple[float, float]]:
    """The region a convex CCW polygon sweeps translating by ``(vx, vy)``: a convex CCW polygon.

    Its hull with its translate, in one pass: the edges facing away from the motion
    stay, those facing it move along, and where the two kinds meet the vertex
    appears at both ends.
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


def _meets(corridor: tuple[list, tuple], body: tuple[list, tuple], eps: float) -> bool:
    """Whether any corridor part and any body part overlap deeper than ``eps``."""
    parts_a, (ax0, ay0, ax1, ay1) = corridor
    parts_b, (bx0, by0, bx1, by1) = body
    if ax1 - bx0 <= eps or bx1 - ax0 <= eps or ay1 - by0 <= eps or by1 - ay0 <= eps:
        return False
    for part in parts_b:
        bx0, by0, bx1, by1 = part[2]
        for pa, na, ea, (ax0, ay0, ax1, ay1) in parts_a:
            if ax1 - bx0 <= eps or bx1 - ax0 <= eps or ay1 - by0 <= eps or by1 - ay0 <= eps:
                continue
            if part[1] is None:
                part[1] = outward_normals(part[0], oblique_only=True)
            if _sat_overlap(pa, na, ea, part[0], part[1], eps):
                return True
    return False


def _inward_planes(polygon) -> list[tuple[float, float, float]]:
    """Each edge of a convex polygon as ``(nx, ny, c)``: points inside have ``nx·x + ny·y >= c``."""
    pts = [(float(x), float(y)) for x, y in polygon]
    if signed_area(pts) < 0:
        pts.reverse()
    points, directions = edge_lines(pts)  # the interior lies left of each line
    return [
        (-dy, dx, -dy * px + dx * py)
        for (px, py), (dx, dy) in zip(points.tolist(), directions.tolist(), strict=True)
    ]


def _leaves(corridor: tuple[list, tuple], planes: list, eps: float) -> int:
    """1 when a corridor part reaches deeper than ``eps`` outside the convex border, else 0."""
    for hull, _, _, (x0, y0, x1, y1) in corridor[0]:
        for nx, ny, c in planes:
            # the part's box inside the edge's half-plane is enough; else test the hull itself
            if nx * (x0 if nx > 0 else x1) + ny * (y0 if ny > 0 else y1) >= c - eps:
                continue
            if min(nx * x + ny * y for x, y in hull) < c - eps:
                return 1
    return 0


def _extents(poly: list, normals: list) -> list[tuple[float, float]]:
    """The polygon's (min, max) projection on each of the axes."""
    out = []
    for nx, ny in normals:
        proj = [nx * x + ny * y for x, y in poly]
        out.append((min(proj), max(proj)))
    return out


def _sat_overlap(pa: list, na: list, ea: list, pb: list, nb: list, eps: float) -> bool:
    """Separating axes; ``ea`` holds A's own extents on its axes ``na`` (computed once).

    B's axes go first when there are fewer of them: any separating axis ends the test.
    """
    b_first = len(nb) < len(na)
    if b_first and _apart_on(nb, pa, pb, eps):
        return False
    for (nx, ny), (a_lo, a_hi) in zip(na, ea, strict=True):
        b = [nx * x + ny * y for x, y in pb]
        if min(a_hi, max(b)) - max(a_lo, min(b)) <= eps:
            return False
    return b_first or not _apart_on(nb, pa, pb, eps)


def _apart_on(axes: list, pa: list, pb: list, eps: float) -> bool:
    """Whether the projections of A and B overlap by at most ``eps`` on one of ``axes``."""
    for nx, ny in axes:
        a = [nx * x + ny * y for x, y in pa]
        b = [nx * x + ny * y for x, y in pb]
        if min(max(a), max(b)) - max(min(a), min(b)) <= eps:
            return True
    return False
