"""The kernel's plain-Python geometry against shapely: regions, sweeps, the rigid motion,
areas and centroids, self-intersection, outlines.

Seeded random cases, as the contact oracle (``test_contact_oracle.py``): each exact
answer is checked against shapely's, and cases within a hair of the tolerance are
left out (neither answer would be wrong there).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from shapely import affinity

from displace.geometry.constructive import convex_hull
from displace.geometry.outlines import (
    arc_points,
    half_disc,
    recess_bottoms,
    slotted_ring,
    union_outline,
)
from displace.geometry.polygon import (
    centroid,
    first_self_intersection,
    signed_area,
    transformed,
)
from displace.geometry.regions import (
    Part,
    Region,
    box_extended,
    box_of,
    boxes_meet,
    inward_half_planes,
    leave_distance,
    overlaps,
    parts_overlap,
    reaches_outside,
    swept_hull,
    swept_region,
)
from displace.geometry.rigid import cos_sin, placed
from displace.geometry.shape import Shape

EPS = 1e-9
CASES = 300


def convex(rng: np.random.Generator, n: int = 7, scale: float = 1.0) -> list[tuple[float, float]]:
    """A random convex CCW polygon (plain tuples) about a random centre."""
    centre = rng.uniform(-3, 3, size=2)
    return [tuple(map(float, p)) for p in convex_hull(centre + scale * rng.normal(size=(n, 2)))]


def _deep(area: float) -> bool | None:
    """Overlap by area: True when clearly deeper than the tolerance, None when too close to call."""
    if area > 1e-6:
        return True
    if area < 1e-14:
        return False
    return None


@pytest.mark.parametrize("seed", range(3))
def test_part_overlap_matches_shapely(seed: int) -> None:
    rng = np.random.default_rng(seed)
    seen = {True: 0, False: 0}
    for _ in range(CASES):
        a, b = convex(rng), convex(rng)
        want = _deep(shapely.Polygon(a).intersection(shapely.Polygon(b)).area)
        if want is None:
            continue
        assert parts_overlap(Part.of(a), Part.of(b), EPS) is want
        seen[want] += 1
    assert min(seen.values()) > CASES // 10  # both answers were tested


def test_touching_parts_do_not_overlap() -> None:
    rng = np.random.default_rng(5)
    for _ in range(CASES):
        a = convex(rng)
        # b shares a's edge k, on the outside: a's edge reflected across its own line
        k = int(rng.integers(len(a)))
        (x0, y0), (x1, y1) = a[k], a[(k + 1) % len(a)]
        nx, ny = y1 - y0, x0 - x1
        b = [(x1, y1), (x0, y0), (x0 + nx, y0 + ny), (x1 + nx, y1 + ny)]
        assert not parts_overlap(Part.of(a), Part.of(b), EPS)
        moved = [(x - 1e-4 * nx, y - 1e-4 * ny) for x, y in b]  # pushed in: overlap
        assert parts_overlap(Part.of(a), Part.of(moved), EPS)


@pytest.mark.parametrize("seed", range(2))
def test_region_overlap_matches_shapely_unions(seed: int) -> None:
    rng = np.random.default_rng(10 + seed)
    for _ in range(CASES // 2):
        ra = [convex(rng, 5, 0.6) for _ in range(int(rng.integers(1, 4)))]
        rb = [convex(rng, 5, 0.6) for _ in range(int(rng.integers(1, 4)))]
        areas = [
            shapely.Polygon(p).intersection(shapely.Polygon(q)).area for p in ra for q in rb
        ]
        verdicts = [_deep(x) for x in areas]
        if None in verdicts:
            continue
        assert overlaps(Region.of(ra), Region.of(rb), EPS) is any(verdicts)


def test_swept_hull_is_the_hull_of_the_polygon_and_its_translate() -> None:
    rng = np.random.default_rng(11)
    for _ in range(CASES):
        poly = convex(rng)
        vx, vy = (float(v) for v in rng.normal(scale=3, size=2))
        if rng.random() < 0.2:  # along an axis, as most slides are
            vx, vy = (vx, 0.0) if rng.random() < 0.5 else (0.0, vy)
        swept = shapely.Polygon(swept_hull(poly, vx, vy))
        want = shapely.MultiPoint(poly + [(x + vx, y + vy) for x, y in poly]).convex_hull
        assert swept.is_valid and abs(swept.area - want.area) < 1e-9 * max(1.0, want.area)
        assert swept.symmetric_difference(want).area < 1e-9 * max(1.0, want.area)


def test_swept_region_along_legs_covers_the_whole_sweep() -> None:
    rng = np.random.default_rng(12)
    for _ in range(CASES // 3):
        parts = [convex(rng, 5, 0.5) for _ in range(2)]
        legs = [tuple(map(float, rng.normal(scale=2, size=2))) for _ in range(2)]
        region = swept_region(parts, legs)
        union = shapely.union_all([shapely.Polygon(p.points) for p in region.parts])
        x0, y0, x1, y1 = union.bounds
        assert np.allclose(region.box, (x0, y0, x1, y1))
        # the parts at a few points along each leg lie in the region
        ox = oy = 0.0
        for vx, vy in legs:
            for t in (0.0, 0.3, 0.7, 1.0):
                for p in parts:
                    placed_part = shapely.Polygon([(x + ox + t * vx, y + oy + t * vy) for x, y in p])
                    assert placed_part.difference(union).area < 1e-9
            ox, oy = ox + vx, oy + vy


def test_boxes_and_their_regions() -> None:
    rng = np.random.default_rng(13)
    for _ in range(CASES):
        pts = [tuple(map(float, p)) for p in rng.normal(size=(6, 2))]
        assert box_of(pts) == shapely.MultiPoint(pts).bounds
        a, b = box_of(pts[:3]), box_of(pts[3:])
        inter = shapely.box(*a).intersection(shapely.box(*b))
        if inter.is_empty or min(inter.bounds[2] - inter.bounds[0], inter.bounds[3] - inter.bounds[1]) > 1e-6:
            assert boxes_meet(a, b, EPS) is (not inter.is_empty)
        by = float(rng.normal())
        moved = affinity.translate(shapely.box(*a), by, 0)
        assert shapely.box(*box_extended(a, 0, by)).equals(shapely.box(*a).union(moved).envelope)
        region = Region.of_boxes([a, b])
        assert region.box == shapely.box(*a).union(shapely.box(*b)).bounds


def test_reaching_outside_a_convex_border_matches_shapely() -> None:
    rng = np.random.default_rng(14)
    border = convex(rng, 9, 3.0)
    planes = inward_half_planes(border)
    inside = shapely.Polygon(border)
    for _ in range(CASES):
        part = convex(rng, 5, 0.7)
        outside = _deep(shapely.Polygon(part).difference(inside).area)
        if outside is None:
            continue
        assert reaches_outside(Region.of([part]), planes, EPS) is outside


def test_leave_distance_is_enough_and_tight_on_boxes() -> None:
    rng = np.random.default_rng(15)
    for _ in range(CASES):
        region = [box_of([tuple(map(float, p)) for p in rng.normal(size=(2, 2))])]
        body = [box_of([tuple(map(float, p)) for p in rng.normal(size=(2, 2))])]
        axis, sign = int(rng.integers(2)), float(rng.choice([-1.0, 1.0]))
        need = leave_distance(region, body, axis, sign, EPS)
        shift = (sign * need, 0.0) if axis == 0 else (0.0, sign * need)
        moved = affinity.translate(shapely.box(*body[0]), *shift)
        assert moved.intersection(shapely.box(*region[0])).area < 1e-9
        if need > 1e-6:  # less would not do
            back = (sign * (need - 1e-6), 0.0) if axis == 0 else (0.0, sign * (need - 1e-6))
            short = affinity.translate(shapely.box(*body[0]), *back)
            assert short.intersection(shapely.box(*region[0])).area > 0.0


@pytest.mark.parametrize("degrees", [0.0, 90.0, 180.0, 270.0, -90.0, 450.0, 1.0, 33.3, -123.4])
def test_the_rigid_motion_matches_shapely_and_is_exact_at_quarter_turns(degrees: float) -> None:
    rng = np.random.default_rng(16)
    pts = [tuple(map(float, p)) for p in rng.integers(-5, 6, size=(6, 2))]
    about, to = (1.0, -2.0), (3.5, 0.25)
    got = placed(pts, about, degrees, to)
    want = affinity.translate(
        affinity.rotate(shapely.LineString(pts), degrees, origin=about),
        to[0] - about[0],
        to[1] - about[1],
    )
    assert np.allclose(got, np.asarray(want.coords), atol=1e-12)
    # the numpy and the shape faces of the same motion agree to the last bit
    turned = transformed(pts, degrees, about, (to[0] - about[0], to[1] - about[1]))
    assert np.array_equal(np.asarray(got), turned) or np.allclose(got, turned, atol=0)
    if degrees % 90 == 0:
        c, s = cos_sin(degrees)
        assert {abs(c), abs(s)} == {0.0, 1.0}
        assert all((4 * v).is_integer() for p in got for v in p)  # no 6e-17 noise
        square = Shape.from_polygon([(0, 0), (2, 0), (2, 1), (0, 1)])
        assert all(float(v).is_integer() for v in square.transformed(degrees).vertices.ravel())


def test_areas_and_centroids_match_shapely() -> None:
    rng = np.random.default_rng(17)
    for _ in range(CASES):
        n = int(rng.integers(3, 40))  # both the plain-Python and the numpy paths
        angles = (np.arange(n) + rng.uniform(0.1, 0.9, n)) * (2 * np.pi / n)  # star-shaped
        radii = rng.uniform(0.5, 2.0, n)
        pts = np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=1) + rng.normal(size=2)
        if rng.random() < 0.5:
            pts = pts[::-1]
        poly = shapely.Polygon(pts)
        area = signed_area(pts)
        assert math.isclose(abs(area), poly.area, rel_tol=1e-9)
        assert (area > 0) == poly.exterior.is_ccw
        assert np.allclose(centroid(pts), poly.centroid.coords[0], atol=1e-9)


def test_first_self_intersection_matches_shapely_simplicity() -> None:
    rng = np.random.default_rng(18)
    seen = {True: 0, False: 0}
    for _ in range(CASES):
        pts = [tuple(map(float, p)) for p in rng.normal(size=(int(rng.integers(4, 9)), 2))]
        simple = shapely.LinearRing(pts).is_simple
        hit = first_self_intersection(pts)
        assert (hit is None) is simple
        if hit is not None:
            i, j, point = hit
            n = len(pts)
            e1 = shapely.LineString([pts[i], pts[(i + 1) % n]])
            e2 = shapely.LineString([pts[j], pts[(j + 1) % n]])
            assert e1.distance(shapely.Point(point)) < 1e-9 and e2.distance(shapely.Point(point)) < 1e-9
        seen[simple] += 1
    assert min(seen.values()) > CASES // 10


def test_outlines_match_shapely() -> None:
    rng = np.random.default_rng(19)
    for _ in range(60):
        cells = {(int(x), int(y)) for x, y in rng.integers(0, 5, size=(8, 2))}
        union = shapely.union_all([shapely.box(x, y, x + 1, y + 1) for x, y in cells])
        if not isinstance(union, shapely.Polygon) or union.interiors:
            continue
        try:
            outline = union_outline([(x, y, x + 1, y + 1) for x, y in cells])
        except ValueError:  # touches itself at a corner: shapely's union is still one polygon
            continue
        poly = shapely.Polygon(outline)
        assert poly.is_valid and poly.exterior.is_ccw
        assert poly.symmetric_difference(union).area < 1e-12
    circle = shapely.Polygon(arc_points(1, 2, 3, 0, 360, 64)[:-1])
    assert math.isclose(circle.area, 64 / 2 * 9 * math.sin(2 * math.pi / 64), rel_tol=1e-12)
    disc = shapely.Polygon(half_disc(0, 0, 2, 64))
    assert math.isclose(disc.area, circle.area / 9 * 4 / 2, rel_tol=1e-12)
    ring = shapely.Polygon(slotted_ring(0, 0, 2, 3, 1, 0, 256))
    annulus = shapely.Point(0, 0).buffer(3, 256).difference(shapely.Point(0, 0).buffer(2, 256))
    slot = shapely.box(0, -0.5, 4, 0.5)  # facing 0°: the slot runs to the right
    assert ring.is_valid and ring.symmetric_difference(annulus.difference(slot)).area < 0.01
    cup = [(0, 0), (4, 0), (4, 3), (3, 3), (2, 1), (1, 3), (0, 3)]
    assert recess_bottoms([(cup, False)])[(1, -1)].tolist() == [[2.0, 1.0]]
