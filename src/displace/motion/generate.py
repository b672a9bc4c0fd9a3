"""Move generation: every move one piece can make from a state, under a move model.

:class:`MoveGenerator` asks the kernel once per state for every movable piece's
free travel along ±x and ±y and its free turn in both senses (one vectorised
batch), then turns those limits into concrete moves at the stops the
:class:`~displace.motion.model.MoveModel` asks for.  Every generated move is free
by construction: its length never exceeds the kernel's free travel or free angle.

Examples
--------
>>> from displace.model.io import load_riddle
>>> gen = MoveGenerator(load_riddle("thesis/counterheuristic"), MoveModel.thesis())
>>> sorted(str(m) for m, _ in gen.successors(gen.riddle.start_state()))
['M +x 2', 'M +y 4', 'M -x 2', 'M -y 4', 'M rot +1', 'M rot -1']
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from fractions import Fraction
from functools import cached_property, reduce

import numpy as np

from ..geometry.batch import AXIS_DIRECTIONS
from ..geometry.measurement import disc_blocked_intervals
from ..geometry.polygon import signed_area
from ..model.pose import Pose, place
from ..model.riddle import Riddle
from .model import MoveModel
from .moves import Move, Rotate, Translate
from .way import WayCheck
from .world import State, World

__all__ = ["MoveGenerator", "coordinate_lattice", "fold_angle", "riddle_lattice"]

#: extra stops along a slide: (generator, state, piece index, axis 0|1, sign ±1, free) -> distances
StopProvider = Callable[["MoveGenerator", State, int, int, int, float], Sequence[float]]


def fold_angle(degrees: float) -> float:
    """An angle folded into (-180, 180].

    >>> fold_angle(270.0), fold_angle(-180.0), fold_angle(540.0)
    (-90.0, 180.0, 180.0)
    """
    a = math.fmod(degrees, 360.0)
    if a <= -180.0:
        a += 360.0
    elif a > 180.0:
        a -= 360.0
    return a + 0.0


def coordinate_lattice(values: Sequence[float], max_denominator: int = 1000) -> float | None:
    """The greatest step ``g`` with every value a multiple of ``g`` (``None`` if there is none).

    >>> coordinate_lattice([0, 1.5, 4, 10])
    0.5
    >>> coordinate_lattice([0, math.pi]) is None
    True
    """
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


def riddle_lattice(riddle: Riddle) -> tuple[float, float] | None:
    """The riddle's coordinate lattice ``(gx, gy)``: every vertex, and every target offset.

    ``None`` when the coordinates share no common step.

    >>> from displace.model.io import load_riddle
    >>> riddle_lattice(load_riddle("thesis/obstacles-2"))
    (1.0, 0.5)
    """
    r = riddle
    pts = list(r.border) + [q for w in r.walls for q in w.polygon]
    pts += [q for p in r.pieces for q in p.polygon]
    # a target is reached by translating its piece: the offset must be on the lattice
    for t in r.targets:
        ax, ay = r.piece(t.piece).anchor
        pts.append((t.anchor[0] - ax, t.anchor[1] - ay))
    gx = coordinate_lattice([x for x, _ in pts])
    gy = coordinate_lattice([y for _, y in pts])
    return None if gx is None or gy is None else (gx, gy)


class MoveGenerator:
    """Successor function of a riddle under a move model (one piece moves at a time).

    Parameters
    ----------
    riddle : the riddle.
    model : which stops and rotations to generate.
    extra_stops : planner-specific stops along slides (pList's cell borders).
    """

    def __init__(
        self,
        riddle: Riddle | World,
        model: MoveModel | None = None,
        *,
        extra_stops: StopProvider | None = None,
    ) -> None:
        self.world = riddle if isinstance(riddle, World) else World(riddle)
        self.riddle = self.world.riddle
        self.model = model or MoveModel.rich()
        self.extra_stops = extra_stops
        self.eps = self.world.eps
        pieces = self.riddle.pieces
        self.movers = [i for i, p in enumerate(pieces) if p.moves]
        self.targets = {self.riddle.index(t.piece): t for t in self.riddle.targets}
        self.calls = 0
        self._clearing: dict[tuple, list[float]] = {}  # clearing turns by the poses they depend on
        self._in_the_way: tuple[State, frozenset[int]] | None = None
        self._turners = [i for i in self.movers if self._may_turn(i)]
        self._turner_set = frozenset(self._turners)
        static_pts = np.concatenate([np.concatenate(s.parts) for s in self.world.static])
        self._static_coords = (np.unique(static_pts[:, 0]), np.unique(static_pts[:, 1]))
        self._edge_angles = [self._start_edge_angles(i) for i in range(len(pieces))]
        stops = self.model.slide_stops
        if "turn" in stops:
            self._static_parts = [part for shape in self.world.static for part in shape.parts]
            self._static_boxes = np.array(
                [(*part.min(axis=0), *part.max(axis=0)) for part in self._static_parts]
            ).reshape(-1, 4)
        if "recess" in stops:
            outlines = [(w.polygon, False) for w in self.riddle.walls]
            self._static_recesses = _recess_points([*outlines, (self.riddle.border, True)])
            self._hollow = [
                i for i, p in enumerate(pieces) if len(self.world.start_shapes[i].parts) > 1
            ]
        self.lattice: tuple[float, float] | None = None
        if "lattice" in self.model.slide_stops:
            self.lattice = self._lattice()

    # ----------------------------------------------------------------- helpers
    def _start_edge_angles(self, i: int) -> np.ndarray:
        """Directions (degrees) of piece ``i``'s long edges — at least half its longest.

        Short edges (the facets of a polygonised arc) would make ``align`` turns creep.
        """
        pts = np.asarray(self.riddle.pieces[i].polygon, dtype=float)
        d = np.roll(pts, -1, axis=0) - pts
        length = np.hypot(d[:, 0], d[:, 1])
        d = d[length >= 0.5 * length.max()]
        return np.degrees(np.arctan2(d[:, 1], d[:, 0]))

    def _may_turn(self, i: int) -> bool:
        """Whether the model can generate any rotation of piece ``i`` (else its turns are not asked)."""
        piece, rotations = self.riddle.pieces[i], self.model.rotations
        if not piece.can_rotate:
            return False
        target = self.targets.get(i)
        fixed = not (piece.can_slide_x or piece.can_slide_y)
        return bool(
            rotations & {"step", "contact", "align", "clear"}
            or ("target" in rotations and target is not None and target.angle is not None)
            or ("clear-fixed" in rotations and fixed)
        )

    def _lattice(self) -> tuple[float, float]:
        steps = riddle_lattice(self.riddle)
        if steps is None:
            raise ValueError(
                f"riddle {self.riddle.name!r}: its coordinates have no common lattice, so "
                "'lattice' stops are undefined"
            )
        return steps

    def _coords(self, state: State, i: int, axis: int) -> np.ndarray:
        """Edge coordinates along ``axis`` of everything but piece ``i``."""
        parts = [
            np.concatenate(self.world.shape_at(j, p).parts)[:, axis]
            for j, p in enumerate(state)
            if j != i
        ]
        return np.concatenate([self._static_coords[axis], *parts])

    # ------------------------------------------------------------------ stops
    def _slide_stops(
        self, state: State, i: int, axis: int, sign: int, free: float, extent: tuple[float, float]
    ) -> list[float]:
        eps = self.eps
        stops: list[float] = []
        model = self.model.slide_stops
        limit = free if math.isfinite(free) else 0.0
        if "contact" in model and math.isfinite(free):
            stops.append(free)
        if "align" in model:
            c = self._coords(state, i, axis)
            lo, hi = extent
            s = np.concatenate([c - lo, c - hi]) * sign
            stops += s[(s > eps) & (s < limit - eps)].tolist()
        # stops found anywhere along the line: keep those on this side, within the free travel
        wanted: list[float] = []
        if "target" in model and i in self.targets:
            wanted.append((self.targets[i].anchor[axis] - (state[i].x, state[i].y)[axis]) * sign)
        if "turn" in model and self.riddle.pieces[i].can_rotate:
            wanted += self._turn_stops(state, i, axis, sign, limit)
        if "recess" in model:
            wanted += self._recess_stops(state, i, axis, sign)
        if self.extra_stops is not None:
            wanted += self.extra_stops(self, state, i, axis, sign, free)
        stops += [min(s, limit) for s in wanted if eps < s <= limit + eps]
        if self.lattice is not None:
            # lattice points are absolute: the anchor's offset from its start is a multiple of g
            g = self.lattice[axis]
            offset = (state[i].x, state[i].y)[axis] - self.riddle.pieces[i].anchor[axis]
            first = (-offset * sign) % g
            if first < eps or g - first < eps:
                first = g
            k = 0
            while first + k * g <= limit + eps:
                stops.append(first + k * g)
                k += 1
        return _unique(stops, eps)

    def _turn_stops(self, state: State, i: int, axis: int, sign: int, limit: float) -> list[float]:
        """Middles of the stretches of a slide on which piece ``i`` can turn all the way round."""
        pose = state[i]
        radius = self.world.radius(i) - self.eps
        a = (pose.x, pose.y)
        d = (float(sign), 0.0) if axis == 0 else (0.0, float(sign))
        lo = (min(a[0], a[0] + d[0] * limit) - radius, min(a[1], a[1] + d[1] * limit) - radius)
        hi = (max(a[0], a[0] + d[0] * limit) + radius, max(a[1], a[1] + d[1] * limit) + radius)
        box = self._static_boxes
        near = (box[:, 0] < hi[0]) & (box[:, 2] > lo[0]) & (box[:, 1] < hi[1]) & (box[:, 3] > lo[1])
        parts = [self._static_parts[k] for k in np.flatnonzero(near)]
        for j, other in enumerate(state):
            if j != i:
                shape = self.world.shape_at(j, other)
                x0, y0, x1, y1 = shape.bounds
                if x0 < hi[0] and x1 > lo[0] and y0 < hi[1] and y1 > lo[1]:
                    parts.extend(shape.parts)
        blocked = sorted(
            (float(t0), float(t1))
            for t0, t1 in disc_blocked_intervals(parts, a, d, radius)
            if t0 < t1 and t1 > 0.0 and t0 < limit
        )
        out, start = [], 0.0
        for t0, t1 in [*blocked, (limit, math.inf)]:
            if t0 >= start and start > self.eps:  # a free stretch [start, t0] not at the start
                out.append((start + min(t0, limit)) / 2.0)
            start = max(start, t1)
        return out

    def _recess_stops(self, state: State, i: int, axis: int, sign: int) -> list[float]:
        """Slides that bring piece ``i``'s side level with the deepest point of a recess."""
        across = 1 - axis
        recesses = [self._static_recesses]
        for j in self._hollow:
            if j != i:
                p = self.riddle.pieces[j]
                outline = place(p.polygon, p.anchor, p.angle, state[j])
                recesses.append(_recess_points([(outline, False)]))
        pts = np.concatenate(self.world.shape_at(i, state[i]).parts)
        out: list[float] = []
        for side in (1, -1):
            found = [r[(across, side)] for r in recesses if len(r[(across, side)])]
            if not found:
                continue
            bottoms = np.concatenate(found)
            reach = pts[:, across] * side
            lead = pts[reach >= reach.max() - self.eps, axis]
            lead_at = (lead.min() + lead.max()) / 2.0
            beyond = bottoms[bottoms[:, across] * side >= reach.max() - self.eps]
            out += ((beyond[:, axis] - lead_at) * sign).tolist()
        return out

    @cached_property
    def way(self) -> WayCheck:
        """The ways of the targeted pieces to their targets (shared with the blockers heuristic)."""
        return WayCheck(self.world, self.targets)

    def in_the_way(self, state: State) -> frozenset[int]:
        """The pieces whose moves may help at ``state``: the targeted ones, those in their ways
        and those in the way of such a blocker's slides out (:meth:`WayCheck.exit_blockers`).

        The last state asked about is remembered: the search and the heuristic ask in turn.
        """
        last = self._in_the_way
        if last is not None and last[0] is state:
            return last[1]
        way = self.way
        found = set(self.targets)
        for i in self.targets:
            for n in way.way_ids(state, i):
                for j in way.blockers(state, i, n)[0]:
                    found.add(j)
                    found |= way.exit_blockers(state, i, j, n)
        result = frozenset(found)
        self._in_the_way = (state, result)
        return result

    def _rotation_stops(
        self, i: int, pose: Pose, ccw: float, cw: float, state: State | None = None
    ) -> list[float]:
        """Signed rotations (degrees) within the free turns ``ccw`` and ``cw`` (degrees)."""
        model = self.model.rotations
        step = self.riddle.rotation_step
        tiny = 1e-9
        out: list[float] = []
        if "step" in model:
            out += [a for a, free in ((step, ccw), (-step, cw)) if abs(a) <= free + tiny]
        if "contact" in model:
            out += [a for a, free in ((ccw, ccw), (-cw, cw)) if math.isfinite(free)]
        if "target" in model and i in self.targets and self.targets[i].angle is not None:
            delta = (self.targets[i].angle - pose.angle) % 360.0
            if 1e-7 < delta < 360.0 - 1e-7:  # not there yet (a full turn would change nothing)
                for a in (delta, delta - 360.0):
                    if abs(a) <= (ccw if a > 0 else cw) + tiny:
                        out.append(a)
        if "align" in model:
            current = self._edge_angles[i] + (pose.angle - self.riddle.pieces[i].angle)
            up = (-current) % 90.0
            up = np.where(up < 1e-7, 90.0, up)
            down = current % 90.0
            down = np.where(down < 1e-7, 90.0, down)
            if up.min() <= ccw + tiny:
                out.append(float(up.min()))
            if down.min() <= cw + tiny:
                out.append(-float(down.min()))
        piece = self.riddle.pieces[i]
        fixed = not (piece.can_slide_x or piece.can_slide_y)
        if state is not None and ("clear" in model or ("clear-fixed" in model and fixed)):
            out += self._clearing_turns(state, i, ccw, cw)
        # of two turns to the same angle (+90 and -270), the shorter sweep is kept
        shortest: dict[float, float] = {}
        for a in out:
            if abs(a) > tiny:
                end = round(fold_angle(pose.angle + a), 7)
                if end not in shortest or abs(a) < abs(shortest[end]):
                    shortest[end] = a
        return _unique(list(shortest.values()), 1e-7)

    def _clearing_turns(self, state: State, i: int, ccw: float, cw: float) -> list[float]:
        """Turns of obstacle ``i`` that end its blocking of a targeted piece's way."""
        if i in self.targets:
            return []
        blocked = [k for k in self.targets if self.way.blocks(state, k, i)]
        if not blocked:
            return []
        key = (i, state[i], ccw, cw, *((k, state[k]) for k in blocked))
        hit = self._clearing.get(key)
        if hit is None:
            if len(self._clearing) > 100_000:
                self._clearing.clear()
            hit = self._clearing[key] = self._scan_clearing_turns(state, i, blocked, ccw, cw)
        return hit

    def _scan_clearing_turns(
        self, state: State, i: int, blocked: list[int], ccw: float, cw: float
    ) -> list[float]:
        """The first turn in each sense after which obstacle ``i`` blocks none of ``blocked``."""
        step = max(self.riddle.rotation_step, 5.0)
        senses = [
            sense * step * np.arange(1, int(min(free, 360.0) / step + 1e-9) + 1)
            for sense, free in ((1.0, ccw), (-1.0, cw))
        ]
        turns = np.concatenate(senses)
        still = np.zeros(len(turns), dtype=bool)
        for k in blocked:  # one vectorised scan over both senses
            still |= self.way.blocks_turned(state, k, i, turns)
        out = []
        for part, free_of in zip(senses, np.split(~still, [len(senses[0])]), strict=True):
            if free_of.any():
                out.append(float(part[np.argmax(free_of)]))
        return out

    # ------------------------------------------------------------- successors
    def successors(self, state: State) -> list[tuple[Move, State]]:
        """Every move one piece can make from ``state``, with the state it leads to."""
        self.calls += 1
        movers, turners = self.movers, self._turners
        if self.model.in_the_way_only:
            helping = self.in_the_way(state)
            movers = [i for i in movers if i in helping]
            turners = [i for i in turners if i in helping]
        if not movers:
            return []
        pieces = self.riddle.pieces
        scene = self.world.scene(state)
        centres = np.array([(state[i].x, state[i].y) for i in movers])
        batch = scene.all_moves(movers, centres=centres, turners=turners)
        out: list[tuple[Move, State]] = []
        for row, i in enumerate(movers):
            piece, pose = pieces[i], state[i]
            x0, y0, x1, y1 = scene.bodies[i].bounds
            for k, (dx, dy) in enumerate(AXIS_DIRECTIONS.tolist()):
                axis = 0 if k < 2 else 1
                if not (piece.can_slide_x if axis == 0 else piece.can_slide_y):
                    continue
                free = float(batch.travel[row, k])
                if free <= self.eps:
                    continue
                sign = 1 if (dx + dy) > 0 else -1
                extent = (x0, x1) if axis == 0 else (y0, y1)
                for s in self._slide_stops(state, i, axis, sign, free, extent):
                    move = Translate(piece.id, s * dx + 0.0, s * dy + 0.0)
                    out.append((move, _replace(state, i, _snap(move.apply(pose), self, i))))
            if i in self._turner_set:
                ccw = math.degrees(batch.ccw[row])
                cw = math.degrees(batch.cw[row])
                for a in self._rotation_stops(i, pose, ccw, cw, state):
                    new = Pose(pose.x, pose.y, fold_angle(pose.angle + a))
                    out.append((Rotate(piece.id, a), _replace(state, i, new)))
            if self.model.straight_to_target and i in self.targets:
                straight = self._straight(scene, state, i)
                if straight is not None:
                    out.append(straight)
        return out

    def _straight(self, scene, state: State, i: int) -> tuple[Move, State] | None:
        """Piece ``i`` straight onto its target, if its angle is right and the way is free."""
        t, pose, piece = self.targets[i], state[i], self.riddle.pieces[i]
        if t.angle is not None and abs(fold_angle(pose.angle - t.angle)) > 1e-7:
            return None
        vx, vy = t.anchor[0] - pose.x, t.anchor[1] - pose.y
        length = math.hypot(vx, vy)
        if length <= self.eps:
            return None
        axis_ok = (abs(vy) <= self.eps and piece.can_slide_x) or (
            abs(vx) <= self.eps and piece.can_slide_y
        )
        if not ("xy" in piece.moves or axis_ok):
            return None
        if "xy" not in piece.moves:  # an axis slide: drop the sub-eps wobble
            vx, vy = (vx, 0.0) if abs(vy) <= self.eps else (0.0, vy)
        # the swept corridor is every place the piece passes: if anything overlaps it
        # deeper than the tolerance the slide stops short (cheap, and cached for the
        # blockers heuristic); the kernel's travel decides the rest
        pieces, walls = self.way.blockers(state, i, 0)
        if pieces or walls:
            return None
        if float(scene.free_travels(i, [(vx, vy)])[0]) < length - self.eps:
            return None
        move = Translate(piece.id, vx, vy)
        return move, _replace(state, i, Pose(t.anchor[0], t.anchor[1], pose.angle))


def _recess_points(
    outlines: Sequence[tuple[Sequence[tuple[float, float]], bool]],
) -> dict[tuple[int, int], np.ndarray]:
    """Deepest points of the recesses in outlines, by (axis, side): ``(n, 2)`` arrays.

    Each outline comes with whether the free space is inside it (the border) or
    outside (walls, pieces).  A recess bottom towards ``side`` (±1) along ``axis``
    is a vertex that reaches farther that way than both its neighbours and at
    which the free space is convex — it lies in a pocket of the object.
    """
    found: dict[tuple[int, int], list[tuple[float, float]]] = {
        (a, side): [] for a in (0, 1) for side in (1, -1)
    }
    for outline, free_inside in outlines:
        pts = list(outline)
        ccw = signed_area(pts) > 0
        n = len(pts)
        for k, v in enumerate(pts):
            u, w = pts[k - 1], pts[(k + 1) % n]
            turn = (v[0] - u[0]) * (w[1] - v[1]) - (v[1] - u[1]) * (w[0] - v[0])
            free_convex = (turn > 0) == (ccw == free_inside)
            if turn == 0 or not free_convex:
                continue
            for a in (0, 1):
                for side in (1, -1):
                    if v[a] * side > u[a] * side and v[a] * side > w[a] * side:
                        found[(a, side)].append(v)
    return {k: np.array(v, dtype=float).reshape(-1, 2) for k, v in found.items()}


def _snap(pose: Pose, gen: MoveGenerator, i: int) -> Pose:
    """Snap a pose onto its target's coordinates when it is within eps of them."""
    t = gen.targets.get(i)
    if t is None:
        return pose
    x = t.anchor[0] if abs(pose.x - t.anchor[0]) <= gen.eps else pose.x
    y = t.anchor[1] if abs(pose.y - t.anchor[1]) <= gen.eps else pose.y
    return Pose(x, y, pose.angle)


def _replace(state: State, i: int, pose: Pose) -> State:
    return (*state[:i], pose, *state[i + 1 :])


def _unique(values: list[float], tol: float) -> list[float]:
    """Sorted values with near-duplicates (closer than ``tol``) merged."""
    out: list[float] = []
    for v in sorted(values):
        if not out or v - out[-1] > tol:
            out.append(v)
    return out
