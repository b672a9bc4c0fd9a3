"""fList, the thesis's function-list planner (3.1.5, 4.1.3), on the exact kernel.

Node identity: an exact configuration — every piece's pose, compared within the
riddle's tolerance (no cells, no merging of equal pieces).

Moves: each movable piece slides along each allowed axis (±x, ±y) until it
touches something (the thesis's "move until contact", with everything that is
not in the way pruned — here by the kernel's broad phase); rotates by the
riddle's rotation step in either sense (checked continuously, not only at the
end pose); and a piece with a target moves straight onto it when that way is
free (the thesis's target test).  Every move costs 0.1, the search is A* with the
thesis's heuristic, as in chapter 5.

Left out on purpose: the thesis's near-vertical "functions" (6.3) — edges here are
segments, and geometry is the exact kernel's.

Examples
--------
>>> from displace.riddle.io import load
>>> sol = FList(load("thesis/counterheuristic")).solve()
>>> str(sol.status), len(sol.moves) >= 6
('solved', True)
"""

from __future__ import annotations

from ..motion.keys import StateKey
from ..motion.move_model import MoveModel
from ..motion.successors import MoveGenerator
from ..riddle.riddle import Riddle
from .base import Graph, Planner

__all__ = ["THESIS_STEP_COST", "FList"]

#: the thesis's cost of one move (chapter 5)
THESIS_STEP_COST = 0.1


class FList(Planner):
    name = "flist"
    summary = (
        "thesis fList: slide until contact, rotate by the step; a node is an exact configuration"
    )

    def build(self, riddle: Riddle) -> Graph:
        return Graph(
            generator=MoveGenerator(riddle, MoveModel.thesis()),
            key=StateKey(riddle, merge_interchangeable=False),
            step_cost=THESIS_STEP_COST,
            metric="cost",
            node="an exact configuration (every piece's pose within the tolerance)",
        )
