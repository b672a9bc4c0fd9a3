"""displace: solve, verify and draw 2D object displacement riddles.

The few names a user needs, each loaded on first use (``import displace`` and the
command line start fast):

Riddles      load(path_or_name), loads(text), dumps(riddle), bundled_names()
             Riddle, Piece, Wall, Target, Pose
Solving      solve(riddle, planner="auto", ...) -> Solution   (cleaned up, verified)
             verify(riddle, solution_or_moves) -> Report      (independent replay)
             Solution, Verdict, SolutionStats, Move, Translate, Rotate, Budget
Planners     PLANNERS, get_planner, Planner, MoveModel, HEURISTICS, get_heuristic
Searches     ALGORITHMS (bfs, dijkstra, astar, wastar, greedy, rta, lrta), SearchResult,
             SearchStatus
Pictures     riddle_drawing, solution_drawing, write_picture(drawing, path),
             write_animation(path, riddle, solution)   (PNG, GIF, PDF: the ``render`` extra)
Errors       DisplaceError, RiddleFormatError, InvalidMoveError, IllegalMoveError,
             UnknownNameError, UnknownPieceError, UnsupportedRiddleError, GeneratorError,
             VerificationError, RendererNotAvailable, FFmpegError, FFmpegNotFound

Everything else lives in the layers below (``docs/architecture.md``): geometry →
riddle → motion → search → planners → verifier → render, generate, cleanup → bench → cli.

Examples
--------
>>> import displace
>>> s = displace.solve("thesis/obstacles-2")
>>> s.status, [str(m) for m in s.moves], s.stats.verified
(<Verdict.SOLVED: 'solved'>, ['M +x 4', 'O2 +x 7', 'M by 6,2'], True)
>>> bool(displace.verify("thesis/obstacles-2", s))
True
"""

from __future__ import annotations

import importlib
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .motion.moves import Move
    from .motion.solution import Solution
    from .riddle.riddle import Riddle
    from .search import Budget
    from .verifier import Report

from . import exceptions  # plain Python, no dependencies: its names are the error tree below

__version__ = "0.1.0"

#: front-door name -> the module that holds it
_LAZY = {
    "load": "riddle.io",
    "loads": "riddle.io",
    "dumps": "riddle.io",
    "bundled_names": "riddle.io",
    "Riddle": "riddle.riddle",
    "Piece": "riddle.riddle",
    "Wall": "riddle.riddle",
    "Target": "riddle.riddle",
    "Pose": "riddle.pose",
    "Solution": "motion.solution",
    "SolutionStats": "motion.solution",
    "Verdict": "motion.solution",
    "Move": "motion.moves",
    "Translate": "motion.moves",
    "Rotate": "motion.moves",
    "MoveModel": "motion.move_model",
    "Budget": "search",
    "ALGORITHMS": "search",
    "SearchResult": "search",
    "SearchStatus": "search",
    "PLANNERS": "planners.registry",
    "get_planner": "planners.registry",
    "Planner": "planners.base",
    "HEURISTICS": "planners.heuristics",
    "get_heuristic": "planners.heuristics",
    "Report": "verifier",
    "riddle_drawing": "render.drawing",
    "solution_drawing": "render.picture",
    "write_picture": "render.output",
    "write_animation": "render.animate",
    # and every error: the whole tree of displace.exceptions
    **{name: "exceptions" for name in exceptions.__all__},
}

__all__ = sorted(["__version__", "solve", "verify", *_LAZY])


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'displace' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


def _riddle(riddle: Riddle | str | Path) -> Riddle:
    """A riddle, or the riddle in a file or of a bundled name."""
    from .riddle.io import load
    from .riddle.riddle import Riddle

    return riddle if isinstance(riddle, Riddle) else load(riddle)


def solve(
    riddle: Riddle | str | Path,
    *,
    planner: str = "auto",
    search: str | None = None,
    heuristic: str | None = None,
    budget: Budget | None = None,
    progress: Callable[[Any], None] | None = None,
    cancel: Any = None,
    cleanup: bool = True,
    metric: str = "moves",
) -> Solution:
    """Solve ``riddle`` with ``planner``; a found solution is cleaned up and verified.

    The planner runs, a found solution is shortened (:mod:`displace.cleanup`) and the
    independent verifier (:mod:`displace.verifier`) replays every move of the
    final answer.  A solution that fails verification is a bug and raises
    :class:`~displace.exceptions.VerificationError`; it is never returned as solved.

    Parameters
    ----------
    riddle : a :class:`Riddle`, a riddle file's path or a bundled riddle's name.
    planner : ``auto`` (default), ``plist``, ``flist`` or ``fcell``.
    search : any name of :data:`ALGORITHMS`; default: the planner's.
    heuristic : any name of :data:`HEURISTICS`; default: the planner's.
    budget : limits on seconds, expanded nodes and memory; when one runs out the
        verdict is ``gave_up``.
    cleanup : shorten a found solution (skipped for optimal ones, which it could
        only keep as they are).
    metric : ``moves`` (default: straight slides and turns), ``path`` (a piece's
        consecutive slides are one move) or ``steps`` (unit lattice steps); the
        last two need a sliding-block riddle searched by ``bfs`` or ``dijkstra``.

    Raises
    ------
    RiddleFormatError
        If ``riddle`` names a file that is not a valid riddle.
    UnknownNameError
        For an unknown planner, search or heuristic.
    VerificationError
        If the planner's solution does not pass the verifier — a bug in displace.

    Examples
    --------
    >>> s = solve("thesis/translation", planner="flist")
    >>> s.status, s.stats.planner, s.stats.found_moves >= len(s.moves)
    (<Verdict.SOLVED: 'solved'>, 'flist', True)
    """
    from .exceptions import UnsupportedRiddleError, VerificationError
    from .motion.solution import Solution, Verdict
    from .planners.registry import get_planner
    from .verifier import Verifier

    t0 = time.perf_counter()
    riddle = _riddle(riddle)
    cls = get_planner(planner)
    extra: dict[str, Any] = {}
    if metric != "moves":
        if cls.name != "auto":
            raise UnsupportedRiddleError(
                f"metric {metric!r}: only the auto planner counts steps or path length"
            )
        extra["metric"] = metric
    sol = cls(riddle).solve(
        search=search,
        heuristic=heuristic,
        budget=budget,
        progress=progress,
        cancel=cancel,
        **extra,
    )
    assert sol.stats is not None
    if sol.status is not Verdict.SOLVED:
        total = round(time.perf_counter() - t0, 6)
        return replace(sol, stats=replace(sol.stats, total_seconds=total))
    check = Verifier(riddle)  # one set-up for the answer, the clean-up's candidates and the result
    report = check.solution(sol)
    if not report:
        raise VerificationError(
            f"BUG: planner {planner!r} produced an invalid solution of {riddle.name!r}:\n  "
            + "\n  ".join(report.problems)
        )
    found = len(sol.moves)
    if cleanup and not sol.optimal:
        from .cleanup import clean_moves

        moves = clean_moves(riddle, sol.moves, verifier=check)
        if len(moves) < found:
            sol = Solution.from_moves(
                riddle,
                moves,
                status=Verdict.SOLVED,
                optimal=False,
                metric=sol.metric,
                stats=sol.stats,
                model=sol.model,
            )
            report = check.solution(sol)
            if not report:  # pragma: no cover - clean_moves only keeps verified sequences
                raise VerificationError("BUG: clean-up produced an invalid solution")
    assert sol.stats is not None
    stats = replace(
        sol.stats,
        found_moves=found,
        verified=True,
        total_seconds=round(time.perf_counter() - t0, 6),
    )
    return replace(sol, stats=stats)


def verify(
    riddle: Riddle | str | Path, solution: Solution | Sequence[Move | str]
) -> Report:
    """Replay a solution (or a list of moves, in their text form too) with the independent verifier.

    Truthy iff every move is legal (its continuous sweep stays clear) and every
    target holds at the end; the report lists every problem with the move's number.

    Examples
    --------
    >>> report = verify("thesis/translation", ["M +x 10"])
    >>> bool(report), report.problems
    (False, ("move 1 'M +x 10': M sweeps into piece O (overlap area 2)",))
    """
    from .motion.solution import Solution
    from .verifier import verify_moves, verify_solution

    riddle = _riddle(riddle)
    if isinstance(solution, Solution):
        return verify_solution(riddle, solution)
    return verify_moves(riddle, solution)
