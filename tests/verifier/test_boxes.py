"""The bounding-box test clears only what the shapely replay finds nothing in: same reports either way.

Every check here runs a verifier with the box test (the default) and one
without (``box_test=False``: every sweep built and judged with shapely) on the
same riddle and moves, and asks for identical reports: the same verdict, the
same problems (with their overlap figures), the same final state.  The scenes
are random boxes (some pieces not boxes at all), slides that stop short of an
obstacle, touch it exactly, or run into it by fractions and multiples of the
tolerance; and Rush Hour boards with their solutions and random slides.
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from displace import solve
from displace.lattice.rush_hour import parse_line, rush_hour_riddle
from displace.motion.moves import Move, Rotate, Translate
from displace.riddle.riddle import Piece, Riddle, Wall
from displace.search import Budget
from displace.verifier import Verifier
from displace.verifier.boxes import Boxes, bounds, rectangle, slid
from displace.verifier.obstacles import Obstacles

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SIDE = 10.0
EPS = Riddle("size", ((0, 0), (SIDE, 0), (SIDE, SIDE), (0, SIDE)), (), ()).tol.eps
#: how far past contact a slide goes, in eps: grazes within the tolerance, wedges, clear overlaps
PAST_CONTACT = (-1.0, 0.0, 0.0, 0.3, 0.62, 0.9, 1.0, 1.2, 1.3, 2.0, 2.6, 1e4)


def box(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def both(riddle: Riddle, moves: list[Move], start=None):
    """The reports of the verifier with and without the box test, and whether they are equal."""
    fast = Verifier(riddle).moves(moves, start=start, require_solved=False)
    full = Verifier(riddle, box_test=False).moves(moves, start=start, require_solved=False)
    return fast, full


# ------------------------------------------------------------------ random scenes
quarter = st.integers(0, 4 * int(SIDE) - 1).map(lambda k: k / 4)  # edges that can meet exactly
size = st.integers(1, 12).map(lambda k: k / 4)
boxes_ = st.tuples(quarter, quarter, size, size).map(
    lambda b: (b[0], b[1], min(b[0] + b[2], SIDE), min(b[1] + b[3], SIDE))
)
shapes = st.sampled_from(["box", "box", "box", "ell", "triangle"])
axes = st.sampled_from([{"x"}, {"y"}, {"xy"}, {"x", "y", "rotate"}])


def outline(kind: str, b: tuple[float, float, float, float]) -> tuple[tuple[float, float], ...]:
    x0, y0, x1, y1 = b
    if kind == "ell" and x1 - x0 >= 0.5 and y1 - y0 >= 0.5:
        xm, ym = (x0 + x1) / 2, (y0 + y1) / 2
        return ((x0, y0), (x1, y0), (x1, ym), (xm, ym), (xm, y1), (x0, y1))
    if kind == "triangle":
        return ((x0, y0), (x1, y0), (x0, y1))
    return box(*b)


@st.composite
def scenes(draw):
    kinds = draw(st.lists(st.tuples(shapes, boxes_, axes), min_size=1, max_size=4))
    walls = draw(st.lists(boxes_, max_size=3))
    if draw(st.integers(0, 4)):  # mostly a start without overlaps: drop what overlaps the earlier
        kept: list[tuple[float, float, float, float]] = []
        for b in [k[1] for k in kinds] + walls:
            apart = all(b[2] <= c[0] or c[2] <= b[0] or b[3] <= c[1] or c[3] <= b[1] for c in kept)
            kept.append(b if apart else (-1.0, -1.0, -1.0, -1.0))
        kinds = [k for k, b in zip(kinds, kept, strict=False) if b[0] >= 0] or kinds[:1]
        walls = [w for w, b in zip(walls, kept[len(kept) - len(walls) :], strict=True) if b[0] >= 0]
    border = draw(st.sampled_from(["square", "square", "square", "notched"]))
    if border == "square":
        outer = box(0.0, 0.0, SIDE, SIDE)
    else:  # not a rectangle: nothing is cleared by boxes, all goes to shapely
        outer = ((0.0, 0.0), (SIDE, 0.0), (SIDE, SIDE), (1.0, SIDE), (0.0, SIDE - 1.0))
    pieces = tuple(
        Piece(f"P{k}", "main" if k == 0 else "obstacle", outline(kind, b), (b[0], b[1]), 0.0,
              frozenset(moves))
        for k, (kind, b, moves) in enumerate(kinds)
    )  # fmt: skip
    riddle = Riddle("random", outer, pieces, (), tuple(Wall(f"W{k}", box(*w)) for k, w in enumerate(walls)))
    moves = []
    for _ in range(draw(st.integers(1, 5))):
        k = draw(st.integers(0, len(pieces) - 1))
        piece = pieces[k]
        if "rotate" in piece.moves and draw(st.integers(0, 5)) == 0:
            moves.append(Rotate(piece.id, draw(st.sampled_from([90.0, -90.0, 30.0]))))
            continue
        axis = draw(st.sampled_from(sorted(piece.moves - {"rotate"})))
        # mostly a slide up to where the piece (at its start) meets an obstacle or the
        # border, then into it or short of it by a multiple of eps
        a = 0 if axis in ("x", "xy") else 1
        lo, hi = bounds(piece.polygon)[a], bounds(piece.polygon)[a + 2]
        targets = [*walls, *(b for j, (_, b, _) in enumerate(kinds) if j != k)]
        o, mine = 1 - a, bounds(piece.polygon)  # in the way: overlapping across the slide
        targets = [t for t in targets if t[o] < mine[o + 2] and mine[o] < t[o + 2]] or targets
        into = draw(st.sampled_from([1, 1, -1]))
        if targets and draw(st.integers(0, 2)):
            t = draw(st.sampled_from(targets))
            aim, towards = (t[a] - hi, 1) if draw(st.booleans()) else (t[a + 2] - lo, -1)
        elif draw(st.booleans()):
            aim, towards = (SIDE - hi, 1) if draw(st.booleans()) else (-lo, -1)
        else:
            aim, towards = draw(st.integers(-16, 16)) / 4, 1
        dist = aim + draw(st.sampled_from(PAST_CONTACT)) * EPS * into * towards
        if dist == 0.0:
            dist = 0.25
        dx, dy = (dist, 0.0) if axis == "x" else (0.0, dist) if axis == "y" else (dist, dist / 2)
        moves.append(Translate(piece.id, dx, dy))
    return riddle, moves


@SETTINGS
@given(scenes())
def test_random_scenes_get_the_same_report_with_and_without_the_box_test(scene):
    riddle, moves = scene
    fast, full = both(riddle, moves)
    event("valid" if full.valid else "start overlaps" if full.failed_at == 0 else "a move fails")
    if any("overlap area" in p or "area outside" in p for p in full.problems):
        event("with overlap figures")
    assert fast == full


depth = st.one_of(st.sampled_from(PAST_CONTACT), st.floats(-0.5, 3.0)).map(lambda k: k * EPS)


@settings(max_examples=200, deadline=None)
@given(
    mover=boxes_,
    obstacle=boxes_,
    direction=st.sampled_from([(1, 0), (-1, 0), (0, 1), (0, -1)]),
    past=depth,
    kind=st.sampled_from(["wall", "piece", "border"]),
)
def test_a_slide_up_to_an_obstacle_and_a_hair_into_it_gets_the_same_report(
    mover, obstacle, direction, past, kind
):
    """Straight at one wall, piece or the border: short of it, touching, and a fraction of eps to a few eps in."""
    a = 0 if direction[0] else 1
    forward = direction[a] > 0
    if kind == "border":
        aim = (SIDE - mover[a + 2]) if forward else -mover[a]
    else:
        aim = (obstacle[a] - mover[a + 2]) if forward else (obstacle[a + 2] - mover[a])
    dist = aim + past * direction[a]
    dx, dy = (dist, 0.0) if a == 0 else (0.0, dist)
    p = Piece("P", "main", box(*mover), mover[:2], 0.0, frozenset({"x" if a == 0 else "y"}))
    pieces, walls = (p,), ()
    if kind == "piece":
        pieces = (p, Piece("Q", "obstacle", box(*obstacle), obstacle[:2], 0.0, frozenset()))
    elif kind == "wall":
        walls = (Wall("W", box(*obstacle)),)
    riddle = Riddle("slide", box(0.0, 0.0, SIDE, SIDE), pieces, (), walls)
    fast, full = both(riddle, [Translate("P", dx, dy)] if dist else [])
    event("valid" if full.valid else "start overlaps" if full.failed_at == 0 else "the slide fails")
    assert fast == full


overlap = st.sampled_from(PAST_CONTACT).map(lambda k: k * EPS)


@settings(max_examples=300, deadline=None)
@given(
    mover=boxes_,
    others=st.lists(boxes_, min_size=1, max_size=4),
    d=st.tuples(st.integers(-12, 12), st.sampled_from([0, 1])),
    past=overlap,
)
def test_a_cleared_slide_is_one_the_shapely_replay_finds_nothing_in(mover, others, d, past):
    """Straight at the obstacles: when the boxes clear a slide, ``hits`` finds no overlap to judge."""
    along = d[0] / 4 + past
    dx, dy = (along, 0.0) if d[1] == 0 else (0.0, along)
    walls = Boxes((0.0, 0.0, SIDE, SIDE), others[:1])
    swept = slid(mover, dx, dy)
    if not walls.clear(swept, others[1:]):
        event("not cleared")
        return
    event("cleared")
    obstacles = Obstacles.of(
        Riddle("w", box(0, 0, SIDE, SIDE), (), (), (Wall("W", box(*others[0])),))
    )
    region = np.array([shapely.box(*swept)])
    pieces = [(f"P{k}", shapely.box(*b)) for k, b in enumerate(others[1:])]
    intersections = shapely.intersection(region[0], [shapely.box(*b) for b in others])
    assert float(shapely.area(intersections).max()) == 0.0
    assert obstacles.hits(region, pieces, perimeter=4.0) == []


def test_the_border_is_a_rectangle_only_when_its_corners_go_round():
    assert rectangle(box(0.0, 0.0, 6.0, 6.0)) == (0.0, 0.0, 6.0, 6.0)
    assert rectangle(((0, 0), (6, 6), (6, 0), (0, 6))) is None  # a bow tie
    assert rectangle(((0, 0), (6, 0), (6, 6))) is None
    assert rectangle(box(0.0, 0.0, 0.0, 6.0)) is None
    assert bounds(box(1.0, 2.0, 3.0, 4.0)) == (1.0, 2.0, 3.0, 4.0)


def test_a_nan_box_is_never_cleared():
    nan = float("nan")
    assert not Boxes((0.0, 0.0, 6.0, 6.0), []).clear((nan, 0.0, 1.0, 1.0), [])
    assert not Boxes((0.0, 0.0, 6.0, 6.0), [(nan, nan, nan, nan)]).clear((0.0, 0.0, 1.0, 1.0), [])


def test_a_touching_start_is_cleared_and_an_overlapping_one_reported_alike():
    pieces = (
        Piece("A", "main", box(0, 0, 2, 1), (0.0, 0.0), 0.0, frozenset({"x"})),
        Piece("B", "obstacle", box(2, 0, 3, 2), (2.0, 0.0), 0.0, frozenset({"y"})),
        Piece("C", "obstacle", box(2.5, 1.5, 4, 3), (2.5, 1.5), 0.0, frozenset({"y"})),
    )
    r = Riddle("start", box(0, 0, SIDE, SIDE), pieces, (), (Wall("W", box(0, 1, 1, 2)),))
    fast, full = both(r, [])
    assert fast == full
    assert fast.problems == ("start: B overlaps piece C (overlap area 0.25)",)


# ------------------------------------------------------------------ Rush Hour boards
BOARDS = [  # lines of the sample of Fogleman's database (MOVES BOARD CLUSTER), walls among them
    "03 BBBoooooDoooAADoooooooooooxooooooooo 29",
    "05 GBBoxoGoIDDoAAIJooHEEJooHooooooFFFoo 9087",
    "08 JBBoxxJEEooLAAKooLooKFFFoGGoooHHHIIo 11820",
    "12 ooBBJKoxDDJKAAHIJKoGHIoooGoxoooGoFFF 1033",
    "21 oHIBBBoHIJCCAAIJoLxoooKLGEEoKMGFFooM 10892",
    "33 oHBBKoFHoJKoFAAJLoGCCoLoGoIxLoooIEEE 1241",
    "51 GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo 4780",
]


def _sample_lines() -> list[str]:
    rel = Path("shared", "data", "rush-hour", "rush-hour-sample.txt")
    for folder in Path(__file__).resolve().parents[2:]:
        if (folder / rel).is_file():
            return (folder / rel).read_text(encoding="ascii").splitlines()[::600]
    return []


@pytest.mark.parametrize("line", BOARDS + _sample_lines())
def test_rush_hour_solutions_and_random_slides_get_the_same_report(line):
    pos = parse_line(line)
    riddle = rush_hour_riddle(pos.board)
    sol = solve(riddle, search="bfs", budget=Budget(seconds=60))
    assert len(sol.moves) == pos.moves
    fast = Verifier(riddle)
    report = fast.solution(sol)
    assert report.valid and report == Verifier(riddle, box_test=False).solution(sol)
    assert "obstacles" not in vars(fast), "a Rush Hour solution is cleared by boxes alone"
    rng = random.Random(pos.board)
    for _ in range(6):  # random slides: most run into a car, a wall or the border
        moves = []
        for _ in range(rng.randint(1, 4)):
            piece = rng.choice(riddle.pieces)
            dist = rng.randint(-4, 4) + rng.choice(PAST_CONTACT) * rng.choice([1, -1]) * riddle.tol.eps
            dist = dist or 1.0
            dx, dy = (dist, 0.0) if "x" in piece.moves else (0.0, dist)
            moves.append(Translate(piece.id, dx, dy))
        fast_report, full_report = both(riddle, moves)
        assert fast_report == full_report, moves
