"""Convex decomposition and outside-of-border parts, checked with shapely."""

from __future__ import annotations

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from displace.geometry.decompose import convex_parts, outside_parts
from displace.geometry.polygon import area, first_self_intersection, is_convex


@st.composite
def star_polygons(draw: st.DrawFn) -> np.ndarray:
    n = draw(st.integers(4, 14))
    jitter = draw(st.lists(st.floats(0.1, 0.9), min_size=n, max_size=n))
    radii = draw(st.lists(st.floats(0.2, 1.0), min_size=n, max_size=n))
    angles = 2 * np.pi * (np.arange(n) + np.array(jitter)) / n
    return np.stack([np.array(radii) * np.cos(angles), np.array(radii) * np.sin(angles)], 1)


def check_partition(region: shapely.Geometry, parts: list[np.ndarray]) -> None:
    """Convex parts inside the region, pairwise disjoint, of the region's total area: a partition.

    Checked pair by pair: GEOS's cascaded union of many parts that share
    nearly-equal vertices can lose a piece of the result.
    """
    assert all(is_convex(p, eps=1e-9) for p in parts)
    assert np.isclose(sum(area(p) for p in parts), region.area, rtol=1e-9)
    polygons = [shapely.Polygon(p) for p in parts]
    for k, a in enumerate(polygons):
        assert a.difference(region).area < 1e-9
        assert all(a.intersection(b).area < 1e-9 for b in polygons[k + 1 :])


@settings(derandomize=True, max_examples=300, deadline=None)
@given(star_polygons())
def test_convex_parts_partition_star_polygons(polygon: np.ndarray) -> None:
    assert first_self_intersection(polygon) is None
    parts = convex_parts(polygon)
    check_partition(shapely.Polygon(polygon), parts)
    assert len(parts) <= len(polygon) - 2


def test_comb_needs_few_parts() -> None:
    comb = [
        (0, 0),
        (7, 0),
        (7, 3),
        (6, 3),
        (6, 1),
        (5, 1),
        (5, 3),
        (4, 3),
        (4, 1),
        (3, 1),
        (3, 3),
        (2, 3),
        (2, 1),
        (1, 1),
        (1, 3),
        (0, 3),
    ]
    parts = convex_parts(comb)
    check_partition(shapely.Polygon(comb), parts)
    assert len(parts) <= 8


@settings(derandomize=True, max_examples=100, deadline=None)
@given(star_polygons(), st.floats(0.1, 2.0))
def test_outside_parts_fill_frame_minus_border(border: np.ndarray, margin: float) -> None:
    parts = outside_parts(border, margin)
    xmin, ymin, xmax, ymax = shapely.Polygon(border).bounds
    frame = shapely.box(xmin - margin, ymin - margin, xmax + margin, ymax + margin)
    check_partition(frame.difference(shapely.Polygon(border)), parts)


def test_c_shaped_border_outside() -> None:
    c_shape = [(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (4, 3), (4, 4), (0, 4)]
    parts = outside_parts(c_shape, 1.0)
    assert np.isclose(sum(area(p) for p in parts), 36 - shapely.Polygon(c_shape).area)
