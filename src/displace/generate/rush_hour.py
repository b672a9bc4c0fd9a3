"""Rush Hour boards of a chosen difficulty, each the hardest position of its cluster.

A board is a 36-character string in Fogleman's notation
(:mod:`displace.lattice.rush_hour`).  A fresh board puts the red car on the third
row, then fixed wall cells (by default none, one or two, drawn: most hard
boards of Fogleman's database have walls) and then cars (2 cells) and trucks
(3 cells) on random free cells until 12 to 14 vehicles stand (hard boards have
many); no other horizontal vehicle stands on the red car's row (it could never
let the red car out).  :func:`~displace.generate.climb.climb` then changes the
board a vehicle at a time and keeps the hardest position of each cluster, each
rated by :func:`~displace.lattice.rush_hour_cluster.rush_hour_cluster` (the
whole cluster over bit masks), so the difficulty is exact: the riddle's optimal
number of moves, proven by exploring its whole cluster, the count of Fogleman's
database.

Examples
--------
>>> import random
>>> board, moves, states = rush_hour_board(random.Random(3), min_moves=15)
>>> moves >= 15, len(board)
(True, 36)
>>> from displace.lattice import compile_board, rush_hour_riddle, solve
>>> solve(compile_board(rush_hour_riddle(board))).cost == moves
True
"""

from __future__ import annotations

import random
from collections.abc import Callable
from functools import lru_cache

from ..exceptions import GeneratorError
from ..lattice.rush_hour import EXIT_ROW, SIZE
from ..lattice.rush_hour_cluster import canonical_board, rush_hour_cluster
from .climb import Rated, climb

__all__ = ["MAX_STATES", "VEHICLES", "WALLS", "rush_hour_board"]

#: the number of vehicles a fresh board gets (the red car included), drawn uniformly
VEHICLES = (12, 14)
#: the wall cells of a fresh board when the caller does not fix them, drawn with these weights
#: (about the shares among the database's boards of 30 moves or more: 18 %, 40 %, 42 %)
WALLS = {0: 18, 1: 40, 2: 42}
#: clusters of more positions than this are not explored to the end (hard boards have a few thousand)
MAX_STATES = 8_000
#: candidate boards whose ratings a process keeps (a rating is a pure function of the board)
RATED_CACHE = 50_000
#: the share of trucks among the other vehicles (the classic set: 4 trucks and 11 cars)
TRUCK_SHARE = 0.27
_LETTERS = "BCDEFGHIJKLMNOPQRSTUVWYZ"  # every capital but A (the red car) and X (not a wall here)


def _cells(col: int, row: int, length: int, horizontal: bool) -> list[int]:
    if horizontal:
        return [row * SIZE + col + k for k in range(length)]
    return [(row + k) * SIZE + col for k in range(length)]


def _add_vehicle(rng: random.Random, grid: list[str]) -> bool:
    """Put one more car or truck on a random free place; False when none fits in 50 tries."""
    letter = next((c for c in _LETTERS if c not in grid), None)
    if letter is None:
        return False
    length = 3 if rng.random() < TRUCK_SHARE else 2
    for _ in range(50):
        horizontal = rng.random() < 0.5
        col = rng.randrange(SIZE - (length - 1 if horizontal else 0))
        row = rng.randrange(SIZE - (0 if horizontal else length - 1))
        if horizontal and row == EXIT_ROW:
            continue
        cells = _cells(col, row, length, horizontal)
        if all(grid[k] == "o" for k in cells):
            for k in cells:
                grid[k] = letter
            return True
    return False


def _fresh(walls: int | None) -> Callable[[random.Random], str]:
    def fresh(rng: random.Random) -> str:
        grid = ["o"] * (SIZE * SIZE)
        col = rng.randrange(SIZE - 2)
        for k in _cells(col, EXIT_ROW, 2, True):
            grid[k] = "A"
        free = [k for k in range(SIZE * SIZE) if grid[k] == "o" and k // SIZE != EXIT_ROW]
        count = walls if walls is not None else rng.choices(list(WALLS), list(WALLS.values()))[0]
        for k in rng.sample(free, count):
            grid[k] = "x"
        for _ in range(rng.randint(*VEHICLES) - 1):
            _add_vehicle(rng, grid)
        return "".join(grid)

    return fresh


def _mutate(rng: random.Random, board: str) -> str | None:
    """Take a vehicle away, add one, or move one (take away, then add)."""
    grid = list(board)
    others = sorted(set(board) - {"o", "x", "A"})
    kind = rng.random()
    if others and kind < 0.6:
        gone = rng.choice(others)
        grid = ["o" if c == gone else c for c in grid]
        if kind < 0.3:
            return "".join(grid)
    return "".join(grid) if _add_vehicle(rng, grid) else None


def _rater(max_moves: int | None) -> Callable[[str], Rated[str] | None]:
    """A climb's ``rate``: the board's whole cluster, named by its hardest position's canonical board."""
    return lambda board: _rated(canonical_board(board), max_moves)


@lru_cache(maxsize=RATED_CACHE)
def _rated(board: str, max_moves: int | None) -> Rated[str] | None:
    """The rating of a canonical board (a climb draws the same candidate again and again: a third are repeats)."""
    cluster = rush_hour_cluster(board, max_states=MAX_STATES)
    if cluster is None:
        return None
    hardest = cluster.hardest(max_moves)
    if not hardest:
        return None
    moves, _ = cluster.farthest(max_moves)
    return Rated(hardest[0], moves, cluster.size, hardest[0])


def rush_hour_board(
    rng: random.Random,
    *,
    min_moves: int,
    max_moves: int | None = None,
    walls: int | None = None,
    avoid: Callable[[str], bool] = lambda _: False,
    restarts: int = 200,
    near: str | None = None,
) -> tuple[str, int, int]:
    """A board with an optimum of ``min_moves`` to ``max_moves`` moves: ``(board, moves, cluster size)``.

    The board is the hardest position of its cluster within ``max_moves``, its
    vehicles lettered in reading order
    (:func:`~displace.lattice.rush_hour_cluster.canonical_board`; the first such
    board in alphabetical order when several are as hard): also the cluster's
    name, which ``avoid`` is given to reject clusters already handed out.
    ``walls`` fixes the wall cells of fresh boards (``None``: drawn, see
    :data:`WALLS`); the first climb starts beside the board ``near`` when one
    is given (and keeps its walls).  Raises
    :class:`~displace.exceptions.GeneratorError` when ``restarts`` climbs all fail
    (a ``min_moves`` beyond what 6×6 boards reach: 51 without walls, 60 with).
    """
    if walls is not None and not 0 <= walls <= 6:
        raise GeneratorError(f"a Rush Hour board here has 0 to 6 wall cells, not {walls}")
    found = climb(
        rng,
        fresh=_fresh(walls),
        mutate=_mutate,
        rate=_rater(max_moves),
        min_moves=min_moves,
        avoid=avoid,
        restarts=restarts,
        near=near,
    )
    if found is None:
        raise GeneratorError(
            f"no Rush Hour board of {min_moves}"
            + (f" to {max_moves}" if max_moves is not None else " or more")
            + f" moves found in {restarts} climbs"
        )
    return found.candidate, found.moves, found.states
