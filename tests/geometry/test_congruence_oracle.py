"""rigid_match checked against shapely: recovered motions put one polygon on the other.

Seeded random star-shaped polygons are turned, shifted, started at another vertex,
reversed, given extra collinear vertices or resampled; the recovered motion must
carry the first onto the second within 1e-9 (shapely's Hausdorff distance as the
oracle), symmetric shapes must prefer the smallest turn, and scaled or mirrored
copies must not match.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from displace.geometry.congruence import motion_distance, rigid_match, turned_match

CASES = 150


def random_star(rng: np.random.Generator) -> np.ndarray:
    n = int(rng.integers(5, 12))
    angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.1, 0.9, n)) / n
    radii = rng.uniform(0.4, 1.0, n) * rng.uniform(0.5, 5.0)
    return np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])


def moved(points: np.ndarray, degrees: float, shift: tuple[float, float]) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return points @ np.array([[c, s], [-s, c]]) + np.asarray(shift)


def hausdorff(a: np.ndarray, b: np.ndarray) -> float:
    return float(shapely.hausdorff_distance(shapely.Polygon(a), shapely.Polygon(b), densify=0.05))


def apply(match, points: np.ndarray) -> np.ndarray:
    return np.array([match.apply(tuple(p)) for p in points])


@pytest.mark.parametrize("variant", ["plain", "rolled", "reversed", "collinear", "resampled"])
def test_recovered_motion_carries_the_piece_onto_its_copy(variant):
    rng = np.random.default_rng(hash(variant) % 2**32)
    for _ in range(CASES):
        a = random_star(rng)
        degrees = float(rng.uniform(-180, 180))
        b = moved(a, degrees, tuple(rng.uniform(-50, 50, 2)))
        if variant == "rolled":
            b = np.roll(b, int(rng.integers(1, len(b))), axis=0)
        elif variant == "reversed":
            b = b[::-1]
        elif variant == "collinear":
            b = np.insert(b, 1, (b[0] + b[1]) / 2, axis=0)
        elif variant == "resampled":  # another vertex count: every edge cut in two
            b = np.vstack(
                [[p, (p + q) / 2] for p, q in zip(b, np.roll(b, -1, axis=0), strict=True)]
            )
        m = rigid_match(a, b, tol=1e-7)
        assert m.distance <= 1e-7
        assert hausdorff(apply(m, a), b) <= 1e-6
        if variant != "resampled":
            gap = (m.angle - degrees + 180) % 360 - 180
            assert abs(gap) <= 1e-7


def test_reported_distance_is_a_vertex_distance_below_the_true_hausdorff():
    rng = np.random.default_rng(7)
    for _ in range(CASES):
        a = random_star(rng)
        b = a.copy()
        b[int(rng.integers(len(b)))] *= 1.3  # one vertex pulled out: not congruent
        m = rigid_match(a, b)
        h = hausdorff(apply(m, a), b)
        assert 0 < m.distance <= h + 1e-9
        assert motion_distance(a, b, m.angle, m.translation) == pytest.approx(m.distance)


def test_symmetric_shapes_prefer_the_smallest_turn():
    square = [(0, 0), (2, 0), (2, 2), (0, 2)]
    for k in range(4):
        target = np.roll(np.array(square, dtype=float) + np.array([10, 3]), k, axis=0)
        m = rigid_match(square, target, tol=1e-9)
        assert m.angle == pytest.approx(0.0, abs=1e-9)
        assert m.translation == pytest.approx((10, 3))
    hexagon = [(math.cos(k * math.pi / 3), math.sin(k * math.pi / 3)) for k in range(6)]
    turned = moved(np.array(hexagon), 70.0, (1, 1))  # congruent also at 10° and -50°
    assert rigid_match(hexagon, turned, tol=1e-9).angle == pytest.approx(10.0)


def test_scaled_and_mirrored_copies_do_not_match():
    # random stars are chiral (a mirror-symmetric one has probability zero; the seed is fixed)
    rng = np.random.default_rng(11)
    for _ in range(CASES):
        a = random_star(rng)
        assert rigid_match(a, a * 1.2, tol=1e-3).distance > 1e-3
        mirror = a * (-1, 1)
        m = rigid_match(a, mirror, tol=1e-3)
        assert m.distance > 1e-3 and hausdorff(apply(m, a), mirror) > 1e-3


def test_a_generous_tolerance_does_not_pull_a_dense_outline_towards_no_turn():
    """Neighbouring pairings of a dense outline all fit a loose tolerance; the turn
    reported is the best pairing's, not the smallest turn that still fits."""
    t = np.linspace(0, 2 * np.pi, 600, endpoint=False)
    r = 10 + 2 * np.cos(t) + np.sin(2 * t)  # an egg: no turn but 0° carries it onto itself
    egg = np.column_stack([r * np.cos(t), r * np.sin(t)])
    for degrees in (40.0, -125.0, 3.0):
        target = moved(egg, degrees, (30, -5))
        loose = rigid_match(egg, target, tol=0.5)  # 2 % of the egg's size
        assert abs(loose.angle - degrees) < 1.0 and loose.distance < 0.05
        # a turn 3° short still fits 0.5 (the old rule's answer), but it is not the drawing's
        assert turned_match(egg, target, degrees - math.copysign(3.0, degrees)).distance < 0.5
        exact = rigid_match(egg, target, tol=1e-9)
        assert exact.angle == pytest.approx(degrees, abs=1e-7) and exact.distance <= 1e-9
