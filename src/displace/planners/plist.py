"""pList, the thesis's point-list planner (3.1.4, 4.1.2), on the exact kernel.

For the piece that moves, the configuration-space obstacle (C-obstacle) of every
other piece, wall and the outside of the border is the Minkowski sum of that
object's convex parts with the moving piece's parts reflected about its anchor
(2.2.2, 3.1.4).  The lines extending the C-obstacles' edges cut the plane into
cells.

Node identity: a cell — for each piece, the sides of all its C-obstacles' extended
edges its anchor lies on, plus its angle.

Moves: along each allowed axis, the anchor jumps to the nearest crossing with an
extended C-obstacle edge, either stopping just in front of it or jumping just
over it (``delta`` = 5e-5 of the riddle's size; the thesis used 0.001 units in its
18-unit riddles), as long as the kernel says the way is free; rotations by the
riddle's step (checked continuously); the target test.  Cost 0.1 per move, A*
with the thesis's heuristic.  The extended lines of objects far from the way are
its "ghost planes" (Figure 5.6): pList must stop at each of them, which is what
makes it slow.  Every stop is ``delta`` off an edge, so a piece never stands
level with a gap exactly its own width: in sliding-block puzzles (Klotski, Rush
Hour; the thesis never ran pList on them) it exhausts a handful of cells and
answers "unsolvable" under this move model.

Speed: pList generates about sixty children per expansion, and each needs its
cell key and, when expanded, its border stops.  A child differs from its parent
in one piece ``k``, so only the key entries of the pairs with ``k`` are looked up
again, in tables per pair of angles keyed by the anchors' offset; one lookup
serves both orders of a pair.  The border stops of all pieces and all four slide
directions of a state come from one numpy pass over a line layout cached per
combination of angles.  The arithmetic is the plain one, term for term, so keys
and stops are bit for bit those of the straightforward computation.

Examples
--------
>>> from displace.model.io import load_riddle
>>> planner = PList(load_riddle("thesis/translation"))
>>> [str(m) for m, _ in planner.graph.generator.successors(planner.riddle.start_state())][:3]
['M +x 3.99909861218', 'M -x 1.99909861218', 'M +y 3.99909861218']
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Iterable, Sequence

import numpy as np

from ..geometry.constructive import edge_lines, minkowski_sum
from ..geometry.polygon import readonly, transformed
from ..model.pose import Pose
from ..model.riddle import Riddle
from ..motion.generate import MoveGenerator
from ..motion.model import MoveModel
from ..motion.moves import Move
from ..motion.world import State, World
from .base import Graph, Planner
from .flist import THESIS_STEP_COST

__all__ = ["CObstacles", "PList", "PListKey"]

_DELTA = 5e-5
#: a line counts as crossed by an axis slide when its direction's other component exceeds this
_PARALLEL = 1e-12
#: cache bounds: the caches are pure (a cleared entry is recomputed alike), the bounds cap memory
_MAX_BITS = 2_000_000
_MAX_MEMO = 300_000
_MAX_GROUPS = 500_000
_MAX_LAYOUTS = 1024


class CObstacles:
    """C-obstacles of each piece against everything else, with their extended edge lines."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.riddle = world.riddle
        self._static = [part for s in world.static for part in s.parts]
        self._cache: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self._polys: dict[tuple, list[np.ndarray]] = {}
        self._layouts: dict[tuple[float, ...], _Layout] = {}

    def _reflected(self, i: int, angle: float) -> list[np.ndarray]:
        p = self.riddle.pieces[i]
        turn = math.radians(angle - p.angle)
        anchor = np.asarray(p.anchor)
        return [
            -(transformed(part, turn, about=anchor) - anchor)
            for part in self.world.start_shapes[i].parts
        ]

    def polygons(self, state: State, i: int, j: int | None) -> list[np.ndarray]:
        """C-obstacle parts of object ``j`` (a piece index, or ``None`` for all static parts)."""
        rel = self._relative_polygons(i, state[i].angle, j, None if j is None else state[j].angle)
        if j is None:
            return rel
        offset = np.array([state[j].x, state[j].y])
        return [poly + offset for poly in rel]

    def _relative_polygons(
        self, i: int, angle_i: float, j: int | None, angle_j: float | None
    ) -> list[np.ndarray]:
        """C-obstacle parts of ``j`` with ``j``'s anchor at the origin (static parts: absolute).

        A C-obstacle only depends on the two angles; a translation of ``j`` translates it.
        """
        key = (i, angle_i % 360.0, j, None if angle_j is None else angle_j % 360.0)
        polys = self._polys.get(key)
        if polys is None:
            mine = self._reflected(i, angle_i)
            if j is None:
                theirs = self._static
            else:
                theirs = self.world.shape_at(j, Pose(0.0, 0.0, angle_j)).parts
            polys = [minkowski_sum(b, a) for b in theirs for a in mine]
            self._polys[key] = polys
        return polys

    def relative_lines(
        self, i: int, angle_i: float, j: int | None, angle_j: float | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Edge lines of :meth:`_relative_polygons`: points (relative to ``j``) and unit directions."""
        key = (i, angle_i % 360.0, j, None if angle_j is None else angle_j % 360.0)
        hit = self._cache.get(key)
        if hit is None:
            ls = [edge_lines(poly) for poly in self._relative_polygons(i, angle_i, j, angle_j)]
            hit = (
                readonly(np.concatenate([p for p, _ in ls])),
                readonly(np.concatenate([d for _, d in ls])),
            )
            self._cache[key] = hit
        return hit

    def lines(self, state: State, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Points and unit directions of every extended C-obstacle edge for piece ``i``.

        The static objects' lines first, then the other pieces' in index order.
        """
        pts, dirs = [], []
        for j in [None, *[j for j in range(len(state)) if j != i]]:
            p, d = self.relative_lines(i, state[i].angle, j, None if j is None else state[j].angle)
            pts.append(p if j is None else np.add(p, (state[j].x, state[j].y)))
            dirs.append(d)
        return np.concatenate(pts), np.concatenate(dirs)

    def _layout(self, angles: tuple[float, ...]) -> _Layout:
        """The lines of :meth:`lines` of all pieces at once, for pieces at ``angles`` (mod 360)."""
        layout = self._layouts.get(angles)
        if layout is None:
            layout = _Layout(self, angles)
            if len(self._layouts) >= _MAX_LAYOUTS:
                self._layouts.clear()
            self._layouts[angles] = layout
        return layout

    def nearest_crossings(self, state: State, eps: float) -> tuple[np.ndarray, ...]:
        """Per piece, the distance of its anchor to the nearest line of :meth:`lines` ahead.

        Four arrays, one per slide direction +x, -x, +y, -y, with one entry per
        piece: the nearest distance beyond ``eps``, ``inf`` where no line lies
        ahead.  Along axis ``±e`` a line through ``p`` with direction ``d`` is
        crossed at ``(d × (p - anchor)) / (d × ±e)``; the numerator is the same for
        all four directions and ``d × -e = -(d × e)``.  Lines parallel to the axis
        (``|d × e|`` at most 1e-12) are never crossed.  All pieces in one pass: the
        lines of all pieces are laid out in one array per angle combination.

        Examples
        --------
        >>> from displace.model.io import load_riddle
        >>> riddle = load_riddle("thesis/translation")
        >>> cobs = CObstacles(World(riddle))
        >>> [round(float(v[0]), 6) for v in cobs.nearest_crossings(riddle.start_state(), 1e-9)]
        [4.0, 2.0, 4.0, 4.0]
        """
        lay = self._layout(tuple(p.angle % 360.0 for p in state))
        xs = np.array([p.x for p in state] + [0.0])  # the last entry: the static objects
        ys = np.array([p.y for p in state] + [0.0])
        # the points as lines() has them (a piece's lines moved to its pose), minus the anchor
        rx = (lay.px + xs[lay.obj]) - xs[lay.piece]
        ry = (lay.py + ys[lay.obj]) - ys[lay.piece]
        num = lay.dx * ry - lay.dy * rx
        out = []
        for denom in (lay.denom_x, lay.denom_y):
            s = num / denom  # NaN for the lines parallel to the axis
            out.append(np.minimum.reduceat(np.where(s > eps, s, np.inf), lay.starts))
            out.append(-np.maximum.reduceat(np.where(s < -eps, s, -np.inf), lay.starts))
        return tuple(out)


class _Layout:
    """The extended C-obstacle edges of all pieces for one combination of angles.

    Piece by piece, in the order of :meth:`CObstacles.lines`: the points relative
    to the object (absolute for the static objects), the unit directions, which
    object (``n`` = static) and which piece each line belongs to, the crossing
    denominators along +x and +y (NaN where a line is parallel to the axis), and
    where each piece's lines start.
    """

    __slots__ = ("denom_x", "denom_y", "dx", "dy", "obj", "piece", "px", "py", "starts")

    def __init__(self, cobs: CObstacles, angles: tuple[float, ...]) -> None:
        n = len(angles)
        pts, dirs, obj, piece, starts = [], [], [], [], []
        total = 0
        for i, ai in enumerate(angles):
            starts.append(total)
            for j in [None, *[j for j in range(n) if j != i]]:
                p, d = cobs.relative_lines(i, ai, j, None if j is None else angles[j])
                pts.append(p)
                dirs.append(d)
                obj += [n if j is None else j] * len(p)
                piece += [i] * len(p)
                total += len(p)
            if total == starts[-1]:  # reduceat needs every piece to have lines
                raise ValueError(f"piece {i} has no C-obstacle lines (is there no border?)")
        p, d = np.concatenate(pts), np.concatenate(dirs)
        self.px, self.py = readonly(p[:, 0]), readonly(p[:, 1])
        self.dx, self.dy = readonly(d[:, 0]), readonly(d[:, 1])
        self.obj, self.piece = np.array(obj), np.array(piece)
        self.starts = np.array(starts)
        # d × (+x) = -d_y, d × (+y) = d_x
        self.denom_x = readonly(np.where(np.abs(self.dy) > _PARALLEL, -self.dy, np.nan))
        self.denom_y = readonly(np.where(np.abs(self.dx) > _PARALLEL, self.dx, np.nan))


class _Lines:
    """One object's extended C-obstacle edges for one piece, ready for side tests.

    A pair has a handful of lines, so the side tests run in plain Python floats
    (the same IEEE operations as numpy's, without numpy's per-call overhead); the
    bits are packed like :func:`numpy.packbits`.
    """

    __slots__ = ("lines", "nbytes", "pad")

    def __init__(self, points: np.ndarray, directions: np.ndarray) -> None:
        #: per line ``(d_x, p_y, d_y, p_x)``, as Python floats
        self.lines = tuple(
            zip(
                directions[:, 0].tolist(),
                points[:, 1].tolist(),
                directions[:, 1].tolist(),
                points[:, 0].tolist(),
                strict=True,
            )
        )
        n = len(self.lines)
        self.nbytes = (n + 7) // 8
        self.pad = 8 * self.nbytes - n

    def bits(self, dx: float, dy: float) -> bytes:
        """Which lines have the anchor at offset ``(dx, dy)`` strictly on their left.

        Line ``m`` is bit ``m`` counted from the most significant bit of the first byte.

        >>> lines = _Lines(np.array([[0.0, 0.0], [0.0, 1.0]]), np.array([[1.0, 0.0], [1.0, 0.0]]))
        >>> lines.bits(0.0, 0.5) == np.packbits([True, False]).tobytes()
        True
        """
        mask = 0
        for d0, p1, d1, p0 in self.lines:
            mask = (mask << 1) | (d0 * (dy - p1) - d1 * (dx - p0) > 0.0)
        return (mask << self.pad).to_bytes(self.nbytes, "big")


class _Table:
    """Cached key entries by offset, for a fixed combination of angles.

    For the static objects and piece ``i``: the anchor's position maps to ``i``'s
    bits.  For pieces ``a < b``: the offset ``a - b`` maps to the bits of ``a``
    against ``b`` and of ``b`` against ``a`` (at the opposite offset) — a move of
    either changes both, so one lookup serves both.
    """

    __slots__ = ("cells", "entries", "get", "lines", "reverse")

    def __init__(self, lines: _Lines, reverse: _Lines | None = None) -> None:
        self.lines, self.reverse = lines, reverse
        self.entries: dict[tuple[float, float], Hashable] = {}
        self.get = self.entries.get
        #: each distinct entry once: the lines cut the plane into few cells, so many
        #: offsets share an entry (less memory, and keys that share their parts)
        self.cells: dict[Hashable, Hashable] = {}

    def add(self, offset: tuple[float, float], entry: Hashable) -> Hashable:
        """Store ``entry`` at ``offset``, as the one copy of equal entries; return that copy."""
        entry = self.entries[offset] = self.cells.setdefault(entry, entry)
        return entry


class PListKey:
    """Cell id of a state: for each piece, side bits of its C-obstacle lines, plus its angle.

    The key is one flat tuple, ``n + 1`` entries per piece ``i`` in index order:
    the bits against the static objects, the bits against every other piece ``j``
    in index order, then ``i``'s angle (mod 360, rounded to 1e-6).  Two states are
    the same node when all these are equal.

    The bits of piece ``i`` against object ``j`` depend only on both angles and on
    their anchors' offset, so they are cached per pair: a move of piece ``k``
    recomputes only the ``2 n - 1`` entries of the pairs it is part of.

    Examples
    --------
    >>> from displace.model.io import load_riddle
    >>> from displace.motion.generate import MoveGenerator
    >>> riddle = load_riddle("thesis/obstacles-2")
    >>> world = World(riddle)
    >>> key = PListKey(CObstacles(world))
    >>> start = riddle.start_state()
    >>> children = [(riddle.index(m.piece), s) for m, s in MoveGenerator(world).successors(start)]
    >>> key.derive_children(start, children)
    >>> fresh = PListKey(CObstacles(world))
    >>> all(key(s) == fresh(s) for _, s in children)  # incremental = from scratch
    True
    >>> len(key(start)) == len(start) * (len(start) + 1)
    True
    """

    def __init__(self, cobs: CObstacles) -> None:
        self.cobs = cobs
        self._tables: dict[tuple, _Table] = {}
        self._count = 0
        self._groups: dict[tuple, tuple] = {}
        self._memo: dict[State, tuple] = {}

    def _lines(self, i: int, ai: float, j: int | None, aj: float | None) -> _Lines:
        return _Lines(*self.cobs.relative_lines(i, ai, j, aj))

    def _static(self, i: int, ai: float) -> _Table:
        """The table of piece ``i`` at angle ``ai`` (mod 360) against the static objects."""
        key = (i, ai, None, None)
        table = self._tables.get(key)
        if table is None:
            table = self._tables[key] = _Table(self._lines(i, ai, None, None))
        return table

    def _pair(self, a: int, aa: float, b: int, ab: float) -> _Table:
        """The table of pieces ``a < b`` at angles ``aa`` and ``ab`` (mod 360)."""
        key = (a, aa, b, ab)
        table = self._tables.get(key)
        if table is None:
            table = _Table(self._lines(a, aa, b, ab), self._lines(b, ab, a, aa))
            self._tables[key] = table
        return table

    def _static_bits(self, table: _Table, x: float, y: float) -> Hashable:
        self._bound()
        return table.add((x, y), table.lines.bits(x, y))

    def _pair_bits(self, table: _Table, dx: float, dy: float, rx: float, ry: float) -> tuple:
        """Entries of ``table`` at offset ``(dx, dy)`` = ``a - b``; ``(rx, ry)`` = ``b - a``."""
        self._bound()
        return table.add((dx, dy), (table.lines.bits(dx, dy), table.reverse.bits(rx, ry)))

    def _bound(self) -> None:
        """Keep the tables under :data:`_MAX_BITS` entries in all."""
        self._count += 1
        if self._count > _MAX_BITS:
            for table in self._tables.values():
                table.entries.clear()
                table.cells.clear()
            self._count = 1

    def __call__(self, state: State) -> Hashable:
        hit = self._memo.get(state)
        if hit is None:
            n1 = len(state) + 1
            angles = [p.angle % 360.0 for p in state]
            flat: list = [None] * (len(state) * n1)
            for a, pa in enumerate(state):
                table = self._static(a, angles[a])
                bits = table.get((pa.x, pa.y))
                flat[a * n1] = bits if bits is not None else self._static_bits(table, pa.x, pa.y)
                flat[a * n1 + n1 - 1] = round(angles[a], 6)
                for b in range(a + 1, len(state)):
                    pb = state[b]
                    table = self._pair(a, angles[a], b, angles[b])
                    dx, dy = pa.x - pb.x, pa.y - pb.y
                    both = table.get((dx, dy))
                    if both is None:
                        both = self._pair_bits(table, dx, dy, pb.x - pa.x, pb.y - pa.y)
                    flat[a * n1 + b], flat[b * n1 + 1 + a] = both
            hit = tuple(flat)
            self._remember(state, hit)
        return hit

    def derive(self, parent: State, k: int, child: State) -> None:
        """Precompute the key of ``child``, which differs from ``parent`` in piece ``k`` only."""
        self.derive_children(parent, [(k, child)])

    def derive_children(self, parent: State, children: Iterable[tuple[int, State]]) -> None:
        """Precompute the keys of ``children``: ``(k, child)``, ``child`` = ``parent`` but piece ``k``.

        Only the entries of the pairs with ``k`` change: one lookup for the static
        objects and one per other piece.  The tables are looked up once per moved
        piece and angle, not once per child (the generator yields a piece's
        children in a row).
        """
        memo = self._memo
        base = self(parent)
        xs = [p.x for p in parent]
        ys = [p.y for p in parent]
        angles = tuple(p.angle % 360.0 for p in parent)
        last: tuple[int, float] | None = None
        static: _Table | None = None
        others: list[tuple] = []
        row = slot_angle = 0
        rounded = 0.0
        for k, child in children:
            if child in memo:
                continue
            xk, yk, ak = child[k]
            ak = ak % 360.0
            if (k, ak) != last:
                last = (k, ak)
                static, others, row, slot_angle = self._group(k, ak, angles)
                rounded = round(ak, 6)
            flat = list(base)
            bits = static.get((xk, yk))
            flat[row] = bits if bits is not None else self._static_bits(static, xk, yk)
            for j, get, table, first, slot_ab, slot_ba in others:
                xj, yj = xs[j], ys[j]
                if first:  # k is the pair's first piece, j its second
                    dx, dy = xk - xj, yk - yj
                    both = get((dx, dy))
                    if both is None:
                        both = self._pair_bits(table, dx, dy, xj - xk, yj - yk)
                else:
                    dx, dy = xj - xk, yj - yk
                    both = get((dx, dy))
                    if both is None:
                        both = self._pair_bits(table, dx, dy, xk - xj, yk - yj)
                flat[slot_ab], flat[slot_ba] = both
            flat[slot_angle] = rounded
            if len(memo) > _MAX_MEMO:
                memo.clear()
            memo[child] = tuple(flat)

    def _group(self, k: int, ak: float, angles: tuple[float, ...]) -> tuple:
        """What a child needs that turned piece ``k`` to ``ak``, the others at ``angles``.

        The static objects' table of ``k``; for every other piece ``j``: ``j``, the
        pair's table (its ``get`` too), whether ``k`` is its first piece, and the
        key slots of the first piece against the second and of the second against
        the first; the slots of ``k``'s static bits and angle.  Cached: they depend
        on the angles only.
        """
        key = (k, ak, angles)
        hit = self._groups.get(key)
        if hit is None:
            n1 = len(angles) + 1
            others = []
            for j, aj in enumerate(angles):
                if j == k:
                    continue
                (a, aa), (b, ab) = sorted(((k, ak), (j, aj)))
                table = self._pair(a, aa, b, ab)
                others.append((j, table.get, table, k == a, a * n1 + b, b * n1 + 1 + a))
            hit = (self._static(k, ak), others, k * n1, k * n1 + n1 - 1)
            if len(self._groups) >= _MAX_GROUPS:
                self._groups.clear()
            self._groups[key] = hit
        return hit

    def _remember(self, state: State, value: tuple) -> None:
        if len(self._memo) > _MAX_MEMO:
            self._memo.clear()
        self._memo[state] = value


class _PListGraph(Graph):
    """pList's graph: successors precompute their cell keys incrementally."""

    def successors(self, state: State) -> list[tuple[Move, State, float]]:
        key: PListKey = self.key  # type: ignore[assignment]
        index = self.generator.riddle.index
        moves = self.generator.successors(state)
        key.derive_children(state, [(index(m.piece), s) for m, s in moves])
        cost = self.step_cost
        return [(m, s, cost) for m, s in moves]


class _BorderStops:
    """pList's slide: to just in front of, or just over, the nearest extended C-obstacle edge.

    The generator asks for the directions of each piece of one state in turn; the
    nearest crossings of all pieces and directions are computed on the first ask.
    """

    def __init__(self, cobs: CObstacles, delta: float) -> None:
        self.cobs = cobs
        self.delta = delta
        self._state: State | None = None
        self._eps = math.nan
        self._nearest: list[list[float]] = []

    def __call__(
        self, gen: MoveGenerator, state: State, i: int, axis: int, sign: int, free: float
    ) -> Sequence[float]:
        if state is not self._state or gen.eps != self._eps:
            self._nearest = [a.tolist() for a in self.cobs.nearest_crossings(state, gen.eps)]
            self._state, self._eps = state, gen.eps
        nearest = self._nearest[2 * axis + (sign < 0)][i]
        if nearest == math.inf:
            return ()
        eps = gen.eps
        front, over = nearest - self.delta, nearest + self.delta
        if eps < front <= free:
            return (front, over) if over <= free else (front,)
        return (over,) if eps < over <= free else ()


class PList(Planner):
    name = "plist"
    summary = "thesis pList: jump between cells of extended C-obstacle edges; a node is a cell"

    def build(self, riddle: Riddle) -> Graph:
        world = World(riddle)
        cobs = CObstacles(world)
        model = MoveModel(frozenset(), frozenset({"step"}), True)
        return _PListGraph(
            generator=MoveGenerator(
                world, model, extra_stops=_BorderStops(cobs, _DELTA * riddle.size)
            ),
            key=PListKey(cobs),
            step_cost=THESIS_STEP_COST,
            metric="cost",
            node="a cell: for each piece, the sides of its C-obstacles' extended edges its anchor "
            "lies on, plus its angle",
            model="slides stop just in front of or just over the nearest extended C-obstacle edge; "
            f"rotations by {riddle.rotation_step:g}° steps; a piece with a target moves straight "
            "onto it when that way is free",
        )
