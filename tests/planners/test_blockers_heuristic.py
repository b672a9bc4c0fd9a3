"""The blockers heuristic: its incremental evaluation must equal a fresh one, child by child.

A child reached by an idle move (a piece neither in a targeted piece's way nor in
the way out of a blocker) carries the idle-move penalty on top.
"""

from __future__ import annotations

import pytest

from displace.motion.move_model import MoveModel
from displace.motion.successors import MoveGenerator
from displace.planners.heuristics import HEURISTICS, IDLE_MOVE
from displace.riddle.io import load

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
    gen = MoveGenerator(load(name), MoveModel.rich())
    incremental = HEURISTICS["blockers"](gen)
    fresh = HEURISTICS["blockers"](gen)  # never told of a parent: computes from scratch
    checked = moved_obstacle = idle = 0
    for parent, children in _walk(gen, 2 if name == "intro/half-discs" else 3):
        incremental.expand(parent)
        for child in children:
            k = incremental._moved_obstacle(child)
            penalty = IDLE_MOVE if k is not None and k not in incremental.relevant else 0.0
            assert incremental(child) == pytest.approx(fresh(child) + penalty, abs=1e-12), child
            checked += 1
            moved_obstacle += k is not None
            idle += penalty > 0
    assert checked > 50 and moved_obstacle > 20
    if name == "intro/boxes":  # far-away boxes are idle, the ones in the chimney are not
        assert 0 < idle < moved_obstacle


def test_idle_moves_on_boxes():
    """On the boxes riddle, the pieces in M's way and around them matter, the far ones do not."""
    gen = MoveGenerator(load("intro/boxes"), MoveModel.rich())
    h = HEURISTICS["blockers"](gen)
    start = gen.riddle.start_state()
    h.expand(start)
    names = {gen.riddle.pieces[k].id for k in h.relevant}
    assert {"M", "B", "E"} <= names  # M and the two boxes in its chimney way
    assert "F" in names  # in E's way out to the right
    assert "C" not in names  # in nobody's way
