"""Stops where a turn or a sideways slide opens up, and the ways the blockers heuristic sees."""

from __future__ import annotations

import math

from displace.motion.corridors import Corridors
from displace.motion.move_model import MoveModel
from displace.motion.moves import Move
from displace.motion.successors import MoveGenerator
from displace.motion.world import World
from displace.planners.link_distance import LinkDistanceMap
from displace.riddle.io import load


def _generator(riddle, stops: str, rotations: str = "") -> MoveGenerator:
    return MoveGenerator(
        riddle, MoveModel(frozenset(stops.split()), frozenset(rotations.split()), True)
    )


def _after(riddle, texts):
    state = riddle.start_state()
    for text in texts:
        move = Move.parse(text)
        k = riddle.index(move.piece)
        state = tuple(move.apply(p) if j == k else p for j, p in enumerate(state))
    return state


def test_turn_stops_lie_where_the_bar_can_turn_all_the_way_round():
    riddle = load("discussion/spiral")
    gen = _generator(riddle, "turn")
    state = riddle.start_state()
    stops = [m for m, _ in gen.successors(state)]
    assert stops, "the corner room ahead is a place to turn"
    world = World(riddle)
    for move, child in gen.successors(state):
        ccw, cw = world.scene(child).free_angles(0, (child[0].x, child[0].y))
        assert math.isinf(ccw) and math.isinf(cw), move
    # the corridor itself is too narrow to turn in: no stop there, nor at the start
    assert all(m.dx > 10 for m in stops)


def test_recess_stops_bring_the_turned_half_disc_level_with_the_pocket():
    riddle = load("intro/half-discs")
    gen = _generator(riddle, "recess")
    state = _after(riddle, ["H1 rot -90"])
    down = sorted(-m.dy for m, _ in gen.successors(state) if m.piece == "H1" and m.dy < 0)
    assert any(math.isclose(d, 3.6) for d in down)  # the pocket's deepest point is at y = 9.3
    # from there, the half disc slides 1.7 into the left pocket (until contact)
    contact = _generator(riddle, "contact")
    into = _after(riddle, ["H1 rot -90", "H1 -y 3.6"])
    left = [m.dx for m, _ in contact.successors(into) if m.piece == "H1" and m.dx < 0]
    assert any(math.isclose(dx, -1.7) for dx in left)


def test_no_recess_stops_without_recesses():
    riddle = load("thesis/obstacles-4")
    plain = {str(m) for m, _ in _generator(riddle, "contact").successors(riddle.start_state())}
    more = {
        str(m) for m, _ in _generator(riddle, "contact recess").successors(riddle.start_state())
    }
    assert plain == more


def test_l_shaped_ways_and_slides_out_of_the_way():
    riddle = load("intro/half-discs")
    world = World(riddle)
    way = Corridors(world, {0: riddle.targets[0]})
    start = riddle.start_state()
    ((n, legs, pieces, walls),) = way.ways(start, 0)  # M's target is straight below: one way
    assert (n, legs, pieces, walls) == (0, 1, {1, 2}, 0)
    # unturned, a half disc cannot leave the channel in one slide; turned at the pocket it can
    assert not way.slides_out(start, 0, 1)
    assert way.slides_out(_after(riddle, ["H1 rot -90", "H1 -y 3.6"]), 0, 1)
    # a piece that slides along x and y, to a target off both axes: two L-shaped ways
    box = load("intro/boxes")
    ways = Corridors(World(box), {0: box.targets[0]}).ways(box.start_state(), 0)
    assert [(n, legs) for n, legs, _, _ in ways] == [(1, 2), (2, 2)]
    # a piece that moves freely takes the straight way only
    free = load("thesis/obstacles-2")
    ways = Corridors(World(free), {0: free.targets[0]}).ways(free.start_state(), 0)
    assert [(n, legs) for n, legs, _, _ in ways] == [(0, 1)]


def test_leg_map_counts_the_runs_of_a_winding_corridor():
    riddle = load("discussion/spiral")
    legs = LinkDistanceMap(riddle, riddle.targets[0].anchor)
    assert legs(*riddle.pieces[0].anchor) == 9
    box = load("thesis/obstacles-8")
    open_box = LinkDistanceMap(box, box.targets[0].anchor)
    assert open_box(*box.pieces[0].anchor) <= 2


def test_clear_turn_scan_agrees_with_turning_one_angle_at_a_time():
    from displace.riddle.pose import Pose

    riddle = load("thesis/rotation")
    way = Corridors(World(riddle), {0: riddle.targets[0]})
    start = riddle.start_state()
    state = (Pose(2.5, 9.0, 0.0), start[1])  # M above the bar: turned flat, the bar clears its way
    turns = [5.0 * k for k in range(-36, 37) if k]
    scanned = way.blocks_turned(state, 0, 1, turns)
    o = state[1]
    one_by_one = [way.blocks((state[0], Pose(o.x, o.y, o.angle + a)), 0, 1) for a in turns]
    assert scanned.tolist() == one_by_one
    assert any(one_by_one) and not all(one_by_one)  # the bar blocks, and some turns clear it
