"""Run fuzz cases end to end and write down every defect found.

For each case (:func:`check_case`):

1. **load**: the text becomes a riddle, or a :class:`~displace.exceptions.RiddleFormatError`
   whose every error carries a JSON path into the document (an empty path only
   when the text is not a JSON object at all); anything else raised is a defect;
2. **solve** under a small budget (:func:`displace.solve`): the answer is
   ``solved``, ``unsolvable`` or ``gave_up``, never an exception, never
   ``internal-error``, and within the time limit (10 % + 0.2 s); a riddle known to
   be solvable is never called unsolvable;
3. a **solved** answer is replayed again by the verifier and by the independent
   :mod:`~displace.fuzz.oracle`;
4. the **start picture** renders (PNG when Pillow is there, and SVG).

A defect becomes a *finding*: ``finding-<case>.json`` (what went wrong, the
mutations, the case's text), ``<case>.riddle.json`` (the text itself, to replay
with ``displace solve``) and, cut down by :mod:`.shrink`,
``<case>.shrunk.riddle.json`` (the smallest riddle found with a defect of the
same kind) in the output folder.

Examples
--------
>>> from displace.fuzz.mutate import make_case
>>> outcome = check_case(make_case(seed=7, index=0), solve_seconds=0.5, render=False)
>>> outcome.defects
()
"""

from __future__ import annotations

import json
import math
import os
import re
import signal
import threading
import time
import warnings
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from .mutate import Case, make_case
from .shrink import shrink

__all__ = ["CaseTimeout", "Outcome", "Summary", "check_case", "checked", "run", "write_finding"]

TIME_SLACK = (0.10, 0.2)
"""A solve may overshoot its time limit by 10 % + 0.2 s (clean-up and verification included)."""
CASE_TIMEOUT = 120.0
"""Seconds of processor time after which a case counts as hung (beyond its solve budget).

Processor time, not wall time: on a loaded machine a case may wait long for a
processor, which is not displace's doing.  A case also counts as hung after ten
times as many seconds of wall time, whatever it did meanwhile."""


class CaseTimeout(BaseException):
    """A case ran past :data:`CASE_TIMEOUT`: not an ``Exception``, so nothing on the way catches it."""


@dataclass(frozen=True, slots=True)
class Outcome:
    """What one case did: loaded or refused, the verdict, the time and every defect."""

    name: str
    loaded: bool
    status: str  # refused, solved, unsolvable, gave_up, or crashed
    reason: str
    seconds: float
    defects: tuple[str, ...] = ()
    processor_seconds: float = 0.0  # the case's own processor time, in whichever process ran it


@dataclass
class Summary:
    """Counts over a run."""

    cases: int = 0
    seconds: float = 0.0
    #: processor time of the cases, summed over the processes that ran them (the share of
    #: a loaded machine the run got)
    cpu_seconds: float = 0.0
    statuses: Counter = field(default_factory=Counter)
    defects: int = 0
    findings: list[str] = field(default_factory=list)

    @property
    def loaded(self) -> int:
        return self.cases - self.statuses["refused"]

    @property
    def rate(self) -> float:
        return self.cases / self.seconds if self.seconds > 0 else 0.0

    def add(self, outcome: Outcome) -> None:
        self.cases += 1
        self.statuses[outcome.status] += 1
        self.defects += bool(outcome.defects)
        self.cpu_seconds += outcome.processor_seconds

    def __str__(self) -> str:
        s = self.statuses
        return (
            f"{self.cases} cases in {self.seconds:.0f} s ({self.rate:.2f} cases/s): "
            f"{self.loaded} loaded, {s['solved']} solved, {s['unsolvable']} unsolvable, "
            f"{s['gave_up']} gave up, {s['refused']} refused; {self.defects} with defects "
            f"({self.cpu_seconds:.0f} s of processor time)"
        )


def check_case(
    case: Case, *, solve_seconds: float = 1.0, solve_nodes: int | None = None, render: bool = True
) -> Outcome:
    """Load, solve, re-verify, replay independently and render one case."""
    t0 = time.perf_counter()
    defects: list[str] = []
    with _arithmetic_warnings("load", defects):
        riddle, refused = _load(case, defects)
    if riddle is None:
        status = "crashed" if defects and not refused else "refused"
        return Outcome(case.name, False, status, "", time.perf_counter() - t0, tuple(defects))
    status, reason = "crashed", ""
    try:
        with _arithmetic_warnings("solve", defects):
            status, reason = _solve(case, riddle, solve_seconds, solve_nodes, defects)
    except Exception as exc:
        defects.append(f"solve raised {type(exc).__name__}: {exc}")
    if render:
        _render(riddle, defects)
    return Outcome(case.name, True, status, reason, time.perf_counter() - t0, tuple(defects))


@contextmanager
def _arithmetic_warnings(step: str, defects: list[str]) -> Iterator[None]:
    """Every RuntimeWarning (an overflow, an invalid value) during ``step`` is a defect.

    A user would see numpy's warning printed above the answer: the numbers of a
    riddle the format accepts must not overflow (other warnings pass through).
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    for w in caught:
        if issubclass(w.category, RuntimeWarning):
            where = f"{Path(w.filename).name}:{w.lineno}"
            defects.append(f"{step} warned: {w.category.__name__}: {w.message} ({where})")
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _load(case: Case, defects: list[str]) -> tuple[Any, bool]:
    """The riddle, or ``None`` and whether it was refused properly."""
    from ..exceptions import RiddleFormatError
    from ..riddle.format import RiddleDocument
    from ..riddle.io import loads

    try:
        return loads(case.text), False
    except RiddleFormatError as exc:
        try:
            raw = json.loads(case.text)
        except (ValueError, RecursionError):
            raw = None
        known = set(RiddleDocument.model_fields) | (set(raw) if isinstance(raw, dict) else set())
        for p in exc.problems:
            if p.severity != "error":
                defects.append(f"load: a warning among the errors: {p}")
            elif isinstance(raw, dict):
                head = re.match(r"[^.\[]*", p.path)
                if not p.path or head is None or head.group(0) not in known:
                    defects.append(f"load: an error without a JSON path into the document: {p}")
        if not exc.problems:
            defects.append("load: refused without naming a problem")
        return None, True
    except Exception as exc:
        defects.append(f"load raised {type(exc).__name__}: {exc}")
        return None, False


def _solve(case: Case, riddle: Any, seconds: float, nodes: int | None, defects: list[str]):
    from .. import solve
    from ..search import Budget
    from ..verifier import verify_solution
    from .oracle import answer_defects

    t, waited = time.perf_counter(), _waited()
    sol = solve(riddle, budget=Budget(seconds=seconds, nodes=nodes))
    took = time.perf_counter() - t
    # the promise is about displace's own time: a loaded machine's run queue is not its doing
    queued = 0.0 if waited is None else max(_waited() - waited, 0.0)  # type: ignore[operator]
    assert sol.stats is not None
    reason = str(sol.stats.reason)
    allowed = seconds * (1 + TIME_SLACK[0]) + TIME_SLACK[1]
    if took - queued > allowed:
        defects.append(
            f"solve took {took:.2f} s ({queued:.2f} s of it waiting for a processor) for a "
            f"limit of {seconds:g} s (allowed {allowed:.2f} s)"
        )
    if sol.status not in ("solved", "unsolvable", "gave_up"):
        defects.append(f"solve answered {sol.status!r}")
    if reason == "internal-error":
        reports = ", ".join(sol.stats.bug_reports or ())
        defects.append(f"solve gave up with an internal error ({sol.stats.note or ''}; {reports})")
    if sol.status == "unsolvable" and case.known_solvable:
        defects.append("solve called a riddle that is solvable by construction unsolvable")
    if sol.status == "solved":
        report = verify_solution(riddle, sol)
        if not report:
            defects.append(
                f"the verifier rejects the answer solve returned: {'; '.join(report.problems)}"
            )
        defects.extend(f"oracle: {d}" for d in answer_defects(riddle, sol.moves))
    return sol.status, reason


def _waited() -> float | None:
    """Seconds this thread has waited on a run queue, runnable but not running (Linux), else None.

    ``/proc/self/schedstat`` holds the time on the processor, the time waiting for
    one, and the number of time slices, in nanoseconds.
    """
    try:
        with open("/proc/self/schedstat", encoding="ascii") as fh:
            return int(fh.read().split()[1]) / 1e9
    except (OSError, ValueError, IndexError):
        return None


def warm_up() -> None:
    """Solve, verify and draw one small riddle, so that no case pays for the first imports."""
    from .mutate import _bundled

    name, text = next((n, t) for n, t in _bundled() if n == "thesis/translation")
    check_case(Case(f"warm-up {name}", name, (), text, False), solve_seconds=60.0)


def _render(riddle: Any, defects: list[str]) -> None:
    from ..render.svg import riddle_svg

    try:
        if not riddle_svg(riddle, width=160).startswith("<svg"):
            defects.append("render: the SVG is not an <svg> document")
    except Exception as exc:
        defects.append(f"render: SVG raised {type(exc).__name__}: {exc}")
    try:
        from ..render.png import RendererNotAvailable, riddle_image
    except ImportError:
        return
    try:
        image = riddle_image(riddle, width=160)
        if image.size[0] < 1 or image.size[1] < 1:
            defects.append(f"render: the PNG is {image.size}")
    except RendererNotAvailable:
        pass
    except Exception as exc:
        defects.append(f"render: PNG raised {type(exc).__name__}: {exc}")


def write_finding(
    out: Path, case: Case, outcome: Outcome, shrunk: tuple[Case, int] | None = None
) -> Path:
    """Write a finding (``finding-<case>.json``), its riddle text (``<case>.riddle.json``)
    and, when given, the shrunk case's text (``<case>.shrunk.riddle.json``)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{case.name}.riddle.json").write_text(case.text + "\n", encoding="utf-8")
    path = out / f"finding-{case.name}.json"
    doc: dict[str, Any] = {
        "case": case.name,
        "base": case.base,
        "mutations": list(case.mutations),
        "known_solvable": case.known_solvable,
        "outcome": asdict(outcome),
        "riddle_file": f"{case.name}.riddle.json",
    }
    if shrunk is not None:
        small, tried = shrunk
        (out / f"{case.name}.shrunk.riddle.json").write_text(small.text + "\n", encoding="utf-8")
        doc["shrunk_file"] = f"{case.name}.shrunk.riddle.json"
        doc["shrink_attempts"] = tried
        doc["shrunk_bytes"] = [len(case.text), len(small.text)]
    path.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return path


# ---------------------------------------------------------------- running many
#: the running case: (processor time, wall time) at its start, and its limit in seconds
_running: list[float] = [0.0, 0.0, CASE_TIMEOUT]


def _alarm(signum: int, frame: Any) -> None:
    cpu0, wall0, limit = _running
    used = time.process_time() - cpu0
    if used < limit and time.perf_counter() - wall0 < 10 * limit:
        signal.alarm(max(1, math.ceil(limit - used)))  # the machine was busy: wait on
        return
    raise CaseTimeout()


def _one(job: tuple[int, int, float, int | None, bool]) -> tuple[Case, Outcome]:
    seed, index, solve_seconds, solve_nodes, render = job
    try:
        case = make_case(seed, index)
    except Exception as exc:  # a bug in the fuzzer itself: shown, not hidden
        case = Case(f"fuzz-{seed}-{index}", "?", (), "", False)
        why = f"the fuzzer could not make this case: {type(exc).__name__}: {exc}"
        return case, Outcome(case.name, False, "crashed", "", 0.0, (why,))
    return case, checked(case, solve_seconds, solve_nodes, render)


def checked(case: Case, solve_seconds: float, solve_nodes: int | None, render: bool) -> Outcome:
    """:func:`check_case`, with a case that runs past :data:`CASE_TIMEOUT` counted as hung."""
    in_main = threading.current_thread() is threading.main_thread()
    old = signal.signal(signal.SIGALRM, _alarm) if in_main and hasattr(signal, "SIGALRM") else None
    t0, cpu0 = time.perf_counter(), time.process_time()
    _running[:] = [cpu0, t0, CASE_TIMEOUT + solve_seconds]
    if old is not None:
        signal.alarm(math.ceil(CASE_TIMEOUT + solve_seconds))
    try:
        outcome = check_case(
            case, solve_seconds=solve_seconds, solve_nodes=solve_nodes, render=render
        )
        return replace(outcome, processor_seconds=time.process_time() - cpu0)
    except CaseTimeout:
        took, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        why = f"hung: {cpu:.0f} s of processor time ({took:.0f} s of wall time)"
        return Outcome(case.name, False, "crashed", "", took, (why,), cpu)
    finally:
        if old is not None:
            signal.alarm(0)
            signal.signal(signal.SIGALRM, old)


def _worker_init(bug_dir: str) -> None:
    os.environ["DISPLACE_BUG_DIR"] = bug_dir
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent stops the pool
    warm_up()


def run(
    n: int,
    *,
    seed: int = 0,
    start: int = 0,
    jobs: int = 1,
    out: Path | str = "fuzz-findings",
    solve_seconds: float = 1.0,
    solve_nodes: int | None = None,
    render: bool = True,
    progress: Callable[[Summary], None] | None = None,
    every: int = 100,
    shrink_attempts: int = 200,
    stop: Callable[[], bool] | None = None,
) -> Summary:
    """Cases ``start .. start + n - 1`` of run ``seed`` on ``jobs`` processes; findings to ``out``.

    Each finding is shrunk with up to ``shrink_attempts`` smaller cases (0: not shrunk).
    ``stop()`` is asked after every case: when it says so, the run ends there, and
    the case it interrupted is not counted (a solve stopped by Ctrl-C answers
    ``gave_up``, which is not the case's own outcome).
    """
    out = Path(out)
    bug_dir = str(out / "bug-reports")
    summary = Summary()
    t0 = time.perf_counter()
    jobs_list = [(seed, i, solve_seconds, solve_nodes, render) for i in range(start, start + n)]

    def outcomes() -> Iterator[tuple[Case, Outcome]]:
        if jobs <= 1:
            previous = os.environ.get("DISPLACE_BUG_DIR")
            os.environ["DISPLACE_BUG_DIR"] = bug_dir
            try:
                warm_up()
                yield from map(_one, jobs_list)
            finally:
                if previous is None:
                    os.environ.pop("DISPLACE_BUG_DIR", None)
                else:
                    os.environ["DISPLACE_BUG_DIR"] = previous
            return
        import multiprocessing

        ctx = multiprocessing.get_context("fork" if hasattr(os, "fork") else "spawn")
        with ctx.Pool(
            jobs, initializer=_worker_init, initargs=(bug_dir,), maxtasksperchild=500
        ) as pool:
            yield from pool.imap_unordered(_one, jobs_list, chunksize=4)

    try:
        for case, outcome in outcomes():
            if stop is not None and stop():
                break
            summary.add(outcome)
            if outcome.defects:
                shrunk = None
                if shrink_attempts and case.text:
                    shrunk = shrink(
                        case,
                        lambda c: checked(c, solve_seconds, solve_nodes, render).defects,
                        attempts=shrink_attempts,
                    )
                summary.findings.append(str(write_finding(out, case, outcome, shrunk)))
            summary.seconds = time.perf_counter() - t0
            if progress is not None and summary.cases % every == 0:
                progress(summary)
    except KeyboardInterrupt:
        pass  # a long run stopped by hand: the summary so far
    summary.seconds = time.perf_counter() - t0
    return summary
