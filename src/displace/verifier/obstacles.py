"""The obstacles a moving piece must avoid, and how much a swept region hits them.

Overlap counts only beyond the tolerance.  An overlap is *significant* when its area
exceeds ``eps * perimeter`` of the moving piece, or when one of its connected
components is thicker than ``eps`` (thickness ``2 * area / boundary length``, the
depth of a sliver).  Touching and sliding along a shared edge give zero area; a
graze shallower than eps is ignored; a corner clipped deeper than a few eps is not.

Examples
--------
>>> from displace.riddle.io import load
>>> obstacles = Obstacles.of(load("thesis/counterheuristic"))
>>> box = shapely.box(4.0, 4.0, 5.0, 6.0)       # touching wall R1 from the left
>>> obstacles.hits(np.array([box]), [], perimeter=6.0)
[]
>>> [str(h) for h in obstacles.hits(np.array([shapely.box(4.5, 4, 5.5, 6)]), [], perimeter=6.0)]
['wall R1 (overlap area 1)']
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import shapely
from numpy.typing import NDArray

from ..riddle.riddle import Riddle

__all__ = ["Hit", "Obstacles", "measure", "significant"]

Kind = Literal["wall", "piece", "border"]


@dataclass(frozen=True, slots=True)
class Hit:
    """A significant overlap of a moving region with an obstacle (or outside the border).

    Examples
    --------
    >>> str(Hit("border", "", 0.25, 0.5))
    'the border (area outside 0.25)'
    """

    kind: Kind
    id: str
    area: float
    depth: float

    def __str__(self) -> str:
        if self.kind == "border":
            return f"the border (area outside {self.area:.3g})"
        return f"{self.kind} {self.id} (overlap area {self.area:.3g})"


def measure(region: shapely.Geometry) -> tuple[float, float]:
    """``(area, thickness)`` of an overlap region; thickness is the largest ``2A/L`` of a part.

    Examples
    --------
    >>> measure(shapely.box(0, 0, 10, 0.1))
    (1.0, 0.099...)
    >>> measure(shapely.Polygon())
    (0.0, 0.0)
    """
    parts = shapely.get_parts(region)
    areas = shapely.area(parts)
    keep = areas > 0.0
    if not keep.any():
        return 0.0, 0.0
    lengths = shapely.length(parts[keep])
    depth = float((2.0 * areas[keep] / lengths).max())
    return float(areas.sum()), depth


def significant(area: float, depth: float, eps: float, perimeter: float) -> bool:
    """Whether an overlap of this area and thickness is beyond the tolerance.

    Examples
    --------
    >>> significant(1e-4, 5e-7, eps=1e-5, perimeter=4.0)   # a long thin graze
    True
    >>> significant(1e-9, 1e-5 / 4, eps=1e-5, perimeter=4.0)
    False
    >>> significant(4e-6, 1e-3, eps=1e-5, perimeter=4.0)   # a small deep corner clip
    True
    """
    return area > eps * perimeter or depth > eps


@dataclass(frozen=True, eq=False)
class Obstacles:
    """The border and the walls of a riddle as prepared shapely geometry."""

    border: shapely.Polygon
    walls: NDArray[np.object_]
    wall_ids: tuple[str, ...]
    eps: float

    @classmethod
    def of(cls, riddle: Riddle) -> Obstacles:
        """The obstacles of ``riddle`` (its tolerance ``riddle.tol.eps``)."""
        border = shapely.Polygon(riddle.border)
        walls = np.array([shapely.Polygon(w.polygon) for w in riddle.walls], dtype=object)
        shapely.prepare(border)
        shapely.prepare(walls)
        return cls(border, walls, tuple(w.id for w in riddle.walls), riddle.tol.eps)

    def hits(
        self,
        region: NDArray[np.object_],
        pieces: Sequence[tuple[str, shapely.Polygon]],
        perimeter: float,
    ) -> list[Hit]:
        """Every significant overlap of the union of the polygons ``region``.

        ``pieces`` are the other pieces (id, polygon at their current pose); walls come
        first, then pieces, then the border.
        """
        obstacles = np.concatenate([self.walls, np.array([p for _, p in pieces], dtype=object)])
        kinds: list[Kind] = ["wall"] * len(self.walls) + ["piece"] * len(pieces)
        ids = list(self.wall_ids) + [i for i, _ in pieces]
        found: list[Hit] = []
        if len(obstacles):
            tree = shapely.STRtree(region)
            obs_idx, reg_idx = tree.query(obstacles, predicate="intersects")
            for j in np.unique(obs_idx):
                cand = region[reg_idx[obs_idx == j]]
                overlap = shapely.union_all(shapely.intersection(cand, obstacles[j]))
                area, depth = measure(overlap)
                if significant(area, depth, self.eps, perimeter):
                    found.append(Hit(kinds[j], ids[j], area, depth))
        outside = region[~shapely.within(region, self.border)]
        if len(outside):
            area, depth = measure(shapely.union_all(shapely.difference(outside, self.border)))
            if significant(area, depth, self.eps, perimeter):
                found.append(Hit("border", "", area, depth))
        return found
