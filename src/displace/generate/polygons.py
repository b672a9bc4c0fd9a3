"""Riddles of the thesis's kind, generated backwards from a solved arrangement and kept when hard enough.

A candidate is :func:`~displace.generate.backward.backward_riddle`: polyominoes
(squares, bars, L- and T-shapes: convex and not) and, now and then, a disc of
many segments, placed on a grid as the goal, then scrambled backwards with
random legal slides and quarter turns — solvable by construction.  ``auto``
then solves it forward; the verified, cleaned-up answer must be at least
``min_moves`` long (at most ``max_moves``), and a second planner (``auto``'s
lattice tier searched breadth-first, else ``flist``) must not find an answer much
shorter (:data:`SHORTER_SHARE`): a riddle whose first answer is long only because
``auto`` wandered is not a hard riddle.

Examples
--------
>>> import random
>>> found = polygon_riddle(random.Random(1), min_moves=3, pieces=4)
>>> len(found.moves) >= 3, len(found.riddle.pieces)
(True, 4)
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from ..cleanup import clean_moves
from ..exceptions import GeneratorError
from ..motion.moves import Move
from ..planners.auto import Auto
from ..planners.flist import FList
from ..riddle.riddle import Riddle
from ..search import Budget
from ..verifier import verify_moves
from .backward import backward_riddle

__all__ = ["SHORTER_SHARE", "PolygonRiddle", "polygon_riddle"]

#: a second planner's answer shorter than this share of the first's rejects the riddle
SHORTER_SHARE = 0.75
#: cells of the box per piece: a tight box makes pieces block one another
BOX_CELLS_PER_PIECE = 4.5
#: seconds each planner may spend on one candidate
SECONDS = 10.0


@dataclass(frozen=True)
class PolygonRiddle:
    riddle: Riddle
    moves: tuple[Move, ...]  # the verified answer
    second: int | None  # the second planner's answer's length (None: it found none)
    candidates: int  # candidates tried


def polygon_riddle(
    rng: random.Random,
    *,
    min_moves: int,
    max_moves: int | None = None,
    pieces: int = 5,
    tries: int = 100,
    name: str = "polygons",
) -> PolygonRiddle:
    """A riddle with ``pieces`` pieces whose verified answer has ``min_moves`` to ``max_moves`` moves.

    Raises :class:`~displace.exceptions.GeneratorError` after ``tries`` candidates.
    """
    from dataclasses import replace

    for k in range(1, tries + 1):
        seed = rng.randrange(2**31)
        walk = rng.randint(max(3, min_moves), max(6, 3 * min_moves))
        side = math.ceil(math.sqrt(BOX_CELLS_PER_PIECE * pieces))
        try:
            riddle, _known = backward_riddle(
                seed, pieces=pieces, walk=walk, width=side + rng.randint(0, 1), height=side
            )
        except GeneratorError:
            continue
        riddle = replace(riddle, name=name)
        sol = Auto(riddle).solve(budget=Budget(seconds=SECONDS))
        if not sol:
            continue
        moves = clean_moves(riddle, sol.moves)
        if len(moves) < min_moves or (max_moves is not None and len(moves) > max_moves):
            continue
        if not verify_moves(riddle, moves):  # pragma: no cover - clean_moves keeps verified ones
            continue
        second = _second_opinion(riddle)
        if second is not None and second < SHORTER_SHARE * len(moves):
            continue
        return PolygonRiddle(riddle, tuple(moves), second, k)
    raise GeneratorError(
        f"no riddle of {pieces} pieces with an answer of {min_moves}"
        + (f" to {max_moves}" if max_moves is not None else " or more")
        + f" moves in {tries} candidates"
    )


def _second_opinion(riddle: Riddle) -> int | None:
    """The length of another planner's verified answer, or ``None`` if it found none in time."""
    planner = Auto(riddle) if Auto(riddle).on_lattice else FList(riddle)
    search = "bfs" if isinstance(planner, Auto) else None
    sol = planner.solve(search=search, budget=Budget(seconds=SECONDS))
    if not sol or not verify_moves(riddle, sol.moves):
        return None
    return len(clean_moves(riddle, sol.moves))
