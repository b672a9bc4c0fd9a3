"""Every planner on the thesis's riddles: solved, and the verifier accepts the answer."""

from __future__ import annotations

import pytest

from displace import solve
from displace.riddle.io import load
from displace.search import Budget
from displace.verifier import verify_solution

TABLES = [
    "thesis/rotation",
    "thesis/translation",
    "thesis/obstacles-2",
    "thesis/obstacles-4",
    "thesis/obstacles-6",
    "thesis/obstacles-8",
    "thesis/counterheuristic",
]
#: pList reproduces the thesis's slowness (ghost planes); these take at most ~10 s each,
#: obstacles-8 (about a minute) is in the benchmark (`displace bench thesis --planners plist`)
PLIST_QUICK = [
    "thesis/rotation",
    "thesis/translation",
    "thesis/obstacles-2",
    "thesis/obstacles-4",
    "thesis/obstacles-6",
    "thesis/obstacles-12",
    "thesis/counterheuristic",
]
CASES = (
    [("auto", n) for n in [*TABLES, "thesis/obstacles-12"]]
    + [("flist", n) for n in TABLES]
    + [("fcell", n) for n in TABLES]
    + [("plist", n) for n in PLIST_QUICK]
)


@pytest.mark.parametrize(("planner", "name"), CASES)
def test_planner_solves_thesis_riddle(planner, name):
    riddle = load(name)
    sol = solve(riddle, planner=planner, budget=Budget(seconds=120))
    assert sol.status == "solved", sol.stats
    assert sol.stats.verified is True
    assert verify_solution(riddle, sol)
    assert sol.stats.planner == planner
    # a search expanded nodes, or auto planned the one piece that moves (counterheuristic)
    assert sol.stats.expanded >= 1 or sol.stats.search.startswith("one piece")


@pytest.mark.parametrize("search", ["bfs", "dijkstra", "astar", "wastar", "greedy", "rta", "lrta"])
def test_every_search_runs_with_fcell(search):
    """The search is exchangeable: every algorithm drives the same planner."""
    riddle = load("thesis/obstacles-2")
    sol = solve(riddle, planner="fcell", search=search, budget=Budget(seconds=60))
    assert sol.status == "solved", (search, sol.stats)
    assert sol.stats.search == search


def test_thesis_heuristic_is_the_thesis_start_distance():
    from displace.motion.successors import MoveGenerator
    from displace.planners.heuristics import HEURISTICS

    gen = MoveGenerator(load("thesis/obstacles-8"))
    assert HEURISTICS["thesis"](gen)(gen.riddle.start_state()) == pytest.approx(10.198, abs=1e-3)


@pytest.mark.parametrize("heuristic", ["zero", "thesis", "straight-line", "gauss", "blockers"])
def test_every_heuristic_solves_with_auto(heuristic):
    # zero makes weighted A* a uniform-cost search: fine on a small riddle only
    name = "thesis/translation" if heuristic == "zero" else "thesis/obstacles-4"
    sol = solve(load(name), heuristic=heuristic, budget=Budget(seconds=60))
    assert sol.status == "solved"
    assert sol.stats.heuristic == heuristic
