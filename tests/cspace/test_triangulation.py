"""Triangles of free regions (earcut, or GEOS without it), taut paths from them, the quick union.

Both triangulators must cut a free region exactly (no new vertex, the same area,
no triangle outside it), and the paths through either must be straight legs
inside the region; a path whose end lies on an edge between two triangles is
still pulled taut.  The planner's quick union of convex C-obstacles (GEOS's
buffer of distance 0) must give the free region the cascaded union gives.
"""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
import shapely

from displace.cspace import paths, triangles
from displace.cspace.obstacles import padded
from displace.cspace.paths import shortest_path
from displace.cspace.space import PieceSpace
from displace.cspace.triangles import Triangulation, triangle_corners
from displace.geometry.separating_axes import pack

from .common import random_riddle

SEEDS = range(12)


@pytest.fixture(params=["earcut", "geos"])
def triangulator(request, monkeypatch):
    """Each test twice: with earcut (when installed) and with GEOS's triangulation alone."""
    if request.param == "geos":
        monkeypatch.setattr(triangles, "_earcut", None)
    elif triangles._earcut is None:
        pytest.skip("mapbox-earcut is not installed")
    return request.param


def _regions(seed: int) -> list[shapely.Polygon]:
    riddle = random_riddle(seed)
    space = PieceSpace(riddle, "M")
    out = []
    for angle in (0.0, 37.0):
        out.extend(space.free(riddle.start_state(), angle).components)
    return out


@pytest.mark.parametrize("seed", SEEDS)
def test_triangles_cut_the_region_exactly(seed, triangulator):
    for region in _regions(seed):
        xy = triangle_corners(region)
        e1, e2 = xy[:, 1] - xy[:, 0], xy[:, 2] - xy[:, 0]
        area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
        assert area.sum() == pytest.approx(region.area, rel=1e-9), seed
        own = {tuple(p) for p in shapely.get_coordinates(region).tolist()}
        assert {tuple(p) for p in xy.reshape(-1, 2).tolist()} <= own, seed  # no new vertex
        inner = shapely.polygons(xy[area > 1e-9 * region.area])
        shapely.prepare(region)
        assert shapely.covers(region.buffer(1e-9 * region.length), inner).all(), seed


@pytest.mark.parametrize("seed", SEEDS)
def test_paths_are_straight_legs_inside_the_region(seed, triangulator):
    rng = np.random.default_rng(seed)
    for region in _regions(seed):
        tri = Triangulation(region)
        x0, y0, x1, y1 = region.bounds
        pts = rng.uniform((x0, y0), (x1, y1), size=(60, 2))
        pts = pts[shapely.contains_xy(region, pts[:, 0], pts[:, 1])][:10]
        grown = region.buffer(1e-9 * region.length)
        for a, b in pairwise(pts.tolist()):
            path = shortest_path(region, a, b, tri)
            assert path is not None and path[0] == tuple(a) and path[-1] == tuple(b)
            for p, q in pairwise(path):
                assert grown.covers(shapely.LineString([p, q])), (seed, path)


def test_an_end_on_a_triangle_edge_still_gets_a_taut_path(triangulator):
    region = shapely.box(0, 0, 6, 6).difference(shapely.box(1, 1, 5, 5))
    tri = Triangulation(region)
    # every edge two triangles share, its middle as the start: no corner of the path
    # may be cut off (taut: the leg that would skip it leaves the region)
    shared = [(t, k) for t in range(len(tri)) for k in range(3) if tri.neighbours[t, k] >= 0]
    assert shared
    for t, k in shared:
        p, q = tri.points[tri.corners[t, k]], tri.points[tri.corners[t, (k + 1) % 3]]
        a = tuple(((p + q) / 2).tolist())
        for b in ((3.0, 0.5), (0.5, 3.0), (5.5, 5.5)):
            path = shortest_path(region, a, b, tri)
            assert path[0] == a and path[-1] == b
            for before, after in zip(path[:-2], path[2:], strict=True):
                assert not region.covers(shapely.LineString([before, after])), (a, b, path)


def test_both_triangulators_find_equally_short_ways_round_a_hole(monkeypatch):
    ring = shapely.box(0, 0, 6, 6).difference(shapely.box(1, 1, 5, 5))
    first = paths.path_length(shortest_path(ring, (0.5, 0.5), (5.5, 5.5)))
    monkeypatch.setattr(triangles, "_earcut", None)
    second = paths.path_length(shortest_path(ring, (0.5, 0.5), (5.5, 5.5)))
    assert first == pytest.approx(second) == pytest.approx(2 * np.hypot(4.5, 0.5))


@pytest.mark.parametrize("seed", SEEDS)
def test_the_quick_union_gives_the_same_free_region(seed):
    riddle = random_riddle(seed)
    # hulls of the walls and of the piece: every C-obstacle convex, one per wall
    quick = PieceSpace(riddle, "M", hull=True, hull_walls=True, quick_union=True)
    plain = PieceSpace(riddle, "M", hull=True, hull_walls=True)
    assert quick._buffer_union and not plain._buffer_union
    for angle in (0.0, 23.0, 90.0, 211.0):
        a = quick.free(riddle.start_state(), angle).region
        b = plain.free(riddle.start_state(), angle).region
        assert shapely.symmetric_difference(a, b).area <= 1e-9 * max(b.area, 1.0), (seed, angle)


def test_padded_parts_repeat_their_last_vertex():
    rng = np.random.default_rng(3)
    parts = [rng.random((n, 2)) for n in (3, 6, 4, 6, 5)]
    assert np.array_equal(padded(parts), pack(parts)[0])
