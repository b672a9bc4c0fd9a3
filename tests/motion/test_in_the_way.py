"""The in-the-way-only move model: the pieces that cannot help stay put."""

from __future__ import annotations

from dataclasses import replace

from displace.motion.move_model import MoveModel
from displace.motion.successors import MoveGenerator
from displace.riddle.io import load


def test_only_pieces_in_the_way_move_on_boxes():
    riddle = load("intro/boxes")
    every = MoveModel(frozenset({"contact", "target"}), frozenset(), True)
    pruned = replace(every, in_the_way_only=True)
    start = riddle.start_state()
    moved_every = {m.piece for m, _ in MoveGenerator(riddle, every).successors(start)}
    gen = MoveGenerator(riddle, pruned)
    moved_pruned = {m.piece for m, _ in gen.successors(start)}
    helping = {riddle.pieces[i].id for i in gen.in_the_way(start)}
    assert moved_pruned == moved_every & helping
    assert "C" in moved_every and "C" not in moved_pruned  # C is in nobody's way
    assert {"B", "E"} <= moved_pruned  # the boxes in M's chimney
    assert "only the targeted pieces" in pruned.describe(riddle.rotation_step)


def test_pruned_moves_are_a_subset_with_the_same_results():
    riddle = load("thesis/obstacles-6")
    every = MoveModel(frozenset({"contact", "target"}), frozenset({"target"}), True)
    start = riddle.start_state()
    all_moves = {(str(m), s) for m, s in MoveGenerator(riddle, every).successors(start)}
    gen = MoveGenerator(riddle, replace(every, in_the_way_only=True))
    pruned = {(str(m), s) for m, s in gen.successors(start)}
    assert pruned < all_moves
    helping = {riddle.pieces[i].id for i in gen.in_the_way(start)}
    assert {m.split()[0] for m, _ in all_moves - pruned}.isdisjoint(helping)
