"""auto solves the thesis's four showcase riddles, and each solution verifies."""

from __future__ import annotations

import pytest

from displace import solve
from displace.riddle.io import load
from displace.search import Budget
from displace.verifier import verify_solution


def _solved(name: str):
    riddle = load(name)
    sol = solve(riddle, budget=Budget(seconds=120))
    assert sol.status == "solved", sol.stats
    assert verify_solution(riddle, sol)
    return sol


def test_auto_turns_both_ring_gaps_into_line():
    turned = {m.piece for m in _solved("intro/rings").moves if m.kind == "rotate"}
    assert turned == {"R1", "R2"}


def test_auto_clears_the_boxes_in_order():
    sol = _solved("intro/boxes")
    assert sol.moves[-1].piece == "M"
    assert {m.kind for m in sol.moves} == {"translate"}
    assert len(sol.moves) <= 9


def test_auto_turns_the_half_discs_into_their_pockets():
    sol = _solved("intro/half-discs")
    turned = {m.piece for m in sol.moves if m.kind == "rotate"}
    assert turned == {"H1", "H2"}
    assert all(m.piece != "M" for m in sol.moves[:-1])  # M only moves once the way is open


def test_auto_turns_the_bar_through_every_corner_of_the_spiral():
    sol = _solved("discussion/spiral")
    turns = [m.degrees for m in sol.moves if m.kind == "rotate"]
    slides = [m for m in sol.moves if m.kind == "translate"]
    assert len(turns) == 8 and len(slides) == 9  # a turn at each of the eight corners
    # each corner needs a quarter turn, either way (the bar looks the same turned by 180°)
    assert all(abs(a) % 180 == pytest.approx(90.0) for a in turns)
    assert sum(abs(a) for a in turns) >= 720
