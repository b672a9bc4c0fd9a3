"""Hulls, Minkowski sums, distances and point location against shapely."""

from __future__ import annotations

import numpy as np
import shapely

from displace.geometry import (
    convex_hull,
    convex_overlap,
    distance,
    minkowski_sum,
    penetration_depth,
    point_in_polygon,
)

RNG = np.random.default_rng(5)


def test_minkowski_sum_matches_hull_of_vertex_sums() -> None:
    for _ in range(200):
        a = convex_hull(RNG.normal(size=(6, 2)))
        b = convex_hull(RNG.normal(size=(5, 2)))
        brute = convex_hull((a[:, None] + b[None]).reshape(-1, 2))
        assert np.isclose(shapely.Polygon(minkowski_sum(a, b)).area, shapely.Polygon(brute).area)


def test_distance_and_depth_match_shapely() -> None:
    for _ in range(300):
        a = convex_hull(RNG.normal(size=(6, 2)))
        b = convex_hull(RNG.normal(size=(6, 2)) + RNG.uniform(-3, 3, 2))
        pa, pb = shapely.Polygon(a), shapely.Polygon(b)
        assert np.isclose(distance(a, b), pa.distance(pb), atol=1e-12)
        overlapping = pa.intersection(pb).area > 1e-9
        assert convex_overlap(a, b, 1e-12) == overlapping or penetration_depth(a, b) < 1e-6
        assert (penetration_depth(a, b) > 0) == convex_overlap(a, b, 0.0)


def test_point_in_polygon_matches_shapely() -> None:
    poly = np.array([(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (4, 3), (4, 4), (0, 4)], float)
    shape = shapely.Polygon(poly)
    for p in RNG.uniform(-1, 5, (500, 2)):
        assert point_in_polygon(p, poly) == shape.covers(shapely.Point(p))


def test_disc_blocked_intervals_match_shapely_distances() -> None:
    from displace.geometry.measurement import disc_blocked_intervals

    for _ in range(150):
        parts = [
            convex_hull(RNG.normal(size=(5, 2)) + RNG.normal(scale=3, size=2)) for _ in range(3)
        ]
        origin = RNG.normal(scale=3, size=2)
        angle = RNG.uniform(0, 2 * np.pi)
        d = np.array([np.cos(angle), np.sin(angle)])
        radius = float(RNG.uniform(0.2, 2.0))
        got = disc_blocked_intervals(parts, origin, d, radius)
        for part, (lo, hi) in zip(parts, got, strict=True):
            poly = shapely.Polygon(part)
            for t in np.linspace(-12, 12, 97):
                dist = poly.distance(shapely.Point(origin + t * d))
                if dist < radius - 1e-6:
                    assert lo < t < hi, (t, lo, hi, dist)
                elif dist > radius + 1e-6:
                    assert not lo < t < hi, (t, lo, hi, dist)
            if lo < hi:  # the ends are exactly at the radius
                for t in (lo, hi):
                    dist = poly.distance(shapely.Point(origin + t * d))
                    assert abs(dist - radius) < 1e-7


def test_grid_in_polygon_agrees_with_point_in_polygon() -> None:
    from displace.geometry.predicates import grid_in_polygon

    star = [
        (np.cos(a) * r, np.sin(a) * r)
        for a, r in zip(np.linspace(0, 2 * np.pi, 14, endpoint=False), [3, 1.2] * 7, strict=True)
    ]
    xs = np.linspace(-3.3, 3.3, 41) + 1e-3  # off the vertices' coordinates
    ys = np.linspace(-3.3, 3.3, 37) + 2e-3
    grid = grid_in_polygon(xs, ys, star)
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            assert grid[i, j] == point_in_polygon((x, y), star)


def test_edge_normals_of_stacked_packs_match_each_pack() -> None:
    from displace.geometry.separating_axes import edge_normals, pack

    verts, _ = pack([convex_hull(RNG.normal(size=(6, 2))) for _ in range(4)], k=7)
    stacked = np.stack([verts, verts[::-1] + 1.0, verts * 2.0])  # (3, 4, 7, 2)
    want = np.stack([edge_normals(v) for v in stacked])
    assert np.allclose(edge_normals(stacked), want)
