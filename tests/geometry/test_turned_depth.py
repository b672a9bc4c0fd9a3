"""TurnedDepth (overlap of a turning piece at many angles) against shapely at each angle."""

from __future__ import annotations

import math

import numpy as np
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from displace.geometry.turns import TurnedDepth


def _convex(cx: float, cy: float, r: float, n: int, phase: float) -> list[tuple[float, float]]:
    """A convex CCW polygon: ``n`` points on a circle (irregular through ``phase``)."""
    angles = sorted((phase * (k + 1) * 2.399963) % (2 * math.pi) for k in range(n))
    return [(cx + r * math.cos(a), cy + r * math.sin(a)) for a in angles]


def _turned(points, angle: float, centre) -> list[tuple[float, float]]:
    c, s = math.cos(angle), math.sin(angle)
    ox, oy = centre
    return [(ox + c * (x - ox) - s * (y - oy), oy + s * (x - ox) + c * (y - oy)) for x, y in points]


parts = st.tuples(
    st.floats(-3, 3), st.floats(-3, 3), st.floats(0.3, 2.0), st.integers(3, 7), st.floats(0.1, 5)
)


@settings(max_examples=60, deadline=None)
@given(st.lists(parts, min_size=1, max_size=2), st.lists(parts, min_size=1, max_size=3))
def test_overlap_sign_matches_shapely_at_every_angle(moving_specs, fixed_specs):
    moving = [_convex(*spec) for spec in moving_specs]
    fixed = [_convex(*spec) for spec in fixed_specs]
    centre = (0.4, -0.2)
    angles = np.radians(np.arange(0.0, 360.0, 7.5))
    depth = TurnedDepth(moving, fixed, centre).depth(angles)
    obstacles = [shapely.Polygon(f) for f in fixed]
    for a, d in zip(angles, depth, strict=True):
        turned = [shapely.Polygon(_turned(m, a, centre)) for m in moving]
        overlap = max(p.intersection(q).area for p in turned for q in obstacles)
        gap = min(p.distance(q) for p in turned for q in obstacles)
        if d > 1e-6:
            assert overlap > 0.0, (a, d)
        elif d < -1e-6:
            assert overlap == 0.0 and gap > 0.0, (a, d)
        if overlap > 1e-6:
            assert d > 0.0, (a, overlap)
