"""Property tests on random weighted digraphs against brute force."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st
from search_graphs import assert_valid_path, bellman_ford

from displace.search import (
    ALGORITHMS,
    Budget,
    SearchStatus,
    astar,
    bfs,
    dijkstra,
    graph_successors,
)


@st.composite
def graphs(draw, max_nodes: int = 8, unit: bool = False):
    n = draw(st.integers(1, max_nodes))
    cost = st.just(1) if unit else st.integers(0, 9)
    edges = draw(
        st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), cost), max_size=3 * n)
    )
    goals = draw(st.sets(st.integers(0, n - 1), max_size=2))
    return n, [(u, v, float(c)) for u, v, c in edges], frozenset(goals)


def brute_force(n, edges, goals) -> float:
    dist = bellman_ford(n, edges, 0)
    return min((dist[g] for g in goals), default=math.inf)


def successors_of(edges):
    # moves must distinguish parallel edges, so tag them with their index
    table: dict[int, list] = {}
    for i, (u, v, c) in enumerate(edges):
        table.setdefault(u, []).append(((u, v, i), v, c))
    return lambda s: table.get(s, [])


def distances_to_goals(n, edges, goals) -> list[float]:
    reverse = [(v, u, c) for u, v, c in edges]
    best = [math.inf] * n
    for g in goals:
        for node, d in enumerate(bellman_ford(n, reverse, g)):
            best[node] = min(best[node], d)
    return best


@settings(max_examples=150, deadline=None)
@given(graphs())
def test_dijkstra_matches_bellman_ford(graph) -> None:
    n, edges, goals = graph
    succ = successors_of(edges)
    r = dijkstra(0, succ, goals.__contains__)
    expected = brute_force(n, edges, goals)
    if expected == math.inf:
        assert r.status is SearchStatus.EXHAUSTED
        assert r.stats.distinct == sum(d < math.inf for d in bellman_ford(n, edges, 0))
    else:
        assert r.status is SearchStatus.SOLVED and r.optimal
        assert r.cost == expected
        assert_valid_path(r, 0, succ, goals.__contains__)


@settings(max_examples=150, deadline=None)
@given(graphs(), st.lists(st.floats(0, 1), min_size=8, max_size=8))
def test_astar_with_admissible_inconsistent_heuristic_is_optimal(graph, shrink) -> None:
    n, edges, goals = graph
    succ = successors_of(edges)
    exact = distances_to_goals(n, edges, goals)
    # scaling exact distances by random factors in [0, 1] keeps h admissible but
    # usually makes it inconsistent, which exercises re-opening
    h = [d * f if d < math.inf else math.inf for d, f in zip(exact, shrink, strict=False)]
    r = astar(0, succ, goals.__contains__, heuristic=h.__getitem__, admissible=True)
    expected = brute_force(n, edges, goals)
    if expected == math.inf:
        assert r.status is SearchStatus.EXHAUSTED
    else:
        assert r.optimal and r.cost == expected


@settings(max_examples=150, deadline=None)
@given(graphs(unit=True))
def test_bfs_counts_moves(graph) -> None:
    n, edges, goals = graph
    r = bfs(0, successors_of(edges), goals.__contains__)
    expected = brute_force(n, edges, goals)
    if expected == math.inf:
        assert r.status is SearchStatus.EXHAUSTED
    else:
        assert r and len(r.path) == expected == r.cost


@settings(max_examples=100, deadline=None)
@given(graphs(), st.lists(st.floats(0, 20), min_size=8, max_size=8))
def test_every_algorithm_returns_valid_paths(graph, h_values) -> None:
    n, edges, goals = graph
    succ = successors_of(edges)
    reachable = brute_force(n, edges, goals) < math.inf
    for name, algo in ALGORITHMS.items():
        r = algo(
            0, succ, goals.__contains__, heuristic=h_values.__getitem__, budget=Budget(nodes=400)
        )
        if r:
            assert_valid_path(r, 0, succ, goals.__contains__)
        elif name in ("rta", "lrta"):
            assert r.status is SearchStatus.GAVE_UP
        else:  # complete on finite graphs, arbitrary heuristic
            assert not reachable and r.status is SearchStatus.EXHAUSTED, name


def test_graph_successors_undirected_mapping() -> None:
    succ = graph_successors({"a": {"b": 1.0}}, directed=False)
    assert [s for _, s, _ in succ("b")] == ["a"]
    assert list(succ("zzz")) == []
