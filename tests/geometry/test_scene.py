"""Scene batches agree with the pairwise shape functions."""

from __future__ import annotations

import numpy as np
import pytest

from displace.geometry.contact import shape_free_angle, shape_free_travel
from displace.geometry.decompose import outside_parts
from displace.geometry.scene import Scene
from displace.geometry.shape import Shape
from displace.geometry.tolerance import Tolerance

TOL = Tolerance(1e-7)


def random_scene(rng: np.random.Generator, n: int) -> Scene:
    bodies: list[Shape] = []
    while len(bodies) < n:
        w, h = rng.integers(1, 4, 2)
        x, y = rng.integers(0, 15 - w), rng.integers(0, 10 - h)
        if rng.random() < 0.3:  # an L piece, two convex parts
            poly = [(x, y), (x + w + 1, y), (x + w + 1, y + 1), (x + 1, y + 1), (x + 1, y + h + 1),
                    (x, y + h + 1)]
        else:
            poly = [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
        shape = Shape.from_polygon(np.array(poly, dtype=float))
        shape = shape.transformed(np.degrees(rng.choice([0.0, rng.uniform(-0.3, 0.3)])), (x, y))
        bodies.append(shape)
    walls = [Shape((p,)) for p in outside_parts([(0, 0), (15, 0), (15, 10), (0, 10)], 1.0)]
    return Scene(bodies, walls, TOL)


def pairwise_travel(scene: Scene, i: int, d: np.ndarray) -> float:
    others = [b for j, b in enumerate(scene.bodies) if j != i] + list(scene.static)
    return min(shape_free_travel(scene.bodies[i], o, d, TOL) for o in others)


def pairwise_angle(scene: Scene, i: int, c: np.ndarray, sense: int) -> float:
    others = [b for j, b in enumerate(scene.bodies) if j != i] + list(scene.static)
    return min(shape_free_angle(scene.bodies[i], o, c, sense, TOL) for o in others)


@pytest.mark.parametrize("seed", range(6))
def test_all_moves_equal_pairwise(seed: int) -> None:
    rng = np.random.default_rng(seed)
    scene = random_scene(rng, int(rng.integers(2, 9)))
    extra = np.array([[np.cos(a), np.sin(a)] for a in rng.uniform(0, 2 * np.pi, 2)])
    moves = scene.all_moves(directions=extra)
    for row, i in enumerate(moves.movers):
        for k, d in enumerate(moves.directions):
            assert moves.travel[row, k] == pytest.approx(pairwise_travel(scene, i, d), abs=1e-12)
        c = moves.centres[row]
        assert moves.ccw[row] == pytest.approx(pairwise_angle(scene, i, c, 1), abs=1e-12)
        assert moves.cw[row] == pytest.approx(pairwise_angle(scene, i, c, -1), abs=1e-12)


def test_free_travels_and_angles_match_all_moves() -> None:
    scene = random_scene(np.random.default_rng(42), 6)
    moves = scene.all_moves(movers=[2, 4])
    np.testing.assert_array_equal(scene.free_travels(4, moves.directions), moves.travel[1])
    assert scene.free_angles(2) == (moves.ccw[0], moves.cw[0])


def test_with_body_equals_a_fresh_scene() -> None:
    rng = np.random.default_rng(7)
    scene = random_scene(rng, 5)
    moved = scene.bodies[3].transformed(np.degrees(0.2), (1, 1), (0.5, -0.25))
    updated = scene.with_body(3, moved)
    fresh = Scene([*scene.bodies[:3], moved, *scene.bodies[4:]], scene.static, TOL)
    a, b = updated.all_moves(), fresh.all_moves()
    np.testing.assert_array_equal(a.travel, b.travel)
    np.testing.assert_array_equal(a.ccw, b.ccw)
    np.testing.assert_array_equal(a.cw, b.cw)


@pytest.mark.parametrize("seed", range(8))
def test_axis_batch_equals_pairwise(seed: int) -> None:
    """The default batch (+-x, +-y as two axes both ways, box broad phase) is exact too."""
    rng = np.random.default_rng(50 + seed)
    scene = random_scene(rng, int(rng.integers(2, 12)))
    moves = scene.all_moves()
    general = scene.all_moves(directions=[(1.0, 1.0)])
    np.testing.assert_array_equal(moves.travel, general.travel[:, :4])
    for row, i in enumerate(moves.movers):
        for k, d in enumerate(moves.directions):
            assert moves.travel[row, k] == pytest.approx(pairwise_travel(scene, i, d), abs=1e-12)


def test_touching_grid_pieces_batch() -> None:
    """Riddle-like: unit squares touching on a grid, plus one slightly turned."""
    squares = [Shape.from_polygon([(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)])
               for x, y in [(0, 0), (1, 0), (3, 0), (0, 1), (2, 2)]]
    squares[4] = squares[4].transformed(np.degrees(0.02), (2.5, 2.5))
    walls = [Shape((p,)) for p in outside_parts([(0, 0), (5, 0), (5, 4), (0, 4)], 1.0)]
    scene = Scene(squares, walls, TOL)
    moves = scene.all_moves()
    for row, i in enumerate(moves.movers):
        for k, d in enumerate(moves.directions):
            assert moves.travel[row, k] == pytest.approx(pairwise_travel(scene, i, d), abs=1e-12)
        c = moves.centres[row]
        assert moves.ccw[row] == pytest.approx(pairwise_angle(scene, i, c, 1), abs=1e-12)
        assert moves.cw[row] == pytest.approx(pairwise_angle(scene, i, c, -1), abs=1e-12)
    assert moves.travel[0].tolist() == [0.0, 0.0, 0.0, 0.0]  # boxed in by walls and squares
    assert moves.travel[2, :2].tolist() == [1.0, 1.0]
