"""The next move, from the start or from where a partial solution leaves the pieces.

:func:`hint` replays the moves already made (the verifier checks each one),
then solves from the position they reach: on a sliding-block riddle with the
lattice engine (optimal in the chosen metric), otherwise with ``auto`` (the
best found).  It answers the next move — for the ``path`` metric the straight
slides of one piece's walk — and how many moves remain after it.  Following the
hints from the start of a lattice riddle reaches the target in the optimal
number of moves (``tests/test_hints.py`` walks whole solutions).

A plain function of values, for the command line and the web page alike.

Examples
--------
>>> h = hint("puzzles/rush-hour-51")
>>> [str(m) for m in h.moves], h.remaining, h.optimal
(['M +y 1'], 50, True)
>>> h.solved, hint("thesis/translation", after=["O -y 2", "M +y 2"]).remaining
(False, 0)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .exceptions import IllegalMoveError
from .lattice.board import compile_board, why_not
from .lattice.search import solve as solve_on_lattice
from .motion.moves import Move
from .riddle.io import load
from .riddle.pose import Pose
from .riddle.riddle import Piece, Riddle
from .search import Budget
from .verifier import verify_moves

__all__ = ["Hint", "hint", "riddle_from"]


@dataclass(frozen=True, slots=True)
class Hint:
    """The next move and what remains after it.

    ``moves`` is empty when the position is already solved or no solution was
    found (then ``found`` is False and ``solvable`` says whether that is proven:
    ``False``, or unknown: ``None``).  ``remaining`` counts the moves after the
    hinted one in ``metric``; ``optimal`` says whether that count is proven
    minimal.
    """

    moves: tuple[Move, ...]
    remaining: int | None
    optimal: bool
    metric: str
    found: bool
    solvable: bool | None
    solved: bool  # the position is already solved

    def to_document(self) -> dict[str, object]:
        return {
            "moves": [str(m) for m in self.moves],
            "remaining": self.remaining,
            "optimal": self.optimal,
            "metric": self.metric,
            "found": self.found,
            "solvable": self.solvable,
            "solved": self.solved,
        }


def riddle_from(riddle: Riddle, state: Sequence[Pose]) -> Riddle:
    """``riddle`` with its pieces standing in ``state`` as the start (targets unchanged)."""
    from dataclasses import replace

    pieces = [
        Piece(p.id, p.role, tuple(p.polygon_at(pose)), (pose.x, pose.y), pose.angle, p.moves)
        for p, pose in zip(riddle.pieces, state, strict=True)
    ]
    return replace(riddle, pieces=tuple(pieces))


def hint(
    riddle: Riddle | str | Path,
    *,
    after: Sequence[Move | str] = (),
    metric: str = "moves",
    budget: Budget | None = None,
) -> Hint:
    """The next move of ``riddle`` after the moves ``after`` (default: from the start).

    Raises :class:`~displace.exceptions.IllegalMoveError` naming the first move of
    ``after`` that is not legal (the verifier's words), and ``UnsupportedRiddleError``
    for ``metric`` ``path`` or ``steps`` on a riddle that is not a sliding-block one.
    """
    if not isinstance(riddle, Riddle):
        riddle = load(riddle)
    done = [m if isinstance(m, Move) else Move.parse(m) for m in after]
    report = verify_moves(riddle, done, require_solved=False)
    if not report:
        raise IllegalMoveError("; ".join(report.problems))
    state = report.final_state
    if riddle.is_solved(state):
        return Hint((), 0, True, metric, True, True, True)
    if why_not(riddle) is None:
        board = compile_board(riddle)
        res = solve_on_lattice(board, metric=metric, start=state, budget=budget)
        if res:
            assert res.cost is not None
            first = _first_move(board, res, metric)
            return Hint(first, res.cost - 1, True, metric, True, True, False)
        if res.proof is not None:
            return Hint((), None, True, metric, False, False, False)
        return Hint((), None, False, metric, False, None, False)
    from .exceptions import UnsupportedRiddleError
    from .planners.auto import Auto

    if metric != "moves":
        raise UnsupportedRiddleError(
            f"metric {metric!r} needs a sliding-block riddle on a lattice ({why_not(riddle)})"
        )
    sol = Auto(riddle_from(riddle, state)).solve(budget=budget or Budget(seconds=60))
    if not sol:
        return Hint((), None, False, metric, False, False if sol.status == "unsolvable" else None, False)
    return Hint((sol.moves[0],), len(sol.moves) - 1, sol.optimal, metric, True, True, False)


def _first_move(board, res, metric: str) -> tuple[Move, ...]:
    """The slides that make up the first move of a lattice solution in ``metric``."""
    if metric != "path":
        return (res.moves[0],)
    piece = res.moves[0].piece
    first = []
    for m in res.moves:
        if m.piece != piece:
            break
        first.append(m)
    return tuple(first)
