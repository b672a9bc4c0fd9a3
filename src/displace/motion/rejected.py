"""Moves the independent verifier rejected, so that a search can go on without them.

The kernel and the verifier must agree; when they do not (a bug), the planner's
answer contains a move the verifier refuses.  Rather than abort, the solve
loop (:mod:`displace.verified_solve`) records the move together with the state it
was made from, and the planners' successor functions leave it out from then on.

The state is the verifier's replay of the answer, which can differ from the
search's own state by the tolerance (a search snaps poses onto target lines), so
states match when every pose agrees within a few eps and 1e-6 degrees; moves
match when they are the same kind of move of the same piece by the same amount
(within eps, or 1e-6 degrees).

Examples
--------
>>> from displace.riddle.io import load
>>> from displace.motion.successors import MoveGenerator
>>> r = load("thesis/translation")
>>> gen = MoveGenerator(r)
>>> start = r.start_state()
>>> rejected = RejectedMoves(r.tol.eps)
>>> rejected.add(start, Move.parse("M +y 4"))
>>> kept = rejected.filtered(gen.successors)(start)
>>> len(kept) == len(gen.successors(start)) - 1, "M +y 4" in [str(m) for m, _ in kept]
(True, False)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from typing import Any, TypeVar

from ..riddle.pose import Pose
from .moves import Move, Rotate, Translate

__all__ = ["RejectedMoves"]

T = TypeVar("T", bound=tuple)

#: states match when every coordinate agrees within this many eps
STATE_SLACK = 4.0
ANGLE_SLACK = 1e-6  # degrees


class RejectedMoves:
    """A small set of ``(state, move)`` pairs, matched within the tolerance ``eps``."""

    __slots__ = ("_by_piece", "eps")

    def __init__(self, eps: float) -> None:
        self.eps = float(eps)
        self._by_piece: dict[str, list[tuple[tuple[Pose, ...], Move]]] = {}

    def __len__(self) -> int:
        return sum(len(v) for v in self._by_piece.values())

    def __bool__(self) -> bool:
        return bool(self._by_piece)

    def add(self, state: Sequence[Pose], move: Move) -> None:
        """Leave ``move`` out wherever it is generated from (nearly) ``state``."""
        self._by_piece.setdefault(move.piece, []).append((tuple(state), move))

    def __contains__(self, item: tuple[Sequence[Pose], Move]) -> bool:
        state, move = item
        return any(
            _same_move(move, m, self.eps) and _same_state(state, s, self.eps)
            for s, m in self._by_piece.get(move.piece, ())
        )

    def filtered(self, successors: Callable[[Any], Iterable[T]]) -> Callable[[Any], list[T]]:
        """``successors`` without the rejected moves; each item starts with its move.

        Works for the planners' ``(move, state, cost)`` triples and the move
        generator's ``(move, state)`` pairs alike.
        """

        def without_rejected(state: Any) -> list[T]:
            return [item for item in successors(state) if (state, item[0]) not in self]

        return without_rejected


def _same_move(a: Move, b: Move, eps: float) -> bool:
    if a.piece != b.piece or type(a) is not type(b):
        return False
    if isinstance(a, Translate) and isinstance(b, Translate):
        return abs(a.dx - b.dx) <= eps and abs(a.dy - b.dy) <= eps
    assert isinstance(a, Rotate) and isinstance(b, Rotate)
    return abs(a.degrees - b.degrees) <= ANGLE_SLACK


def _same_state(a: Sequence[Pose], b: Sequence[Pose], eps: float) -> bool:
    if len(a) != len(b):
        return False
    slack = STATE_SLACK * eps
    for p, q in zip(a, b, strict=True):
        if abs(p.x - q.x) > slack or abs(p.y - q.y) > slack:
            return False
        gap = math.remainder(p.angle - q.angle, 360.0)
        if abs(gap) > ANGLE_SLACK:
            return False
    return True
