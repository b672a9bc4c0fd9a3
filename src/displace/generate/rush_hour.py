"""Rush Hour boards of a chosen difficulty, each the hardest position of its cluster.

A board is a 36-character string in Fogleman's notation
(:mod:`displace.lattice.rush_hour`).  A fresh board puts the red car on the third
row and then cars (2 cells) and trucks (3 cells) on random free cells until
about a dozen vehicles stand, with optional fixed wall cells; no other
horizontal vehicle stands on the red car's row (it could never let the red car
out).  :func:`~displace.generate.climb.climb` then changes the board a vehicle
at a time and keeps the hardest position of each cluster, so the difficulty is
exact: the riddle's optimal number of moves, proven by exploring its whole
cluster, the count of Fogleman's database.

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

from ..exceptions import GeneratorError
from ..lattice.board import Board, compile_board
from ..lattice.rush_hour import EXIT_ROW, SIZE, board_string, rush_hour_riddle
from .climb import Hardest, climb

__all__ = ["VEHICLES", "rush_hour_board"]

#: the number of vehicles a fresh board gets (the red car included), drawn uniformly
VEHICLES = (11, 14)
#: clusters of more positions than this are not explored to the end (hard boards have a few thousand)
MAX_STATES = 12_000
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


def _fresh(walls: int) -> Callable[[random.Random], str]:
    def fresh(rng: random.Random) -> str:
        grid = ["o"] * (SIZE * SIZE)
        col = rng.randrange(SIZE - 2)
        for k in _cells(col, EXIT_ROW, 2, True):
            grid[k] = "A"
        free = [k for k in range(SIZE * SIZE) if grid[k] == "o" and k // SIZE != EXIT_ROW]
        for k in rng.sample(free, walls):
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


def _board_of(board: str) -> Board | None:
    return compile_board(rush_hour_riddle(board))


def _board_at(found: Hardest) -> str:
    return board_string(found.board.riddle_at(found.key))


def rush_hour_board(
    rng: random.Random,
    *,
    min_moves: int,
    max_moves: int | None = None,
    walls: int = 0,
    avoid: Callable[[str], bool] = lambda _: False,
    restarts: int = 200,
    near: str | None = None,
) -> tuple[str, int, int]:
    """A board with an optimum of ``min_moves`` to ``max_moves`` moves: ``(board, moves, cluster size)``.

    The board is the hardest position of its cluster within ``max_moves``
    (letters renamed in reading order, as in Fogleman's database).  ``avoid`` is
    given each candidate cluster's name (:func:`~displace.generate.climb.label`)
    and rejects those already handed out; the first climb starts beside the
    board ``near`` when one is given.  Raises
    :class:`~displace.exceptions.GeneratorError` when ``restarts`` climbs all fail
    (a ``min_moves`` beyond what 6×6 boards reach: 51 without walls, 60 with).
    """
    if not 0 <= walls <= 6:
        raise GeneratorError(f"a Rush Hour board here has 0 to 6 wall cells, not {walls}")
    found = climb(
        rng,
        fresh=_fresh(walls),
        mutate=_mutate,
        board_of=_board_of,
        candidate_at=_board_at,
        min_moves=min_moves,
        max_moves=max_moves,
        max_states=MAX_STATES,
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
    return _lettered(_board_at(found)), found.moves, found.states


def _lettered(board: str) -> str:
    """The board with its vehicles other than the red car lettered B, C, … in reading order.

    >>> _lettered("ooZoooooZoooAAZooooooooooooooooooooo")
    'ooBoooooBoooAABooooooooooooooooooooo'
    """
    names = {"o": "o", "x": "x", "A": "A"}
    for ch in board:
        if ch not in names:
            names[ch] = _LETTERS[len(names) - 3]
    return "".join(names[ch] for ch in board)
