"""Proofs of impossibility: each kind on a riddle made for it, and never one for a solvable riddle."""

from __future__ import annotations

from dataclasses import replace
from functools import cache

import pytest

from displace.cspace.proofs import (
    lattice_exhausted,
    prove_blocked,
    prove_disc_relaxation,
    prove_translation_only,
    prove_unsolvable,
)
from displace.generate.backward import backward_riddle
from displace.motion.solution import PROOF_KINDS, Proof
from displace.riddle.io import bundled_names, load
from displace.riddle.pose import Pose
from displace.riddle.riddle import Target
from displace.verifier import verify_moves

MADE_FOR = [
    ("continuous/boxed-in-square", prove_disc_relaxation, "disc-relaxation"),
    ("continuous/square-too-wide", prove_disc_relaxation, "disc-relaxation"),
    ("continuous/target-in-wall", prove_blocked, "blocked-target"),
    ("continuous/bar-behind-gap", prove_translation_only, "translation-only"),
]
IMPOSSIBLE = {name for name, _, _ in MADE_FOR}


@pytest.mark.parametrize(("name", "prover", "kind"), MADE_FOR)
def test_each_proof_kind_on_a_riddle_made_for_it(name, prover, kind):
    riddle = load(name)
    proof = prover(riddle)
    assert proof is not None and proof.kind == kind, proof
    assert "M" in proof.detail
    assert prove_unsolvable(riddle) is not None


def test_blocked_start_and_fixed_angle_targets():
    riddle = load("continuous/bar-behind-gap")
    sunk = replace(riddle, targets=(Target("M", (5.0, 5.25), 0.0),))  # the bar inside the wall
    assert prove_blocked(sunk).kind == "blocked-target"
    across = replace(riddle, targets=(Target("M", (5.0, 5.25), 90.0),))  # it cannot turn either
    assert prove_translation_only(across).kind == "translation-only"
    p = riddle.pieces[0]
    inside = replace(p, polygon=tuple((x, y + 3.0) for x, y in p.polygon), anchor=(5.0, 5.0))
    assert prove_blocked(replace(riddle, pieces=(inside,))).kind == "blocked-start"


def test_axes_alone_can_prove():
    riddle = load("thesis/translation")
    o = riddle.piece("O")
    only_x = replace(o, moves=frozenset({"x"}))
    r = replace(riddle, pieces=(riddle.pieces[0], only_x), targets=(Target("O", (7.5, 6.0)),))
    proof = prove_translation_only(r)
    assert proof.kind == "translation-only" and "along y" in proof.detail


def test_proof_values():
    p = lattice_exhausted("blocks on a 1 x 1 lattice")
    assert p.kind in PROOF_KINDS and p == Proof(p.kind, p.detail)
    with pytest.raises(ValueError, match="unknown proof kind"):
        Proof("hunch", "it looks hard")


@cache
def _generated(seed):
    return backward_riddle(seed, pieces=2 + seed % 9)


@pytest.mark.parametrize("block", range(4))
def test_no_proof_for_a_generated_riddle(block):
    for seed in range(block, 200, 4):
        riddle, _known = _generated(seed)
        assert prove_unsolvable(riddle) is None, seed


def _solvable_bundled():
    return [n for n in bundled_names() if n not in IMPOSSIBLE]


def test_no_proof_for_a_bundled_riddle_with_a_known_solution():
    names = _solvable_bundled()
    assert {
        "thesis/obstacles-8",
        "intro/rings",
        "puzzles/klotski",
        "continuous/piano-corridor",
    } <= set(names)
    for name in names:
        assert prove_unsolvable(load(name)) is None, name


def test_no_proof_when_a_pose_is_reachable_by_known_moves():
    # the start of a generated riddle with a target put where its known solution leads
    for seed in range(0, 40, 5):
        riddle, known = _generated(seed)
        report = verify_moves(riddle, known)
        assert report.valid
        end = report.final_state
        targets = tuple(
            Target(p.id, (pose.x, pose.y), pose.angle)
            for p, pose in zip(riddle.pieces, end, strict=False)
        )
        assert prove_unsolvable(replace(riddle, targets=targets)) is None, seed
        assert all(isinstance(p, Pose) for p in end)
