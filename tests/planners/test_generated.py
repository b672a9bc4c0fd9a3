"""Riddles solvable by construction (random moves applied backwards from a goal)."""

from __future__ import annotations

from functools import cache

import pytest

from displace import solve
from displace.generate.backward import backward_riddle
from displace.geometry.polygon import is_convex
from displace.search import Budget
from displace.verifier import verify_moves, verify_solution

SEEDS = range(200)


@cache
def _riddle(seed):
    return backward_riddle(seed, pieces=2 + seed % 9)


def test_generated_riddles_cover_convex_and_non_convex_pieces():
    shapes = [is_convex(p.polygon) for s in range(20) for p in _riddle(s)[0].pieces]
    assert any(shapes) and not all(shapes)
    counts = {len(_riddle(s)[0].pieces) for s in SEEDS}
    assert counts == set(range(2, 11))


@pytest.mark.parametrize("block", range(4))
def test_auto_solves_every_generated_riddle(block):
    for seed in SEEDS[block::4]:
        riddle, known = _riddle(seed)
        assert verify_moves(riddle, known), f"seed {seed}: the construction's own solution"
        sol = solve(riddle, budget=Budget(seconds=60))
        assert sol.status == "solved", (seed, sol.stats)
        assert verify_solution(riddle, sol), seed


@pytest.mark.parametrize("seed", range(0, 40, 3))
def test_bfs_and_dijkstra_agree_on_optimal_move_counts(seed):
    riddle, _ = backward_riddle(seed, pieces=2 + seed % 3)
    a = solve(riddle, search="bfs", budget=Budget(seconds=60))
    b = solve(riddle, search="dijkstra", budget=Budget(seconds=60))
    assert a.status == b.status == "solved"
    assert a.optimal and b.optimal
    assert len(a.moves) == len(b.moves), seed
