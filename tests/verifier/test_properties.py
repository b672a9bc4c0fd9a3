"""Random small scenes: the verifier agrees with simple, independent criteria."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import shapely
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st

from displace.motion.moves import Rotate, Translate
from displace.riddle.riddle import Piece, Riddle, Wall
from displace.verifier import verify_moves

SETTINGS = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def box(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def riddle(piece: tuple, anchor: tuple, moves: str, wall: tuple, border: tuple) -> Riddle:
    p = Piece("P", "main", piece, anchor, 0.0, frozenset({moves}))
    return Riddle("random", border, (p,), (), (Wall("W", wall),))


def _open_interval(p0: int, p1: int, w0: int, w1: int, v: int) -> tuple[Fraction, Fraction]:
    """The times t at which ``(p0 + t v, p1 + t v)`` overlaps ``(w0, w1)`` as open intervals."""
    if v == 0:
        inside = p0 < w1 and p1 > w0
        return (Fraction(-10), Fraction(10)) if inside else (Fraction(1), Fraction(0))
    a, b = Fraction(w0 - p1, v), Fraction(w1 - p0, v)
    return (min(a, b), max(a, b))


def exact_slide_is_clear(sq: tuple[int, int, int], wall: tuple[int, ...], d: tuple[int, int]):
    """Exact rational test: does the square's interior ever meet the wall's during the slide?"""
    x, y, s = sq
    xs = _open_interval(x, x + s, wall[0], wall[2], d[0])
    ys = _open_interval(y, y + s, wall[1], wall[3], d[1])
    lo, hi = max(xs[0], ys[0], Fraction(0)), min(xs[1], ys[1], Fraction(1))
    return not lo < hi


grid = st.integers(0, 9)


@SETTINGS
@given(
    x=grid,
    y=grid,
    s=st.integers(1, 2),
    wall=st.tuples(grid, grid, st.integers(1, 4), st.integers(1, 4)),
    d=st.tuples(st.integers(-6, 6), st.integers(-6, 6)),
)
def test_square_slide_matches_exact_interval_check(x, y, s, wall, d):
    assume(d != (0, 0) and x + s <= 10 and y + s <= 10)
    w = (wall[0], wall[1], min(wall[0] + wall[2], 10), min(wall[1] + wall[3], 10))
    assume(exact_slide_is_clear((x, y, s), w, (0, 0)))  # the start is clear
    r = riddle(box(x, y, x + s, y + s), (x, y), "xy", box(*w), box(0, 0, 10, 10))
    inside = min(x + d[0], y + d[1]) >= 0 and max(x + d[0], y + d[1]) + s <= 10
    expected = inside and exact_slide_is_clear((x, y, s), w, d)
    event(f"expected valid: {expected}")
    report = verify_moves(r, [Translate("P", float(d[0]), float(d[1]))])
    assert report.valid is expected, report.problems


coord = st.floats(2.0, 8.0, allow_nan=False)
half = st.floats(0.25, 2.0, allow_nan=False)


@SETTINGS
@given(
    c=st.tuples(coord, coord),
    h=st.tuples(half, half),
    wall=st.tuples(coord, coord, half, half),
    degrees=st.floats(-400.0, 400.0).filter(lambda a: abs(a) > 1e-3),
)
def test_rectangle_turn_matches_dense_sampling(c, h, wall, degrees):
    cx, cy = c
    rect = np.array(box(cx - h[0], cy - h[1], cx + h[0], cy + h[1]))
    w = box(wall[0] - wall[2], wall[1] - wall[3], wall[0] + wall[2], wall[1] + wall[3])
    # the oracle: the rectangle at every 0.05 degrees of the turn, vertices rotated directly
    n = int(np.ceil(abs(degrees) / 0.05)) + 1
    theta = np.radians(np.linspace(0.0, degrees, n))[:, None]
    rx, ry = rect[:, 0] - cx, rect[:, 1] - cy
    xs = cx + np.cos(theta) * rx - np.sin(theta) * ry
    ys = cy + np.sin(theta) * rx + np.cos(theta) * ry
    poses = shapely.polygons(np.stack([xs, ys], axis=-1))
    wall_poly = shapely.Polygon(w)
    area = shapely.area(shapely.intersection(poses, wall_poly)).max()
    gap = shapely.distance(poses, wall_poly).min()
    # between samples a vertex moves at most 0.005; stay away from the ambiguous band
    assume(area > 1e-3 or gap > 0.01)
    r = riddle(tuple(map(tuple, rect)), (cx, cy), "rotate", w, box(-20, -20, 30, 30))
    event(f"expected valid: {bool(gap > 0.01)}")
    report = verify_moves(r, [Rotate("P", degrees)])
    assert report.valid is bool(gap > 0.01), report.problems


def test_a_turn_about_a_far_anchor_meets_what_lies_on_its_orbit():
    # the piece circles the anchor (10, 10) at radius 5; a wall sits halfway round
    piece = box(14.5, 9.5, 15.5, 10.5)
    on_orbit = box(4.5, 9.5, 5.5, 10.5)
    off_orbit = box(9.5, 9.5, 10.5, 10.5)  # at the centre: no point of the piece comes near
    p = Piece("P", "main", piece, (10.0, 10.0), 0.0, frozenset({"rotate"}))
    for wall, valid in ((on_orbit, False), (off_orbit, True)):
        r = Riddle("orbit", box(0, 0, 20, 20), (p,), (), (Wall("W", wall),))
        assert verify_moves(r, [Rotate("P", 270.0)]).valid is valid
        assert verify_moves(r, [Rotate("P", 90.0)]).valid  # a quarter turn stays clear of both
