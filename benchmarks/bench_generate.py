"""Generation: time per riddle for each family, jobs side by side, and the Rush Hour cluster explorer.

Run: ``python benchmarks/bench_generate.py`` (some minutes: hard Rush Hour boards
take many whole-cluster explorations each); ``--rush-count``, ``--rush-min-moves``,
``--jobs``, ``--sliding-count``, ``--polygons-count``, ``--runs`` shorten or
lengthen it.

Timed, wall seconds on this machine (shared: the load is written beside the figures):

* **explorer**: the whole cluster of a Rush Hour board, with every position's
  distance to the exit, by :func:`displace.lattice.rush_hour_cluster.rush_hour_cluster`
  compiled (numba, :mod:`displace.lattice.rush_hour_kernel`) and in pure Python
  (bit masks and dicts), and by the lattice engine
  (``explore(compile_board(rush_hour_riddle(b)))``, compiling included); median
  of ``--runs``; all three must agree on the cluster's size and radius.
  ``python/compiled`` and ``engine/compiled`` above 1: the compiled passes are faster.
* **generate**: ``displace.generate.families.generate(FAMILY, count=N, seed=S, ...)``
  as ``displace generate`` runs it (search, the lattice check, the verifier),
  each riddle timed from the previous one; the median, the total and the
  riddles' optimal counts.  rush-hour runs once per ``--jobs`` value, the files
  of every run compared byte for byte (the same seed must give the same riddles
  whatever the jobs); ``jobs 1 / jobs N`` is the ratio of the totals.  Then
  ``--python-count`` boards with the pure-Python explorer (``DISPLACE_PURE_PYTHON=1``),
  jobs 1, whose files must be the first ones of the compiled runs.

Results: printed, and written to ``benchmarks/results/generation-time-per-family.{txt,json}``
with the machine, its load and the command's arguments.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from displace.bench.machine import machine_info
from displace.generate.families import generate
from displace.generate.rush_hour import _rated
from displace.lattice import compile_board, explore, rush_hour_riddle
from displace.lattice.rush_hour_cluster import rush_hour_cluster
from displace.lattice.rush_hour_kernel import PURE_PYTHON_ENV, kernel
from displace.riddle.io import dumps

RESULTS = Path(__file__).resolve().parent / "results"
STEM = "generation-time-per-family"

#: boards for the explorer: the hardest of the database without and with walls, and smaller ones
BOARDS = [
    "GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo",
    "IBBxooIooLDDJAALooJoKEEMFFKooMGGHHHM",
    "BBBCCJoooxoJAAHooKGoHEEKGFFIoKoooIoo",
    "ooBoooooBoooAABooooooooooooooooooooo",
]


def _timed(f, runs: int) -> tuple[list[float], object]:
    out = None
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return times, out


class _Explorer:
    """Within it, ``rush_hour_cluster`` runs compiled or in pure Python (and so do pool processes)."""

    def __init__(self, compiled: bool) -> None:
        self.compiled = compiled

    def __enter__(self) -> None:
        self.before = os.environ.get(PURE_PYTHON_ENV)
        os.environ[PURE_PYTHON_ENV] = "0" if self.compiled else "1"
        kernel.cache_clear()
        if self.compiled and kernel() is None:
            raise SystemExit("numba is not installed: pip install -e '.[fast]'")

    def __exit__(self, *exc: object) -> None:
        if self.before is None:
            os.environ.pop(PURE_PYTHON_ENV, None)
        else:
            os.environ[PURE_PYTHON_ENV] = self.before
        kernel.cache_clear()


def explorer_rows(runs: int) -> list[dict]:
    with _Explorer(compiled=True):
        rush_hour_cluster(BOARDS[-1])  # compiled (or loaded from numba's cache) before timing
    rows = []
    for board in BOARDS:
        with _Explorer(compiled=True):
            t_comp, mine = _timed(lambda b=board: rush_hour_cluster(b), runs)
        with _Explorer(compiled=False):
            t_py, slow = _timed(lambda b=board: rush_hour_cluster(b), runs)
        t_engine, theirs = _timed(lambda b=board: explore(compile_board(rush_hour_riddle(b))), runs)
        assert mine is not None and slow is not None, board
        assert (mine.size, mine.radius) == (slow.size, slow.radius), board
        assert (mine.size, mine.radius) == (len(theirs.states), theirs.radius), board
        c, p, e = (statistics.median(t) for t in (t_comp, t_py, t_engine))
        rows.append({
            "board": board, "positions": mine.size, "radius": mine.radius,
            "compiled_s": f"{c:.5f}", "python_s": f"{p:.4f}", "engine_s": f"{e:.4f}",
            "python/compiled": f"{p / c:.1f}×", "engine/compiled": f"{e / c:.1f}×",
            "compiled_per_s": round(mine.size / c), "python_per_s": round(mine.size / p),
        })
    return rows


def generation(
    family: str, count: int, seed: int, least: int | None, jobs: int, explorer: str = "—"
) -> dict:
    _rated.cache_clear()  # each run starts cold (a pool's processes inherit this one's ratings)
    files = []
    per = []
    moves = []
    t0 = last = time.perf_counter()
    for g in generate(family, count=count, seed=seed, min_moves=least, jobs=jobs):
        now = time.perf_counter()
        per.append(now - last)
        last = now
        moves.append(g.moves)
        files.append(dumps(g.riddle) + g.solution.dumps())
    total = time.perf_counter() - t0
    return {
        "family": family, "explorer": explorer, "count": count, "seed": seed, "min_moves": least,
        "jobs": jobs,
        "total_s": round(total, 1), "median_per_riddle_s": round(statistics.median(per), 2),
        "max_per_riddle_s": round(max(per), 2), "moves": moves, "files": files,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs of each explorer per board")
    ap.add_argument("--rush-count", type=int, default=5)
    ap.add_argument("--rush-min-moves", type=int, default=30)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", default="1,2", help="comma-separated jobs values for rush-hour")
    ap.add_argument("--python-count", type=int, default=1,
                    help="rush-hour boards with the pure-Python explorer (0: none)")
    ap.add_argument("--sliding-count", type=int, default=2)
    ap.add_argument("--sliding-min-moves", type=int, default=30)
    ap.add_argument("--polygons-count", type=int, default=2)
    ap.add_argument("--polygons-min-moves", type=int, default=5)
    ap.add_argument("--no-save", action="store_true", help="do not write benchmarks/results/")
    args = ap.parse_args(argv)

    explorer = explorer_rows(args.runs)
    with _Explorer(compiled=True):
        runs = [generation("rush-hour", args.rush_count, args.seed, args.rush_min_moves, int(j),
                           explorer="compiled") for j in args.jobs.split(",")]
    same = all(r["files"] == runs[0]["files"] for r in runs)
    assert same, "the same seed gave other riddles with other jobs"
    if args.python_count:
        with _Explorer(compiled=False):
            slow = generation("rush-hour", args.python_count, args.seed, args.rush_min_moves, 1,
                              explorer="python")
        assert slow["files"] == runs[0]["files"][: args.python_count], "python gave other riddles"
        runs.append(slow)
    if args.sliding_count:
        runs.append(generation("sliding", args.sliding_count, args.seed, args.sliding_min_moves, 1))
    if args.polygons_count:
        runs.append(generation("polygons", args.polygons_count, args.seed, args.polygons_min_moves, 1))

    lines = [f"Rush Hour clusters: seconds per whole cluster, median of {args.runs} (compiled and "
             "python: lattice.rush_hour_cluster with and without numba; engine: "
             "lattice.search.explore, compiling included)"]
    cols = ["board", "positions", "radius", "compiled_s", "python_s", "engine_s",
            "python/compiled", "engine/compiled", "compiled_per_s", "python_per_s"]
    widths = [max(len(c), *(len(str(r[c])) for r in explorer)) for c in cols]
    lines.append("  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True)))
    lines += ["  ".join(str(r[c]).ljust(w) for c, w in zip(cols, widths, strict=True)) for r in explorer]
    lines.append("")
    lines.append("Generation: wall seconds, each riddle timed from the one before (search, lattice "
                 "check, verifier)")
    gcols = ["family", "explorer", "count", "min_moves", "jobs", "total_s",
             "median_per_riddle_s", "max_per_riddle_s", "moves"]
    base = runs[0]["total_s"]
    shown = [{**r, "moves": " ".join(map(str, r["moves"]))} for r in runs]
    for r in shown:
        compared = r["family"] == "rush-hour" and r["explorer"] == "compiled"
        r["jobs 1 / jobs N"] = f"{base / r['total_s']:.2f}×" if compared else "—"
    gcols.append("jobs 1 / jobs N")
    widths = [max(len(c), *(len(str(r[c])) for r in shown)) for c in gcols]
    lines.append("  ".join(c.ljust(w) for c, w in zip(gcols, widths, strict=True)))
    lines += ["  ".join(str(r[c]).ljust(w) for c, w in zip(gcols, widths, strict=True)) for r in shown]
    lines.append(f"rush-hour files identical across jobs {args.jobs}: {same}")
    info = machine_info()
    lines.append(f"machine: {info['cpu']}, {info['cores']} cores, load {info['load_average']} "
                 "(shared with other sessions: rough figures)")
    lines.append("command: python benchmarks/bench_generate.py " + " ".join(argv or sys.argv[1:]))
    text = "\n".join(lines)
    print(text)
    if not args.no_save:
        RESULTS.mkdir(exist_ok=True)
        (RESULTS / f"{STEM}.txt").write_text(text + "\n", encoding="utf-8")
        doc = {"machine": info, "arguments": vars(args), "explorer": explorer,
               "generation": [{k: v for k, v in r.items() if k != "files"} for r in runs]}
        (RESULTS / f"{STEM}.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
