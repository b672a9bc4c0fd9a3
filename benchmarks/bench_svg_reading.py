"""Reading drawn riddles: ``read_svg`` on the README's drawing, exported riddles and a 2000-vertex case.

Run: ``python benchmarks/bench_svg_reading.py`` (under a minute). Prints the median
milliseconds of :func:`~displace.riddle.svg_reader.read_svg` (parsing with svgelements,
flattening, congruence of the targets, validation) per drawing, with its vertex count,
and the share the congruence match takes in the largest case.
"""

from __future__ import annotations

import math
import sys
import timeit
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from displace.geometry.congruence import rigid_match
from displace.render.svg_file import riddle_svg_file
from displace.riddle.io import load
from displace.riddle.pose import Pose
from displace.riddle.svg_reader import read_svg

ROOT = Path(__file__).resolve().parents[1]


def median_ms(fn, repeat: int = 7) -> float:
    number = max(1, int(0.2 / max(timeit.timeit(fn, number=1), 1e-6)))
    return 1e3 * float(np.median(timeit.repeat(fn, number=number, repeat=repeat))) / number


def many_vertices(n: int = 1990) -> str:
    """A star-shaped piece of ``n`` vertices and its target turned by 37° (congruence's worst case)."""
    pts = [
        (50 + (20 + 3 * math.sin(7 * t)) * math.cos(t), 50 + (20 + 3 * math.sin(7 * t)) * math.sin(t))
        for t in (2 * math.pi * k / n for k in range(n))
    ]
    c, s = math.cos(math.radians(37)), math.sin(math.radians(37))
    turned = [(150 + c * (x - 50) - s * (y - 50), 50 + s * (x - 50) + c * (y - 50)) for x, y in pts]
    poly = " ".join(f"{x:.9f},{y:.9f}" for x, y in pts)
    goal = " ".join(f"{x:.9f},{y:.9f}" for x, y in turned)
    return (
        '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100">'
        '<rect x="0" y="0" width="200" height="100" fill="none" stroke="black"/>'
        f'<polygon id="M" points="{poly}" fill="green"/>'
        f'<polygon points="{goal}" fill="none" stroke="red"/></svg>'
    )


def main() -> None:
    cases = {
        "docs/examples/garage.svg": ROOT / "docs" / "examples" / "garage.svg",
        "thesis/obstacles-8 exported": riddle_svg_file(load("thesis/obstacles-8")),
        "intro/rings exported": riddle_svg_file(load("intro/rings")),
        "puzzles/klotski exported": riddle_svg_file(load("puzzles/klotski")),
        "a 1990-vertex piece, turned target": many_vertices(),
    }
    print(f"{'drawing':38} {'vertices':>8} {'read_svg ms':>12}")
    for name, source in cases.items():
        riddle = read_svg(source).riddle
        assert riddle is not None, name
        vertices = sum(len(p.polygon) for p in riddle.pieces) + sum(len(w.polygon) for w in riddle.walls)
        print(f"{name:38} {vertices:8d} {median_ms(lambda s=source: read_svg(s)):12.1f}")
    r = read_svg(many_vertices()).riddle
    assert r is not None
    piece = r.main.polygon
    goal = r.main.polygon_at(Pose(*r.targets[0].anchor, r.targets[0].angle))
    ms = median_ms(lambda: rigid_match(piece, goal, 0.2))
    print(f"{'  of which rigid_match (1990 vertices)':38} {'':8} {ms:12.1f}")


if __name__ == "__main__":
    main()
