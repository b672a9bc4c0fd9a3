"""The blockers heuristic: its incremental evaluation must equal a fresh one, child by child."""

from __future__ import annotations

import pytest

from displace.model.io import load_riddle
from displace.motion.generate import MoveGenerator
from displace.motion.model import MoveModel
from displace.planners.heuristics import HEURISTICS

RIDDLES = [
    "thesis/obstacles-6",
    "thesis/obstacles-12",
    "thesis/rotation",
    "intro/boxes",  # walls: pinned blockers cost two, L-shaped ways, the leg map
    "intro/half-discs",
]


def _walk(gen: MoveGenerator, depth: int):
    """States expanded breadth-first to ``depth``, each with its children."""
    layer, seen = [gen.riddle.start_state()], set()
    for _ in range(depth):
        nxt = []
        for state in layer:
            if state in seen:
                continue
            seen.add(state)
            children = [child for _, child in gen.successors(state)]
            yield state, children
            nxt += children[::3]
        layer = nxt[:12]


@pytest.mark.parametrize("name", RIDDLES)
def test_incremental_estimate_equals_a_fresh_one(name):
    gen = MoveGenerator(load_riddle(name), MoveModel.rich())
    incremental = HEURISTICS["blockers"](gen)
    checked = moved_obstacle = 0
    for parent, children in _walk(gen, 3):
        incremental.expand(parent)
        for child in children:
            fresh = HEURISTICS["blockers"](gen)  # no parent announced: computed from scratch
            assert incremental(child) == pytest.approx(fresh(child), abs=1e-12), child
            checked += 1
            moved_obstacle += incremental._moved_obstacle(child) is not None
    assert checked > 50 and moved_obstacle > 20
