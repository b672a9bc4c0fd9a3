"""The batch job on Rush Hour positions: rate per core and speed-up from 1 worker to N, side by side.

Runs the same positions (every k-th line of the sample, so every depth is in)
through :func:`displace.batch.run_batch` — ``displace batch --search bfs`` without
the progress bar — on each backend in turn, in one process run (the machine is
noisy: compare within one run), and prints wall time, positions per second,
per second per worker, the speed-up over one worker, and whether every count
matched the database.

    python benchmarks/bench_batch.py --positions 1000 --jobs 1,2 [--dask]

With ``--trees OLD_SRC NEW_SRC`` it compares instead what one position costs in
two source trees: each tree solves the positions in one interpreter of its own
(no pool), the way a batch worker does (:func:`displace.batch.work.solve_task`,
``--search bfs``), timed in CPU seconds per position, and split into the
lattice engine (compiling the board and searching), the verifier (replaying
the answer) and the rest (the board read into a riddle, the planner set up,
the answer assembled).  The positions are cut into ``--rounds`` slices and the
trees take turns slice by slice, so machine noise falls on both alike::

    git archive main src | tar -x -C /tmp/base
    python benchmarks/bench_batch.py --positions 1000 --trees /tmp/base/src src

The whole sample (18,053 positions) is ``displace batch
../shared/data/rush-hour/rush-hour-sample.txt --search bfs --jobs 2 --out FILE``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from displace.batch import (
    DaskCluster,
    InProcess,
    Options,
    ProcessPool,
    read_inputs,
    read_results,
    run_batch,
)
from displace.bench.reference import RUSH_HOUR_SAMPLE, shared_path


def _positions(sample: Path, count: int, folder: Path) -> Path:
    lines = sample.read_text(encoding="ascii").splitlines()
    step = max(len(lines) // count, 1)
    path = folder / "positions.txt"
    path.write_text("\n".join(lines[::step][:count]) + "\n", encoding="ascii")
    return path


#: runs in the child interpreter of one tree: every position of the file, CPU seconds each
CHILD = r"""
import json, sys, time
from displace.batch.tasks import Task
from displace.batch.work import Options, _import_solvers, solve_task
from displace.lattice.rush_hour import parse_line
from displace.planners.auto import Auto
from displace.verifier.checker import Verifier

spent = {"engine": 0.0, "verifier": 0.0}

def timed(cls, name, part):
    inner = getattr(cls, name)
    def wrapper(*args, **kw):
        t0 = time.process_time()
        try:
            return inner(*args, **kw)
        finally:
            spent[part] += time.process_time() - t0
    setattr(cls, name, wrapper)

timed(Auto, "_solve_on_lattice", "engine")
timed(Verifier, "solution", "verifier")
_import_solvers()
options = Options(search="bfs")
out = []
for line in open(PATH, encoding="ascii").read().splitlines():
    pos = parse_line(line)
    task = Task(id=pos.board, source=PATH, board=pos.board, expected=pos.moves)
    spent.update(engine=0.0, verifier=0.0)
    t0 = time.process_time()
    result = solve_task(task, options)
    total = time.process_time() - t0
    out.append([total, spent["engine"], spent["verifier"], bool(result.get("matched"))])
print(json.dumps(out))
"""


def _run_tree(src: Path, positions: Path) -> list[list]:
    code = f"import sys; sys.path.insert(0, {str(src)!r})\nPATH = {str(positions)!r}\n" + CHILD
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def compare_trees(old: Path, new: Path, positions: list[str], rounds: int, folder: Path) -> int:
    """Per-position CPU seconds in two trees, slice by slice in turn; medians and ratios."""
    step = -(-len(positions) // rounds)
    runs: dict[str, list[list]] = {"old": [], "new": []}
    for k in range(rounds):
        path = folder / f"slice-{k}.txt"
        path.write_text("\n".join(positions[k * step : (k + 1) * step]) + "\n", encoding="ascii")
        order = [("old", old), ("new", new)]
        for label, src in order if k % 2 == 0 else order[::-1]:
            runs[label].extend(_run_tree(src.resolve(), path))
        print(f"slice {k + 1}/{rounds} done", file=sys.stderr)
    print(
        f"{len(positions)} Rush Hour positions, bfs, one process per tree, CPU ms per position, "
        f"{platform.node()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}"
    )
    print(f"{'':22} {'old':>9} {'new':>9} {'old/new':>8}")
    columns = [("total", 0), ("engine", 1), ("verifier", 2)]
    rows = [(label, [r[i] for r in runs["old"]], [r[i] for r in runs["new"]]) for label, i in columns]
    rest = [[r[0] - r[1] - r[2] for r in runs[t]] for t in ("old", "new")]
    rows.append(("rest (set-up)", rest[0], rest[1]))
    for label, a, b in rows:
        for what, f in (("median", statistics.median), ("mean", statistics.fmean)):
            x, y = 1000 * f(a), 1000 * f(b)
            print(f"{label + ' ' + what:22} {x:9.2f} {y:9.2f} {x / y if y else float('inf'):7.2f}x")
    total = [sum(r[0] for r in runs[t]) for t in ("old", "new")]
    print(f"{'total CPU s':22} {total[0]:9.2f} {total[1]:9.2f} {total[0] / total[1]:7.2f}x")
    matched = [sum(r[3] for r in runs[t]) for t in ("old", "new")]
    print(f"{'matched':22} {matched[0]:>9} {matched[1]:>9}")
    return 0 if matched[1] == len(positions) else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--positions", type=int, default=1000)
    ap.add_argument("--jobs", default="1,2", help="worker counts to compare (1 = in this process)")
    ap.add_argument("--dask", action="store_true", help="also a LocalCluster of the largest count")
    ap.add_argument(
        "--sample", type=Path, default=shared_path(*RUSH_HOUR_SAMPLE),
        help="the Rush Hour sample (default: shared/data/rush-hour beside the repository)",
    )  # fmt: skip
    ap.add_argument(
        "--trees", nargs=2, type=Path, metavar=("OLD_SRC", "NEW_SRC"),
        help="compare the CPU cost of one position in two source trees instead",
    )  # fmt: skip
    ap.add_argument("--rounds", type=int, default=4, help="slices the trees take turns on")
    args = ap.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-batch-"))
    if args.trees:
        lines = _positions(args.sample, args.positions, folder).read_text(encoding="ascii")
        return compare_trees(*args.trees, lines.splitlines(), args.rounds, folder)
    tasks, problems = read_inputs([str(_positions(args.sample, args.positions, folder))])
    assert not problems, problems
    jobs = [int(j) for j in args.jobs.split(",")]
    runs: list[tuple[str, int, object]] = [
        (f"jobs {j}", j, (lambda j=j: InProcess() if j == 1 else ProcessPool(j))) for j in jobs
    ]
    if args.dask:
        runs.append(
            (f"dask local {max(jobs)}", max(jobs), lambda: DaskCluster("local", jobs=max(jobs)))
        )
    print(
        f"{len(tasks)} Rush Hour positions, bfs, {platform.node()}, {os.cpu_count()} cores, "
        f"load {os.getloadavg()[0]:.1f}, python {sys.version.split()[0]}"
    )
    print(
        f"{'backend':<14} {'wall s':>8} {'pos/s':>8} {'pos/s/worker':>13} {'speed-up':>9}    matched  same lines"
    )
    base = None
    first: dict[str, dict] | None = None
    for k, (label, workers, make) in enumerate(runs):
        with make() as backend:  # type: ignore[operator]
            t0 = time.perf_counter()
            run = run_batch(tasks, Options(search="bfs"), folder / f"run-{k}.jsonl", backend)
            wall = time.perf_counter() - t0
        rate = len(tasks) / wall
        base = base or rate
        s = run.summary
        ok = f"{s.solved - s.mismatches}/{len(tasks)}"
        lines = {
            line["id"]: {key: v for key, v in line.items() if key != "seconds"}
            for line in read_results(folder / f"run-{k}.jsonl")
        }
        first = first or lines
        same = "yes" if lines == first else "NO"
        print(
            f"{label:<14} {wall:>8.1f} {rate:>8.1f} {rate / workers:>13.1f} {rate / base:>8.2f}x  "
            f"{ok:>9}  {same}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
