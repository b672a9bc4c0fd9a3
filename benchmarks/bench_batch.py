"""The batch job on Rush Hour positions: rate per core and speed-up from 1 worker to N, side by side.

Runs the same positions (every k-th line of the sample, so every depth is in)
through :func:`displace.batch.run_batch` — ``displace batch --search bfs`` without
the progress bar — on each backend in turn, in one process run (the machine is
noisy: compare within one run), and prints wall time, positions per second,
per second per worker, the speed-up over one worker, and whether every count
matched the database.

    python benchmarks/bench_batch.py --positions 1000 --jobs 1,2 [--dask]

The whole sample (18,053 positions) is ``displace batch
../shared/data/rush-hour/rush-hour-sample.txt --search bfs --jobs 2 --out FILE``.
"""

from __future__ import annotations

import argparse
import os
import platform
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


def _sample() -> Path:
    """``shared/data/rush-hour/rush-hour-sample.txt`` beside the repository (or an ancestor)."""
    rel = Path("shared", "data", "rush-hour", "rush-hour-sample.txt")
    for folder in Path(__file__).resolve().parents:
        if (folder / rel).is_file():
            return folder / rel
    return rel


def _positions(sample: Path, count: int, folder: Path) -> Path:
    lines = sample.read_text(encoding="ascii").splitlines()
    step = max(len(lines) // count, 1)
    path = folder / "positions.txt"
    path.write_text("\n".join(lines[::step][:count]) + "\n", encoding="ascii")
    return path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--positions", type=int, default=1000)
    ap.add_argument("--jobs", default="1,2", help="worker counts to compare (1 = in this process)")
    ap.add_argument("--dask", action="store_true", help="also a LocalCluster of the largest count")
    ap.add_argument("--sample", type=Path, default=_sample())
    args = ap.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="bench-batch-"))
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
