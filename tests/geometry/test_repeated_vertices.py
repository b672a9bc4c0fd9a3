"""A repeated vertex hides no corner: the kernel sees the true shape (issue 15, case-7-1154)."""

from __future__ import annotations

import numpy as np
import pytest

from displace.geometry.polygon import is_convex
from displace.geometry.scene import Scene
from displace.geometry.shape import Shape
from displace.geometry.tolerance import Tolerance
from displace.motion.world import _shape

# obstacle O of case-7-1154: a reflex corner at (7, 8), given twice
OBSTACLE = [(3.260462665399478, 9.403610000047742), (8.00000000005805, 2.0000000008698766),
     (8, 8), (7, 8), (7, 8)]  # fmt: skip


@pytest.mark.parametrize("repeat", [0, 1, 2])
def test_is_convex_sees_a_reflex_corner_however_often_it_repeats(repeat):
    assert not is_convex(OBSTACLE[:4] + [OBSTACLE[3]] * repeat)


def test_a_nearly_repeated_vertex_hides_no_corner_either():
    assert not is_convex([*OBSTACLE[:4], (7.0, 8.0 + 1e-15)])


def test_the_main_piece_cannot_slide_through_the_obstacle():
    world_shape = _shape(OBSTACLE)
    assert len(world_shape.parts) >= 2  # decomposed, not taken for one convex part
    m = Shape.from_polygon([(2, 8), (3, 8), (3, 10), (2, 10)])  # M after "M +y 4"
    scene = Scene([m, world_shape], (), Tolerance(1e-5))
    travel = scene.free_travels(0, [(1, 0)])[0]
    # M's right side at x = 3 meets O's upper-left edge, which runs from (3.26, 9.40) down to y = 8
    assert travel == pytest.approx(0.26046, abs=1e-4)
    assert np.isfinite(travel)


def test_a_repeated_vertex_adds_no_line():
    """Before, the zero-length edge gave a line of NaN direction (fCell's cells, corridors)."""
    from displace.geometry.constructive import edge_lines
    from displace.geometry.regions import inward_half_planes

    square = [(0, 0), (4, 0), (4, 0), (4, 4), (0, 4)]
    points, directions = edge_lines(square)
    assert len(points) == 4 and np.isfinite(directions).all()
    planes = inward_half_planes(square)
    assert len(planes) == 4 and np.isfinite(planes).all()
