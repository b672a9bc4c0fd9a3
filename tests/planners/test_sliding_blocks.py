"""Sliding-block puzzles: the fast lattice generator, and the published minima it reproduces.

The metric of breadth-first search here is *straight moves*: one piece, one straight
slide of any length, is one move.  Published Klotski-family counts usually count a
piece's whole (possibly bent) slide as one move instead; :func:`_piece_moves`
computes that metric too, so both published figures are checked.
"""

from __future__ import annotations

import random
from collections import deque

import pytest

from displace.motion.keys import StateKey
from displace.motion.sliding_blocks import (
    LATTICE_MODEL,
    SlidingBlockGenerator,
    qualifies,
    sliding_block_generator,
)
from displace.motion.solution import Solution
from displace.motion.successors import MoveGenerator
from displace.riddle.io import load, loads
from displace.search import bfs, dijkstra
from displace.verifier import verify_solution

PUZZLES = [
    "puzzles/klotski",
    "puzzles/pennant",
    "puzzles/rush-hour-51",
    "puzzles/rush-hour-walls-60",
]


def _graph(riddle, key=None):
    gen = sliding_block_generator(riddle)
    assert gen is not None

    def successors(state):
        return [(m, s, 1.0) for m, s in gen.successors(state)]

    return gen, successors, key or gen.state_key


def _walk_states(riddle, gen, n, seed):
    rng = random.Random(seed)
    state = riddle.start_state()
    states = [state]
    for _ in range(n):
        succ = gen.successors(state)
        state = rng.choice(succ)[1]
        states.append(state)
    return states


def _solve(riddle, search=bfs, key=None):
    _gen, successors, key = _graph(riddle, key)
    return search(riddle.start_state(), successors, riddle.is_solved, key=key)


def _verified(riddle, result) -> Solution:
    sol = Solution.from_moves(
        riddle, list(result.moves), status="solved", optimal=True, metric="moves"
    )
    report = verify_solution(riddle, sol)
    assert report, report.problems
    return sol


def _piece_moves(riddle) -> int:
    """Minimum number of moves when consecutive slides of one piece count as one move.

    0-1 breadth-first search over (state, the cell of the piece moved last): sliding that
    same piece again is free, any other slide costs one.
    """
    gen = sliding_block_generator(riddle)
    key = gen.state_key
    start = riddle.start_state()
    index = {p.id: i for i, p in enumerate(riddle.pieces)}
    best = {(key(start), None): 0}
    queue = deque([(0, start, None)])
    while queue:
        d, state, last = queue.popleft()
        if best.get((key(state), last), d) < d:
            continue
        if riddle.is_solved(state):
            return d
        for move, nxt in gen.successors(state):
            i = index[move.piece]
            same = last is not None and (state[i].x, state[i].y) == last
            nd = d if same else d + 1
            mark = (nxt[i].x, nxt[i].y)
            k = (key(nxt), mark)
            if nd < best.get(k, nd + 1):
                best[k] = nd
                if same:
                    queue.appendleft((nd, nxt, mark))
                else:
                    queue.append((nd, nxt, mark))
    raise AssertionError("unsolvable")


# ------------------------------------------------------------------ qualification
@pytest.mark.parametrize("name", PUZZLES)
def test_bundled_puzzles_qualify(name):
    r = load(name)
    assert qualifies(r) is None
    gen = sliding_block_generator(r)
    assert isinstance(gen, SlidingBlockGenerator) and isinstance(gen, MoveGenerator)
    assert gen.model == LATTICE_MODEL and gen.lattice == (1.0, 1.0)
    assert gen.riddle is r and gen.movers and gen.targets
    assert r.description  # what it is, where the layout and the minimum come from


@pytest.mark.parametrize("name", ["thesis/obstacles-2", "thesis/translation", "thesis/rotation"])
def test_rotating_or_odd_riddles_do_not_qualify(name):
    r = load(name)
    if qualifies(r) is None:  # a translation-only thesis riddle of rectangles may qualify
        assert sliding_block_generator(r) is not None
    else:
        assert sliding_block_generator(r) is None
        with pytest.raises(ValueError):
            SlidingBlockGenerator(r)


def test_l_shaped_piece_or_free_direction_does_not_qualify():
    base = load("puzzles/pennant")
    from displace.riddle.io import document_of

    doc = document_of(base)
    doc["pieces"][1]["moves"] = ["xy"]
    import json

    assert sliding_block_generator(loads(json.dumps(doc))) is None
    doc = document_of(base)
    doc["border"] = [[0, 0], [4, 0], [4, 5], [2, 5], [2, 6], [0, 6]]
    assert "border" in qualifies(loads(json.dumps(doc)))


# ------------------------------------------------------- same moves as the generic one
@pytest.mark.parametrize("name", PUZZLES)
def test_same_successors_as_the_generic_lattice_generator(name):
    r = load(name)
    fast = sliding_block_generator(r)
    slow = MoveGenerator(r, LATTICE_MODEL)
    key = StateKey(r)
    states = []
    for seed in range(3):
        states += _walk_states(r, fast, 12, seed)[::3]
    for state in states:
        got = fast.successors(state)
        want = slow.successors(state)
        assert {(m, s) for m, s in got} == {(m, s) for m, s in want}
        assert len(got) == len({m for m, _ in got})  # no duplicate moves
        # the fast key is the same node identity as StateKey
        for _, s in got:
            for _, t in got:
                assert (fast.state_key(s) == fast.state_key(t)) == (key(s) == key(t))


def test_interval_scan_and_bit_masks_agree():
    for name in PUZZLES:
        r = load(name)
        gen = sliding_block_generator(r)
        for state in _walk_states(r, gen, 20, 7):
            boxes = gen.boxes(state)
            scanned = []
            for i, _, sx, sy in gen._slides:
                px, mx, py, my = gen._travels(boxes, i)
                scanned.append((px * sx, mx * sx, py * sy, my * sy))
            assert gen._all_travels(boxes) == scanned


def test_off_lattice_state_falls_back_to_the_generic_generator():
    r = load("puzzles/pennant")
    gen = sliding_block_generator(r)
    state = list(r.start_state())
    i = r.index("S2")  # the 1×1 block next to the gap: nudge it half a cell right
    state[i] = state[i].moved(dx=0.5)
    state = tuple(state)
    assert gen.boxes(state) is None
    slow = MoveGenerator(r, LATTICE_MODEL)
    assert {(m, s) for m, s in gen.successors(state)} == {(m, s) for m, s in slow.successors(state)}


# ------------------------------------------------------------------ published minima
@pytest.mark.parametrize(
    ("name", "moves"), [("puzzles/rush-hour-51", 51), ("puzzles/rush-hour-walls-60", 60)]
)
def test_rush_hour_published_minimum(name, moves):
    r = load(name)
    res = _solve(r)
    assert res.solved and res.optimal
    assert len(res.moves) == moves
    _verified(r, res)
    if name.endswith("-51"):  # Fogleman's database: 4780 positions in this cluster
        _gen, successors, key = _graph(r)
        full = bfs(r.start_state(), successors, lambda s: False, key=key)
        assert full.status.name == "EXHAUSTED" and full.stats.expanded == 4780


def test_pennant_minima_and_bfs_agrees_with_dijkstra():
    r = load("puzzles/pennant")
    res = _solve(r)
    assert res.solved and res.optimal
    _verified(r, res)
    assert len(res.moves) == 62  # straight moves (computed here; not a published figure)
    uniform = _solve(r, dijkstra)
    assert uniform.solved and uniform.cost == len(res.moves) == res.cost
    assert _piece_moves(r) == 59  # the published minimum (GNOME Klotski; Gardner)


@pytest.mark.slow
def test_klotski_full_breadth_first_search():
    """Klotski: 90 straight moves (81 piece moves), 25,955 positions with equal blocks merged."""
    r = load("puzzles/klotski")
    res = _solve(r)
    assert res.solved and res.optimal
    assert len(res.moves) == 90
    sol = _verified(r, res)
    assert sol.status == "solved" and sol.optimal
    _gen, successors, key = _graph(r)
    full = bfs(r.start_state(), successors, lambda s: False, key=key)
    assert full.status.name == "EXHAUSTED" and full.stats.expanded == 25955


def test_sliding_blocks_in_an_odd_box_take_the_tiers_but_bfs_sees_the_lattice_only():
    from displace.planners.auto import Auto, is_sliding_block
    from displace.search import Budget

    riddle = load("intro/boxes")  # rectangles, but the box has a chimney
    assert is_sliding_block(riddle)
    planner = Auto(riddle)
    assert planner.default_search == "wastar"
    assert planner.solve().status == "solved"
    bfs = planner.solve(search="bfs", budget=Budget(nodes=50))
    assert bfs.status == "gave_up" and bfs.stats.tiers == 1
    assert "every lattice point" in bfs.model
