"""Replay moves continuously and check every sweep against walls, pieces and border.

This is an independent check: it uses shapely (GEOS), never displace's own geometry
kernel, planners or search.

Examples
--------
>>> from displace.riddle.io import load
>>> r = load("thesis/translation")
>>> verify_moves(r, ["O -y 2", "M +y 2", "M +x 10"]).valid
True
>>> print(verify_moves(r, ["M +x 10"]))
invalid at move 1 (1 moves checked):
  move 1 'M +x 10': M sweeps into piece O (overlap area 2)
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np
import shapely
from numpy.typing import NDArray

from ..exceptions import InvalidMoveError, VerificationError, VerificationTimeout
from ..motion.moves import Move, Rotate, Translate
from ..motion.solution import Solution
from ..riddle.pose import Pose, fold_angle
from ..riddle.riddle import Piece, Riddle
from .obstacles import Obstacles
from .report import Report
from .sweep import Parts, convex_parts, parts_at, slide_hulls, turn_chunks, turn_hulls

__all__ = ["Verifier", "assert_valid", "verify_moves", "verify_solution"]

ANGLE_TOLERANCE = 1e-6  # degrees, as in Riddle.is_solved


def _moves_text(piece: Piece) -> str:
    return ", ".join(sorted(piece.moves)) or "none"


def _forbidden(piece: Piece, move: Translate | Rotate) -> str | None:
    """Why ``piece`` may not make ``move``, or ``None`` when the motion is allowed."""
    allowed = f"(its moves: {_moves_text(piece)})"
    if isinstance(move, Rotate):
        if move.degrees == 0.0:
            return f"{piece.id}: empty move (rotation by 0)"
        if "rotate" not in piece.moves:
            return f"{piece.id} may not rotate {allowed}"
        return None
    if move.dx == 0.0 and move.dy == 0.0:
        return f"{piece.id}: empty move (slide by 0,0)"
    if move.dy == 0.0:
        ok, what = bool(piece.moves & {"x", "xy"}), "slide along x"
    elif move.dx == 0.0:
        ok, what = bool(piece.moves & {"y", "xy"}), "slide along y"
    else:
        ok, what = "xy" in piece.moves, "slide diagonally"
    return None if ok else f"{piece.id} may not {what} {allowed}"


class Verifier:
    """One riddle's verifier: its obstacles and its pieces' convex parts, prepared once.

    :func:`verify_moves` and :func:`verify_solution` build one per call; code that
    checks many move lists of one riddle (the clean-up tries every shortcut, the
    front door verifies before and after it) keeps one, and pays for the set-up
    (shapely polygons, the parts' triangulation, the start state's check) once.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> check = Verifier(load("thesis/translation"))
    >>> bool(check.moves(["O -y 2", "M +y 2", "M +x 10"])), bool(check.moves(["M +x 10"]))
    (True, False)
    """

    def __init__(self, riddle: Riddle) -> None:
        self.riddle = riddle
        self.obstacles = Obstacles.of(riddle)
        self.parts: list[Parts] = [convex_parts(p.polygon) for p in riddle.pieces]
        self.perimeter = [shapely.Polygon(p.polygon).length for p in riddle.pieces]
        #: the start state's polygons and problems, once asked for
        self._start: tuple[list[shapely.Polygon], list[str]] | None = None

    def moves(
        self,
        moves: Sequence[Move | str],
        *,
        start: Sequence[Pose] | None = None,
        require_solved: bool = True,
        deadline: float | None = None,
    ) -> Report:
        """:func:`verify_moves` of this riddle."""
        return _run(self, moves, start, (), require_solved, deadline)

    def solution(self, solution: Solution, *, deadline: float | None = None) -> Report:
        """:func:`verify_solution` of this riddle."""
        riddle = self.riddle
        if solution.status != "solved":
            problem = f"solution status is {solution.status!r}, not 'solved'"
            return Report(False, (problem,), riddle.start_state(), None, 0)
        if solution.poses and len(solution.poses) != len(solution.moves):
            problem = f"solution lists {len(solution.poses)} poses for {len(solution.moves)} moves"
            return Report(False, (problem,), riddle.start_state(), None, 0)
        return _run(self, solution.moves, None, solution.poses, True, deadline)

    def replay(self, state: tuple[Pose, ...], at_start: bool) -> tuple[_Replay, list[str]]:
        """A replay from ``state`` and the state's problems (remembered for the riddle's start)."""
        if not at_start:
            replay = _Replay(self, state, None)
            return replay, replay.start_problems()
        if self._start is None:
            replay = _Replay(self, state, None)
            self._start = (list(replay.shapes), replay.start_problems())
            return replay, self._start[1]
        return _Replay(self, state, list(self._start[0])), self._start[1]


class _Replay:
    """Mutable replay state: the poses and the shapely polygons of every piece."""

    def __init__(
        self, setup: Verifier, state: tuple[Pose, ...], shapes: list[shapely.Polygon] | None
    ) -> None:
        self.riddle = setup.riddle
        self.obstacles = setup.obstacles
        self.state = state
        self.parts = setup.parts
        self.perimeter = setup.perimeter
        self.shapes = shapes if shapes is not None else [
            self._shape(i, pose) for i, pose in enumerate(state)
        ]

    def _shape(self, i: int, pose: Pose) -> shapely.Polygon:
        return shapely.Polygon(self.riddle.pieces[i].polygon_at(pose))

    def _parts(self, i: int, pose: Pose) -> Parts:
        p = self.riddle.pieces[i]
        return parts_at(self.parts[i], p.anchor, p.angle, pose)

    def _others(self, i: int, skip: int = -1) -> list[tuple[str, shapely.Polygon]]:
        pieces = self.riddle.pieces
        return [(pieces[j].id, s) for j, s in enumerate(self.shapes) if j != i and j > skip]

    def _within_reach(self, i: int, parts: Parts, centre: tuple[float, float]) -> NDArray[np.bool_]:
        """Which parts of piece ``i`` may meet an obstacle or the border while turning about ``centre``.

        A turn keeps every point at its distance from the centre, so a part whose
        range of distances is apart (by more than the tolerance) from every
        obstacle's, and that stays inside the largest disc about the centre within
        the border, cannot hit anything at any angle: its sweep need not be built.
        """
        c = shapely.Point(centre)
        eps = self.obstacles.eps
        polys = shapely.polygons(parts)
        lo = shapely.distance(c, polys)
        hi = np.sqrt(((parts - np.asarray(centre)) ** 2).sum(axis=-1)).max(axis=1)
        obstacles = [*self.obstacles.walls, *(poly for _, poly in self._others(i))]
        near = np.zeros(len(parts), dtype=bool)
        for obstacle in obstacles:
            o_lo = shapely.distance(c, obstacle)
            o_hi = float(
                np.sqrt(((shapely.get_coordinates(obstacle) - centre) ** 2).sum(axis=1)).max()
            )
            near |= (lo <= o_hi + eps) & (hi >= o_lo - eps)
        border = self.obstacles.border
        room = shapely.distance(c, border.exterior) if shapely.contains(border, c) else 0.0
        near |= hi >= room - eps
        return near

    def start_problems(self) -> list[str]:
        """Overlaps and border violations in the current (start) state."""
        out = []
        for i, pose in enumerate(self.state):
            pid = self.riddle.pieces[i].id
            if not all(map(math.isfinite, pose.as_tuple())):
                out.append(f"start: {pid} has no finite pose {pose}")
                continue
            region = np.array(list(shapely.polygons(self._parts(i, pose))), dtype=object)
            for hit in self.obstacles.hits(region, self._others(i, skip=i), self.perimeter[i]):
                verb = "is outside" if hit.kind == "border" else "overlaps"
                out.append(f"start: {pid} {verb} {hit}")
        return out

    def play(self, move: Translate | Rotate, deadline: float | None = None) -> list[str]:
        """Check ``move`` in the current state; apply it when it is legal.

        A long turn is checked in chunks (:func:`.sweep.turn_chunks`), with the
        ``deadline`` looked at between them.
        """
        try:
            i = self.riddle.index(move.piece)
        except KeyError:
            return [f"unknown piece {move.piece!r}"]
        piece = self.riddle.pieces[i]
        if reason := _forbidden(piece, move):
            return [reason]
        pose = self.state[i]
        parts = self._parts(i, pose)
        if isinstance(move, Translate):
            verb = "sweeps into"
            hits = self.obstacles.hits(
                slide_hulls(parts, move.dx, move.dy), self._others(i), self.perimeter[i]
            )
        else:
            verb = "turns into"
            hits = []
            # parts whose distances from the centre no obstacle shares cannot meet one
            near = self._within_reach(i, parts, (pose.x, pose.y))
            centre, eps = (pose.x, pose.y), self.obstacles.eps
            for start, degrees in turn_chunks(parts[near], centre, move.degrees, eps):
                if deadline is not None and time.perf_counter() > deadline:
                    raise VerificationTimeout(f"verification stopped at its deadline in move '{move}'")
                turned = self._parts(i, pose.rotated(start))[near]
                region = turn_hulls(turned, centre, degrees, eps)
                if hits := self.obstacles.hits(region, self._others(i), self.perimeter[i]):
                    break
        if hits:
            return [f"{piece.id} {'leaves' if h.kind == 'border' else verb} {h}" for h in hits]
        new = move.apply(pose)
        self.state = (*self.state[:i], new, *self.state[i + 1 :])
        self.shapes[i] = self._shape(i, new)
        return []


def _pose_mismatch(riddle: Riddle, actual: Pose, claimed: Pose) -> bool:
    eps = riddle.tol.eps
    return (
        abs(actual.x - claimed.x) > eps
        or abs(actual.y - claimed.y) > eps
        or abs(fold_angle(actual.angle - claimed.angle)) > ANGLE_TOLERANCE
    )


def _target_problems(riddle: Riddle, state: tuple[Pose, ...]) -> list[str]:
    out = []
    eps = riddle.tol.eps
    for t in riddle.targets:
        try:
            pose = state[riddle.index(t.piece)]
        except KeyError:
            out.append(f"target: no piece {t.piece!r}")
            continue
        off = abs(pose.x - t.anchor[0]) > eps or abs(pose.y - t.anchor[1]) > eps
        if t.angle is not None and abs(fold_angle(pose.angle - t.angle)) > ANGLE_TOLERANCE:
            off = True
        if off:
            want = f"({t.anchor[0]:.6g}, {t.anchor[1]:.6g}" + (
                f", {t.angle:.6g}°)" if t.angle is not None else ", any angle)"
            )
            out.append(f"target: {t.piece} is at {pose}, not at its target {want}")
    if not out and not riddle.is_solved(state):  # pragma: no cover - defensive
        out.append("target: the riddle reports it is not solved")
    return out


def _run(
    setup: Verifier,
    moves: Sequence[Move | str],
    start: Sequence[Pose] | None,
    claimed: Sequence[Pose],
    require_solved: bool,
    deadline: float | None = None,
) -> Report:
    riddle = setup.riddle
    state = tuple(start) if start is not None else riddle.start_state()
    if len(state) != len(riddle.pieces):
        problem = f"start: {len(state)} poses given for {len(riddle.pieces)} pieces"
        return Report(False, (problem,), state, 0, 0)
    replay, problems = setup.replay(state, at_start=start is None)
    if problems:
        return Report(False, tuple(problems), state, 0, 0)
    for k, raw in enumerate(moves, 1):
        if deadline is not None and time.perf_counter() > deadline:
            raise VerificationTimeout(f"verification stopped at its deadline after {k - 1} moves")
        try:
            move = Move.parse(raw) if isinstance(raw, str) else raw
        except InvalidMoveError as exc:
            return Report(False, (f"move {k} {raw!r}: {exc}",), replay.state, k, k)
        head = f"move {k} '{move}'"
        if not isinstance(move, Translate | Rotate):
            return Report(False, (f"{head}: not a move",), replay.state, k, k)
        if problems := replay.play(move, deadline):
            return Report(False, tuple(f"{head}: {p}" for p in problems), replay.state, k, k)
        if k <= len(claimed):
            want = claimed[k - 1]
            got = replay.state[riddle.index(move.piece)]
            if all(map(math.isfinite, want.as_tuple())) and _pose_mismatch(riddle, got, want):
                problem = f"{head}: {move.piece} ends at {got}, but the solution says {want}"
                return Report(False, (problem,), replay.state, k, k)
    n = len(moves)
    problems = _target_problems(riddle, replay.state) if require_solved else []
    return Report(not problems, tuple(problems), replay.state, None, n)


def verify_moves(
    riddle: Riddle,
    moves: Sequence[Move | str],
    *,
    start: Sequence[Pose] | None = None,
    require_solved: bool = True,
    deadline: float | None = None,
) -> Report:
    """Replay ``moves`` from ``start`` (default: the riddle's start) and check each one.

    Each move must name a piece that allows that motion; its continuous sweep must
    stay inside the border and not overlap a wall or another piece beyond the
    tolerance.  With ``require_solved`` every target must hold at the end.  Moves
    may be given in their text form.  Verification stops at the first illegal move.
    With a ``deadline`` (a :func:`time.perf_counter` value) a replay still running
    then raises :class:`~displace.exceptions.VerificationTimeout` (checked between
    moves, and between the pieces of a long turn).

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> r = load("thesis/translation")
    >>> rep = verify_moves(r, ["O rot +90"])
    >>> rep.valid, rep.failed_at, rep.problems
    (False, 1, ("move 1 'O rot +90': O may not rotate (its moves: x, y)",))
    >>> bool(verify_moves(r, ["M -y 1"], require_solved=False))
    True
    """
    return Verifier(riddle).moves(
        moves, start=start, require_solved=require_solved, deadline=deadline
    )


def verify_solution(
    riddle: Riddle, solution: Solution, *, deadline: float | None = None
) -> Report:
    """Verify a :class:`~displace.motion.solution.Solution` that claims to solve ``riddle``.

    Besides :func:`verify_moves`, the pose each move claims (``to``) must equal the
    replayed pose (within eps, and 1e-6 degrees).  A solution whose status is not
    ``solved`` is reported invalid: there is nothing to verify.  ``deadline`` as
    for :func:`verify_moves`.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> r = load("thesis/translation")
    >>> sol = Solution.from_moves(r, [Move.parse(t) for t in ("O -y 2", "M +y 2", "M +x 10")], status="solved")
    >>> verify_solution(r, sol).valid
    True
    """
    return Verifier(riddle).solution(solution, deadline=deadline)


def assert_valid(
    riddle: Riddle,
    moves: Solution | Sequence[Move | str],
    *,
    start: Sequence[Pose] | None = None,
) -> Report:
    """Verify and return the report, or raise :class:`VerificationError` listing the problems.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> r = load("thesis/translation")
    >>> assert_valid(r, ["M +x 10"])
    Traceback (most recent call last):
    ...
    displace.exceptions.VerificationError: invalid at move 1 (1 moves checked):
      move 1 'M +x 10': M sweeps into piece O (overlap area 2)
    """
    if isinstance(moves, Solution):
        if start is not None:
            raise TypeError("start applies to a list of moves, not to a Solution")
        report = verify_solution(riddle, moves)
    else:
        report = verify_moves(riddle, moves, start=start)
    if not report:
        raise VerificationError(str(report))
    return report
