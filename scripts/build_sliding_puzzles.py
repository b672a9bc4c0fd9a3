"""Write the bundled sliding-block puzzles ``src/displace/riddle/bundled/puzzles/*.json``.

Each puzzle is drawn as a text grid (top row first, one character per unit cell):
a letter is a piece (all its cells form one rectangle), ``.`` is empty, ``x`` is a
fixed 1×1 wall.  Cell ``(column c, row r)`` becomes the unit square
``[c, c+1] × [H-1-r, H-r]`` (y points up).  Pieces are rectangles whose anchor
is their lower-left corner, so every pose and target lies on the unit lattice (a centre
anchor would put targets on half cells, and the lattice stops would halve); nothing
rotates (``rotation_step`` is irrelevant).

The move counts quoted in the descriptions are the published minima; the tests
(``tests/planners/test_sliding_blocks.py``) reproduce them by breadth-first search.

Usage::

    python scripts/build_sliding_puzzles.py
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

from displace.riddle.io import dumps, loads

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src" / "displace" / "riddle" / "bundled" / "puzzles"


@dataclass
class Puzzle:
    name: str
    description: str
    grid: list[str]
    main: str  # the grid letter of the main piece
    target: tuple[int, int]  # lower-left cell (column, row from the top) of the main piece's goal
    ids: dict[str, str] = field(default_factory=dict)  # grid letter -> piece id (default: itself)
    moves: str = "free"  # "free": every piece ["x","y"]; "axis": along its long side only


def _cells(grid: list[str]) -> dict[str, list[tuple[int, int]]]:
    width = len(grid[0])
    if any(len(row) != width for row in grid):
        raise ValueError("ragged grid")
    cells: dict[str, list[tuple[int, int]]] = {}
    for r, row in enumerate(grid):
        for c, ch in enumerate(row):
            if ch != ".":
                cells.setdefault(ch, []).append((c, r))
    return cells


def _box(name: str, cells: list[tuple[int, int]], height: int) -> tuple[int, int, int, int]:
    """``(x0, y0, x1, y1)`` of a letter's cells, which must fill a rectangle."""
    cs = [c for c, _ in cells]
    rs = [r for _, r in cells]
    c0, c1, r0, r1 = min(cs), max(cs) + 1, min(rs), max(rs) + 1
    if len(cells) != (c1 - c0) * (r1 - r0):
        raise ValueError(f"{name}: cells do not form a rectangle")
    return c0, height - r1, c1, height - r0


def _square(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def build(p: Puzzle) -> str:
    height, width = len(p.grid), len(p.grid[0])
    cells = _cells(p.grid)
    walls, pieces = [], []
    n_walls = 0
    for ch in sorted(cells, key=lambda k: (k != p.main, k)):
        if ch == "x":
            for c, r in sorted(cells[ch]):
                n_walls += 1
                y = height - 1 - r
                walls.append({"id": f"W{n_walls}", "polygon": _square(c, y, c + 1, y + 1)})
            continue
        x0, y0, x1, y1 = _box(ch, cells[ch], height)
        if p.moves == "axis":
            if (x1 - x0) == (y1 - y0):
                raise ValueError(f"{ch}: a car must be longer one way")
            moves = ["x"] if (x1 - x0) > (y1 - y0) else ["y"]
        else:
            moves = ["x", "y"]
        pieces.append(
            {
                "id": p.ids.get(ch, ch),
                "role": "main" if ch == p.main else "obstacle",
                "polygon": _square(x0, y0, x1, y1),
                "anchor": [x0, y0],
                "angle": 0,
                "moves": moves,
            }
        )
    tc, tr = p.target  # lower-left cell, row counted from the top
    tx0, ty0 = tc, height - 1 - tr
    doc = {
        "format": "displace-riddle/1",
        "name": p.name,
        "description": p.description,
        "border": _square(0, 0, width, height),
        "walls": walls,
        "pieces": pieces,
        "targets": [{"piece": p.ids.get(p.main, p.main), "anchor": [tx0, ty0], "angle": 0}],
        "rotation_step": 90,
        "tolerance": 1e-6,
    }
    return dumps(loads(json.dumps(doc)))


def _fogleman(board: str) -> list[str]:
    """A 36-character board of Fogleman's database (``o`` empty, ``x`` wall) as a 6×6 grid."""
    if len(board) != 36:
        raise ValueError("a Rush Hour board has 36 cells")
    text = board.replace("o", ".")
    return [text[k : k + 6] for k in range(0, 36, 6)]


RUSH_NOTE = (
    ' Cars slide only along their own length (moves ["x"] or ["y"]); one slide of any length '
    "is one move, the metric of the published count. The exit is not a gap in the border: the "
    "target is the red car A at the exit position inside the 6×6 board (the two rightmost cells "
    "of its row), so the count includes the red car's last slide up to the exit. Piece ids are "
    "the letters of the database string, so its solutions read directly as moves."
)
FOGLEMAN = "Michael Fogleman, 'Solving Rush Hour, the Puzzle' (2018), https://www.michaelfogleman.com/rush/ and its database rush.txt"

PUZZLES = [
    Puzzle(
        name="klotski",
        description=(
            "Klotski in its standard layout ('Forget-me-not', 横刀立马 in Huarong Dao): a 4×5 box, "
            "the 2×2 main block M at the top centre, one horizontal 2×1 block H, four vertical "
            "1×2 blocks V1–V4, four 1×1 blocks S1–S4 and two empty cells; M must reach the exit "
            "at the bottom centre. Every block slides along x and y. Layout: the standard "
            "starting position as given in Wikipedia's 'Klotski' article and Winning Ways for "
            "your Mathematical Plays (Berlekamp, Conway, Guy, vol. 4, 2nd ed.). Minimum: 81 "
            "moves when a piece's whole (possibly bent) slide counts as one move (Wikipedia, "
            "'Klotski', citing the computer-verified count; Gardner, Scientific American, Feb. "
            "1964, gave 81), 116 in unit steps; in displace's metric — one straight slide of "
            "one piece, any length, is one move — the minimum is 90 (breadth-first search over "
            "every lattice stop, 25,955 positions with equal blocks merged; the tests reproduce 90, and the same search reproduces 81 in the other metric)."
        ),
        grid=["ABBC", "ABBC", "DEEF", "DGHF", "I..J"],
        main="B",
        target=(1, 4),
        ids={
            "B": "M",
            "A": "V1",
            "C": "V2",
            "D": "V3",
            "F": "V4",
            "E": "H",
            "G": "S1",
            "H": "S2",
            "I": "S3",
            "J": "S4",
        },
    ),
    Puzzle(
        name="pennant",
        description=(
            "The Pennant Puzzle (L. W. Hardy, patented 1912; also sold as 'Dad's Puzzler'): a "
            "4×5 box, the 2×2 main block M at the top left, four horizontal 2×1 blocks H1–H4, "
            "two vertical 1×2 blocks V1, V2, two 1×1 blocks S1, S2 and two empty cells; M must "
            "reach the bottom-left corner. Every block slides along x and y. Layout and "
            "minimum: GNOME Klotski's level 'Pennant Puzzle' (gnome-klotski, src/puzzle.vala) "
            "with its minimum of 59 moves, counting a piece's whole (possibly bent) slide as "
            "one move (also Gardner, Scientific American, Feb. 1964). In straight moves, the "
            "metric of displace's breadth-first search, the minimum is 62 (found here by "
            "exhaustive search; the tests check both 62 and 59)."
        ),
        grid=["MMaa", "MMbb", "cd..", "efgg", "efhh"],
        main="M",
        target=(0, 4),
        ids={
            "a": "H1",
            "b": "H2",
            "g": "H3",
            "h": "H4",
            "e": "V1",
            "f": "V2",
            "c": "S1",
            "d": "S2",
        },
    ),
    Puzzle(
        name="rush-hour-51",
        description=(
            "Rush Hour (Nob Yoshigahara; ThinkFun): the hardest wall-free 6×6 Rush Hour "
            "position found by an exhaustive search of every configuration, 51 moves: board "
            "GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo of " + FOGLEMAN + " (listed there as 51 "
            "moves, 4780 positions in its cluster)." + RUSH_NOTE
        ),
        grid=_fogleman("GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo"),
        main="A",
        target=(4, 2),
        moves="axis",
    ),
    Puzzle(
        name="rush-hour-walls-60",
        description=(
            "Rush Hour with fixed 1×1 walls (the ThinkFun edition with walls): the hardest "
            "such 6×6 position of an exhaustive search, 60 moves: board "
            "IBBxooIooLDDJAALooJoKEEMFFKooMGGHHHM of " + FOGLEMAN + " (listed there as 60 "
            "moves). The wall W1 is the cell marked x." + RUSH_NOTE
        ),
        grid=_fogleman("IBBxooIooLDDJAALooJoKEEMFFKooMGGHHHM"),
        main="A",
        target=(4, 2),
        moves="axis",
    ),
]


def main(argv: list[str]) -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    for p in PUZZLES:
        path = OUT / f"{p.name}.json"
        path.write_text(build(p), encoding="utf-8")
        print("wrote", path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
