"""Slides and turns checked against shapely as an independent brute-force oracle.

For random convex and star-shaped (non-convex) pairs, directions and centres:
moving by the returned amount (and at every sampled amount before it) leaves the
interiors disjoint up to the tolerance; moving a little further makes them overlap.
Many cases per test, seeded, with shapely's vectorised operations to stay fast.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from displace.geometry.constructive import convex_hull
from displace.geometry.contact import (
    free_angle,
    free_travel,
    shape_free_angle,
    shape_free_travel,
)
from displace.geometry.polygon import transformed
from displace.geometry.shape import Shape
from displace.geometry.tolerance import Tolerance

TOL = Tolerance(1e-7)
CASES = 400
GRID = 64


def random_convex(rng: np.random.Generator) -> np.ndarray:
    while True:
        hull = convex_hull(rng.normal(size=(rng.integers(3, 9), 2)) * rng.uniform(0.2, 1.0, 2))
        if len(hull) >= 3 and shapely.Polygon(hull).area > 1e-2:
            return np.array(hull)


def random_star(rng: np.random.Generator) -> np.ndarray:
    n = rng.integers(5, 11)
    angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.1, 0.9, n)) / n
    radii = rng.uniform(0.3, 1.0, n)
    return np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=1)


def place_apart(rng: np.random.Generator, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Translate b to a random place where it does not overlap a."""
    pa = shapely.Polygon(a)
    while True:
        moved = b + rng.uniform(-2.5, 2.5, 2)
        if pa.intersection(shapely.Polygon(moved)).area == 0.0:
            return moved


def overlap_areas(moving: list[np.ndarray], fixed: shapely.Geometry) -> np.ndarray:
    polys = shapely.polygons(np.array(moving)) if len({len(m) for m in moving}) == 1 else (
        np.array([shapely.Polygon(m) for m in moving])
    )
    return shapely.area(shapely.intersection(polys, fixed))


def allowed_area(a: np.ndarray, b: np.ndarray) -> float:
    return 4 * TOL.eps * (shapely.Polygon(a).length + shapely.Polygon(b).length)


def check_slide(a: np.ndarray, b: np.ndarray, d: np.ndarray, t: float) -> None:
    fixed = shapely.Polygon(b)
    reach = t if np.isfinite(t) else 8.0
    before = overlap_areas([a + s * d for s in np.linspace(0, reach, GRID)], fixed)
    assert before.max() <= allowed_area(a, b), (t, before.max())
    if np.isfinite(t):
        after = overlap_areas([a + (t + delta) * d for delta in (1e-5, 1e-4, 1e-3)], fixed)
        assert after.max() > 0.0, t


def check_turn(a: np.ndarray, b: np.ndarray, c: np.ndarray, sense: int, theta: float) -> None:
    fixed = shapely.Polygon(b)
    reach = theta if np.isfinite(theta) else 2 * np.pi
    radius = np.hypot(*(a - c).T).max()
    before = overlap_areas([transformed(a, np.degrees(sense * s), c) for s in np.linspace(0, reach, GRID)], fixed)
    assert before.max() <= allowed_area(a, b), (theta, before.max())
    if np.isfinite(theta):
        steps = np.array([1e-5, 1e-4, 1e-3]) / max(radius, 1e-3)
        after = overlap_areas([transformed(a, np.degrees(sense * (theta + s)), c) for s in steps], fixed)
        assert after.max() > 0.0, theta


@pytest.mark.parametrize("seed", range(4))
def test_convex_slides_match_oracle(seed: int) -> None:
    rng = np.random.default_rng(seed)
    finite = 0
    for _ in range(CASES // 4):
        a, b = random_convex(rng), random_convex(rng)
        b = place_apart(rng, a, b)
        angle = rng.uniform(0, 2 * np.pi)
        d = np.array([np.cos(angle), np.sin(angle)])
        t = free_travel(a, b, d, TOL)
        finite += np.isfinite(t)
        check_slide(a, b, d, t)
    assert finite > CASES // 40  # the sample exercises blocking slides, not only misses


@pytest.mark.parametrize("seed", range(4))
def test_convex_turns_match_oracle(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    finite = 0
    for _ in range(CASES // 4):
        a, b = random_convex(rng), random_convex(rng)
        b = place_apart(rng, a, b)
        c = a.mean(axis=0) + rng.normal(size=2) * rng.choice([0.1, 1.0])  # may lie outside a
        sense = int(rng.choice([-1, 1]))
        theta = free_angle(a, b, c, sense, TOL)
        finite += np.isfinite(theta)
        check_turn(a, b, c, sense, theta)
    assert finite > CASES // 40


@pytest.mark.parametrize("seed", range(2))
def test_star_shaped_slides_and_turns_match_oracle(seed: int) -> None:
    rng = np.random.default_rng(200 + seed)
    for _ in range(CASES // 4):
        a, b = random_star(rng), random_star(rng)
        b = place_apart(rng, a, b)
        sa, sb = Shape.from_polygon(a), Shape.from_polygon(b)
        angle = rng.uniform(0, 2 * np.pi)
        d = np.array([np.cos(angle), np.sin(angle)])
        check_slide(a, b, d, shape_free_travel(sa, sb, d, TOL))
        c = rng.uniform(-1, 1, 2)
        sense = int(rng.choice([-1, 1]))
        check_turn(a, b, c, sense, shape_free_angle(sa, sb, c, sense, TOL))


@pytest.mark.parametrize("seed", range(2))
def test_axis_aligned_rectangles_match_oracle(seed: int) -> None:
    """The riddle-like case: touching, aligned edges and exact contact are the norm."""
    rng = np.random.default_rng(300 + seed)
    for _ in range(CASES // 4):
        wa, ha, wb, hb = rng.integers(1, 4, 4).astype(float)
        a = np.array([(0, 0), (wa, 0), (wa, ha), (0, ha)])
        b = np.array([(0, 0), (wb, 0), (wb, hb), (0, hb)]) + rng.integers(-4, 5, 2)
        if shapely.Polygon(a).intersection(shapely.Polygon(b)).area > 0:
            continue
        d = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)][rng.integers(4)]
        d = np.array(d)
        t = free_travel(a, b, d, TOL)
        check_slide(a, b, d, t)
        if np.isfinite(t):
            assert t == np.round(t)  # exact on integer grids
        corner = a[rng.integers(4)]
        sense = int(rng.choice([-1, 1]))
        check_turn(a, b, corner, sense, free_angle(a, b, corner, sense, TOL))
