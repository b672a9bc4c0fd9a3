"""The summary of a batch: counts by verdict, mismatches, time percentiles, rate, and the exit code.

Exit codes (the command line's): 0 every riddle answered and nothing
mismatched, 1 a mismatch (an answer that contradicts the input's expected
count), 2 a bad input (reported and skipped), 3 a riddle that gave up (a limit,
an unsupported riddle, an error, or a run stopped before the end).  When several
apply the first in the order 1, 2, 3 wins: a wrong answer matters most.

Examples
--------
>>> lines = [
...     {"status": "solved", "seconds": 0.1, "matched": True},
...     {"status": "solved", "seconds": 0.3, "matched": False},
...     {"status": "unsolvable", "seconds": 0.2},
... ]
>>> s = Summary.of(lines, wall_seconds=0.5, workers=2)
>>> s.solved, s.unsolvable, s.mismatches, s.exit_code
(2, 1, 1, 1)
>>> s.percentile(50), round(s.rate_per_worker, 1)
(0.2, 3.0)
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = ["Summary"]


@dataclass(frozen=True, slots=True)
class Summary:
    """What a batch found, over every result line of its inputs (earlier runs' too)."""

    solved: int = 0
    unsolvable: int = 0
    gave_up: int = 0
    errors: int = 0
    mismatches: int = 0
    bad_inputs: int = 0
    missing: int = 0  # tasks without a line: the run was stopped before them
    times: tuple[float, ...] = ()  # seconds per riddle, sorted
    wall_seconds: float = 0.0  # this run's wall time
    solved_now: int = 0  # lines this run produced
    workers: int = 1

    @classmethod
    def of(
        cls,
        lines: Iterable[dict[str, Any]],
        *,
        bad_inputs: int = 0,
        missing: int = 0,
        wall_seconds: float = 0.0,
        solved_now: int | None = None,
        workers: int = 1,
    ) -> Summary:
        lines = list(lines)
        status = [line.get("status") for line in lines]
        return cls(
            solved=status.count("solved"),
            unsolvable=status.count("unsolvable"),
            gave_up=status.count("gave_up"),
            errors=status.count("error"),
            mismatches=sum(line.get("matched") is False for line in lines),
            bad_inputs=bad_inputs,
            missing=missing,
            times=tuple(sorted(float(line.get("seconds") or 0.0) for line in lines)),
            wall_seconds=wall_seconds,
            solved_now=len(lines) if solved_now is None else solved_now,
            workers=workers,
        )

    @property
    def answered(self) -> int:
        return self.solved + self.unsolvable

    @property
    def total(self) -> int:
        return len(self.times) + self.missing

    def percentile(self, q: float) -> float:
        """The ``q``-th percentile of the seconds per riddle (nearest rank); 0 when empty."""
        if not self.times:
            return 0.0
        rank = max(math.ceil(q / 100 * len(self.times)), 1)
        return self.times[rank - 1]

    @property
    def rate(self) -> float:
        """Riddles this run answered per second of wall time."""
        return self.solved_now / self.wall_seconds if self.wall_seconds > 0 else 0.0

    @property
    def rate_per_worker(self) -> float:
        return self.rate / max(self.workers, 1)

    @property
    def exit_code(self) -> int:
        if self.mismatches:
            return 1
        if self.bad_inputs:
            return 2
        if self.gave_up or self.errors or self.missing:
            return 3
        return 0

    def rows(self) -> list[tuple[str, str]]:
        """The summary as (label, value) rows, for a table."""
        rows = [
            ("solved", f"{self.solved}"),
            ("unsolvable", f"{self.unsolvable}"),
            ("gave up", f"{self.gave_up}"),
        ]
        if self.errors:
            rows.append(("errors", f"{self.errors}"))
        rows.append(("mismatches", f"{self.mismatches}"))
        if self.bad_inputs:
            rows.append(("bad inputs", f"{self.bad_inputs}"))
        if self.missing:
            rows.append(("not done", f"{self.missing}"))
        rows.append(
            (
                "seconds per riddle",
                "p50 {:.3f}  p90 {:.3f}  p99 {:.3f}  max {:.3f}".format(
                    *(self.percentile(q) for q in (50, 90, 99, 100))
                ),
            )
        )
        rows.append(
            (
                "this run",
                f"{self.solved_now} riddles in {self.wall_seconds:.1f} s: {self.rate:.1f}/s, "
                f"{self.rate_per_worker:.1f}/s per worker ({self.workers})",
            )
        )
        return rows
