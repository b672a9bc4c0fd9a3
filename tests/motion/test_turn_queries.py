"""Free turns are asked only of pieces that can turn under the model: the moves stay the same."""

from __future__ import annotations

import pytest

from displace.motion.move_model import MoveModel
from displace.motion.successors import MoveGenerator
from displace.riddle.io import bundled_names, load

#: auto's coarse tier: turns to the target angle, and of fixed obstacles out of the way
COARSE = MoveModel(
    frozenset({"contact", "target"}),
    frozenset({"target", "clear-fixed"}),
    True,
    in_the_way_only=True,
)
MODELS = {"coarse": COARSE, "rich": MoveModel.rich(), "thesis": MoveModel.thesis()}


def _moves(gen: MoveGenerator, state) -> list[tuple[str, tuple]]:
    return [(str(m), s) for m, s in gen.successors(state)]


@pytest.mark.parametrize("model", list(MODELS))
@pytest.mark.parametrize(
    "name", [n for n in bundled_names() if n.startswith(("thesis/", "intro/"))]
)
def test_skipping_turn_queries_changes_no_move(name, model, monkeypatch):
    riddle = load(name)
    gen = MoveGenerator(riddle, MODELS[model])
    states = [riddle.start_state(), *[s for _, s in gen.successors(riddle.start_state())][:6]]
    fast = [_moves(gen, s) for s in states]
    monkeypatch.setattr(gen.stops, "may_turn", lambda i, state: True)  # ask every turner
    assert fast == [_moves(gen, s) for s in states]


def test_a_piece_at_its_target_angle_is_not_asked_under_target_turns():
    riddle = load("thesis/counterheuristic")  # M turns, and stands at its target angle 0
    start = riddle.start_state()
    assert not MoveGenerator(riddle, COARSE).stops.may_turn(0, start)
    assert MoveGenerator(riddle, MoveModel.rich()).stops.may_turn(0, start)  # steps, contact


def test_a_fixed_obstacle_in_the_way_is_asked():
    riddle = load("thesis/rotation")  # O only turns, and stands in M's way
    gen = MoveGenerator(riddle, COARSE)
    assert gen.stops.may_turn(riddle.index("O"), riddle.start_state())
