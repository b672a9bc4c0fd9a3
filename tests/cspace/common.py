"""Random riddles of one piece among walls, for the configuration-space oracle tests."""

from __future__ import annotations

import math

import numpy as np
import shapely

from displace.geometry.constructive import convex_hull
from displace.riddle.riddle import Piece, Riddle, Wall


def random_convex(rng: np.random.Generator, scale: float) -> np.ndarray:
    while True:
        hull = convex_hull(
            rng.normal(size=(rng.integers(3, 8), 2)) * scale * rng.uniform(0.3, 1.0, 2)
        )
        if len(hull) >= 3 and shapely.Polygon(hull).area > 0.05 * scale * scale:
            return np.array(hull)


def random_star(rng: np.random.Generator, scale: float) -> np.ndarray:
    n = int(rng.integers(5, 9))
    angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.1, 0.9, n)) / n
    radii = scale * rng.uniform(0.4, 1.0, n)
    return np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=1)


def random_riddle(seed: int, *, walls: int = 4, moves=("xy", "rotate")) -> Riddle:
    """A 10 x 10 box, a few convex or star-shaped walls, one piece (convex or not) clear of them."""
    rng = np.random.default_rng(seed)
    shapes = []
    for _ in range(walls):
        shape = random_star(rng, 1.4) if rng.random() < 0.5 else random_convex(rng, 1.2)
        shapes.append(shape + rng.uniform(1.5, 8.5, 2))
    blocked = shapely.union_all([shapely.Polygon(s) for s in shapes])
    piece = random_star(rng, 0.7) if rng.random() < 0.5 else random_convex(rng, 0.6)
    box = shapely.box(0, 0, 10, 10)
    while True:
        at = rng.uniform(1.0, 9.0, 2)
        body = shapely.Polygon(piece + at)
        if box.contains(body) and not body.intersects(blocked):
            break
    poly = tuple(map(tuple, (piece + at).tolist()))
    anchor = tuple(shapely.Polygon(poly).centroid.coords[0])
    return Riddle(
        name=f"random-{seed}",
        border=((0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)),
        pieces=(Piece("M", "main", poly, anchor, 0.0, frozenset(moves)),),
        targets=(),
        walls=tuple(Wall(f"W{k}", tuple(map(tuple, s.tolist()))) for k, s in enumerate(shapes)),
    )


def body_at(riddle: Riddle, x: float, y: float, angle: float) -> shapely.Polygon:
    """The piece's body at an anchor position and angle (shapely, independent of the kernel)."""
    p = riddle.pieces[0]
    turn = math.radians(angle - p.angle)
    c, s = math.cos(turn), math.sin(turn)
    rel = np.asarray(p.polygon) - p.anchor
    pts = np.stack([c * rel[:, 0] - s * rel[:, 1] + x, s * rel[:, 0] + c * rel[:, 1] + y], axis=1)
    return shapely.Polygon(pts)


def obstacles(riddle: Riddle) -> shapely.Geometry:
    """Walls and the outside of the border, as one shapely geometry."""
    outside = shapely.box(-20, -20, 30, 30).difference(shapely.Polygon(riddle.border))
    return shapely.union_all([outside, *(shapely.Polygon(w.polygon) for w in riddle.walls)])
