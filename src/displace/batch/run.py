"""The batch driver: skip what is done, send the rest in chunks, write every line as it comes back.

:func:`run_batch` reads the results file (a resumed run skips its ids), cuts the
remaining tasks into chunks, hands them to a backend and appends each chunk's
lines to the file the moment they arrive; the driver is the only writer (of
the results and of ``--solutions``).  Ctrl-C stops the workers and returns what
is done; the same call again finishes the rest, solving nothing twice.

Examples
--------
>>> import pathlib, tempfile
>>> from displace.batch.backends import InProcess
>>> from displace.batch.tasks import read_inputs
>>> from displace.batch.work import Options
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> _ = (folder / "two.txt").write_text(
...     "01 ooooooooooooAAoooooooooooooooooooooo 5\\n"
...     "02 ooBoooooBoooAABooooooooooooooooooooo 14\\n")
>>> tasks, _ = read_inputs([str(folder / "two.txt")])
>>> run = run_batch(tasks, Options(search="bfs"), folder / "out.jsonl", InProcess())
>>> run.summary.solved, run.summary.mismatches, run.summary.exit_code
(2, 0, 0)
>>> run_batch(tasks, Options(search="bfs"), folder / "out.jsonl", InProcess()).skipped
2
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from .backends import chunk_size, chunked
from .results import ResultsFile, read_results, solution_path
from .summary import Summary
from .tasks import Task
from .work import Options

__all__ = ["BatchRun", "run_batch"]


@dataclass(frozen=True, slots=True)
class BatchRun:
    """How a run went: its summary, how many tasks an earlier run had done, whether it was stopped.

    ``mismatched`` holds the lines whose answer contradicts the input's expected count.
    """

    summary: Summary
    skipped: int
    interrupted: bool
    mismatched: tuple[dict[str, Any], ...] = ()


def run_batch(
    tasks: list[Task],
    options: Options,
    out: Path,
    backend: Any,
    *,
    chunk: int | None = None,
    solutions: Path | None = None,
    bad_inputs: int = 0,
    on_start: Callable[[int, int], None] | None = None,
    on_lines: Callable[[list[dict[str, Any]]], None] | None = None,
) -> BatchRun:
    """Solve the tasks not yet in ``out`` on ``backend``; append their lines; summarise them all.

    ``on_start(todo, skipped)`` is called once the file is read, ``on_lines``
    after each chunk (the command line's progress bar).  The summary covers
    every task of ``tasks`` (lines of earlier runs included); tasks left undone
    by an interruption count as ``missing``.
    """
    wanted = {t.id for t in tasks}
    earlier = [line for line in read_results(out) if line["id"] in wanted]
    done = {line["id"] for line in earlier}
    todo = [t for t in tasks if t.id not in done]
    if on_start is not None:
        on_start(len(todo), len(done))
    if options.solutions and solutions is None:
        raise ValueError("options.solutions needs a folder to write the solutions to")
    if solutions is not None:
        solutions.mkdir(parents=True, exist_ok=True)
        options = replace(options, solutions=True)
    new: list[dict[str, Any]] = []
    interrupted = False
    t0 = time.perf_counter()
    size = chunk or chunk_size(len(todo), backend.workers)
    with ResultsFile(out) as results:
        lines_of = backend.map_chunks(chunked(todo, size), options) if todo else iter(())
        try:
            for lines in lines_of:
                for line in lines:
                    text = line.pop("solution", None)
                    if text is not None and solutions is not None:
                        solution_path(solutions, line).write_text(text, encoding="utf-8")
                results.write(*lines)
                new.extend(lines)
                if on_lines is not None:
                    on_lines(lines)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            close = getattr(lines_of, "close", None)
            if close is not None:
                close()  # stops the workers of an interrupted run
    wall = time.perf_counter() - t0
    summary = Summary.of(
        earlier + new,
        bad_inputs=bad_inputs,
        missing=len(todo) - len(new),
        wall_seconds=wall,
        solved_now=len(new),
        workers=backend.workers,
    )
    wrong = tuple(line for line in earlier + new if line.get("matched") is False)
    return BatchRun(summary, len(done), interrupted, wrong)
