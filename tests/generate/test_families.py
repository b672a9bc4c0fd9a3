"""``generate``: every family's riddles are valid, solved, verified, as hard as asked, reproducible."""

from __future__ import annotations

import json
from functools import cache

import pytest

from displace import solve
from displace.exceptions import UnknownNameError
from displace.generate.families import generate
from displace.lattice.rush_hour import board_string
from displace.riddle.io import dumps
from displace.riddle.validation import check_document
from displace.verifier import verify_solution


@cache
def _batch(family, count, seed, least, most=None, pieces=None):
    return tuple(generate(family, count=count, seed=seed, min_moves=least, max_moves=most,
                          pieces=pieces))


def _valid(riddle):
    doc, problems = check_document(json.loads(dumps(riddle)))
    assert doc is not None and not [p for p in problems if p.severity == "error"], problems


@pytest.mark.parametrize(("family", "least", "most"), [("rush-hour", 12, None), ("sliding", 10, 25)])
def test_exact_families_are_as_hard_as_asked_and_optimal(family, least, most):
    batch = _batch(family, 3, 5, least, most)
    assert [g.name for g in batch] == [f"{family}-5-{k:02d}" for k in (1, 2, 3)]
    for g in batch:
        _valid(g.riddle)
        assert g.optimal and g.moves >= least and (most is None or g.moves <= most)
        assert verify_solution(g.riddle, g.solution)
        assert len(g.solution.moves) == g.moves and g.solution.optimal
        best = solve(g.riddle, search="bfs")  # an independent optimal search
        assert best.optimal and len(best.moves) == g.moves, g.name
    assert len({dumps(g.riddle).split('"name"')[0] + str(g.riddle.pieces) for g in batch}) == 3


def test_rush_hour_boards_are_classic_boards():
    for g in _batch("rush-hour", 3, 5, 12):
        board = board_string(g.riddle)
        assert board.count("A") == 2 and "AA" in board[12:18]
        assert g.riddle.main.id == "A"


def test_same_seed_same_files_other_seed_other_files():
    a = [(dumps(g.riddle), g.solution.dumps()) for g in generate("rush-hour", count=2, seed=9, min_moves=8)]
    b = [(dumps(g.riddle), g.solution.dumps()) for g in generate("rush-hour", count=2, seed=9, min_moves=8)]
    c = [(dumps(g.riddle), g.solution.dumps()) for g in generate("rush-hour", count=2, seed=10, min_moves=8)]
    assert a == b and a != c


def test_polygons_are_solved_and_verified_with_convex_and_non_convex_pieces():
    (g,) = _batch("polygons", 1, 2, 3, None, 4)
    _valid(g.riddle)
    assert len(g.riddle.pieces) == 4 and g.moves >= 3 and not g.optimal
    assert verify_solution(g.riddle, g.solution)


def test_unknown_family_names_the_known_ones():
    with pytest.raises(UnknownNameError, match="rush-hour, sliding, polygons"):
        next(generate("tangram", count=1, seed=0))


def test_the_same_riddles_whatever_the_number_of_jobs():
    """Climbs run ahead on other processes, yet the first success in the attempts' order is kept."""
    one = [(dumps(g.riddle), g.solution.dumps())
           for g in generate("rush-hour", count=3, seed=4, min_moves=14, jobs=1)]
    two = [(dumps(g.riddle), g.solution.dumps())
           for g in generate("rush-hour", count=3, seed=4, min_moves=14, jobs=2)]
    assert one == two


def test_rush_hour_walls_fixed_or_drawn():
    fixed = list(generate("rush-hour", count=2, seed=3, min_moves=10, walls=2))
    assert [board_string(g.riddle).count("x") for g in fixed] == [2, 2]
    drawn = {board_string(g.riddle).count("x") for g in generate("rush-hour", count=6, seed=3,
                                                                     min_moves=8)}
    assert drawn <= {0, 1, 2}


def test_the_same_riddles_with_or_without_the_compiled_explorer(monkeypatch):
    """numba only makes the ratings faster: the clusters, so the boards, are the same."""
    from displace.generate.rush_hour import _rated
    from displace.lattice import rush_hour_kernel

    pytest.importorskip("numba")
    files = []
    for pure in ("0", "1"):
        monkeypatch.setenv(rush_hour_kernel.PURE_PYTHON_ENV, pure)
        rush_hour_kernel.kernel.cache_clear()
        _rated.cache_clear()
        files.append([(dumps(g.riddle), g.solution.dumps())
                      for g in generate("rush-hour", count=2, seed=5, min_moves=16)])
    rush_hour_kernel.kernel.cache_clear()
    _rated.cache_clear()
    assert files[0] == files[1]


def test_hard_riddles_are_climbed_to_by_rungs(monkeypatch):
    """Past LADDER_FROM the first riddle starts beside a board found by easier rungs."""
    from displace.generate import families

    monkeypatch.setattr(families, "LADDER_FROM", 20)
    rungs = []
    real = families._stepping_stone

    def spy(*args, **kwargs):
        stone = real(*args, **kwargs)
        rungs.append(stone)
        return stone

    monkeypatch.setattr(families, "_stepping_stone", spy)
    one = [(dumps(g.riddle), g.solution.dumps(), g.moves)
           for g in generate("rush-hour", count=2, seed=6, min_moves=24, jobs=1)]
    two = [(dumps(g.riddle), g.solution.dumps(), g.moves)
           for g in generate("rush-hour", count=2, seed=6, min_moves=24, jobs=2)]
    assert one == two
    assert all(moves >= 24 for *_, moves in one)
    assert rungs and all(isinstance(stone, str) for stone in rungs), rungs  # a board each time
    easy = real(None, "rush-hour", 6, 1, 0, 15, None, None, frozenset())  # below LADDER_FROM
    assert easy is None
