"""Heuristics: estimates of the remaining cost from a state to the goal.

Each factory takes a :class:`~displace.motion.generate.MoveGenerator` (the riddle,
its kernel view and its targets) and returns ``h(state) -> float``:

* ``zero`` — no estimate (Dijkstra, breadth-first);
* ``thesis`` — the thesis's (chapter 5): Euclidean distance of each targeted
  piece's ``(x, y, φ)`` to its target (φ in degrees, as in its configuration space);
* ``straight-line`` — thesis 6.1.2, second idea: the thesis's distance plus one
  unit for every obstacle on the targeted piece's straight way to its target;
* ``gauss`` — thesis 6.1.2, first idea: the thesis's distance plus a field made of
  a two-dimensional Gaussian on every obstacle, averaged along the straight way
  to the target, and a sink (a negative Gaussian) at the target;
* ``blockers`` — ours, in moves: for each targeted piece not yet on its target,
  the cheapest of its ways there (straight, or L-shaped along the axes for a
  piece that slides along x and y): one move per leg, plus one for every piece
  that blocks that way (every blocking piece must move at least once), plus one
  if a wall or the border blocks it (a detour); one more if its angle is wrong; a small
  tie-break by distance.  It counts exactly the moves the thesis's heuristic
  cannot see: those of the obstacles.

Examples
--------
>>> from displace.model.io import load_riddle
>>> from displace.motion.generate import MoveGenerator
>>> gen = MoveGenerator(load_riddle("thesis/obstacles-2"))
>>> s = gen.riddle.start_state()
>>> round(HEURISTICS["thesis"](gen)(s), 4)   # the thesis's start distance
10.198
>>> HEURISTICS["blockers"](gen)(s) >= 2      # M must move, and O2 is in its way
True
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..geometry.predicates import point_in_polygon
from ..model.riddle import Piece
from ..motion.generate import MoveGenerator, fold_angle
from ..motion.world import State
from .legs import LegMap

__all__ = ["HEURISTICS", "Heuristic", "get_heuristic"]

Heuristic = Callable[[State], float]


def zero(gen: MoveGenerator) -> Heuristic:
    """No estimate."""
    return lambda state: 0.0


def thesis(gen: MoveGenerator) -> Heuristic:
    """Euclidean distance of each targeted piece's (x, y, φ°) to its target."""
    targets = list(gen.targets.items())

    def h(state: State) -> float:
        total = 0.0
        for i, t in targets:
            p = state[i]
            dphi = 0.0 if t.angle is None else fold_angle(p.angle - t.angle)
            total += math.sqrt((p.x - t.anchor[0]) ** 2 + (p.y - t.anchor[1]) ** 2 + dphi**2)
        return total

    return h


def straight_line(gen: MoveGenerator) -> Heuristic:
    """Thesis 6.1.2: prefer moving the obstacles on the straight way to the target."""
    base, way = thesis(gen), gen.way
    targets = list(gen.targets)

    def h(state: State) -> float:
        return base(state) + sum(len(way.blockers(state, i)[0]) for i in targets)

    return h


def gauss(gen: MoveGenerator, sigma: float | None = None, samples: int = 16) -> Heuristic:
    """Thesis 6.1.2: Gaussians on the obstacles, a sink at the target, along the way."""
    base = thesis(gen)
    r = gen.riddle
    s = sigma if sigma is not None else 0.05 * r.size
    targets = list(gen.targets.items())
    others = {i: [j for j in range(len(r.pieces)) if j != i] for i, _ in targets}
    ts = np.linspace(0.0, 1.0, samples)

    def h(state: State) -> float:
        field = 0.0
        for i, t in targets:
            p = state[i]
            path = np.stack(
                [p.x + ts * (t.anchor[0] - p.x), p.y + ts * (t.anchor[1] - p.y)], axis=1
            )
            obs = np.array([(state[j].x, state[j].y) for j in others[i]]).reshape(-1, 2)
            if len(obs):
                d2 = ((path[:, None, :] - obs[None, :, :]) ** 2).sum(axis=2)
                field += float(np.exp(-d2 / (2 * s * s)).sum(axis=1).mean())
            sink = math.exp(-((p.x - t.anchor[0]) ** 2 + (p.y - t.anchor[1]) ** 2) / (2 * s * s))
            field -= sink
        return base(state) + field + len(targets)  # +len keeps it non-negative

    return h


class _BlockersHeuristic:
    """Ours: moves still needed by the targeted pieces and by what blocks their way.

    Each way of a targeted piece to its target (:class:`~displace.motion.way.WayCheck`:
    the straight one, or for a piece that slides along x and y only the two
    L-shaped ones) costs one move per leg, one per piece in it (two if the walls
    leave it no single slide out of the way) and one more if a wall or the border
    is in it; the estimate takes the cheapest way, and at least the fewest
    axis-parallel legs the walls leave its anchor
    (:class:`~displace.planners.legs.LegMap`, when walls or a non-convex border
    can force detours).  Evaluated incrementally: the search announces the state
    it expands (:meth:`expand`), and a child that differs
    from it in one obstacle only re-checks that obstacle against the ways.
    """

    def __init__(self, gen: MoveGenerator) -> None:
        self.gen = gen
        self.way = gen.way
        self.targets = list(gen.targets.items())
        self.target_ids = set(gen.targets)
        self.scale = 1.0 / (gen.riddle.size * 100.0)
        self.parent: State | None = None
        self.parent_ways: dict[int, list[tuple[int, int, frozenset[int], int]]] = {}
        r = gen.riddle
        #: walls or a non-convex border can force detours and pin a piece in the way
        self.detours = bool(r.walls) or not gen.world.convex_border
        self.legs = {
            i: LegMap(r, t.anchor)
            for i, t in self.targets
            if self.detours and _slides_on_axes(r.pieces[i])
        }

    def expand(self, state: State) -> None:
        self.parent = state
        self.parent_ways = {i: self.way.ways(state, i) for i, _ in self.targets}

    def _ways(self, state: State) -> dict[int, list[tuple[int, int, frozenset[int], int]]]:
        parent = self.parent
        if parent is not None and len(parent) == len(state):
            moved = [k for k in range(len(state)) if state[k] is not parent[k]]
            if len(moved) == 1 and moved[0] not in self.target_ids:
                k = moved[0]
                return {
                    i: [
                        (
                            n,
                            legs,
                            (pieces | {k}) if self.way.blocks(state, i, k, n) else (pieces - {k}),
                            walls,
                        )
                        for n, legs, pieces, walls in ways
                    ]
                    for i, ways in self.parent_ways.items()
                }
        return {i: self.way.ways(state, i) for i, _ in self.targets}

    def _moves_to_clear(self, state: State, i: int, way: int, pieces: frozenset[int]) -> int:
        """One move per piece in the way, two for one the walls pin in it (see ``detours``)."""
        if not self.detours:
            return len(pieces)
        return sum(1 if self.way.slides_out(state, i, j, way) else 2 for j in pieces)

    def __call__(self, state: State) -> float:
        total = 0.0
        eps = self.gen.eps
        ways = None
        for i, t in self.targets:
            p = state[i]
            dist = math.hypot(p.x - t.anchor[0], p.y - t.anchor[1])
            wrong_angle = t.angle is not None and abs(fold_angle(p.angle - t.angle)) > 1e-7
            if dist <= eps and not wrong_angle:
                continue
            total += (1.0 if wrong_angle else 0.0) + dist * self.scale
            if dist <= eps:
                continue
            if ways is None:
                ways = self._ways(state)
            # cheapest way; a way whose lower bound (one move per blocker) is no better is skipped
            best = math.inf
            candidates = [
                (legs + len(pieces) + (1.0 if walls else 0.0), n, pieces)
                for n, legs, pieces, walls in ways[i]
            ]
            for low, n, pieces in sorted(candidates) if len(candidates) > 1 else candidates:
                if low >= best:
                    break
                best = min(best, low + self._moves_to_clear(state, i, n, pieces) - len(pieces))
            leg_map = self.legs.get(i)
            if leg_map is not None:
                needed = leg_map(p.x, p.y)
                if math.isfinite(needed):
                    best = max(best, needed)
            total += best
        return total


def _slides_on_axes(piece: Piece) -> bool:
    """Whether a piece slides along x and y only, with its anchor on the piece (see LegMap)."""
    return (
        piece.can_slide_x
        and piece.can_slide_y
        and "xy" not in piece.moves
        and point_in_polygon(piece.anchor, piece.polygon)
    )


def blockers(gen: MoveGenerator) -> Heuristic:
    """Ours: moves still needed by the targeted pieces and by what blocks their way."""
    return _BlockersHeuristic(gen)


HEURISTICS: dict[str, Callable[[MoveGenerator], Heuristic]] = {
    "zero": zero,
    "thesis": thesis,
    "straight-line": straight_line,
    "gauss": gauss,
    "blockers": blockers,
}


def get_heuristic(name: str) -> Callable[[MoveGenerator], Heuristic]:
    """The heuristic factory called ``name``; a ValueError lists the valid names."""
    try:
        return HEURISTICS[name]
    except KeyError:
        raise ValueError(
            f"unknown heuristic {name!r}; choose from {', '.join(HEURISTICS)}"
        ) from None
