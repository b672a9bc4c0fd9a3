"""A riddle compiled for the geometry kernel: piece shapes at any pose, and the scene of a state.

The :class:`World` holds each piece's convex parts at its start pose, the walls,
and the region outside the border as more walls (so the border needs no special
case).  :meth:`World.scene` packs a whole state for the kernel's vectorised
queries; shapes are cached per pose, because a search meets the same poses again
and again.

Examples
--------
>>> from displace.riddle.io import load
>>> world = World(load("thesis/translation"))
>>> scene = world.scene(world.riddle.start_state())
>>> scene.free_travels(0, [(1, 0), (0, 1)]).round(9).tolist()   # M: to O, to the top
[4.0, 4.0]
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Sequence

from ..geometry.decompose import outside_parts
from ..geometry.polygon import is_convex
from ..geometry.scene import Scene
from ..geometry.shape import Shape
from ..riddle.pose import Pose
from ..riddle.riddle import Riddle

__all__ = ["State", "World"]

State = tuple[Pose, ...]

_CACHE_SIZE = 200_000


class World:
    """The kernel's view of a riddle: shapes per piece and pose, static walls, tolerance."""

    def __init__(self, riddle: Riddle) -> None:
        self.riddle = riddle
        self.tol = riddle.tol
        self.eps = riddle.tol.eps
        self.start_shapes = tuple(_shape(p.polygon) for p in riddle.pieces)
        margin = 0.25 * riddle.size
        frame = outside_parts(riddle.border, margin)
        self.walls = tuple(_shape(w.polygon) for w in riddle.walls)
        self.convex_border = is_convex(riddle.border)
        self.static = (*self.walls, Shape.from_convex(frame))
        self._radii = tuple(
            max(math.hypot(x - p.anchor[0], y - p.anchor[1]) for x, y in p.polygon)
            for p in riddle.pieces
        )
        self._shapes: OrderedDict[tuple[int, float, float, float], Shape] = OrderedDict()

    def shape_at(self, i: int, pose: Pose) -> Shape:
        """Piece ``i`` placed at ``pose`` (cached)."""
        key = (i, pose.x, pose.y, pose.angle % 360.0)
        shape = self._shapes.get(key)
        if shape is None:
            p = self.riddle.pieces[i]
            turn = (pose.angle - p.angle) % 360.0
            shape = self.start_shapes[i].transformed(
                turn,
                about=p.anchor,
                translation=(pose.x - p.anchor[0], pose.y - p.anchor[1]),
            )
            self._shapes[key] = shape
            if len(self._shapes) > _CACHE_SIZE:
                self._shapes.popitem(last=False)
        return shape

    def scene(self, state: Sequence[Pose]) -> Scene:
        """All pieces at ``state`` against the walls and the outside of the border."""
        return Scene(
            [self.shape_at(i, pose) for i, pose in enumerate(state)], self.static, self.tol
        )

    def radius(self, i: int) -> float:
        """Largest distance of piece ``i``'s vertices from its anchor: the disc it keeps at any angle."""
        return self._radii[i]


def _shape(polygon: Sequence[tuple[float, float]]) -> Shape:
    """A kernel shape; convex polygons skip the decomposition."""
    return Shape.from_convex([polygon]) if is_convex(polygon) else Shape.from_polygon(polygon)
