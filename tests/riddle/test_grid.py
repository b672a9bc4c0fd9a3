"""The text grid format: the issue's Klotski, errors at line and column, and round trips."""

from __future__ import annotations

import pytest

from displace.exceptions import UnsupportedRiddleError
from displace.render.grid_text import grid_text
from displace.riddle.grid import load_grid, read_grid
from displace.riddle.io import load
from displace.riddle.pose import Pose, place
from displace.riddle.riddle import Riddle

KLOTSKI = """\
ABBC
ABBC
DEEF
DGHF
I..J
target B 1 3
"""
SLIDING = [
    "puzzles/klotski",
    "puzzles/pennant",
    "puzzles/rush-hour-51",
    "puzzles/rush-hour-walls-60",
]


def geometry(r: Riddle) -> tuple:
    """What a grid says of a riddle, independent of ids and anchors."""
    rename = {p.id: k for k, p in enumerate(sorted(r.pieces, key=lambda p: sorted(p.polygon)))}

    def box(points):
        return tuple(sorted({(round(x, 9), round(y, 9)) for x, y in points}))

    cells = set()
    for w in r.walls:
        (x0, y0), (x1, y1) = min(w.polygon), max(w.polygon)
        cells |= {(x, y) for x in range(round(x0), round(x1)) for y in range(round(y0), round(y1))}
    targets = set()
    for t in r.targets:
        p = r.piece(t.piece)
        pose = Pose(t.anchor[0], t.anchor[1], p.angle)
        targets.add((rename[t.piece], box(place(p.polygon, p.anchor, p.angle, pose))))
    return (
        box(r.border),
        frozenset(cells),
        frozenset((rename[p.id], box(p.polygon), p.role, p.moves) for p in r.pieces),
        frozenset(targets),
    )


def test_the_issues_klotski():
    r = load_grid(KLOTSKI, name="klotski")
    assert r.main.id == "B" and r.border == ((0, 0), (4, 0), (4, 5), (0, 5))
    assert r.main.polygon == ((1, 3), (3, 3), (3, 5), (1, 5)) and r.main.anchor == (1, 3)
    assert r.targets[0].anchor == (1, 0) and r.targets[0].angle == 0
    assert all(p.moves == frozenset({"x", "y"}) for p in r.pieces)
    assert geometry(r) == geometry(load("puzzles/klotski"))


def test_comments_walls_moves_and_several_targets():
    r = load_grid(
        "; a small yard\n"
        "#AA.\n"
        ".B.#\n"
        "\n"
        "; goals\n"
        "target B 2 1\n"
        "target A 2 0\n"
        "moves A x\n"
        "moves B none\n"
    )
    assert [w.id for w in r.walls] == ["W1", "W2"]
    assert r.walls[1].polygon == ((3, 0), (4, 0), (4, 1), (3, 1))
    assert [(p.id, p.role) for p in r.pieces] == [("B", "main"), ("A", "obstacle")]
    assert r.piece("A").moves == frozenset({"x"}) and r.piece("B").moves == frozenset()
    assert [t.piece for t in r.targets] == ["B", "A"]


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [
        ("AB*\ntarget A 0 0\n", "line 1, column 3", "unexpected character '*'"),
        ("AB\nABC\ntarget A 0 0\n", "line 2, column 3", "this row has 3 cells; the first row (line 1) has 2"),
        ("AA\nA.\ntarget A 0 0\n", "line 2, column 2", "block A: its cells do not fill a rectangle"),
        ("A.A\ntarget A 0 0\n", "line 1, column 2", "block A: its cells do not fill a rectangle"),
        ("AB\ntarget C 0 0\n", "line 2, column 8", "'C' is not a block of the grid (blocks: AB)"),
        ("AB\ntarget A 1\n", "line 2, column 10", "a target is 'target X COL ROW'"),
        ("AB\ntarget A one 0\n", "line 2, column 10", "a target is 'target X COL ROW'"),
        ("AA\ntarget A 1 0\n", "line 2, column 10", "block A (2×1) does not fit at column 1, row 0"),
        ("AB\ntarget A 0 0\ntarget A 1 0\n", "line 3, column 8", "block A already has a target"),
        ("AB\ntarget A 0 0\nmoves A rotate\n", "line 3, column 9", "a block slides along x, y, both (x y) or none, not 'rotate'"),
        ("AB\ntarget A 0 0\nmoves A x\nmoves A y\n", "line 4, column 7", "block A already has a moves line"),
        ("AB\ngoal A 0 0\n", "line 2, column 1", "unknown line 'goal'"),
        ("AB\n", "line 2", "no target: add a line 'target X COL ROW'"),
        ("; only a comment\n", "line 1", "no grid"),
    ],
)  # fmt: skip
def test_errors_name_line_and_column(text, where, message):
    riddle, problems = read_grid(text)
    assert riddle is None
    assert any(p.path == where and p.message.startswith(message) for p in problems), [
        str(p) for p in problems
    ]


def test_every_error_is_reported_at_once():
    _, problems = read_grid("AB*\nABCD\nAA.\ntarget Q 0 0\n")
    assert [p.path for p in problems] == [
        "line 1, column 3",  # the '*'
        "line 2, column 4",  # a row too long
        "line 1, column 2",  # A is no rectangle
        "line 4, column 8",  # no block Q
    ]


@pytest.mark.parametrize("name", SLIDING)
def test_bundled_puzzles_round_trip(name):
    riddle = load(name)
    text = grid_text(riddle)
    back = load_grid(text, name=riddle.name)
    assert geometry(back) == geometry(riddle)  # riddle → grid → riddle
    again = grid_text(back)
    body = [line for line in text.splitlines() if not line.startswith(";")]
    assert [line for line in again.splitlines() if not line.startswith(";")] == body
    assert load_grid(again) is not None  # grid → riddle → grid is stable


def test_klotski_is_written_as_the_issue_types_it():
    text = grid_text(load("puzzles/klotski"))
    assert [line for line in text.splitlines() if not line.startswith(";")] == KLOTSKI.splitlines()
    assert "; blocks: A = V1, B = M, C = V2" in text


@pytest.mark.parametrize(
    ("name", "reason"),
    [
        ("thesis/obstacles-2", "piece 'M' may also move xy and rotate"),
        ("intro/boxes", "the border is not an axis-aligned rectangle"),
        ("intro/rings", "wall 'W' is not an axis-aligned rectangle"),
    ],
)
def test_riddles_that_do_not_fit_a_grid_say_why(name, reason):
    with pytest.raises(UnsupportedRiddleError, match=reason):
        grid_text(load(name))


def test_a_coarser_lattice_is_written_with_a_note():
    r = load_grid(KLOTSKI)
    from dataclasses import replace

    doubled = replace(
        r,
        border=tuple((2 * x, 2 * y) for x, y in r.border),
        pieces=tuple(
            replace(p, polygon=tuple((2 * x, 2 * y) for x, y in p.polygon),
                    anchor=(2 * p.anchor[0], 2 * p.anchor[1]))
            for p in r.pieces
        ),
        targets=tuple(replace(t, anchor=(2 * t.anchor[0], 2 * t.anchor[1])) for t in r.targets),
    )  # fmt: skip
    text = grid_text(doubled)
    assert "; a cell is 2 wide in the riddle" in text
    assert [ln for ln in text.splitlines() if not ln.startswith(";")] == KLOTSKI.splitlines()
