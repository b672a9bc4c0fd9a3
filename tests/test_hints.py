"""``hint``: following the hints from the start reaches the target in the optimal number of moves."""

from __future__ import annotations

import pytest

from displace.exceptions import IllegalMoveError, UnsupportedRiddleError
from displace.hints import hint
from displace.lattice import compile_board, rush_hour_riddle, solve
from displace.riddle.io import load
from displace.verifier import verify_moves

BOARD = "BBBCCKooIDDKAAIJoKHEEJooHoooooHFFFGG"  # 12 moves in the sample, cluster of 1,416


def _follow(riddle, metric="moves"):
    done, remaining = [], []
    while True:
        h = hint(riddle, after=done, metric=metric)
        if h.solved:
            return done, remaining
        assert h.found and h.optimal
        done.extend(h.moves)
        remaining.append(h.remaining)


@pytest.mark.parametrize("metric", ["moves", "path"])
def test_hints_walk_an_optimal_solution(metric):
    riddle = rush_hour_riddle(BOARD)
    optimum = solve(compile_board(riddle), metric=metric).cost
    done, remaining = _follow(riddle, metric)
    assert remaining == list(range(optimum - 1, -1, -1))
    assert verify_moves(riddle, done)


def test_hints_on_a_riddle_off_the_lattice():
    riddle = load("thesis/translation")
    done, remaining = _follow_best(riddle)
    assert verify_moves(riddle, done) and remaining[-1] == 0


def _follow_best(riddle):
    done, remaining = [], []
    for _ in range(20):
        h = hint(riddle, after=done)
        if h.solved:
            break
        done.extend(h.moves)
        remaining.append(h.remaining)
    return done, remaining


def test_an_illegal_prefix_is_named():
    with pytest.raises(IllegalMoveError, match="move 1"):
        hint("puzzles/klotski", after=["M +y 1"])


def test_metrics_other_than_moves_need_a_lattice():
    with pytest.raises(UnsupportedRiddleError, match="lattice"):
        hint("thesis/obstacles-2", metric="steps")


def test_a_hint_from_poses_is_the_hint_after_the_moves_that_reach_them():
    riddle = rush_hour_riddle(BOARD)
    first = hint(riddle)
    after = hint(riddle, after=first.moves)
    state = verify_moves(riddle, first.moves, require_solved=False).final_state
    assert hint(riddle, state=state) == after


def test_no_hint_for_a_riddle_proven_impossible_names_the_proof():
    h = hint("continuous/boxed-in-square")
    assert not h.found and h.solvable is False and h.proof is not None
    assert h.to_document()["proof"]["kind"] == h.proof.kind
