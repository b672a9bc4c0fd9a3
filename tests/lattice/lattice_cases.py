"""Shared riddles for the lattice tests: the bundled puzzles, a polyomino riddle, random walks."""

from __future__ import annotations

import random

from displace.lattice.board import Board
from displace.lattice.expand import successor_function
from displace.riddle.riddle import Piece, Riddle, Target

PUZZLES = [
    "puzzles/klotski",
    "puzzles/pennant",
    "puzzles/rush-hour-51",
    "puzzles/rush-hour-walls-60",
]


def _rect(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def notched_riddle() -> Riddle:
    """A 4×4 box with a one-cell notch below its left column and an L-shaped main piece.

    The L (cells (0,2), (0,3), (1,3) at the start) must end with its foot in the
    notch (cells (0,-1), (0,0), (1,0)); a bar, two squares and a bar that only
    slides along y are in the way.  Rectilinear border, polyomino piece: what
    the old sliding-block generator did not take.
    """
    border = ((0, -1), (1, -1), (1, 0), (4, 0), (4, 4), (0, 4))
    ell = ((0, 2), (1, 2), (1, 3), (2, 3), (2, 4), (0, 4))
    xy = frozenset({"x", "y"})
    pieces = (
        Piece("L", "main", tuple(map(_f, ell)), (0.0, 2.0), 0.0, xy),
        Piece("B", "obstacle", _rect(0, 0, 2, 1), (0.0, 0.0), 0.0, xy),
        Piece("S1", "obstacle", _rect(2, 0, 3, 1), (2.0, 0.0), 0.0, xy),
        Piece("S2", "obstacle", _rect(0, 1, 1, 2), (0.0, 1.0), 0.0, xy),
        Piece("V", "obstacle", _rect(3, 1, 4, 3), (3.0, 1.0), 0.0, frozenset({"y"})),
    )
    return Riddle(
        name="notched",
        border=tuple(map(_f, border)),
        pieces=pieces,
        targets=(Target("L", (0.0, -1.0)),),
        rotation_step=90.0,
    )


def _f(p: tuple[float, float]) -> tuple[float, float]:
    return (float(p[0]), float(p[1]))


def random_keys(board: Board, n: int, seed: int, metric: str = "moves") -> list[int]:
    """``n`` states met on a seeded random walk from the start (the start included)."""
    rng = random.Random(seed)
    succ = successor_function(board, metric)
    key = board.start
    out = [key]
    for _ in range(n - 1):
        key = rng.choice(succ(key))
        out.append(key)
    return out
