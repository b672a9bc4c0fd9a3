"""A fast, exact successor generator for sliding-block puzzles (Klotski, Rush Hour).

A riddle *qualifies* when its border and walls are axis-aligned rectangles, every
piece is an axis-aligned rectangle, every movable piece only slides along x and
y (``moves ⊆ {"x", "y"}``), and all coordinates lie on a common lattice
(:func:`~displace.motion.lattice.absolute_lattice`).  Then every rectangle is a
box of whole lattice cells, and the free travel of a piece along an axis
direction is plain interval arithmetic: the gap to the nearest rectangle (another
piece, a wall, or the border) whose perpendicular extent overlaps the piece's
(open intervals, so touching is fine).  The moves are one straight slide to
every lattice multiple up to that gap — exactly the moves the generic
:class:`~displace.motion.successors.MoveGenerator` makes under the ``lattice`` move
model, without the geometry kernel.

Breadth-first search over these moves returns the true minimum number of
straight moves (one piece, one straight slide of any length = one move).

Examples
--------
>>> from displace.riddle.io import load
>>> gen = sliding_block_generator(load("puzzles/klotski"))
>>> sorted(str(m) for m, _ in gen.successors(gen.riddle.start_state()))
['S1 -y 1', 'S2 -y 1', 'S3 +x 1', 'S3 +x 2', 'S4 -x 1', 'S4 -x 2']
>>> sliding_block_generator(load("thesis/obstacles-2")) is None   # rotating pieces
True
"""

from __future__ import annotations

from collections.abc import Hashable
from fractions import Fraction

from ..exceptions import UnsupportedRiddleError
from ..geometry.polygon import axis_rectangle
from ..riddle.pose import Pose
from ..riddle.riddle import Riddle
from .keys import StateKey
from .lattice import absolute_lattice, riddle_lattice
from .move_model import MoveModel, SlideStop
from .moves import Move, Translate
from .successors import MoveGenerator
from .world import State, World

__all__ = ["LATTICE_MODEL", "SlidingBlockGenerator", "sliding_block_generator"]

#: the move model this generator implements: every lattice stop, no rotations
LATTICE_MODEL = MoveModel(frozenset({SlideStop.LATTICE}), frozenset(), True)

#: boards of at most this many lattice cells use bit masks for the free travel
MASK_CELLS = 1 << 14

Point = tuple[float, float]
Box = tuple[int, int, int, int]  # x0, x1, y0, y1 in lattice units


def qualifies(riddle: Riddle) -> str | None:
    """``None`` if the riddle is a sliding-block riddle this generator handles, else why not."""
    if axis_rectangle(riddle.border) is None:
        return "the border is not an axis-aligned rectangle"
    for w in riddle.walls:
        if axis_rectangle(w.polygon) is None:
            return f"wall {w.id!r} is not an axis-aligned rectangle"
    for p in riddle.pieces:
        if axis_rectangle(p.polygon) is None:
            return f"piece {p.id!r} is not an axis-aligned rectangle"
        if p.moves - {"x", "y"}:
            return f"piece {p.id!r} may move other than along x and y"
    lattice = absolute_lattice(riddle)
    if lattice is None:
        return "the coordinates have no common lattice"
    if riddle_lattice(riddle) is None:
        # the generic generator's lattice (which this one shares) holds the targets'
        # offsets from their pieces' anchors: an anchor off the lattice leaves none
        return "the targets' offsets from their pieces' anchors are off the lattice"
    if min(lattice) <= 100 * riddle.tol.eps:
        return "the lattice is not coarse compared with the tolerance"
    return None


def sliding_block_generator(riddle: Riddle | World) -> SlidingBlockGenerator | None:
    """A :class:`SlidingBlockGenerator` for ``riddle``, or ``None`` if it does not qualify."""
    r = riddle.riddle if isinstance(riddle, World) else riddle
    if qualifies(r) is not None:
        return None
    return SlidingBlockGenerator(riddle)


class SlidingBlockGenerator(MoveGenerator):
    """Successors of a sliding-block riddle by exact interval arithmetic on the lattice.

    Same interface and same moves as ``MoveGenerator(riddle, LATTICE_MODEL)``; raises
    :class:`ValueError` for a riddle that does not qualify (see
    :func:`sliding_block_generator`).  A state off the lattice (never produced by
    this generator) is handed to the generic generator.
    """

    def __init__(self, riddle: Riddle | World, model: MoveModel | None = None) -> None:
        r = riddle.riddle if isinstance(riddle, World) else riddle
        why = qualifies(r)
        if why is not None:
            raise UnsupportedRiddleError(f"riddle {r.name!r} is not a sliding-block riddle: {why}")
        super().__init__(riddle, LATTICE_MODEL if model is None else model)
        if self.model != LATTICE_MODEL:
            raise ValueError("SlidingBlockGenerator implements only the lattice move model")
        assert self.lattice is not None
        gx, gy = self.lattice
        self.gx, self.gy = gx, gy
        bx0, bx1, by0, by1 = axis_rectangle(r.border)  # type: ignore[misc]
        self._ox, self._oy = bx0, by0  # the lattice origin: the border's lower-left corner
        self._width = self._units(bx1 - bx0, gx)
        self._height = self._units(by1 - by0, gy)
        self._walls: list[Box] = []
        for w in r.walls:
            x0, x1, y0, y1 = axis_rectangle(w.polygon)  # type: ignore[misc]
            self._walls.append(self._box(x0, x1, y0, y1))
        # per piece: its box relative to its anchor, in world units, and its size in cells
        self._offset: list[tuple[float, float]] = []
        self._size: list[tuple[int, int]] = []
        for p in r.pieces:
            x0, x1, y0, y1 = axis_rectangle(p.polygon)  # type: ignore[misc]
            self._offset.append((x0 - p.anchor[0] - bx0, y0 - p.anchor[1] - by0))
            self._size.append((self._units(x1 - x0, gx), self._units(y1 - y0, gy)))
        self._slides = [
            (i, r.pieces[i].id, "x" in r.pieces[i].moves, "y" in r.pieces[i].moves)
            for i in self.movers
        ]
        self._target_xy = {i: t.anchor for i, t in self.targets.items()}

        self._inv = (1.0 / gx, 1.0 / gy)
        self._masks: dict[tuple[int, int, int, int], int] = {}
        self._move_cache: dict[tuple[int, int, float, int], tuple[Translate, float]] = {}
        #: step cell bit masks when the board has at most this many cells, else scan boxes
        self._use_masks = self._width * self._height <= MASK_CELLS
        self._wall_mask = 0
        if self._use_masks:
            for x0, x1, y0, y1 in self._walls:
                self._wall_mask |= self._cell_mask(x1 - x0, y1 - y0, x0, y0)
        #: per piece: the lattice cell of each pose seen (see :meth:`state_key`)
        self._cells: list[dict[Pose, tuple[int, int]]] = [{} for _ in r.pieces]
        key = StateKey(r)
        self.key_groups = key.groups
        self.key_singles = key.singles

    def state_key(self, state: State) -> Hashable:
        """The node identity of :class:`~displace.motion.keys.StateKey`, computed faster.

        Every piece's lattice cell, interchangeable pieces as a sorted tuple; two states
        of this generator share a key exactly when they share a ``StateKey`` (angles never
        change here, so they are left out).
        """
        memo = self._cells
        try:  # the poses of the pieces that did not move were seen before: one lookup each
            cells = [known[p] for known, p in zip(memo, state, strict=True)]
        except KeyError:
            ix, iy = self._inv
            cells = []
            for known, p, (ox, oy) in zip(memo, state, self._offset, strict=True):
                cell = known.get(p)
                if cell is None:
                    if len(known) > 100_000:
                        known.clear()
                    cell = known[p] = (round((p.x + ox) * ix), round((p.y + oy) * iy))
                cells.append(cell)
        singles = tuple([cells[i] for i in self.key_singles])
        if not self.key_groups:
            return singles
        return singles, tuple([tuple(sorted([cells[i] for i in g])) for g in self.key_groups])

    @staticmethod
    def _units(length: float, g: float) -> int:
        return round(
            Fraction(length).limit_denominator(10**6) / Fraction(g).limit_denominator(10**6)
        )

    def _box(self, x0: float, x1: float, y0: float, y1: float) -> Box:
        gx, gy = self.gx, self.gy
        return (
            self._units(x0 - self._ox, gx),
            self._units(x1 - self._ox, gx),
            self._units(y0 - self._oy, gy),
            self._units(y1 - self._oy, gy),
        )

    def boxes(self, state: State) -> list[Box] | None:
        """Every piece's box in lattice cells, or ``None`` if a pose is off the lattice."""
        gx, gy, eps = self.gx, self.gy, self.eps
        out: list[Box] = []
        for (ox, oy), (w, h), pose in zip(self._offset, self._size, state, strict=True):
            fx = (pose.x + ox) / gx
            fy = (pose.y + oy) / gy
            x0 = round(fx)
            y0 = round(fy)
            if abs(x0 - fx) * gx > eps or abs(y0 - fy) * gy > eps:
                return None
            out.append((x0, x0 + w, y0, y0 + h))
        return out

    def free_travels(self, state: State, i: int) -> tuple[int, int, int, int] | None:
        """Free travel of piece ``i`` along +x, -x, +y, -y, in lattice cells."""
        boxes = self.boxes(state)
        if boxes is None:
            return None
        return self._travels(boxes, i)

    def _travels(self, boxes: list[Box], i: int) -> tuple[int, int, int, int]:
        x0, x1, y0, y1 = boxes[i]
        px, mx, py, my = self._width - x1, x0, self._height - y1, y0
        for j, (a0, a1, b0, b1) in enumerate(boxes):
            if j == i:
                continue
            if b0 < y1 and y0 < b1:  # overlaps in y: blocks along x
                if a0 >= x1:
                    if a0 - x1 < px:
                        px = a0 - x1
                elif x0 - a1 < mx:
                    mx = x0 - a1
            elif a0 < x1 and x0 < a1:  # overlaps in x: blocks along y
                if b0 >= y1:
                    if b0 - y1 < py:
                        py = b0 - y1
                elif y0 - b1 < my:
                    my = y0 - b1
        for a0, a1, b0, b1 in self._walls:
            if b0 < y1 and y0 < b1:
                if a0 >= x1:
                    px = min(px, a0 - x1)
                elif a1 <= x0:
                    mx = min(mx, x0 - a1)
            elif a0 < x1 and x0 < a1:
                if b0 >= y1:
                    py = min(py, b0 - y1)
                elif b1 <= y0:
                    my = min(my, y0 - b1)
        return max(px, 0), max(mx, 0), max(py, 0), max(my, 0)

    # ----------------------------------------------------------- cell masks
    def _cell_mask(self, w: int, h: int, x0: int, y0: int) -> int:
        """The bit mask of a ``w × h`` box at cell ``(x0, y0)`` (bit ``y·W + x``)."""
        key = (w, h, x0, y0)
        m = self._masks.get(key)
        if m is None:
            row = ((1 << w) - 1) << x0
            m = 0
            for r in range(y0, y0 + h):
                m |= row << (r * self._width)
            self._masks[key] = m
        return m

    def _mask_travels(
        self, box: Box, m: int, other: int, sx: bool = True, sy: bool = True
    ) -> tuple[int, int, int, int]:
        """Free travel along +x, -x, +y, -y by stepping the piece's mask against ``other``.

        Axes the piece may not slide along (``sx``/``sy`` false) report 0.
        """
        x0, x1, y0, y1 = box
        width = self._width
        out = []
        for lim, shift, left in (
            (width - x1 if sx else 0, 1, True),
            (x0 if sx else 0, 1, False),
            (self._height - y1 if sy else 0, width, True),
            (y0 if sy else 0, width, False),
        ):
            n, mm = 0, m
            while n < lim:
                mm = mm << shift if left else mm >> shift
                if mm & other:
                    break
                n += 1
            out.append(n)
        return out[0], out[1], out[2], out[3]

    def _all_travels(self, boxes: list[Box]) -> list[tuple[int, int, int, int]]:
        """Free travel of every mover (in :attr:`movers` order)."""
        if not self._use_masks:
            return [self._travels(boxes, i) for i in self.movers]
        cm = self._cell_mask
        masks = [cm(x1 - x0, y1 - y0, x0, y0) for x0, x1, y0, y1 in boxes]
        occ = self._wall_mask
        for m in masks:
            occ |= m
        travel = self._mask_travels
        return [travel(boxes[i], masks[i], occ ^ masks[i], sx, sy) for i, _, sx, sy in self._slides]

    def _move(self, i: int, pid: str, axis: int, sign: float, k: int) -> tuple[Translate, float]:
        """The shared (immutable) move of piece ``i``: ``k`` lattice steps along ``axis``."""
        key = (i, axis, sign, k)
        hit = self._move_cache.get(key)
        if hit is None:
            d = k * (self.gx if axis == 0 else self.gy) * sign + 0.0
            hit = (Translate(pid, d, 0.0) if axis == 0 else Translate(pid, 0.0, d)), d
            self._move_cache[key] = hit
        return hit

    # ------------------------------------------------------------- successors
    def successors(self, state: State) -> list[tuple[Move, State]]:
        """Every straight slide of one piece to a lattice stop, with the state it leads to."""
        boxes = self.boxes(state)
        if boxes is None:  # off the lattice: not ours to judge
            return super().successors(state)
        self.calls += 1
        eps = self.eps
        out: list[tuple[Move, State]] = []
        targets = self._target_xy
        move = self._move
        for (i, pid, slide_x, slide_y), (px, mx, py, my) in zip(
            self._slides, self._all_travels(boxes), strict=True
        ):
            pose = state[i]
            t = targets.get(i)
            head, tail = state[:i], state[i + 1 :]
            if slide_x:
                for n, sign in ((px, 1.0), (mx, -1.0)):
                    for k in range(1, n + 1):
                        m, d = move(i, pid, 0, sign, k)
                        x, y = pose.x + d, pose.y + 0.0
                        if t is not None:
                            x, y = _snap(x, y, t, eps)
                        out.append((m, (*head, Pose(x, y, pose.angle), *tail)))
            if slide_y:
                for n, sign in ((py, 1.0), (my, -1.0)):
                    for k in range(1, n + 1):
                        m, d = move(i, pid, 1, sign, k)
                        x, y = pose.x + 0.0, pose.y + d
                        if t is not None:
                            x, y = _snap(x, y, t, eps)
                        out.append((m, (*head, Pose(x, y, pose.angle), *tail)))
        return out


def _snap(x: float, y: float, target: Point, eps: float) -> tuple[float, float]:
    """Snap onto the target's coordinates when within ``eps`` of them (as the generic generator)."""
    tx, ty = target
    return (tx if abs(x - tx) <= eps else x, ty if abs(y - ty) <= eps else y)
