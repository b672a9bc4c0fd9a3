"""Every bundled riddle, exported as SVG and read back, is the same riddle within its tolerance."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from displace.render.svg_file import riddle_svg_file
from displace.riddle.io import bundled_names, load, read_problems
from displace.riddle.riddle import Piece, Riddle, Target, Wall
from displace.riddle.svg_reader import read_svg


def assert_same_riddle(a: Riddle, b: Riddle) -> None:
    eps = a.tol.eps

    def same_points(p, q, what):
        assert len(p) == len(q), what
        worst = max(math.dist(u, v) for u, v in zip(p, q, strict=True))
        assert worst <= eps, f"{what}: a vertex moved by {worst}"

    assert (b.name, b.description, b.rotation_step, b.tolerance) == (
        a.name, a.description, a.rotation_step, a.tolerance,
    )  # fmt: skip
    same_points(a.border, b.border, "border")
    assert [w.id for w in b.walls] == [w.id for w in a.walls]
    for w, v in zip(a.walls, b.walls, strict=True):
        same_points(w.polygon, v.polygon, f"wall {w.id}")
    assert [(p.id, p.role, p.moves) for p in b.pieces] == [
        (p.id, p.role, p.moves) for p in a.pieces
    ]
    for p, q in zip(a.pieces, b.pieces, strict=True):
        same_points(p.polygon, q.polygon, f"piece {p.id}")
        assert math.dist(p.anchor, q.anchor) <= eps and q.angle == pytest.approx(p.angle, abs=1e-9)
    assert [t.piece for t in b.targets] == [t.piece for t in a.targets]
    for t, u in zip(a.targets, b.targets, strict=True):
        assert math.dist(t.anchor, u.anchor) <= eps
        assert (t.angle is None) == (u.angle is None)
        if t.angle is not None:
            assert u.angle == pytest.approx(t.angle, abs=1e-9)


@pytest.mark.parametrize("name", bundled_names())
def test_bundled_riddle_round_trips_through_svg(name):
    riddle = load(name)
    text = riddle_svg_file(riddle)
    ET.fromstring(text)  # well-formed XML
    reading = read_svg(text)
    assert reading.riddle is not None, [str(p) for p in reading.problems]
    _, from_json = read_problems(name)  # the same warnings as the JSON file, no more
    assert [p.message for p in reading.problems] == [p.message for p in from_json]
    assert_same_riddle(riddle, reading.riddle)


def test_awkward_ids_angles_and_origins_round_trip():
    square = ((0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0))

    def at(x, y, pts=square):
        return tuple((px + x, py + y) for px, py in pts)

    riddle = Riddle(
        name='awkward <names> & "quotes"',
        description="ünïcode, <tags> and & signs",
        border=at(-5, 3, ((0, 0), (20, 0), (20, 10), (0, 10))),
        walls=(Wall("border", at(10, 4)), Wall("rect12", at(12, 8))),
        pieces=(
            Piece("1 main", "main", at(-4, 4), (-3.0, 5.0), 0.0, frozenset({"xy", "rotate"})),
            Piece("M", "obstacle", at(0, 4), (1.0, 5.0), 45.0, frozenset({"rotate"})),
            Piece("fixed", "obstacle", at(4, 4), (5.0, 5.0), 0.0, frozenset()),
            Piece("A:x", "obstacle", at(0, 9), (1.0, 10.0), 0.0, frozenset({"x"})),
        ),
        targets=(
            Target("1 main", (8.0, 8.0), 90.0),
            Target("M", (1.0, 5.0), None),
            Target("A:x", (4.0, 10.0), 0.0),
        ),
        rotation_step=15.0,
        tolerance=1e-5,
    )
    reading = read_svg(riddle_svg_file(riddle))
    assert reading.riddle is not None, [str(p) for p in reading.problems]
    assert_same_riddle(riddle, reading.riddle)
