"""Sliding-block puzzles: the lattice engine against the generic breadth-first search, in one run.

Run: ``python benchmarks/bench_sliding_blocks.py`` (about five minutes: the generic
searches take seconds each, the Rush Hour sample a few minutes);
``--runs``, ``--before-runs``, ``--no-before`` and ``--positions`` shorten it.

Timed: ``stats.seconds`` of ``Auto(riddle).solve(...)`` (the solver's own clock,
as issue 14 measures; for the engine it includes compiling the board).  *Before*
is the generic path auto took until now for the same question: best-first
breadth-first search over pose tuples with the sliding-block generator
(``planner.solve_graph(planner.complete, search="bfs")``); ``path`` and ``steps``
had no optimal search before.  The Rush Hour row solves every position of
``shared/data/rush-hour/rush-hour-sample.txt`` on one core: board string to
riddle, compile, breadth-first search, count compared with the database
(verification not included), and reports positions per second.

Results: printed, and written to ``benchmarks/results/sliding-blocks.{txt,json}``
with the machine, its load and the versions.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from displace.bench.machine import machine_info
from displace.bench.reference import RUSH_HOUR_SAMPLE, shared_path
from displace.lattice import compile_board, parse_line, rush_hour_riddle, solve, tile_riddle
from displace.planners.auto import Auto
from displace.riddle.io import load as load_riddle
from displace.riddle.riddle import Riddle

RESULTS = Path(__file__).resolve().parent / "results"


@dataclass(frozen=True)
class Case:
    label: str
    riddle: Callable[[], Riddle]
    metric: str
    goal: float | None  # seconds (issue 14), None where the issue sets none
    answer: str  # what the answer must be


CASES = [
    Case("puzzles/klotski", lambda: load_riddle("puzzles/klotski"), "moves", 0.3, "90"),
    Case("puzzles/klotski", lambda: load_riddle("puzzles/klotski"), "path", None, "81"),
    Case("puzzles/klotski", lambda: load_riddle("puzzles/klotski"), "steps", None, "116"),
    Case("8-puzzle 867254301 (hardest)", lambda: tile_riddle("867254301"), "moves", 2.0, "31"),
    Case(
        "8-puzzle 213456780 (unsolvable)",
        lambda: tile_riddle("213456780"),
        "moves",
        2.0,
        "unsolvable",
    ),
]


def _answer(sol) -> str:
    return str(sol.stats.get("cost", len(sol.moves))) if sol.status == "solved" else sol.status


def after(case: Case) -> tuple[float, str]:
    sol = Auto(case.riddle()).solve(search="bfs", metric=case.metric)
    return sol.stats.seconds, _answer(sol)


def before(case: Case) -> tuple[float, str] | None:
    if case.metric != "moves":
        return None
    planner = Auto(case.riddle())
    sol = planner.solve_graph(planner.complete, search="bfs")
    return sol.stats.seconds, _answer(sol)


def spread(times: list[float]) -> str:
    if not times:
        return "—"
    return f"{statistics.median(times):.3f} ({min(times):.3f}–{max(times):.3f})"


def rush_hour_sample(path: Path, limit: int | None) -> dict:
    lines = path.read_text(encoding="ascii").splitlines()[:limit]
    mismatches = 0
    t0 = time.perf_counter()
    for line in lines:
        pos = parse_line(line)
        res = solve(compile_board(rush_hour_riddle(pos.board)))
        mismatches += res.cost != pos.moves
    seconds = time.perf_counter() - t0
    return {
        "positions": len(lines),
        "seconds": round(seconds, 2),
        "per_second": round(len(lines) / seconds, 1),
        "mismatches": mismatches,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs of the engine per case")
    ap.add_argument("--before-runs", type=int, default=3, help="runs of the generic search")
    ap.add_argument("--no-before", action="store_true", help="skip the generic searches")
    ap.add_argument("--positions", type=int, default=None, help="Rush Hour positions (all)")
    ap.add_argument("--no-save", action="store_true", help="do not write benchmarks/results/")
    args = ap.parse_args(argv)

    Auto(load_riddle("puzzles/pennant")).solve()  # warm-up: first calls are not the engine's
    rows = []
    for case in CASES:
        new = [after(case) for _ in range(args.runs)]
        old = [] if args.no_before else [before(case) for _ in range(args.before_runs)]
        old = [o for o in old if o is not None]
        answers = {a for _, a in new} | {a for _, a in old}
        assert answers == {case.answer}, (case.label, case.metric, answers)
        t_new = [t for t, _ in new]
        t_old = [t for t, _ in old]
        med_new = statistics.median(t_new)
        rows.append(
            {
                "riddle": case.label,
                "metric": case.metric,
                "answer": case.answer,
                "before": spread(t_old),
                "after": spread(t_new),
                "goal": "—" if case.goal is None else f"≤ {case.goal:g}",
                "before/after": f"{statistics.median(t_old) / med_new:.0f}×" if t_old else "—",
                "goal/after": "—" if case.goal is None else f"{case.goal / med_new:.1f}×",
                "before_s": t_old,
                "after_s": t_new,
            }
        )
    cols = ["riddle", "metric", "answer", "before", "after", "goal", "before/after", "goal/after"]
    widths = [max(len(c), *(len(str(r[c])) for r in rows)) for c in cols]
    lines = [
        "Sliding-block puzzles: seconds (stats.seconds of auto + bfs), median (min–max)",
        f"runs: after {args.runs}, before {0 if args.no_before else args.before_runs}",
        "  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True)),
    ]
    lines += [
        "  ".join(str(r[c]).ljust(w) for c, w in zip(cols, widths, strict=True)) for r in rows
    ]
    sample = shared_path(*RUSH_HOUR_SAMPLE)
    rush = None
    if sample is not None:
        rush = rush_hour_sample(sample, args.positions)
        lines.append(
            f"Rush Hour sample: {rush['positions']} positions in {rush['seconds']} s on one core, "
            f"{rush['per_second']} positions/s (goal ≥ 15/s: 18,053 in 10 min on 2 cores), "
            f"{rush['mismatches']} mismatches"
        )
    info = machine_info()
    lines.append(
        f"machine: {info['cpu']}, {info['cores']} cores, load {info['load_average']} (shared)"
    )
    text = "\n".join(lines)
    print(text)
    if not args.no_save:
        RESULTS.mkdir(exist_ok=True)
        (RESULTS / "sliding-blocks.txt").write_text(text + "\n", encoding="utf-8")
        doc = {"machine": info, "cases": rows, "rush_hour": rush}
        (RESULTS / "sliding-blocks.json").write_text(
            json.dumps(doc, indent=1) + "\n", encoding="utf-8"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
