"""Write the bundled riddles of one piece in continuous space: ``src/displace/riddle/bundled/continuous/``.

Solvable ones, where one piece must find its own way (a fixed menu of stops does
not reach it):

* ``piano-corridor``: a 3.4 x 0.4 bar turns the corner of an L-shaped corridor 2
  wide; the whole quarter turn is free only from a window of about 0.09 x 0.09
  anchor positions in the corner (the turning disc's reach, 1.7117, plus the
  bar's half width 0.2, leaves 2 - 0.2 - 1.7117 = 0.088 each way), reached by
  stopping a slide where nothing touches.
* ``couch-door``: a U-shaped couch, standing across the room, turns to pass a door
  narrower than its length and turns back on the other side.
* ``recess-turn``: an arrow-shaped bar in a corridor 0.6 high must point the
  other way; the only place it can turn round is a square recess above the
  corridor.

Impossible ones, each answered by a proof of :mod:`displace.cspace.proofs`:

* ``boxed-in-square``: a square inside a closed ring of walls, its target
  outside (``disc-relaxation``).
* ``target-in-wall``: the target of a square lies inside a wall at every angle
  (``blocked-target``).
* ``bar-behind-gap``: a bar that cannot turn lies below a wall whose gap is
  narrower than the bar is long; its target is above (``translation-only``).
* ``square-too-wide``: a 2 x 2 square that may turn must pass a gap 1.5 wide
  (``disc-relaxation``: the disc it contains at every angle is 2 across).

Usage::

    python scripts/build_continuous_riddles.py [--out DIR]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from displace.riddle.io import dumps, loads

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src" / "displace" / "riddle" / "bundled"


def _box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def _riddle(name: str, description: str, border, walls, pieces, targets) -> dict[str, Any]:
    return {
        "format": "displace-riddle/1",
        "name": name,
        "description": description,
        "border": border,
        "walls": [{"id": f"W{k + 1}", "polygon": w} for k, w in enumerate(walls)],
        "pieces": pieces,
        "targets": targets,
        "rotation_step": 1,
        "tolerance": 1e-06,
    }


def _piece(
    pid: str, polygon, anchor, moves, role: str = "main", angle: float = 0.0
) -> dict[str, Any]:
    return {
        "id": pid,
        "role": role,
        "polygon": polygon,
        "anchor": anchor,
        "angle": angle,
        "moves": moves,
    }


def riddles() -> dict[str, dict[str, Any]]:
    """The riddle documents by bundled name."""
    out: dict[str, dict[str, Any]] = {}
    out["continuous/piano-corridor"] = _riddle(
        "piano-corridor",
        "A 3.4 x 0.4 bar must turn the corner of an L-shaped corridor 2 wide. The whole quarter "
        "turn is free only from a window of about 0.09 x 0.09 anchor positions in the corner, "
        "which a slide must stop in where nothing touches.",
        [[0, 0], [8, 0], [8, 8], [6, 8], [6, 2], [0, 2]],
        [],
        [_piece("M", _box(0.3, 0.8, 3.7, 1.2), [2.0, 1.0], ["xy", "rotate"])],
        [{"piece": "M", "anchor": [7.0, 6.0], "angle": 90}],
    )
    couch = [[0, 0], [2.4, 0], [2.4, 0.9], [2.1, 0.9], [2.1, 0.3], [0.3, 0.3], [0.3, 0.9], [0, 0.9]]
    # standing across the left room: turned by 90 about its anchor (1.2, 0.45) moved to (2, 3)
    standing = [[2.45 - y, 1.8 + x] for x, y in couch]
    out["continuous/couch-door"] = _riddle(
        "couch-door",
        "A U-shaped couch, 2.4 long and 0.9 deep, stands across the left room; the door in the "
        "wall is 1.1 wide. It must turn to pass the door lengthwise and turn back in the right room.",
        _box(0, 0, 10, 6),
        [_box(4.9, 0, 5.1, 2.45), _box(4.9, 3.55, 5.1, 6)],
        [_piece("M", standing, [2.0, 3.0], ["xy", "rotate"], angle=90.0)],
        [{"piece": "M", "anchor": [8.0, 3.0], "angle": 90}],
    )
    arrow = [[0.3, 0.1], [3.3, 0.1], [3.7, 0.3], [3.3, 0.5], [0.3, 0.5]]
    out["continuous/recess-turn"] = _riddle(
        "recess-turn",
        "An arrow-shaped bar 3.4 long lies in a corridor 0.6 high and must point the other way. "
        "It can only turn round in the square recess above the corridor.",
        [[0, 0], [12, 0], [12, 0.6], [7.6, 0.6], [7.6, 4.2], [4, 4.2], [4, 0.6], [0, 0.6]],
        [],
        [_piece("M", arrow, [2.0, 0.3], ["xy", "rotate"])],
        [{"piece": "M", "anchor": [2.0, 0.3], "angle": 180}],
    )
    out["continuous/boxed-in-square"] = _riddle(
        "boxed-in-square",
        "A square is boxed in by a closed ring of walls; its target lies outside. Impossible: "
        "the disc it contains at every angle cannot leave the ring.",
        _box(0, 0, 10, 10),
        [_box(1.5, 1.5, 4.5, 2), _box(4, 2, 4.5, 4.5), _box(1.5, 4, 4, 4.5), _box(1.5, 2, 2, 4)],
        [_piece("M", _box(2.5, 2.5, 3.5, 3.5), [3.0, 3.0], ["xy", "rotate"])],
        [{"piece": "M", "anchor": [8.0, 8.0]}],
    )
    out["continuous/target-in-wall"] = _riddle(
        "target-in-wall",
        "The target of a square lies inside a wall: at every angle the square would overlap it.",
        _box(0, 0, 10, 10),
        [_box(6, 6, 9, 9)],
        [_piece("M", _box(1, 1, 2, 2), [1.5, 1.5], ["xy", "rotate"])],
        [{"piece": "M", "anchor": [7.5, 7.5]}],
    )
    out["continuous/bar-behind-gap"] = _riddle(
        "bar-behind-gap",
        "A 2 x 0.5 bar that cannot turn lies below a wall with a gap 1 wide; its target is above.",
        _box(0, 0, 10, 10),
        [_box(0, 5, 4.5, 5.5), _box(5.5, 5, 10, 5.5)],
        [_piece("M", _box(4, 1.75, 6, 2.25), [5.0, 2.0], ["xy"])],
        [{"piece": "M", "anchor": [5.0, 8.0], "angle": 0}],
    )
    out["continuous/square-too-wide"] = _riddle(
        "square-too-wide",
        "A 2 x 2 square may turn but must pass a gap 1.5 wide: at no angle is it narrower than 2.",
        _box(0, 0, 10, 10),
        [_box(0, 5, 4.25, 5.5), _box(5.75, 5, 10, 5.5)],
        [_piece("M", _box(4, 1, 6, 3), [5.0, 2.0], ["xy", "rotate"])],
        [{"piece": "M", "anchor": [5.0, 8.0]}],
    )
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=OUT, help="the riddle library folder")
    args = ap.parse_args(argv)
    for name, doc in riddles().items():
        text = dumps(loads(json.dumps(doc)))  # raises listing every error
        path = args.out / f"{name}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path.relative_to(args.out.parent) if args.out == OUT else path}")


if __name__ == "__main__":
    main()
