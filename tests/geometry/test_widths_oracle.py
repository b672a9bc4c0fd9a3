"""``pinches`` against a plain check of every vertex against every edge."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from displace.geometry.widths import pinches


def _brute_force(points: list[tuple[float, float]], gap: float) -> list[tuple[int, int, float, int]]:
    n = len(points)
    found = []
    for i, v in enumerate(points):
        for j in range(n):
            if j in (i, (i - 1) % n):
                continue
            a, b = np.asarray(points[j]), np.asarray(points[(j + 1) % n])
            d = b - a
            dd = float(d @ d)
            t = min(max(float((np.asarray(v) - a) @ d) / dd if dd > 0 else 0.0, 0.0), 1.0)
            dist = float(np.linalg.norm(np.asarray(v) - (a + t * d)))
            twin = j if t <= 0.0 else (j + 1) % n if t >= 1.0 else -1
            if dist < gap and twin not in ((i + 1) % n, (i - 1) % n):
                found.append((dist, i, j, twin))
    found.sort()
    seen, out = set(), []
    for x, i, j, k in found:
        place = frozenset((i, k)) if k >= 0 else frozenset((i, -1 - j))
        if place not in seen:
            seen.add(place)
            out.append((i, j, x, k))
    return out


@st.composite
def wobbly_rings(draw: st.DrawFn) -> list[tuple[float, float]]:
    """Star-shaped rings whose radii jump, so that far parts come close to each other."""
    n = draw(st.integers(4, 40))
    radii = draw(st.lists(st.floats(0.01, 2.0), min_size=n, max_size=n))
    return [
        (r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n))
        for k, r in enumerate(radii)
    ]


@settings(max_examples=150, deadline=None)
@given(wobbly_rings(), st.floats(1e-3, 0.5))
def test_pinches_are_every_vertex_near_an_edge(ring: list[tuple[float, float]], gap: float) -> None:
    _same(pinches(ring, gap), _brute_force(ring, gap))


def _same(got: list, want: list) -> None:
    assert [(i, j, k) for i, j, _, k in got] == [(i, j, k) for i, j, _, k in want]
    assert np.allclose([x for _, _, x, _ in got], [x for _, _, x, _ in want])


def test_chunks_find_what_one_pass_finds(monkeypatch) -> None:
    from displace.geometry import widths

    n = 300  # a long thin ring: every vertex of the bottom is a hair below the top edge
    ring = [(float(k), 0.0) for k in range(n)] + [(float(n), 1e-4), (0.0, 1e-4)]
    whole = pinches(ring, 1e-3)
    monkeypatch.setattr(widths, "_PAIRS_PER_CHUNK", 1000)
    assert pinches(ring, 1e-3) == whole
    _same(whole, _brute_force(ring, 1e-3))
    assert len(whole) >= n - 1
