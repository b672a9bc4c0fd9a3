"""``rate``: exact counts on lattice riddles, the Rush Hour oracle, the score's order."""

from __future__ import annotations

from displace.lattice import compile_board, parse_line, rush_hour_riddle
from displace.lattice.tiles import tile_riddle
from displace.rating import rate, score


def test_klotski_in_all_three_metrics():
    r = rate("puzzles/klotski")
    assert (r.moves, r.path_moves, r.steps, r.states, r.optimal) == (90, 81, 116, 25955, True)
    assert r.dead_ends == 0 and r.branching > 1 and 0 < r.score <= 100
    doc = r.to_document()
    assert {"moves", "optimal", "path_moves", "steps", "states", "dead_ends", "branching", "score"} <= doc.keys()


def test_unsolvable_lattice_riddle_is_all_dead_ends():
    r = rate(tile_riddle("213450", "123450", columns=3))
    assert r.solvable is False and r.moves is None and r.states == r.dead_ends == 360


def test_other_riddles_are_rated_by_auto_without_claiming_optimality():
    r = rate("thesis/obstacles-2")
    assert r.method == "auto" and r.moves == 3 and not r.optimal
    assert r.steps is None and r.path_moves is None and r.states is None


def _spearman(xs, ys):
    def ranks(v):
        order = sorted(range(len(v)), key=v.__getitem__)
        out = [0.0] * len(v)
        i = 0
        while i < len(order):
            j = i
            while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                out[order[k]] = (i + j) / 2
            i = j + 1
        return out

    rx, ry = ranks(xs), ranks(ys)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    cov = sum((a - mx) * (b - my) for a, b in zip(rx, ry, strict=True))
    var = (sum((a - mx) ** 2 for a in rx) * sum((b - my) ** 2 for b in ry)) ** 0.5
    return cov / var


def test_rush_hour_sample_counts_and_the_score_orders_the_boards(sample_lines):
    lines = [ln for ln in sample_lines if ln.strip()]
    sample = [parse_line(ln) for ln in lines[:: len(lines) // 40]]
    scores, moves = [], []
    for pos in sample:
        riddle = rush_hour_riddle(pos.board)
        r = rate(riddle)
        assert (r.moves, r.optimal) == (pos.moves, True), pos
        if compile_board(riddle).step == (1.0, 1.0):
            # a near-empty board whose coordinates are all even compiles onto a coarser
            # lattice: the same optimum, fewer positions than the database's cluster
            assert r.states == pos.cluster, pos
        scores.append(r.score)
        moves.append(pos.moves)
    assert _spearman(scores, moves) > 0.95


def test_score_grows_with_depth():
    assert score(0) == 0 < score(5) < score(5, 4) < score(30) < score(60) < 100
