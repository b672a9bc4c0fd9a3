"""Fewest straight axis-parallel legs from any point of a riddle's free space to a target.

A piece that only slides along x and y reaches its target in at least as many
slides as its anchor needs straight axis-parallel legs through the space the
walls leave free (a rectilinear *link distance*).  :class:`LinkDistanceMap` rasterises
the free space (inside the border, outside every wall) on a grid and floods it
from the target leg by leg: cells that a straight run of free cells along a row
or a column connects to a cell reached with ``k`` legs are reached with
``k + 1``.  The ``blockers`` heuristic uses it to see detours that walls force
(a corridor that winds, a spiral), which straight or L-shaped ways miss.

Examples
--------
>>> from displace.riddle.io import load
>>> r = load("discussion/spiral")
>>> legs = LinkDistanceMap(r, r.targets[0].anchor)
>>> legs(*r.pieces[0].anchor)   # nine runs of the spiral, each one slide
9
>>> legs(*r.targets[0].anchor)
0
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry.predicates import grid_in_polygon
from ..riddle.riddle import Riddle

__all__ = ["LinkDistanceMap"]

#: grid cells along the longer side of the riddle's bounding box
CELLS = 160


class LinkDistanceMap:
    """Fewest axis-parallel legs to a target point, on a grid over the riddle's free space.

    A cell is free when its centre or any of its corners lies in the free space,
    so corridors at least a cell wide survive the rasterisation and the count
    stays a lower bound there.  Cells the flood never reaches report ``inf``.
    """

    def __init__(self, riddle: Riddle, target: tuple[float, float], cells: int = CELLS) -> None:
        x0, y0, x1, y1 = riddle.bounds
        self.cell = max(x1 - x0, y1 - y0) / cells
        self.origin = (x0, y0)
        nx = max(1, math.ceil((x1 - x0) / self.cell))
        ny = max(1, math.ceil((y1 - y0) / self.cell))

        def free_at(xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
            inside = grid_in_polygon(xs, ys, riddle.border)
            for wall in riddle.walls:
                inside &= ~grid_in_polygon(xs, ys, wall.polygon)
            return inside

        corners = free_at(x0 + np.arange(nx + 1) * self.cell, y0 + np.arange(ny + 1) * self.cell)
        free = free_at(
            x0 + (np.arange(nx) + 0.5) * self.cell, y0 + (np.arange(ny) + 0.5) * self.cell
        )
        free |= corners[:-1, :-1] | corners[1:, :-1] | corners[:-1, 1:] | corners[1:, 1:]
        self.free = free
        self.levels = _flood(free, self._index(*target))

    def _index(self, x: float, y: float) -> tuple[int, int]:
        ny, nx = self.free.shape
        ix = min(max(int((x - self.origin[0]) / self.cell), 0), nx - 1)
        iy = min(max(int((y - self.origin[1]) / self.cell), 0), ny - 1)
        return iy, ix

    def __call__(self, x: float, y: float) -> float:
        """Fewest legs from the point ``(x, y)`` to the target (``inf`` if the grid sees no way)."""
        level = self.levels[self._index(x, y)]
        return math.inf if level < 0 else int(level)


def _runs(free: np.ndarray) -> np.ndarray:
    """A label per cell for the maximal run of free cells along each row (-1 for blocked cells)."""
    starts = free & ~np.pad(free, ((0, 0), (1, 0)))[:, :-1]
    labels = np.cumsum(starts.ravel()).reshape(free.shape) - 1
    return np.where(free, labels, -1)


def _flood(free: np.ndarray, start: tuple[int, int]) -> np.ndarray:
    """Legs from ``start`` to every cell (-1 where unreachable), one straight run per leg."""
    free = free.copy()
    free[start] = True
    rows, cols = _runs(free), _runs(free.T).T
    levels = np.full(free.shape, -1, dtype=np.int64)
    levels[start] = 0
    reached = levels >= 0
    sizes = [int(runs.max()) + 2 for runs in (rows, cols)]
    k = 0
    while True:
        k += 1
        hit = np.zeros(free.shape, dtype=bool)
        for runs, size in zip((rows, cols), sizes, strict=True):
            # the last slot stands for blocked cells (label -1) and stays False
            marked = np.zeros(size, dtype=bool)
            marked[runs[reached]] = True
            marked[-1] = False
            hit |= marked[runs]
        new = hit & ~reached
        if not new.any():
            return levels
        levels[new] = k
        reached |= new
