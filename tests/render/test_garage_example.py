"""The hand-drawn example of the README reads, solves and animates."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from displace import solve
from displace.render.svg_animation import solution_animation_svg
from displace.riddle.svg_reader import read_svg
from displace.search import Budget

DOCS = Path(__file__).resolve().parents[2] / "docs"


def test_the_drawn_garage_reads_solves_and_animates():
    reading = read_svg(DOCS / "examples" / "garage.svg")
    assert reading.riddle is not None, [str(p) for p in reading.problems]
    assert reading.summary() == "3 pieces (main car), 2 walls, a target for car"
    r = reading.riddle
    assert (r.name, [p.id for p in r.pieces], [w.id for w in r.walls]) == (
        "garage", ["car", "crate", "turnstile"], ["north wall", "pillar"],
    )  # fmt: skip
    assert r.piece("crate").moves == frozenset({"x"})
    assert r.piece("turnstile").moves == frozenset({"rotate"})
    assert r.piece("turnstile").anchor == (100, 48)  # data-anchor through two transforms
    sol = solve(r, budget=Budget(seconds=60))
    assert sol.status == "solved" and sol.stats.verified
    ET.fromstring(solution_animation_svg(r, sol))
    ET.parse(DOCS / "img" / "garage-solution.svg")
