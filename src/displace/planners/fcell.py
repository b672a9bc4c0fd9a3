"""fCell, the thesis's fList with cells as search nodes (3.1.3, "Adaption Using Cells as Nodes").

Node identity: the cell id of 3.1.3 — for each piece, the bit vector saying on
which side of every other piece's and every wall's extended edges its anchor lies,
plus its angle.  All configurations in one cell are one node; when a cheaper
arrival reaches a cell, it becomes the cell's representative (the search's
re-opening by key).

Moves: exactly fList's (slide until contact, rotate by the step, the target
test), cost 0.1 each, A* with the thesis's heuristic.

Examples
--------
>>> from displace.riddle.io import load
>>> r = load("thesis/obstacles-2")
>>> planner = FCell(r)
>>> len(planner.graph.key(r.start_state()))   # one (bits, angle) pair per piece
3
"""

from __future__ import annotations

from collections.abc import Hashable

import numpy as np

from ..geometry.constructive import edge_lines, side_of_lines
from ..motion.move_model import MoveModel
from ..motion.successors import MoveGenerator
from ..motion.world import State, World
from ..riddle.riddle import Riddle
from .base import Graph, Planner
from .flist import THESIS_STEP_COST

__all__ = ["CellKey", "FCell"]


class CellKey:
    """The thesis's cell id of a state: per piece, side bits of the other objects' edge lines."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.eps = world.eps
        wall_lines = [edge_lines(part) for w in world.walls for part in w.parts]
        if wall_lines:
            self._wall_p = np.concatenate([p for p, _ in wall_lines])
            self._wall_d = np.concatenate([d for _, d in wall_lines])
        else:
            self._wall_p = self._wall_d = np.zeros((0, 2))

    def _lines(self, state: State) -> list[tuple[np.ndarray, np.ndarray]]:
        out = []
        for j, pose in enumerate(state):
            shape = self.world.shape_at(j, pose)
            lines = [edge_lines(part) for part in shape.parts]
            out.append(
                (np.concatenate([p for p, _ in lines]), np.concatenate([d for _, d in lines]))
            )
        return out

    def __call__(self, state: State) -> Hashable:
        lines = self._lines(state)
        key = []
        for i, pose in enumerate(state):
            pts = [self._wall_p] + [lines[j][0] for j in range(len(state)) if j != i]
            dirs = [self._wall_d] + [lines[j][1] for j in range(len(state)) if j != i]
            edges = (np.concatenate(pts), np.concatenate(dirs))
            side = side_of_lines((pose.x, pose.y), edges, self.eps)
            key.append((np.packbits(side).tobytes(), round(pose.angle % 360.0, 6)))
        return tuple(key)


class FCell(Planner):
    name = "fcell"
    summary = (
        "thesis fCell: fList's moves; a node is the cell id of the extended edges, plus angles"
    )

    def build(self, riddle: Riddle) -> Graph:
        world = World(riddle)
        return Graph(
            generator=MoveGenerator(world, MoveModel.thesis()),
            key=CellKey(world),
            step_cost=THESIS_STEP_COST,
            metric="cost",
            node="a cell: for each piece, the sides of all other objects' extended edges "
            "its anchor lies on, plus its angle",
        )
