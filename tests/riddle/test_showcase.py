"""The showcase riddles (thesis Figures 1.1 and 6.1): valid, faithful, solvable by hand.

Geometry facts are checked with shapely, the hand solutions with the independent
verifier (shapely sweeps); no planner is involved.
"""

from __future__ import annotations

import doctest
import importlib.util
import json
import math
from pathlib import Path

import pytest
import shapely
from shapely import affinity

from displace.motion.moves import Move, Rotate
from displace.riddle.io import dumps, load, loads
from displace.riddle.pose import Pose
from displace.riddle.validation import check_document
from displace.verifier import verify_moves

NAMES = ["intro/rings", "intro/boxes", "intro/half-discs", "discussion/spiral"]
ROOT = Path(__file__).resolve().parents[2]


def _script_module(name: str):
    """A module of ``scripts/`` (the showcase builders are not part of the library)."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


builders = _script_module("showcase_riddles")


def test_builders_examples_run():
    assert doctest.testmod(builders, optionflags=doctest.ELLIPSIS).failed == 0


def _riddle(doc):
    return loads(json.dumps(doc))


def _poly(points):
    return shapely.Polygon(points)


def _problems(doc):
    _, problems = check_document(doc)
    return [str(p) for p in problems]


# --------------------------------------------------------------------------- all four


@pytest.mark.parametrize("segments", [16, 32, 64, 128])
def test_every_riddle_builds_and_validates_without_problems(segments):
    docs = builders.showcase_riddles(segments)
    assert sorted(docs) == sorted(NAMES)
    for name, doc in docs.items():
        assert _problems(doc) == [], name


@pytest.mark.parametrize("name", NAMES)
def test_bundled_file_is_what_the_builder_makes(name):
    built = _riddle(builders.showcase_riddles()[name])
    assert load(name) == built, "regenerate: python scripts/build_showcase_riddles.py"
    text = (ROOT / "src" / "displace" / "riddle" / "bundled" / f"{name}.json").read_text()
    assert text == dumps(built)


@pytest.mark.parametrize("name", NAMES)
def test_description_names_the_figure_and_the_solution(name):
    d = load(name).description
    assert "Figure 1.1" in d or "Figure 6.1" in d
    assert "thesis" in d and len(d) > 200


@pytest.mark.parametrize("name", NAMES)
def test_hand_solution_is_verified(name):
    riddle = load(name)
    report = verify_moves(riddle, builders.HAND_SOLUTIONS[name])
    assert report.valid, str(report)


@pytest.mark.parametrize("segments", [16, 32])
@pytest.mark.parametrize("name", ["intro/half-discs", "intro/rings"])
def test_hand_solution_holds_for_coarser_arcs(name, segments):
    riddle = _riddle(builders.showcase_riddles(segments)[name])
    report = verify_moves(riddle, builders.HAND_SOLUTIONS[name])
    assert report.valid, str(report)


@pytest.mark.parametrize("name", NAMES)
def test_main_piece_cannot_go_straight_to_its_target(name):
    """Without the other pieces' moves (or a turn) the main piece is stuck: the moves matter."""
    riddle = load(name)
    moves = builders.HAND_SOLUTIONS[name]
    main_only = [m for m in moves if Move.parse(m).piece == riddle.main.id]
    if name == "discussion/spiral":
        main_only = [m for m in main_only if not isinstance(Move.parse(m), Rotate)]
    assert not verify_moves(riddle, main_only).valid


@pytest.mark.parametrize("bad", [8, 12, 30, 15.5])
def test_too_few_or_odd_segments_are_refused(bad):
    with pytest.raises(ValueError):
        builders.rings(segments=bad)
    with pytest.raises(ValueError):
        builders.half_discs(segments=bad)


def test_segment_count_changes_the_vertex_count():
    def counts(segments):
        r = _riddle(builders.showcase_riddles(segments)["intro/rings"])
        h = _riddle(builders.showcase_riddles(segments)["intro/half-discs"])
        return (
            [len(p.polygon) for p in r.pieces[1:]] + [len(r.walls[0].polygon)],
            [len(p.polygon) for p in h.pieces[1:]] + [len(w.polygon) for w in h.walls],
        )

    coarse, fine = counts(16), counts(64)
    for a, b in zip(coarse, fine, strict=True):
        assert all(x < y for x, y in zip(a, b, strict=True))
    # a half disc is half a circle: segments/2 sides on the arc plus the flat side
    h = builders.half_discs(segments=64)
    assert len(h["pieces"][1]["polygon"]) == 64 // 2 + 1


# --------------------------------------------------------------------------- rings


def _gap_direction(points, centre):
    """The direction a C-ring's gap faces: opposite its centroid, seen from the centre."""
    c = _poly(points).centroid
    return math.degrees(math.atan2(centre[1] - c.y, centre[0] - c.x)) % 360


def _angle_apart(a, b):
    d = abs(a - b) % 360
    return min(d, 360 - d)


def test_rings_gaps_are_not_in_line_at_the_start():
    r = load("intro/rings")
    ring1, ring2 = r.piece("R1"), r.piece("R2")
    assert ring1.anchor == ring2.anchor and ring1.moves == ring2.moves == frozenset({"rotate"})
    centre = ring1.anchor
    wall = _gap_direction(r.walls[0].polygon, centre)
    g1, g2 = _gap_direction(ring1.polygon, centre), _gap_direction(ring2.polygon, centre)
    assert wall == pytest.approx(90, abs=1e-6)
    assert _angle_apart(g1, wall) > 45 and _angle_apart(g2, wall) > 45
    assert _angle_apart(g1, g2) > 45
    # the way down from the opening is blocked by both rings
    m = r.main
    x0, _, x1, _ = _poly(m.polygon).bounds
    shaft = shapely.box(x0, centre[1], x1, m.anchor[1])
    assert _poly(ring1.polygon).intersection(shaft).area > 0.1
    assert _poly(ring2.polygon).intersection(shaft).area > 0.1


def test_rings_main_piece_is_narrower_than_each_gap():
    r = load("intro/rings")
    m = r.main
    mx0, _, mx1, _ = _poly(m.polygon).bounds
    width = mx1 - mx0
    centre = r.piece("R1").anchor
    for pid, turn in (("R1", 90), ("R2", -90), ("W", 0)):
        points = r.piece(pid).polygon if pid != "W" else r.walls[0].polygon
        turned = affinity.rotate(_poly(points), turn, origin=centre)
        # turned into line, the gap leaves a straight shaft a bit wider than M
        assert _gap_direction(turned.exterior.coords[:-1], centre) == pytest.approx(90, abs=1e-6)
        slack = 0.05
        shaft = shapely.box(mx0 - slack, centre[1], mx1 + slack, centre[1] + 5)
        assert not turned.intersects(shaft), pid
        too_wide = shapely.box(mx0 - width, centre[1], mx1 + width, centre[1] + 5)
        assert turned.intersects(too_wide), pid
    # the target at the centre lies inside the inner ring
    tgt = _poly(m.polygon_at(Pose(*r.targets[0].anchor, m.angle)))
    hole = shapely.Point(centre).buffer(1.9)
    assert hole.contains(tgt)


# --------------------------------------------------------------------------- boxes


def test_boxes_has_at_least_four_rectangles_of_three_sizes():
    r = load("intro/boxes")
    sizes = set()
    for p in r.obstacles:
        poly = _poly(p.polygon)
        assert len(p.polygon) == 4 and poly.area == pytest.approx(poly.envelope.area)
        x0, y0, x1, y1 = poly.bounds
        sizes.add(tuple(sorted((round(x1 - x0, 9), round(y1 - y0, 9)))))
        assert p.moves == frozenset({"x", "y"})
    assert len(r.obstacles) >= 4 and len(sizes) >= 3
    # the target is at the bottom left of the box, the main piece enters from above
    border = _poly(r.border)
    bx0, by0, bx1, by1 = border.bounds
    tx, ty = r.targets[0].anchor
    assert tx < bx0 + (bx1 - bx0) / 4 and ty < by0 + (by1 - by0) / 3
    assert _poly(r.main.polygon).bounds[1] >= max(y for _, y in r.border if y < by1)


# --------------------------------------------------------------------------- half discs


def test_half_discs_block_the_channel_and_fit_their_pockets():
    r = load("intro/half-discs")
    m = r.main
    mx0, _, mx1, _ = _poly(m.polygon).bounds
    width = mx1 - mx0
    free = shapely.Polygon(r.border).difference(
        shapely.union_all([_poly(w.polygon) for w in r.walls])
    )
    pocket_poses = {"H1": Pose(2.9, 9.3, -90.0), "H2": Pose(6.1, 9.3, 90.0)}
    placed = []
    for pid, pocket in pocket_poses.items():
        p = r.piece(pid)
        disc = _poly(p.polygon)
        x0, y0, x1, y1 = disc.bounds
        # at the start: across the channel, leaving less than M's width
        row = free.intersection(shapely.box(free.bounds[0], y0, free.bounds[2], y1))
        rx0, _, rx1, _ = row.bounds
        assert (rx1 - rx0) - (x1 - x0) < width
        # turned on edge (either way) it still leaves less than M's width beside it
        for turn in (90, -90):
            on_edge = affinity.rotate(disc, turn, origin=p.anchor)
            ex0, _, ex1, _ = on_edge.bounds
            assert (rx1 - rx0) - (ex1 - ex0) < width
        # unturned and pushed as deep as it goes into a pocket, it still sticks out too far
        for dx in (-1.7, 1.7):
            unturned = affinity.translate(disc, dx, 9.3 - p.anchor[1])
            assert free.buffer(1e-9).contains(unturned)
            ux0, _, ux1, _ = unturned.bounds
            beside = rx1 - ux1 if dx < 0 else ux0 - rx0
            assert 0 < beside < width
            # ... and a little deeper does not fit
            deeper = affinity.translate(unturned, 0.05 * math.copysign(1, dx), 0)
            assert not free.buffer(1e-9).contains(deeper)
        # turned and slid into its pocket, it lies in the free space, out of the channel
        there = _poly(p.polygon_at(pocket))
        assert free.buffer(1e-9).contains(there)
        placed.append(there)
    # with both in their pockets, M's column is free from top to bottom
    column = shapely.box(mx0, 0, mx1, m.anchor[1])
    assert not any(d.intersects(column) for d in placed)


# --------------------------------------------------------------------------- spiral


def _spiral_defaults():
    import inspect

    sig = inspect.signature(builders.spiral)
    return {k: v.default for k, v in sig.parameters.items()}


def test_spiral_bar_must_turn_and_can_turn_in_every_corner():
    r = load("discussion/spiral")
    d = _spiral_defaults()
    bar = _poly(r.main.polygon)
    x0, y0, x1, y1 = bar.bounds
    length, width = max(x1 - x0, y1 - y0), min(x1 - x0, y1 - y0)
    assert length > d["corridor"] and length == pytest.approx(1.6 * d["corridor"])
    radius = math.hypot(length, width) / 2
    assert radius < d["room"] / 2  # the turning bar fits inside a corner square
    assert radius > d["corridor"] / 2  # ... but not inside the corridor
    border = _poly(r.border)
    # replay the hand solution: every turn happens where a disc of that radius is free
    pose = r.main.start_pose
    turns = 0.0
    for text in builders.HAND_SOLUTIONS["discussion/spiral"]:
        move = Move.parse(text)
        if isinstance(move, Rotate):
            assert border.contains(shapely.Point(pose.x, pose.y).buffer(radius, 64))
            turns += abs(move.degrees)
        pose = move.apply(pose)
    assert turns > 360 and turns == 720
    assert r.targets[0].angle == 0


def test_spiral_bar_cannot_turn_in_a_corridor_nor_skip_a_corner():
    r = load("discussion/spiral")
    moves = list(builders.HAND_SOLUTIONS["discussion/spiral"])
    # turning before reaching the first corner room hits the corridor's walls
    assert not verify_moves(r, ["M rot -90"], require_solved=False).valid
    # sliding on past the first corner without the turn does not get round it
    first = moves.index("M rot -90")
    report = verify_moves(r, moves[:first] + moves[first + 1 : first + 2], require_solved=False)
    assert not report.valid


def test_spiral_parameters_are_checked():
    with pytest.raises(ValueError):
        builders.spiral(bar_length=0.9)
    with pytest.raises(ValueError):
        builders.spiral(room=1.5)


@pytest.mark.parametrize("clearance", [0.0, 0.2, 0.3])
def test_half_disc_clearance_that_would_let_the_main_piece_by_is_refused(clearance):
    with pytest.raises(ValueError):
        builders.half_discs(clearance=clearance)
