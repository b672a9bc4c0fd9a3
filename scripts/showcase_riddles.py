"""The showcase riddles of the thesis, built as ``displace-riddle/1`` documents (not part of the library).

Four riddles follow the thesis's figures (which carry no coordinates, so the
numbers here are our own):

* :func:`rings` — riddle 1 of Figure 1.1 (``circleRiddle``), solved by rotation;
* :func:`boxes` — riddle 2 of Figure 1.1 (``boxRiddle``), solved by translation;
* :func:`half_discs` — riddle 3 of Figure 1.1 (``mixedRiddle``), needs both;
* :func:`spiral` — Figure 6.1 (``endlessRot``), the main piece turns 720° in all.

Each function returns a plain JSON object (dicts and lists) that
:func:`displace.riddle.io.loads` accepts; ``scripts/build_showcase_riddles.py``
writes them to ``src/displace/riddle/bundled/intro/`` and ``.../discussion/``.
:data:`HAND_SOLUTIONS` holds, for each riddle built with the default parameters, a
solution written by hand in the text form of :mod:`displace.motion.moves`.

Curved shapes are polygons (:mod:`displace.geometry.outlines`): ``segments`` is
the number of segments a *full* circle would have (default 64); an arc of a
quarter circle gets a quarter of them, plus its exact end points.  Arcs are inscribed (every vertex lies on the
circle), so a curved boundary lies at most ``r·(1 − cos(π/segments))`` inside
its circle; the clearances below are chosen so that every riddle stays valid and
solvable for any even ``segments`` ≥ :data:`MIN_SEGMENTS`.

The tests import this module from ``scripts/`` (``tests/riddle/test_showcase.py``).

Examples
--------
>>> from displace.riddle.io import loads
>>> import json
>>> r = loads(json.dumps(rings()))
>>> [p.id for p in r.pieces], [w.id for w in r.walls]
(['M', 'R1', 'R2'], ['W'])
>>> len(rings(segments=32)["pieces"][1]["polygon"]) < len(rings()["pieces"][1]["polygon"])
True
>>> sorted(showcase_riddles())
['discussion/spiral', 'intro/boxes', 'intro/half-discs', 'intro/rings']
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import Any

from displace.geometry.outlines import arc_points, half_disc, slotted_ring, union_outline
from displace.riddle.format import FORMAT

__all__ = [
    "DEFAULT_SEGMENTS",
    "HAND_SOLUTIONS",
    "MIN_SEGMENTS",
    "boxes",
    "half_discs",
    "rings",
    "showcase_riddles",
    "spiral",
]

Point = tuple[float, float]
Document = dict[str, Any]

#: segments per full circle of the bundled riddles
DEFAULT_SEGMENTS = 64
#: fewest segments per full circle the builders accept (coarser arcs eat the clearances)
MIN_SEGMENTS = 16

# --------------------------------------------------------------------------- helpers


def _check_segments(segments: int) -> None:
    if not isinstance(segments, int) or segments < MIN_SEGMENTS or segments % 4:
        raise ValueError(
            f"segments must be a multiple of 4 and at least {MIN_SEGMENTS}, not {segments!r}"
        )


def _r(v: float) -> float:
    """A coordinate rounded to 9 decimals (no float noise in the files)."""
    v = round(v, 9)
    return 0.0 if v == 0 else v


def _pt(x: float, y: float) -> list[float]:
    return [_r(x), _r(y)]


def _rect(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [_pt(x0, y0), _pt(x1, y0), _pt(x1, y1), _pt(x0, y1)]


def _ring(
    cx: float, cy: float, r_in: float, r_out: float, slot: float, facing: float, segments: int
) -> list[list[float]]:
    return [_pt(x, y) for x, y in slotted_ring(cx, cy, r_in, r_out, slot, facing, segments)]


def _half_disc(cx: float, cy: float, r: float, segments: int) -> list[list[float]]:
    return [_pt(x, y) for x, y in half_disc(cx, cy, r, segments)]


def _doc(
    name: str,
    description: str,
    border: list[list[float]],
    walls: list[Document],
    pieces: list[Document],
    targets: list[Document],
    rotation_step: float,
) -> Document:
    return {
        "format": FORMAT,
        "name": name,
        "description": description,
        "border": border,
        "walls": walls,
        "pieces": pieces,
        "targets": targets,
        "rotation_step": rotation_step,
    }


# --------------------------------------------------------------------------- riddle 1


def rings(
    segments: int = DEFAULT_SEGMENTS,
    clearance: float = 0.1,
    ring_gap: float = 0.2,
    rotation_step: float = 1.0,
) -> Document:
    """Riddle 1 of the thesis's Figure 1.1: two rotating rings between the main piece and its target.

    A fixed black ring ``W`` (a wall, a C-shape open at the top) holds two
    concentric blue C-rings that may only rotate about the common centre: ``R1``
    (inner, its slot facing right) and ``R2`` (outer, its slot facing left).  The
    main piece ``M`` (1 × 1.6, slides along x and y) waits above the opening; its
    target is the centre.  It gets there only once both slots point up: turn
    ``R1`` by +90° and ``R2`` by −90°, then slide ``M`` down.

    ``clearance`` is the free space on each side of ``M`` in a ring's slot (the
    slots are ``1 + 2·clearance`` wide, the wall's opening ``1 + 4·clearance``);
    ``ring_gap`` is the radial space between neighbouring rings.
    """
    _check_segments(segments)
    cx, cy = 5.0, 5.0
    w, h = 1.0, 1.6
    slot = w + 2 * clearance
    r1_in = 2.0
    r1_out = r1_in + 0.4
    r2_in = r1_out + ring_gap
    r2_out = r2_in + 0.4
    w_in = r2_out + ring_gap
    w_out = w_in + 0.5
    m_bottom = cy + w_out + 0.5
    pieces = [
        {
            "id": "M",
            "role": "main",
            "polygon": _rect(cx - w / 2, m_bottom, cx + w / 2, m_bottom + h),
            "anchor": _pt(cx, m_bottom + h / 2),
            "moves": ["x", "y"],
        },
        {
            "id": "R1",
            "polygon": _ring(cx, cy, r1_in, r1_out, slot, 0.0, segments),
            "anchor": _pt(cx, cy),
            "moves": ["rotate"],
        },
        {
            "id": "R2",
            "polygon": _ring(cx, cy, r2_in, r2_out, slot, 180.0, segments),
            "anchor": _pt(cx, cy),
            "moves": ["rotate"],
        },
    ]
    walls = [
        {"id": "W", "polygon": _ring(cx, cy, w_in, w_out, w + 4 * clearance, 90.0, segments)}
    ]
    description = (
        "Riddle 1 of the thesis's Figure 1.1 (circleRiddle), solved by rotation. A fixed ring W "
        "with an opening at the top holds two concentric C-shaped rings that may only rotate "
        "about their common centre: R1 (inner, slot facing right) and R2 (outer, slot facing "
        "left). The main piece M, which slides along x and y, waits above the opening; its "
        "target is the centre, which it reaches only after both slots have been turned up in "
        "line with the opening (R1 by +90 degrees, R2 by -90 degrees). "
        f"Arcs: {segments} segments per full circle; M has {clearance:g} to spare on each side "
        "of a slot."
    )
    return _doc(
        "rings",
        description,
        _rect(0.0, 0.0, 2 * cx, m_bottom + h + 0.5),
        walls,
        pieces,
        [{"piece": "M", "anchor": _pt(cx, cy)}],
        rotation_step,
    )


# --------------------------------------------------------------------------- riddle 2


def boxes(clearance: float = 0.5, rotation_step: float = 1.0) -> Document:
    """Riddle 2 of the thesis's Figure 1.1: a box packed with rectangles that slide out of the way.

    The box is 18 × 19 with a chimney (``3 + 2·clearance`` wide) at the top in which the
    main piece ``M`` (3 × 5) waits; its target is at the bottom left.  Six rectangles
    ``A``–``F`` of three sizes (7 × 10, 5 × 3 or 3 × 5, 5 × 7) slide along x and y.  ``B``
    closes the way down and ``E`` and ``D`` the way to the left: ``B`` goes right, ``E``
    down into the free strip at the bottom, ``D`` right into the space ``E`` left, up the
    shaft that ``B`` opened and right against ``C``; then ``M`` drops and slides left.
    """
    x0, x1 = 7.5, 10.5  # M's columns
    top = 19.0
    border = [
        _pt(0, 0), _pt(18, 0), _pt(18, top), _pt(x1 + clearance, top),
        _pt(x1 + clearance, top + 6), _pt(x0 - clearance, top + 6),
        _pt(x0 - clearance, top), _pt(0, top),
    ]  # fmt: skip
    blocks = {
        "A": (0.5, 8.5, 7.5, 18.5),
        "B": (9.0, 15.5, 14.0, 18.5),
        "C": (14.5, 9.0, 17.5, 14.0),
        "D": (4.0, 3.0, 7.0, 8.0),
        "E": (7.5, 5.0, 12.5, 8.0),
        "F": (13.0, 0.5, 18.0, 7.5),
    }
    pieces = [
        {
            "id": "M",
            "role": "main",
            "polygon": _rect(x0, top + 1, x1, top + 6),
            "anchor": _pt((x0 + x1) / 2, top + 3.5),
            "moves": ["x", "y"],
        }
    ] + [
        {
            "id": k,
            "polygon": _rect(*r),
            "anchor": _pt((r[0] + r[2]) / 2, (r[1] + r[3]) / 2),
            "moves": ["x", "y"],
        }
        for k, r in blocks.items()
    ]
    description = (
        "Riddle 2 of the thesis's Figure 1.1 (boxRiddle), solved by translation. A box with an "
        "opening at the top is packed with six rectangles A-F of three sizes that slide along x "
        "and y; the main piece M waits in the opening and must reach its target at the bottom "
        "left. The rectangles have to make room in the right order: B slides right to open the "
        "shaft below M, E slides down into the free strip at the bottom, D slides right into "
        "the place E left, up the shaft and right against C; then M drops down the shaft and "
        "slides left onto its target."
    )
    return _doc(
        "boxes",
        description,
        border,
        [],
        pieces,
        [{"piece": "M", "anchor": _pt(2.0, 5.5)}],
        rotation_step,
    )


# --------------------------------------------------------------------------- riddle 3


def half_discs(
    segments: int = DEFAULT_SEGMENTS, clearance: float = 0.1, rotation_step: float = 1.0
) -> Document:
    """Riddle 3 of the thesis's Figure 1.1: two half discs that must be turned into side pockets.

    A vertical channel (3.2 wide in the middle, 2.6 above, 2.2 below) runs between
    two black walls ``L`` and ``R``, each with a round pocket (a half circle of
    radius ``1.5 + clearance``) halfway up.  Two half discs ``H1`` (above) and
    ``H2`` (below), radius 1.5, flat side up, anchored at the middle of their flat
    side, block the channel and M (1.9 wide) cannot pass one: turned on edge a half
    disc takes 1.5 of the 3.2, and pushed unturned as deep as it goes into a pocket
    its flat side still sticks ``1.5 − clearance`` into the channel, leaving
    ``1.7 + clearance`` < 1.9 (hence ``clearance`` < 0.2).  ``H1`` turns −90° (round side left), slides down to the
    pockets and left into ``L``'s pocket; ``H2`` turns +90°, slides up and right into
    ``R``'s pocket; then ``M`` drops to its target in the lower channel.
    """
    _check_segments(segments)
    if not 0 < clearance < 0.2:
        raise ValueError("clearance must lie in (0, 0.2): else an unturned half disc lets M by")
    cx = 4.5
    half_mid, half_top, half_bottom = 1.6, 1.3, 1.1
    y_mid0, y_mid1, y_top = 4.0, 14.6, 21.0
    r = 1.5
    rp = r + clearance
    yp = 9.3
    mw, mh = 1.9, 2.8

    def side(sign: float) -> list[list[float]]:
        # the wall left (sign -1) or right (sign +1) of the channel, from the bottom up
        x = lambda d: cx + sign * d  # noqa: E731
        pocket = arc_points(x(half_mid), yp, rp, -90.0, -270.0, segments)
        pts = [(x(half_bottom), 0.0), (x(half_bottom), y_mid0), (x(half_mid), y_mid0)]
        pts += [(x(half_mid) - sign * (px - x(half_mid)), py) for px, py in pocket]
        pts += [(x(half_mid), y_mid1), (x(half_top), y_mid1), (x(half_top), y_top)]
        pts += [(x(cx), y_top), (x(cx), 0.0)]
        pts = [_pt(px, py) for px, py in pts]
        return pts if sign < 0 else pts[::-1]

    y_h1, y_h2 = 12.9, 6.5
    pieces = [
        {
            "id": "M",
            "role": "main",
            "polygon": _rect(cx - mw / 2, 16.6, cx + mw / 2, 16.6 + mh),
            "anchor": _pt(cx, 16.6 + mh / 2),
            "moves": ["x", "y"],
        },
        {"id": "H1", "polygon": _half_disc(cx, y_h1, r, segments), "anchor": _pt(cx, y_h1)},
        {"id": "H2", "polygon": _half_disc(cx, y_h2, r, segments), "anchor": _pt(cx, y_h2)},
    ]
    description = (
        "Riddle 3 of the thesis's Figure 1.1 (mixedRiddle), which needs rotation and "
        "translation. A vertical channel runs between two fixed walls L and R, each with a "
        "round pocket halfway up. Two half discs H1 and H2 (flat side up, anchored at the middle "
        "of the flat side, sliding along x and y and rotating) block the channel; even turned on "
        "edge, or pushed unturned into a pocket as far as it goes, a half disc leaves too little "
        "room for the main piece M. H1 must be turned -90 "
        "degrees, slid down and into the left pocket, H2 turned +90 degrees, slid up and into "
        "the right pocket; then M can drop down the channel to its target in the narrow lower "
        f"part. Arcs: {segments} segments per full circle; {clearance:g} to spare around a half "
        "disc in its pocket."
    )
    return _doc(
        "half-discs",
        description,
        _rect(0.0, 0.0, 2 * cx, y_top),
        [{"id": "L", "polygon": side(-1.0)}, {"id": "R", "polygon": side(1.0)}],
        pieces,
        [{"piece": "M", "anchor": _pt(cx, 0.5 + mh / 2)}],
        rotation_step,
    )


# --------------------------------------------------------------------------- Figure 6.1


def _spiral_corners(pitch: float) -> list[Point]:
    """The corners of the spiral's centre line, clockwise inwards, centred on (0, 0)."""
    a, p = 2 * pitch, pitch
    return [(a, a), (a, -a), (-a, -a), (-a, p), (p, p), (p, -p), (-p, -p), (-p, 0.0)]


def spiral(
    corridor: float = 1.0,
    bar_length: float = 1.6,
    bar_width: float = 0.4,
    room: float = 2.0,
    pitch: float = 2.5,
    rotation_step: float = 1.0,
) -> Document:
    """Figure 6.1 of the thesis (``endlessRot``): a bar that turns 720° through a spiral.

    The border is a rectangular spiral corridor (``corridor`` wide, its centre lines
    ``pitch`` apart) that winds clockwise inwards in eight straight runs; at each of
    its eight corners it widens into a square room of side ``room``.  The main piece
    ``M`` is a bar ``bar_length`` × ``bar_width`` (anchor at its centre) that starts
    outside, at the top left, and whose target is the centre of the spiral, lying as
    it started.  The bar is longer than the corridor is wide, so it cannot leave a
    run without turning; it turns about its centre in the corner rooms, −90° at
    each, 720° in all, back to its start angle.
    """
    if bar_length <= corridor:
        raise ValueError("the bar must be longer than the corridor is wide")
    if math.hypot(bar_length, bar_width) >= room:
        raise ValueError("the bar must be able to turn inside a corner room")
    if room + corridor >= 2 * pitch:
        raise ValueError("the rooms and corridors of neighbouring turns would merge")
    corners = _spiral_corners(pitch)
    a = 2 * pitch
    hc, hs = corridor / 2, room / 2
    start_x = -a - pitch + 0.2 + bar_length / 2
    entry = (-a - pitch + hc, a)
    end_x = bar_length / 2 + 0.2 - hc
    rects = [(x - hs, y - hs, x + hs, y + hs) for x, y in corners]
    path = [entry, *corners, (end_x, 0.0)]
    for (xa, ya), (xb, yb) in itertools.pairwise(path):
        rects.append((min(xa, xb) - hc, min(ya, yb) - hc, max(xa, xb) + hc, max(ya, yb) + hc))
    # shift so that every coordinate is positive
    dx, dy = a + pitch + 0.5, a + hs + 0.5
    outline = union_outline([(x0 + dx, y0 + dy, x1 + dx, y1 + dy) for x0, y0, x1, y1 in rects])
    hl, hw = bar_length / 2, bar_width / 2
    sx, sy = start_x + dx, a + dy
    description = (
        "Figure 6.1 of the thesis (endlessRot, section 6.1.1 Rotation Steps): a main piece that "
        "must turn more than 360 degrees. The border is a rectangular spiral corridor, "
        f"{corridor:g} wide, winding clockwise inwards in eight runs, with a square room "
        f"({room:g} x {room:g}) at each of its eight corners. The main piece M, a "
        f"{bar_length:g} x {bar_width:g} bar that slides along x and y and rotates about its "
        "centre, starts outside the spiral at the top left; its target is the centre of the "
        "spiral, lying as it started. The bar is longer than the corridor is wide, so it must "
        "turn in every corner room: -90 degrees eight times, 720 degrees in all, which a solver "
        "has to allow although the collision sets at angles a and a+360 are the same."
    )
    return _doc(
        "spiral",
        description,
        [_pt(x, y) for x, y in outline],
        [],
        [
            {
                "id": "M",
                "role": "main",
                "polygon": _rect(sx - hl, sy - hw, sx + hl, sy + hw),
                "anchor": _pt(sx, sy),
                "moves": ["x", "y", "rotate"],
            }
        ],
        [{"piece": "M", "anchor": _pt(dx, dy), "angle": 0}],
        rotation_step,
    )


def _spiral_solution(pitch: float = 2.5, bar_length: float = 1.6) -> list[str]:
    a = 2 * pitch
    x, y = -a - pitch + 0.2 + bar_length / 2, a
    moves = []
    for cx, cy in [*_spiral_corners(pitch), (0.0, 0.0)]:
        if cx != x:
            moves.append(f"M {'+' if cx > x else '-'}x {abs(cx - x):g}")
        else:
            moves.append(f"M {'+' if cy > y else '-'}y {abs(cy - y):g}")
        x, y = cx, cy
        moves.append("M rot -90")
    return moves[:-1]


# --------------------------------------------------------------------------- the set


def showcase_riddles(segments: int = DEFAULT_SEGMENTS) -> dict[str, Document]:
    """Every showcase riddle by its bundled name (``group/name``), built with ``segments``."""
    builders: dict[str, Callable[[], Document]] = {
        "intro/rings": lambda: rings(segments=segments),
        "intro/boxes": boxes,
        "intro/half-discs": lambda: half_discs(segments=segments),
        "discussion/spiral": spiral,
    }
    return {name: build() for name, build in builders.items()}


#: a solution by hand for each riddle built with the default parameters (any ``segments``)
HAND_SOLUTIONS: dict[str, Sequence[str]] = {
    "intro/rings": ("R1 rot +90", "R2 rot -90", "M -y 5"),
    "intro/boxes": (
        "B +x 4",
        "E -y 5",
        "D +x 3.5",
        "D +y 6",
        "D +x 4",
        "M -y 17",
        "M -x 7",
    ),
    "intro/half-discs": (
        "H1 rot -90",
        "H1 -y 3.6",
        "H1 -x 1.6",
        "H2 rot +90",
        "H2 +y 2.8",
        "H2 +x 1.6",
        "M -y 16.1",
    ),
    "discussion/spiral": tuple(_spiral_solution()),
}
