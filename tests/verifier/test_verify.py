"""The independent verifier on the bundled thesis riddles and on small hand-made scenes."""

from __future__ import annotations

import dataclasses

import pytest

from displace.exceptions import VerificationError
from displace.motion.moves import Move, Rotate, Translate
from displace.motion.solution import Solution
from displace.riddle.io import load
from displace.riddle.pose import Pose
from displace.riddle.riddle import Piece, Riddle, Target, Wall
from displace.verifier import Report, assert_valid, verify_moves, verify_solution

# down below R2, right past its end, up into the corridor, left to R3's end, up, right
COUNTER = ["M -y 3.5", "M +x 11", "M +y 3", "M -x 7", "M +y 3.5", "M +x 6"]
TRANSLATION = ["O -y 2", "M +y 2", "M +x 10"]


@pytest.fixture(scope="module")
def counter() -> Riddle:
    return load("thesis/counterheuristic")


@pytest.fixture(scope="module")
def translation() -> Riddle:
    return load("thesis/translation")


@pytest.fixture(scope="module")
def rotation() -> Riddle:
    return load("thesis/rotation")


def box(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[float, float], ...]:
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def scene(polygon, moves=("xy", "rotate"), walls=(), anchor=None, size=10.0) -> Riddle:
    """One piece P (anchor: first vertex unless given) and some walls in a square border."""
    piece = Piece("P", "main", tuple(polygon), anchor or polygon[0], 0.0, frozenset(moves))
    walls = tuple(Wall(f"W{k + 1}", tuple(w)) for k, w in enumerate(walls))
    return Riddle("scene", box(0, 0, size, size), (piece,), (), walls)


def only(report: Report) -> str:
    assert not report.valid and not report
    assert len(report.problems) == 1, report.problems
    return report.problems[0]


# --- accepted ---------------------------------------------------------------------------


def test_counterheuristic_by_hand(counter):
    report = verify_moves(counter, COUNTER)
    assert report.valid and report, report.problems
    assert report.problems == () and report.failed_at is None and report.checked_moves == 6
    assert report.final_state == (Pose(12.5, 8.0, 0.0),)


def test_counterheuristic_as_solution_and_assert_valid(counter):
    sol = Solution.from_moves(counter, [Move.parse(t) for t in COUNTER], status="solved")
    assert verify_solution(counter, sol).valid
    assert assert_valid(counter, sol).valid
    assert assert_valid(counter, COUNTER).checked_moves == 6


def test_translation_by_hand(translation):
    report = verify_moves(translation, TRANSLATION)
    assert report.valid, report.problems
    assert report.final_state == (Pose(12.5, 7.0, 0.0), Pose(7.5, 3.0, 0.0))


def test_rotation_by_hand_including_more_than_a_full_turn(rotation):
    assert verify_moves(rotation, ["O rot +90", "M +y 2", "M +x 10"]).valid
    report = verify_moves(rotation, ["O rot -450", "M +y 2", "M +x 10"])
    assert report.valid, report.problems
    assert report.final_state[1] == Pose(7.5, 5.0, -450.0)


def test_move_objects_and_text_are_equivalent(translation):
    moves = [Translate("O", 0.0, -2.0), Translate("M", 0.0, 2.0), Translate("M", 10.0, 0.0)]
    assert verify_moves(translation, moves) == verify_moves(translation, TRANSLATION)


def test_sliding_along_a_wall_edge_is_touching(counter):
    # M touches R1 from the left, then slides up along it to the top border
    report = verify_moves(counter, ["M +x 2", "M +y 4", "M -y 6"], require_solved=False)
    assert report.valid, report.problems
    assert report.final_state == (Pose(4.5, 3.0, 0.0),)


def test_penetration_below_eps_is_touching(counter):
    eps = counter.tol.eps
    start = (Pose(4.5 + 0.4 * eps, 5.0, 0.0),)  # 0.4 eps into R1
    assert verify_moves(counter, ["M +y 4"], start=start, require_solved=False).valid


def test_penetration_beyond_eps_is_overlap(counter):
    eps = counter.tol.eps
    report = verify_moves(counter, ["M +y 1"], start=(Pose(4.5 + 50 * eps, 5.0, 0.0),))
    assert report.failed_at == 0
    assert only(report).startswith("start: M overlaps wall R1")


def test_start_argument_is_the_replay_origin(translation):
    start = (Pose(2.5, 7.0, 0.0), Pose(7.5, 3.0, 0.0))
    assert verify_moves(translation, ["M +x 10"], start=start).valid
    assert not verify_moves(translation, ["M +x 10"]).valid


# --- rejected ---------------------------------------------------------------------------


def test_move_through_a_wall_clear_at_its_end(counter):
    report = verify_moves(counter, ["M +x 4"], require_solved=False)
    assert report.failed_at == 1 and report.checked_moves == 1
    assert only(report).startswith("move 1 'M +x 4': M sweeps into wall R1 (overlap area 1")
    assert report.final_state == counter.start_state()
    # the end pose itself is clear
    assert verify_moves(counter, [], start=(Pose(6.5, 5.0, 0.0),), require_solved=False)


def test_rotation_through_a_neighbour_clear_at_both_ends(rotation):
    report = verify_moves(rotation, ["M +x 3", "O rot +180"], require_solved=False)
    assert report.failed_at == 2
    assert only(report).startswith("move 2 'O rot +180': O turns into piece M (overlap area")
    # both end poses of O are clear of M: its shape at 180 degrees is its start shape
    after = (Pose(5.5, 5.0, 0.0), Pose(7.5, 5.0, 180.0))
    assert verify_moves(rotation, [], start=after, require_solved=False)


def test_full_turn_hits_what_a_half_turn_misses(rotation):
    start = (Pose(9.0, 7.5, 0.0), Pose(7.5, 5.0, 0.0))  # M up and right of O, inside its disc
    clear = verify_moves(rotation, ["O rot +10"], start=start, require_solved=False)
    assert clear.valid, clear.problems
    report = verify_moves(rotation, ["O rot +370"], start=start, require_solved=False)
    assert "O turns into piece M" in only(report)


def test_forbidden_rotation_of_a_sliding_obstacle(translation):
    assert only(verify_moves(translation, ["O rot +90"])) == (
        "move 1 'O rot +90': O may not rotate (its moves: x, y)"
    )


def test_forbidden_diagonal_slide(translation):
    assert only(verify_moves(translation, ["O by 1,-1"])) == (
        "move 1 'O by 1,-1': O may not slide diagonally (its moves: x, y)"
    )


@pytest.mark.parametrize(
    ("moves", "text", "ok"),
    [
        (("x",), "P +x 1", True),
        (("x",), "P -y 1", False),
        (("y",), "P +y 1", True),
        (("y",), "P -x 1", False),
        (("xy",), "P +x 1", True),
        (("xy",), "P +y 1", True),
        (("xy",), "P rot +90", False),
        (("rotate",), "P +x 1", False),
        ((), "P +x 1", False),
    ],
)
def test_allowed_motions(moves, text, ok):
    r = scene(box(4, 4, 5, 5), moves=moves, anchor=(4.5, 4.5))
    assert verify_moves(r, [text]).valid is ok


def test_empty_moves_are_rejected(translation):
    assert "empty move" in only(verify_moves(translation, ["M +x 0"]))
    assert "empty move" in only(verify_moves(translation, [Rotate("M", 0.0)]))


def test_missed_target(counter):
    report = verify_moves(counter, COUNTER[:3])
    assert report.failed_at is None and report.checked_moves == 3
    assert only(report) == ("target: M is at (13.5, 4.5, 0°), not at its target (12.5, 8, 0°)")


def test_missed_target_angle(rotation):
    report = verify_moves(rotation, ["O rot +90", "M +y 2", "M +x 10", "M rot +90"])
    assert "target: M is at (12.5, 7, 90°)" in only(report)


def test_leaving_the_border(translation):
    assert only(verify_moves(translation, ["M -x 3"])) == (
        "move 1 'M -x 3': M leaves the border (area outside 2)"
    )


def test_rotating_out_of_the_border(rotation):
    start = (Pose(2.5, 5.0, 0.0), Pose(7.5, 3.0, 0.0))
    report = verify_moves(rotation, ["O rot +45"], start=start, require_solved=False)
    assert "O leaves the border" in only(report)


def test_unknown_piece(translation):
    assert only(verify_moves(translation, ["X +x 1"])) == "move 1 'X +x 1': unknown piece 'X'"


def test_unparsable_move(translation):
    report = verify_moves(translation, ["M sideways"])
    assert report.failed_at == 1 and "is not a move" in only(report)


def test_verification_stops_at_the_first_illegal_move(translation):
    report = verify_moves(translation, ["O -y 2", "M -x 3", "X +x 1"])
    assert report.failed_at == 2 and report.checked_moves == 2
    assert report.final_state == (Pose(2.5, 5.0, 0.0), Pose(7.5, 3.0, 0.0))


def test_assert_valid_raises(translation):
    with pytest.raises(VerificationError, match="O may not rotate"):
        assert_valid(translation, ["O rot +90"])


def test_solution_with_wrong_claimed_pose(translation):
    sol = Solution.from_moves(translation, [Move.parse(t) for t in TRANSLATION], status="solved")
    poses = list(sol.poses)
    poses[1] = Pose(2.5, 7.0 + 1e-3, 0.0)
    bad = dataclasses.replace(sol, poses=tuple(poses))
    assert only(verify_solution(translation, bad)).startswith(
        "move 2 'M +y 2': M ends at (2.5, 7, 0°), but the solution says (2.5, 7.001, 0°)"
    )
    poses[1] = Pose(2.5, 7.0, 360.0)  # the same pose, angle written differently
    assert verify_solution(translation, dataclasses.replace(sol, poses=tuple(poses))).valid


def test_solution_round_trip_through_its_document(translation):
    sol = Solution.from_moves(translation, [Move.parse(t) for t in TRANSLATION], status="solved")
    assert verify_solution(translation, Solution.from_document(sol.to_document())).valid


def test_unsolved_solution_is_not_valid(translation):
    sol = Solution(riddle="translation", status="gave_up")
    assert "not 'solved'" in only(verify_solution(translation, sol))


def test_start_state_of_the_wrong_length(translation):
    assert "1 poses given for 2 pieces" in only(verify_moves(translation, [], start=[Pose(0, 0)]))


# --- non-convex pieces ------------------------------------------------------------------

U = ((4, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3))  # notch x 5..6, y 1..3
BAR = box(5.25, 5, 5.75, 9)
L = ((1, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3))  # notch x 2..3, y 2..3
BLOCK = box(3.5, 3.5, 6, 6)


def test_bar_entering_the_notch_of_a_u_is_accepted():
    r = scene(U, walls=[BAR])
    assert verify_moves(r, ["P +y 3"]).valid
    assert verify_moves(r, ["P +y 3", "P -y 2", "P +y 2"]).valid


def test_bar_hitting_the_floor_of_the_notch_is_rejected():
    r = scene(U, walls=[BAR])
    assert "P sweeps into wall W1" in only(verify_moves(r, ["P +y 4.5"]))


def test_u_sliding_sideways_with_the_bar_in_its_notch_is_rejected():
    r = scene(U, walls=[BAR])
    report = verify_moves(r, ["P +y 3", "P +x 1"])
    assert report.failed_at == 2 and "P sweeps into wall W1" in only(report)


def test_corner_entering_the_notch_of_an_l_is_accepted():
    r = scene(L, walls=[BLOCK])
    assert verify_moves(r, ["P by 1,1"]).valid


def test_corner_hitting_the_arm_of_an_l_is_rejected():
    r = scene(L, walls=[BLOCK])
    assert "P sweeps into wall W1" in only(verify_moves(r, ["P by 2,2"]))
    assert verify_moves(r, ["P by 1,1", "P +x 0.5"]).valid  # the notch's side touches
    report = verify_moves(r, ["P by 1,1", "P +x 0.75"])
    assert report.failed_at == 2 and "P sweeps into wall W1" in only(report)


def test_l_turning_with_the_corner_in_its_notch():
    r = scene(L, walls=[BLOCK], anchor=(1.5, 1.5))
    assert verify_moves(r, ["P by 1,1", "P rot +20", "P rot -20"]).valid
    report = verify_moves(r, ["P by 1,1", "P rot +30"])
    assert report.failed_at == 2 and "P turns into wall W1" in only(report)


def test_targets_of_a_scene():
    r = dataclasses.replace(scene(L, walls=[BLOCK]), targets=(Target("P", (2, 2), None),))
    assert verify_moves(r, ["P by 1,1"]).valid
    assert "any angle" in only(verify_moves(r, ["P by 1,0.5"]))


# --- the tolerance on a turn ---------------------------------------------------------


@pytest.mark.parametrize(("k", "ok"), [(-1.0, True), (0.0, True), (0.25, True), (20.0, False)])
def test_turning_corner_grazing_a_wall(k, ok):
    """A 2x2 square turning about its centre sweeps a disc of radius sqrt(2)."""
    r = scene(box(4, 4, 6, 6), walls=[box(0, 0, 1, 1)], anchor=(5, 5))
    eps = r.tol.eps
    wall = box(5 + 2**0.5 - k * eps, 3, 9, 7)  # k eps into the disc
    r = dataclasses.replace(r, walls=(Wall("W1", wall),))
    report = verify_moves(r, ["P rot +90"])
    assert report.valid is ok, report.problems
    if not ok:  # far too small for the area rule alone: the depth rule catches it
        assert "P turns into wall W1" in only(report)
