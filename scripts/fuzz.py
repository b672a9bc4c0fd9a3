"""Fuzz displace for a long run: N mutated riddles, each loaded, solved, re-verified and drawn.

Usage: ``python scripts/fuzz.py N [--seed S] [--jobs J] [--out DIR] [--start K]
[--solve-seconds T]``.  Every case is a function of (seed, index), so a finding
replays exactly with ``--start INDEX 1``.  Findings (one JSON file per case with
a defect, plus the case's riddle file) and bug reports go to ``DIR``
(default ``fuzz-findings``); the summary line reports cases per second and how
many loaded, solved, were unsolvable, gave up or were refused.  Exit status 1
when any case had a defect.  Ctrl-C (or SIGTERM) stops the run with the summary
so far.  With ``--results FILE`` the summary, the command and the machine's load
are written there at every progress line and at the end, so a run stopped
early still leaves its numbers.
"""

from __future__ import annotations

import argparse
import os
import platform
import shlex
import signal
import sys
import time
from pathlib import Path

from displace.fuzz.run import run


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("n", type=int, help="number of cases")
    parser.add_argument("--seed", type=int, default=0, help="run seed (default 0)")
    parser.add_argument("--start", type=int, default=0, help="first case index (default 0)")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--out", default="fuzz-findings", help="folder for findings")
    parser.add_argument("--solve-seconds", type=float, default=1.0, help="solve time limit per case")
    parser.add_argument(
        "--solve-nodes", type=int, default=None,
        help="solve node limit per case (makes verdicts independent of the machine's load)",
    )  # fmt: skip
    parser.add_argument("--every", type=int, default=500, help="progress line every N cases")
    parser.add_argument(
        "--shrink", type=int, default=200, help="smaller cases tried per finding (0: no shrinking)"
    )
    parser.add_argument("--results", type=Path, help="write the summary and the load here")
    args = parser.parse_args(argv)
    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    load_at_start = _load()
    command = "python scripts/fuzz.py " + shlex.join(sys.argv[1:] if argv is None else argv)

    def write_results(summary, final: bool) -> None:
        if args.results is None:
            return
        s = summary.statuses
        lines = [
            f"# displace fuzz run, seed {args.seed}, cases {args.start}..{args.start + summary.cases - 1}",
            f"command      {command}  (under nice -n 10: {os.nice(0) >= 10})",
            f"started      {started}",
            f"state        {'finished' if final and summary.cases == args.n else 'stopped early' if final else 'running'}"
            f" ({summary.cases} of {args.n} cases)",
            f"machine      {platform.node()}, {os.cpu_count()} cores; load average at start "
            f"{load_at_start}, now {_load()}",
            f"time         {summary.seconds:.0f} s wall, {summary.cpu_seconds:.0f} s processor "
            f"({summary.cpu_seconds / max(summary.seconds, 1e-9):.0%} of one core)",
            f"rate         {summary.rate:.2f} cases/s wall, "
            f"{summary.cases / max(summary.cpu_seconds, 1e-9):.2f} cases per processor second",
            f"cases        {summary.cases}",
            f"loaded       {summary.loaded}",
            f"solved       {s['solved']}",
            f"unsolvable   {s['unsolvable']}",
            f"gave up      {s['gave_up']}",
            f"refused      {s['refused']}",
            f"crashed      {s['crashed']}",
            f"defects      {summary.defects} (cases with at least one)",
            f"solve budget {args.solve_seconds:g} s"
            + (f" and {args.solve_nodes} nodes" if args.solve_nodes else "") + " per case",
        ]
        lines += [f"finding      {p}" for p in summary.findings]
        args.results.write_text("\n".join(lines) + "\n", encoding="utf-8")

    def progress(summary) -> None:
        print(summary, file=sys.stderr, flush=True)
        write_results(summary, final=False)

    stopping: list[int] = []

    def stop(signum, frame) -> None:
        stopping.append(signum)
        raise KeyboardInterrupt  # the case running now stops; the run ends with the summary

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)

    summary = run(
        args.n, seed=args.seed, start=args.start, jobs=args.jobs, out=args.out,
        solve_seconds=args.solve_seconds, solve_nodes=args.solve_nodes, progress=progress,
        every=args.every,
        shrink_attempts=args.shrink, stop=lambda: bool(stopping),
    )  # fmt: skip
    write_results(summary, final=True)
    print(summary)
    for path in summary.findings:
        print(f"finding: {path}")
    return 1 if summary.defects else 0


def _load() -> str:
    try:
        return ", ".join(f"{v:.1f}" for v in os.getloadavg())
    except OSError:
        return "unknown"


if __name__ == "__main__":
    sys.exit(main())
