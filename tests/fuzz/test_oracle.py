"""The fuzzer's independent replay: it accepts what the tolerance allows and catches depth beyond it."""

from __future__ import annotations

import json
import math

import pytest

from displace import solve
from displace.fuzz.oracle import answer_defects
from displace.motion.moves import Move
from displace.riddle.io import load, loads
from displace.verifier import verify_moves

HALF_DIAGONAL = math.hypot(0.5, 1.0)  # of the 1 x 2 piece below, about its centre
EPS = 1e-6 * math.hypot(15, 10)


def corner_cut(depth: float):
    """M turns by 90 degrees; its corners' circle reaches ``depth`` into O's left side."""
    cx = 7 - HALF_DIAGONAL + depth
    return loads(json.dumps({
        "format": "displace-riddle/1", "name": "corner-cut",
        "border": [[0, 0], [15, 0], [15, 10], [0, 10]],
        "pieces": [
            {"id": "M", "role": "main", "polygon": [[cx - 0.5, 4], [cx + 0.5, 4], [cx + 0.5, 6], [cx - 0.5, 6]],
             "anchor": [cx, 5], "moves": ["xy", "rotate"]},
            {"id": "O", "polygon": [[7, 2], [8, 2], [8, 8], [7, 8]], "moves": []},
        ],
        "targets": [{"piece": "M", "anchor": [cx, 5], "angle": 90}],
    }))  # fmt: skip


@pytest.mark.parametrize("factor", [0.0, 0.5, 0.9])
def test_a_turn_within_the_tolerance_passes(factor):
    assert answer_defects(corner_cut(factor * EPS), [Move.parse("M rot +90")]) == []


@pytest.mark.parametrize("factor", [1.5, 3.0, 100.0])
def test_a_turn_deeper_than_the_tolerance_is_caught(factor):
    riddle = corner_cut(factor * EPS)
    [defect] = answer_defects(riddle, [Move.parse("M rot +90")])
    assert "piece O" in defect and "deep" in defect


@pytest.mark.parametrize("factor, ok", [(0.9, True), (1.5, False), (3.0, False)])
def test_the_verifier_agrees_on_a_corner_clip(factor, ok):
    """A corner clip is a wedge: tiny in area, as deep as its corner (issue 15, fuzz-2024-17)."""
    riddle = corner_cut(factor * EPS)
    assert bool(verify_moves(riddle, ["M rot +90"])) == ok
    assert (answer_defects(riddle, [Move.parse("M rot +90")]) == []) == ok


def test_slides_graze_and_cut():
    r = load("thesis/translation")  # O (x 7..8, y 2..8) stands in M's way along y 4..6
    assert (
        answer_defects(r, [Move.parse("O -y 2"), Move.parse("M +y 2"), Move.parse("M +x 10")]) == []
    )
    [defect] = answer_defects(r, [Move.parse("M +x 10")])
    assert "piece O" in defect


@pytest.mark.parametrize("name", ["thesis/obstacles-8", "thesis/rotation", "intro/boxes"])
def test_the_answers_of_bundled_riddles_pass(name):
    riddle = load(name)
    sol = solve(riddle)
    assert sol.status == "solved"
    assert answer_defects(riddle, sol.moves) == []
