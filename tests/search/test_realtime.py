"""RTA* and LRTA*."""

from __future__ import annotations

import pytest
from search_graphs import (
    MAZE,
    TRAP,
    WALLED_OFF,
    assert_valid_path,
    puzzle_is_goal,
    puzzle_manhattan,
    puzzle_scramble,
    puzzle_successors,
)

from displace.search import Budget, SearchStatus, dijkstra, graph_successors, lrta_star, rta_star

REALTIME = [rta_star, lrta_star]


@pytest.mark.parametrize("algo", REALTIME)
@pytest.mark.parametrize("grid", [MAZE, TRAP])
@pytest.mark.parametrize("lookahead", [1, 2, 3])
def test_solves_grids(algo, grid, lookahead) -> None:
    r = algo(
        grid.start,
        grid.successors,
        grid.is_goal,
        heuristic=grid.manhattan,
        lookahead=lookahead,
        budget=Budget(nodes=20_000),
    )
    assert_valid_path(r, grid.start, grid.successors, grid.is_goal)
    assert len({s for s in r.states}) == len(r.states)  # loops pruned
    assert r.stats.distinct > 0


@pytest.mark.parametrize("algo", REALTIME)
def test_solves_puzzle(algo) -> None:
    start = puzzle_scramble(5, 12)
    r = algo(
        start,
        puzzle_successors,
        puzzle_is_goal,
        heuristic=puzzle_manhattan,
        lookahead=2,
        budget=Budget(nodes=50_000),
    )
    assert_valid_path(r, start, puzzle_successors, puzzle_is_goal)


def test_without_loop_pruning_the_walk_is_returned() -> None:
    g = TRAP
    kept = rta_star(g.start, g.successors, g.is_goal, heuristic=g.manhattan, prune_loops=False)
    pruned = rta_star(g.start, g.successors, g.is_goal, heuristic=g.manhattan)
    assert_valid_path(kept, g.start, g.successors, g.is_goal)
    assert pruned.cost <= kept.cost


@pytest.mark.parametrize("algo", REALTIME)
def test_unreachable_goal_gives_up_on_budget(algo) -> None:
    g = WALLED_OFF
    r = algo(g.start, g.successors, g.is_goal, heuristic=g.manhattan, budget=Budget(nodes=300))
    assert r.status is SearchStatus.GAVE_UP and not r
    assert r.stats.reason == "nodes" and r.stats.expanded == 300


@pytest.mark.parametrize("algo", REALTIME)
def test_dead_end_is_stuck(algo) -> None:
    succ = graph_successors([("a", "b", 1.0)])
    r = algo("a", succ, lambda s: s == "z", budget=Budget(nodes=100))
    assert r.status is SearchStatus.GAVE_UP and r.stats.reason == "stuck"


@pytest.mark.parametrize("algo", REALTIME)
def test_keyboard_interrupt(algo) -> None:
    calls = 0

    def successors(cell):
        nonlocal calls
        calls += 1
        if calls > 40:
            raise KeyboardInterrupt
        return WALLED_OFF.successors(cell)

    r = algo(WALLED_OFF.start, successors, WALLED_OFF.is_goal)
    assert r.status is SearchStatus.GAVE_UP and r.stats.reason == "interrupted"
    assert r.stats.expanded == 41


def test_lrta_trials_converge_to_optimal() -> None:
    g = TRAP
    opt = dijkstra(g.start, g.successors, g.is_goal).cost
    table: dict = {}
    r = lrta_star(
        g.start,
        g.successors,
        g.is_goal,
        heuristic=g.manhattan,
        trials=200,
        admissible=True,
        table=table,
        budget=Budget(nodes=100_000),
    )
    assert r.optimal and r.cost == opt
    assert r.stats.reason == "goal" and 1 < r.stats.trials < 200
    assert table and all(v >= g.manhattan(k) for k, v in table.items())
    # the learned table is reused: a second call converges in one trial
    again = lrta_star(
        g.start, g.successors, g.is_goal, heuristic=g.manhattan, admissible=True, table=table
    )
    assert again.optimal and again.cost == opt and again.stats.trials == 1


def test_lrta_trial_limit_reason() -> None:
    g = TRAP
    r = lrta_star(g.start, g.successors, g.is_goal, heuristic=g.manhattan, trials=2)
    assert r and r.stats.trials == 2 and r.stats.reason == "trials" and not r.optimal


def test_parameters_are_checked() -> None:
    g = MAZE
    with pytest.raises(ValueError, match="lookahead"):
        rta_star(g.start, g.successors, g.is_goal, lookahead=0)
    with pytest.raises(ValueError, match="trials"):
        lrta_star(g.start, g.successors, g.is_goal, trials=0)


def test_rta_is_never_flagged_optimal() -> None:
    g = MAZE
    r = rta_star(g.start, g.successors, g.is_goal, heuristic=g.manhattan)
    assert r and not r.optimal
