"""Generate the picture gallery in docs/img/gallery/ and print how long each item took.

    .venv/bin/python scripts/make_gallery.py [--out docs/img/gallery] [--width 640]

Items: an animation of thesis/obstacles-8 solved by the auto planner (GIF), a
picture of that solution, the cells of its main piece (Figure 3.1), the
C-obstacles of its main piece with their ghost planes (Figures 2.x, 5.6), the
states pList's search expanded on thesis/obstacles-2, and an animation of each of
the thesis's four showcase riddles (Figures 1.1 and 6.1) solved by auto.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from pathlib import Path

from displace import solve
from displace.render.animate import write_animation
from displace.render.diagrams import cells_drawing, cobstacle_drawing, record_search, search_drawing
from displace.render.output import write_picture
from displace.render.picture import solution_drawing
from displace.riddle.io import load

ROOT = Path(__file__).resolve().parents[1]


def timed(label: str, job: Callable[[], str]) -> None:
    t0 = time.perf_counter()
    detail = job()
    print(f"{label:<34} {time.perf_counter() - t0:6.2f} s  {detail}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs/img/gallery")
    ap.add_argument("--width", type=int, default=640)
    args = ap.parse_args()
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    riddle = load("thesis/obstacles-8")
    holder: dict = {}

    def solve8() -> str:
        holder["sol"] = sol = solve(riddle, planner="auto")
        return f"{sol.status}, {len(sol.moves)} moves: " + "; ".join(map(str, sol.moves))

    def animation() -> str:
        path = out / "obstacles-8-solution.gif"
        n = write_animation(
            path, riddle, holder["sol"], width=args.width, fps=20, seconds_per_move=1
        )
        return f"{path.relative_to(ROOT)} ({n} frames)"

    def picture() -> str:
        path = out / "obstacles-8-solution.png"
        write_picture(solution_drawing(riddle, holder["sol"]), path, width=args.width)
        return str(path.relative_to(ROOT))

    def cells() -> str:
        path = out / "obstacles-8-cells.png"
        drawing = cells_drawing(riddle, piece="M")
        write_picture(drawing, path, width=args.width)
        return f"{path.relative_to(ROOT)} ({drawing.caption})"

    def cobstacle() -> str:
        path = out / "obstacles-8-cobstacle-M.png"
        write_picture(cobstacle_drawing(riddle, piece="M"), path, width=args.width)
        return str(path.relative_to(ROOT))

    def search() -> str:
        r2 = load("thesis/obstacles-2")
        sol, seen = record_search(r2, "plist")
        path = out / "obstacles-2-search-plist.png"
        write_picture(search_drawing(r2, seen, sol, colour_by="order"), path, width=args.width)
        return f"{path.relative_to(ROOT)} ({len(seen)} expansions, {sol.status})"

    def showcase(name: str) -> Callable[[], str]:
        def job() -> str:
            r = load(name)
            sol = solve(r, planner="auto")
            path = out / f"{name.replace('/', '-')}-solution.gif"
            n = write_animation(
                path, r, sol, width=args.width // 2, fps=10, seconds_per_move=0.6, hold=1.5
            )
            return f"{sol.status}, {len(sol.moves)} moves; {path.relative_to(ROOT)} ({n} frames)"

        return job

    timed("solve obstacles-8 (auto)", solve8)
    timed("animation (GIF)", animation)
    timed("solution picture", picture)
    timed("cells of M", cells)
    timed("C-obstacles of M", cobstacle)
    timed("search of plist on obstacles-2", search)
    for name in ("intro/rings", "intro/boxes", "intro/half-discs", "discussion/spiral"):
        timed(f"{name} solved and animated", showcase(name))


if __name__ == "__main__":
    main()
