"""``auto`` on OMPL.app's five planar problems, beside OMPL's RRTConnect: recorded, and run here.

The problems are the riddles in ``shared/peers/ompl-planar/`` (one robot in an
SE(2) maze, converted from OMPL.app's ``resources/2D``; that folder's README says
how).  For each, :func:`run_ompl_app` times

* **auto**: ``get_planner("auto")(riddle).solve(budget)``, a fresh planner per run
  (building it included), process CPU seconds, median over ``runs``; its answer is
  replayed once by the independent verifier (timed apart, ``verify_s``);
* **OMPL recorded**: the median CPU seconds of RRTConnect's exact runs recorded in
  ``ompl_timing_res0.01.jsonl`` (OMPL.app's own setup: resolution 0.01, 10 seeds,
  this machine);
* **OMPL here** (when the ``bench`` extra is installed and ``ompl_seeds`` > 0):
  RRTConnect run in this process as OMPL.app's benchmark poses the problem (an
  ``SE2StateSpace`` over the border's box, validity checking resolution 0.01 of
  the maximum extent, goal threshold 1e-6, the planner's self-configured range),
  with a shapely validity test (inside the border, wall overlap no deeper than the
  riddle's tolerance).

``ratio`` is OMPL's median over auto's: above 1, auto is faster.  The machine is
shared; compare within one run.

Examples
--------
>>> ratio_text(0.47, 0.05), ratio_text(0.55, 0.0032), ratio_text(0.011, 0.02), ratio_text(None, 1)
('9.4x', '172x', '0.55x', '-')
"""

from __future__ import annotations

import json
import math
import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..planners.registry import get_planner
from ..riddle.io import load
from ..riddle.pose import Pose
from ..riddle.riddle import Riddle
from ..search import Budget
from ..verifier import verify_solution
from .machine import machine_info
from .ompl_peer import available

__all__ = [
    "PROBLEMS",
    "RESULT_STEM",
    "format_ompl_app",
    "peers_folder",
    "ratio_text",
    "recorded_rrtconnect",
    "rrtconnect_here",
    "run_ompl_app",
    "write_ompl_app",
]

PROBLEMS = (
    "Barriers",
    "BugTrap_planar",
    "Maze_planar",
    "RandomPolygons_planar",
    "UniqueSolutionMaze",
)
#: the result files' name: the problems, then who is timed
RESULT_STEM = "ompl-app-auto-vs-rrtconnect"
#: OMPL.app's default state validity checking resolution (a fraction of the maximum extent)
RESOLUTION = 0.01


def peers_folder(start: Path | None = None) -> Path | None:
    """``shared/peers/ompl-planar`` in the first folder above ``start`` that has it, or ``None``."""
    here = (start or Path(__file__)).resolve()
    for parent in (here, *here.parents):
        folder = parent / "shared" / "peers" / "ompl-planar"
        if folder.is_dir():
            return folder
    return None


def recorded_rrtconnect(folder: Path) -> dict[str, list[float]]:
    """CPU seconds of the exact runs recorded at resolution 0.01, by problem."""
    runs: dict[str, list[float]] = {}
    path = folder / "ompl_timing_res0.01.jsonl"
    if not path.is_file():
        return runs
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip():
            r = json.loads(line)
            if r.get("exact"):
                runs.setdefault(r["riddle"].removesuffix(".json"), []).append(float(r["cpu"]))
    return runs


def ratio_text(ompl_s: float | None, auto_s: float | None) -> str:
    """OMPL's time over auto's, as ``9.4x`` or ``170x``, or ``-``."""
    if not ompl_s or not auto_s:
        return "-"
    ratio = ompl_s / auto_s
    return f"{ratio:.0f}x" if ratio >= 10 else f"{ratio:.2g}x"


def _time_auto(riddle: Riddle, runs: int, budget_s: float) -> dict[str, Any]:
    cpu: list[float] = []
    wall: list[float] = []
    sol = None
    for _ in range(runs):
        c0, w0 = time.process_time(), time.perf_counter()
        sol = get_planner("auto")(riddle).solve(budget=Budget(seconds=budget_s))
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
        if not sol:
            break
    assert sol is not None and sol.stats is not None
    v0 = time.process_time()
    verified = bool(sol) and bool(verify_solution(riddle, sol))
    return {
        "status": str(sol.status),
        "reason": sol.stats.reason,
        "how": sol.stats.search,
        "moves": len(sol.moves),
        "verified": verified,
        "runs": len(cpu),
        "median_s": statistics.median(cpu),
        "min_s": min(cpu),
        "max_s": max(cpu),
        "wall_median_s": statistics.median(wall),
        "verify_s": time.process_time() - v0,
    }


def rrtconnect_here(riddle: Riddle, seed: int, seconds: float) -> dict[str, Any]:
    """One RRTConnect run on ``riddle``'s one robot, posed as OMPL.app poses it (needs ``ompl``)."""
    import shapely
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    if hasattr(ou, "setLogLevel"):
        ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(seed)
    robot = next(p for p in riddle.pieces if p.moves)
    target = next(t for t in riddle.targets if t.piece == robot.id)
    border = shapely.Polygon(riddle.border).buffer(riddle.tol.eps, join_style="mitre")
    walls = shapely.union_all([shapely.Polygon(w.polygon) for w in riddle.walls])
    shapely.prepare(border)
    shapely.prepare(walls)
    area_tol = max(riddle.tol.eps * riddle.size, 1e-9)
    checks = [0]

    def valid(s: Any) -> bool:
        checks[0] += 1
        pose = Pose(s.getX(), s.getY(), robot.angle + math.degrees(s.getYaw()))
        body = shapely.Polygon(robot.polygon_at(pose))
        if not border.contains(body):
            return False
        return not walls.intersects(body) or walls.intersection(body).area <= area_tol

    space = ob.SE2StateSpace()
    x0, y0, x1, y1 = riddle.bounds
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, x0)
    bounds.setLow(1, y0)
    bounds.setHigh(0, x1)
    bounds.setHigh(1, y1)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(valid)
    si.setStateValidityCheckingResolution(RESOLUTION)
    si.setup()
    start, goal = space.allocState(), space.allocState()
    start.setX(robot.anchor[0])
    start.setY(robot.anchor[1])
    start.setYaw(0.0)
    goal.setX(target.anchor[0])
    goal.setY(target.anchor[1])
    turn = 0.0 if target.angle is None else math.radians(target.angle - robot.angle)
    goal.setYaw(math.remainder(turn, 2 * math.pi))
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(start, goal, 1e-6)
    planner = og.RRTConnect(si)
    planner.setProblemDefinition(pdef)
    planner.setup()
    c0, w0 = time.process_time(), time.perf_counter()
    planner.solve(float(seconds))
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    return {"seed": seed, "exact": bool(pdef.hasExactSolution()), "cpu_s": cpu, "wall_s": wall,
            "validity_checks": checks[0]}  # fmt: skip


def run_ompl_app(
    folder: Path,
    *,
    runs: int = 10,
    budget_s: float = 60.0,
    ompl_seeds: int = 10,
    ompl_seconds: float = 20.0,
    problems: Sequence[str] = PROBLEMS,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Time auto (and RRTConnect, if OMPL imports and ``ompl_seeds`` > 0) on each problem."""
    recorded = recorded_rrtconnect(folder)
    here = ompl_seeds > 0 and available()[0]
    rows = []
    for name in problems:
        riddle = load(str(folder / f"{name}.json"))
        get_planner("auto")(riddle).solve(budget=Budget(seconds=budget_s))  # warm-up, untimed
        if log:
            log(f"  auto on {name}: {runs} runs")
        row: dict[str, Any] = {"problem": name, "auto": _time_auto(riddle, runs, budget_s)}
        rec = recorded.get(name, [])
        row["ompl_recorded"] = {"runs": len(rec), "median_s": statistics.median(rec) if rec else None}
        if here:
            if log:
                log(f"  RRTConnect on {name}: {ompl_seeds} seeds")
            got = [rrtconnect_here(riddle, seed, ompl_seconds) for seed in range(1, ompl_seeds + 1)]
            exact = [g["cpu_s"] for g in got if g["exact"]]
            row["ompl_here"] = {
                "solved": f"{len(exact)}/{len(got)}",
                "median_s": statistics.median(exact) if exact else None,
                "runs": got,
            }
        rows.append(row)
    return {
        "machine": machine_info(),
        "settings": {
            "runs": runs,
            "budget_s": budget_s,
            "ompl_seeds": ompl_seeds if here else 0,
            "ompl_seconds": ompl_seconds,
            "resolution": RESOLUTION,
        },
        "rows": rows,
    }


def format_ompl_app(doc: dict[str, Any]) -> str:
    """The table: auto's median CPU time beside OMPL's, and the ratios."""
    here = bool(doc["settings"]["ompl_seeds"])
    head = (f"{'OMPL.app problem':22} {'auto':>7} {'moves':>5} {'ok':>3} {'median ms':>9} {'min ms':>7}"
            f" {'verify ms':>9} | {'OMPL recorded ms':>16} {'ratio':>6}")  # fmt: skip
    if here:
        head += f" | {'OMPL here ms':>12} {'solved':>6} {'ratio':>6}"
    out = [head]
    for r in doc["rows"]:
        a, rec = r["auto"], r["ompl_recorded"]
        line = (
            f"{r['problem']:22} {a['status']:>7} {a['moves']:>5} {'yes' if a['verified'] else 'NO':>3}"
            f" {1e3 * a['median_s']:>9.1f} {1e3 * a['min_s']:>7.1f} {1e3 * a['verify_s']:>9.1f}"
            f" | {_ms(rec['median_s']):>16} {ratio_text(rec['median_s'], a['median_s']):>6}"
        )
        if here:
            h = r["ompl_here"]
            line += (f" | {_ms(h['median_s']):>12} {h['solved']:>6}"
                     f" {ratio_text(h['median_s'], a['median_s']):>6}")  # fmt: skip
        out.append(line)
    s = doc["settings"]
    out.append(
        f"CPU seconds. auto: median of {s['runs']} runs, a fresh planner each, its answer verified"
        " once (verify ms). OMPL: RRTConnect, median of its exact runs; recorded: OMPL.app's setup,"
        " 10 seeds, resolution 0.01 (shared/peers/ompl-planar); ratio = OMPL / auto (above 1: auto"
        " is faster). A shared machine: compare within one run."
    )
    return "\n".join(out)


def _ms(seconds: float | None) -> str:
    return "-" if seconds is None else f"{1e3 * seconds:.1f}"


def write_ompl_app(doc: dict[str, Any], out_dir: Path) -> tuple[str, list[Path]]:
    """The table, and the files it is written to: ``RESULT_STEM.json`` and ``.txt`` in ``out_dir``."""
    text = format_ompl_app(doc)
    out_dir.mkdir(parents=True, exist_ok=True)
    js, txt = out_dir / f"{RESULT_STEM}.json", out_dir / f"{RESULT_STEM}.txt"
    js.write_text(json.dumps(doc, indent=1, default=str) + "\n", encoding="utf-8")
    txt.write_text(text + "\n", encoding="utf-8")
    return text, [js, txt]
