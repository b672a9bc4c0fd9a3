"""Curves flattened within the chord error: every point of the curve is that close to a chord."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from displace.geometry.curves import arc_steps, flatten_cubic, flatten_quadratic

coord = st.floats(-100, 100, allow_nan=False)
point = st.tuples(coord, coord)


def _cubic(p0, c1, c2, p3, t):
    t = np.asarray(t)[:, None]
    p0, c1, c2, p3 = (np.asarray(p, dtype=float) for p in (p0, c1, c2, p3))
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * c1 + 3 * (1 - t) * t**2 * c2 + t**3 * p3


def _distance_to_polyline(points, line):
    """Each point's distance to the nearest segment of the open polyline ``line``."""
    a, b = np.asarray(line[:-1], dtype=float), np.asarray(line[1:], dtype=float)
    d = b - a
    dd = np.maximum((d**2).sum(axis=1), 1e-300)
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip((rel * d[None]).sum(axis=2) / dd[None], 0.0, 1.0)
    near = a[None] + t[..., None] * d[None]
    return np.sqrt(((points[:, None, :] - near) ** 2).sum(axis=2)).min(axis=1)


@settings(max_examples=60, deadline=None)
@given(point, point, point, point, st.sampled_from([1.0, 0.1, 0.01]))
def test_a_flattened_cubic_stays_within_the_chord_error(p0, c1, c2, p3, err):
    line = [p0, *flatten_cubic(p0, c1, c2, p3, err)]
    assert line[-1] == p3
    samples = _cubic(p0, c1, c2, p3, np.linspace(0.0, 1.0, 400))
    assert _distance_to_polyline(samples, line).max() <= err * (1 + 1e-9) + 1e-9


def test_fewer_vertices_for_a_larger_error_and_a_quadratic_is_its_cubic():
    curve = ((0, 0), (0, 10), (10, 10), (10, 0))
    counts = [len(flatten_cubic(*curve, err)) for err in (1.0, 0.1, 0.01, 0.001)]
    assert counts == sorted(counts) and counts[0] < counts[-1]
    q = flatten_quadratic((0, 0), (5, 10), (10, 0), 0.01)
    c = flatten_cubic((0, 0), (10 / 3, 20 / 3), (20 / 3, 20 / 3), (10, 0), 0.01)
    assert np.allclose(q, c)


@given(st.floats(0.1, 1000), st.floats(1, 360), st.floats(1e-4, 10))
def test_arc_steps_keep_the_sagitta_within_the_error(radius, sweep, err):
    n = arc_steps(radius, sweep, err)
    step = math.radians(sweep) / n
    if err < radius:
        assert radius * (1 - math.cos(step / 2)) <= err * (1 + 1e-9)
        # and no more steps than needed (one fewer would stray too far)
        if n > 1:
            wider = math.radians(sweep) / (n - 1)
            assert radius * (1 - math.cos(wider / 2)) > err * (1 - 1e-9) or wider > math.pi / 2
