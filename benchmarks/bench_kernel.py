"""Geometry kernel benchmark: pair queries and full-scene batches (median microseconds).

Run: ``python benchmarks/bench_kernel.py`` (well under a minute). Scenes are built by
:func:`build_scene` from plain lists of polygons, so a riddle file reader can feed
its own; the bundled riddles ``thesis/obstacles-8`` and ``thesis/obstacles-12`` are
measured as the motion layer uses them (``World(riddle).scene(state)`` then
``all_moves`` of every movable piece about its anchor: +-x, +-y, both turns).
"""

from __future__ import annotations

import sys
import timeit
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from displace.geometry.contact import free_angle, free_travel
from displace.geometry.decompose import outside_parts
from displace.geometry.scene import AXIS_DIRECTIONS, Scene
from displace.geometry.shape import Shape
from displace.geometry.tolerance import Tolerance
from displace.geometry.turns import TurnedDepth
from displace.motion.world import World
from displace.riddle.io import load

BOX = [(0.0, 0.0), (15.0, 0.0), (15.0, 10.0), (0.0, 10.0)]


def median_us(fn: Callable[[], object], repeat: int = 15) -> float:
    number = max(1, int(0.02 / max(timeit.timeit(fn, number=1), 1e-7)))
    return 1e6 * float(np.median(timeit.repeat(fn, number=number, repeat=repeat))) / number


def rect(x: float, y: float, w: float, h: float) -> list[tuple[float, float]]:
    return [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]


def build_scene(pieces: Sequence[Sequence[tuple[float, float]]], border=BOX) -> Scene:
    """Scene of movable polygons inside a border polygon (its outside becomes walls)."""
    walls = [Shape((p,)) for p in outside_parts(border, margin=1.0)]
    return Scene([Shape.from_polygon(p) for p in pieces], walls, Tolerance.for_size(18.0))


def thesis_like(n_obstacles: int, seed: int = 0) -> list[list[tuple[float, float]]]:
    """A 1x2 main piece plus 1x1..1x3 rectangles scattered without overlap in the box."""
    rng = np.random.default_rng(seed)
    taken = np.zeros((15, 10), dtype=bool)
    pieces = []
    sizes = [(1, 2)] + [tuple(rng.permutation([1, int(rng.integers(1, 4))])) for _ in range(n_obstacles)]
    for w, h in sizes:
        while True:
            x, y = int(rng.integers(0, 16 - w)), int(rng.integers(0, 11 - h))
            if not taken[x : x + w, y : y + h].any():
                taken[x : x + w, y : y + h] = True
                pieces.append(rect(x, y, w, h))
                break
    return pieces


def synthetic(n: int, seed: int = 1) -> list[list[tuple[float, float]]]:
    """``n`` unit squares on a grid sized for them, in the 15x10 box scaled to fit."""
    side = int(np.ceil(np.sqrt(n * 2)))
    rng = np.random.default_rng(seed)
    cells = rng.choice(side * side, n, replace=False)
    return [rect(2 * (c % side), 2 * (c // side), 1, 1) for c in cells]


def riddle_rows(name: str) -> list[tuple[str, float]]:
    """Full batch on a bundled riddle's start state, as the move generator runs it."""
    riddle = load(name)
    world = World(riddle)
    state = riddle.start_state()
    movers = [i for i, p in enumerate(riddle.pieces) if p.moves]
    centres = [(state[i].x, state[i].y) for i in movers]
    scene = world.scene(state)
    pairs = sum(len(scene.bodies[i].parts) for i in movers) * (
        sum(len(b.parts) for b in scene.bodies) + sum(len(w.parts) for w in scene.static) - 1
    )
    batch = median_us(lambda: world.scene(state).all_moves(movers, centres=centres))
    only = median_us(lambda: scene.all_moves(movers, centres=centres))
    short = name.split("/")[-1]
    return [
        (f"{short}: scene + all_moves ({len(movers)} movers)", batch),
        (f"{short}: all_moves only", only),
        (f"{short}: per part pair ({pairs} pairs x 6 motions)", only / pairs),
    ]


def main() -> None:
    tol = Tolerance(1e-9)
    square = np.array(rect(0, 0, 1, 1))
    rng = np.random.default_rng(0)
    angles = np.sort(rng.uniform(0, 2 * np.pi, 8))
    octagon = np.stack([np.cos(angles), np.sin(angles)], 1)
    rows = [
        ("pair slide, squares", median_us(lambda: free_travel(square, square + 2, (1, 1), tol))),
        ("pair slide, random 8-gons",
         median_us(lambda: free_travel(octagon, octagon + 2.5, (1, 1), tol))),
        ("pair turn, squares",
         median_us(lambda: free_angle(square, square + np.array([1.2, 0.0]), (0.5, 0.5), 1, tol))),
        ("pair turn, random 8-gons",
         median_us(lambda: free_angle(octagon, octagon + np.array([1.5, 0.0]), (0, 0), 1, tol))),
    ]
    for name in ("thesis/obstacles-8", "thesis/obstacles-12"):
        rows.extend(riddle_rows(name))
    for n in (8, 12):
        scene = build_scene(thesis_like(n))
        rows.append((f"batch all_moves, thesis-like {n}+1 pieces",
                     median_us(lambda scene=scene: scene.all_moves())))
        rows.append((f"  one body's slides (+-x, +-y), {n}+1 pieces",
                     median_us(lambda scene=scene: scene.free_travels(0, AXIS_DIRECTIONS))))
    for n in (2, 5, 10, 20, 50):
        pieces = synthetic(n)
        side = max(max(x for p in pieces for x, _ in p), max(y for p in pieces for _, y in p)) + 1
        shapes = [Shape.from_polygon(p) for p in pieces]
        walls = [Shape((p,)) for p in outside_parts(rect(-1, -1, side + 1, side + 1), margin=1.0)]
        tol18 = Tolerance.for_size(18.0)
        scene = Scene(shapes, walls, tol18)
        rows.append((f"batch all_moves, synthetic {n} pieces",
                     median_us(lambda scene=scene: scene.all_moves())))
        rows.append((f"  Scene + all_moves, synthetic {n} pieces",
                     median_us(lambda shapes=shapes, walls=walls, tol18=tol18:
                               Scene(shapes, walls, tol18).all_moves())))
    scene = build_scene(thesis_like(12))
    body = scene.bodies[0]
    moved = body.transformed(translation=(0.0, 0.0))
    rows.append(("with_body (13 pieces)", median_us(lambda: scene.with_body(0, moved))))
    rows.append(("Scene(...) build (13 pieces)",
                 median_us(lambda: Scene(scene.bodies, scene.static, Tolerance(scene.eps)))))
    rows.append(("Shape(parts)", median_us(lambda: Shape(body.parts))))
    rows.append(("Shape.transformed, rotation",
                 median_us(lambda: body.transformed(17.0, (1.0, 2.0), (0.5, 0.5)))))
    rows.append(("Shape.transformed, translation",
                 median_us(lambda: body.transformed(0.0, (1.0, 2.0), (0.5, 0.5)))))
    # the "clear" turn scan of thesis/rotation's start: O's bar turned 5..360 degrees both
    # ways against M's straight corridor (a 6-gon), as MoveGenerator runs it
    bar = [rect(7.0, 2.0, 1.0, 6.0)]
    corridor = [[(2.0, 4.0), (3.0, 4.0), (13.0, 6.0), (13.0, 8.0), (12.0, 8.0), (2.0, 6.0)]]
    turns = np.radians(np.concatenate([5.0 * np.arange(1, 73), -5.0 * np.arange(1, 73)]))
    rows.append(("TurnedDepth build (bar vs 6-gon)",
                 median_us(lambda: TurnedDepth(bar, corridor, (7.5, 5.0)))))
    turned = TurnedDepth(bar, corridor, (7.5, 5.0))
    rows.append(("TurnedDepth.depth, 144 angles", median_us(lambda: turned.depth(turns))))
    rows.append(("World(thesis/obstacles-12)",
                 median_us(lambda: World(load("thesis/obstacles-12")), repeat=5)))
    width = max(len(name) for name, _ in rows)
    print(f"{'query'.ljust(width)}  median us")
    for name, us in rows:
        print(f"{name.ljust(width)}  {us:10.1f}")


if __name__ == "__main__":
    main()
