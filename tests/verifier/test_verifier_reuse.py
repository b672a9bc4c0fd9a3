"""One Verifier for many replays of a riddle: the same reports as a fresh verifier each time."""

from __future__ import annotations

from displace.motion.moves import Move
from displace.motion.solution import Solution, Verdict
from displace.riddle.io import load
from displace.verifier import Verifier, verify_moves, verify_solution

CANDIDATES = [
    ["O -y 2", "M +y 2", "M +x 10"],
    ["M +x 10"],  # sweeps into O
    ["O -y 2"],  # legal, does not solve
    ["O rot +90"],  # O may not rotate
    ["O -y 2", "M +y 2", "M +x 10", "M -x 1"],  # solves, then leaves the target
    [],
]


def test_a_reused_verifier_reports_what_a_fresh_one_reports():
    riddle = load("thesis/translation")
    check = Verifier(riddle)
    for _ in range(2):  # the second round replays from the remembered start
        for moves in CANDIDATES:
            assert check.moves(moves) == verify_moves(riddle, moves)
            assert check.moves(moves, require_solved=False) == verify_moves(
                riddle, moves, require_solved=False
            )


def test_a_reused_verifier_checks_solutions_and_other_starts():
    riddle = load("thesis/translation")
    check = Verifier(riddle)
    moves = [Move.parse(t) for t in CANDIDATES[0]]
    sol = Solution.from_moves(riddle, moves, status=Verdict.SOLVED)
    assert check.solution(sol) == verify_solution(riddle, sol) and check.solution(sol).valid
    # a start that overlaps is reported, and does not spoil the riddle's own start
    bad = (riddle.start_state()[1], *riddle.start_state()[1:])  # M where O stands
    assert check.moves([], start=bad) == verify_moves(riddle, [], start=bad)
    assert not check.moves([], start=bad, require_solved=False).valid
    assert check.moves(CANDIDATES[0]).valid
