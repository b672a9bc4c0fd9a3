"""The thesis benchmark: its riddles x the planners x N runs, laid out as Tables 5.1-5.4.

Each run builds a fresh planner object (``get_planner(name)(riddle)``) and times
``planner.solve(budget=...)`` alone - the planner's search without
:func:`displace.api.solve`'s clean-up and verification - after one untimed
warm-up solve per planner (:data:`WARM_UP`).  The verifier's time on the found
solution is measured separately (``verify_s``).  A case that gives up (its
budget ran out) in the first run is not repeated.

The thesis's own figures (:data:`THESIS_TABLES`) are transcribed from
``shared/thesis/thesis.md``, chapter 5, Tables 5.1 (rotation, translation), 5.2
(2 and 4 objects), 5.3 (6 and 8 objects) and 5.4 (counterheuristic; the thesis's
"fList with cells" row is fCell); the pList figure for counterheuristic
(">57600, abandoned") is from ``shared/thesis/riddles.json`` ``thesis_median_s``.
"""

from __future__ import annotations

import csv
import itertools
import json
import statistics
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from ..model.io import bundled_names, load_riddle
from ..planners.registry import get_planner
from ..search import Budget
from ..verify import verify_solution
from .machine import machine_info

__all__ = [
    "COLUMNS",
    "PLANNERS",
    "THESIS_RIDDLES",
    "THESIS_TABLES",
    "format_table",
    "plot_figure_55",
    "resolve_riddles",
    "run_case",
    "run_thesis",
    "write_results",
]

THESIS_RIDDLES = (
    "thesis/rotation",
    "thesis/translation",
    "thesis/obstacles-2",
    "thesis/obstacles-4",
    "thesis/obstacles-6",
    "thesis/obstacles-8",
    "thesis/obstacles-12",
    "thesis/counterheuristic",
)
PLANNERS = ("plist", "flist", "fcell", "auto")
#: solved once by every planner before anything is timed (see :func:`run_thesis`)
WARM_UP = "thesis/translation"

#: (fastest, slowest, median) seconds per riddle and planner, from thesis.md Tables 5.1-5.4
THESIS_TABLES: dict[str, dict[str, tuple[float, float, float]]] = {
    "rotation": {
        "plist": (18.8819, 22.8457, 21.0269),
        "flist": (0.1176, 0.1635, 0.1296),
        "fcell": (0.3404, 0.4012, 0.3698),
    },
    "translation": {
        "plist": (0.1211, 0.1272, 0.1231),
        "flist": (0.0291, 0.0504, 0.0367),
        "fcell": (0.2894, 0.4112, 0.3358),
    },
    "obstacles-2": {
        "plist": (4.7801, 5.1930, 4.9305),
        "flist": (0.6242, 0.8082, 0.6747),
        "fcell": (0.1362, 0.1591, 0.1472),
    },
    "obstacles-4": {
        "plist": (85.1726, 90.9629, 89.3621),
        "flist": (7.3608, 8.1557, 7.7242),
        "fcell": (13.2560, 14.0114, 13.5623),
    },
    "obstacles-6": {
        "plist": (395.0670, 415.7986, 403.9329),
        "flist": (32.6039, 34.4411, 33.7001),
        "fcell": (49.1205, 51.2846, 50.3155),
    },
    "obstacles-8": {
        "plist": (1790.5, 1972.5, 1855.4),
        "flist": (30.4606, 33.9077, 32.1049),
        "fcell": (95.5828, 106.6468, 100.63497),
    },
    "counterheuristic": {
        "flist": (34234.0, 35599.0, 34917.0),
        "fcell": (24.036, 27.8225, 25.001),
    },
}
#: thesis figures that are not numbers
THESIS_NOTES = {("counterheuristic", "plist"): ">57600 (abandoned)"}

#: number of movable objects besides the main piece, for Figure 5.5
OBJECTS = {
    "rotation": 1,
    "translation": 1,
    "obstacles-2": 2,
    "obstacles-4": 4,
    "obstacles-6": 6,
    "obstacles-8": 8,
    "obstacles-12": 12,
}

COLUMNS = (
    "riddle",
    "planner",
    "status",
    "runs",
    "budget_s",
    "fastest_s",
    "slowest_s",
    "median_s",
    "verify_s",
    "expanded",
    "generated",
    "moves",
    "thesis_fastest_s",
    "thesis_slowest_s",
    "thesis_median_s",
    "ratio",
    "times_s",
)


def resolve_riddles(spec: Sequence[str] | None) -> list[str]:
    """Riddle names from a command line: default the thesis's; ``all`` adds every bundled one.

    ``showcase`` stands for the thesis's four showcase riddles (its Figures 1.1 and 6.1).

    >>> resolve_riddles(["obstacles-2"])
    ['thesis/obstacles-2']
    >>> resolve_riddles(["showcase"])
    ['discussion/spiral', 'intro/boxes', 'intro/half-discs', 'intro/rings']
    >>> len(resolve_riddles(["all"])) >= len(THESIS_RIDDLES)
    True
    """
    if not spec:
        return list(THESIS_RIDDLES)
    names = bundled_names()
    out: list[str] = []
    for item in spec:
        for s in item.split(","):
            s = s.strip()
            if not s:
                continue
            if s == "all":
                extra = [n for n in names if n.split("/")[0] in ("puzzles", "intro", "discussion")]
                picked = list(THESIS_RIDDLES) + sorted(extra)
            elif s == "thesis":
                picked = list(THESIS_RIDDLES)
            elif s == "showcase":
                picked = sorted(n for n in names if n.split("/")[0] in ("intro", "discussion"))
            elif s in names or Path(s).exists():
                picked = [s]
            elif f"thesis/{s}" in names:
                picked = [f"thesis/{s}"]
            else:
                raise ValueError(f"unknown riddle {s!r}")
            out += [p for p in picked if p not in out]
    return out


def run_case(
    riddle_name: str,
    planner: str,
    *,
    runs: int = 10,
    budget_s: float = 60.0,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """``runs`` timed runs of one planner on one riddle, each from a fresh planner object."""
    riddle = load_riddle(riddle_name)
    cls = get_planner(planner)
    times: list[float] = []
    verify: list[float] = []
    statuses: list[str] = []
    sol = None
    for k in range(runs):
        p = cls(riddle)
        t0 = time.perf_counter()
        sol = p.solve(budget=Budget(seconds=budget_s))
        times.append(time.perf_counter() - t0)
        statuses.append(sol.status)
        if sol.status == "solved":
            t1 = time.perf_counter()
            report = verify_solution(riddle, sol)
            verify.append(time.perf_counter() - t1)
            if not report:
                statuses[-1] = "invalid"
        if log:
            log(f"  {riddle_name} {planner} run {k + 1}/{runs}: {statuses[-1]} {times[-1]:.4f} s")
        if sol.status == "gave_up":
            break
    short = riddle.name if riddle_name.startswith("thesis/") else riddle_name
    short = riddle_name.split("/", 1)[1] if riddle_name.startswith("thesis/") else riddle_name
    thesis = THESIS_TABLES.get(short, {}).get(planner)
    status = statuses[0] if len(set(statuses)) == 1 else "mixed:" + ",".join(sorted(set(statuses)))
    median = statistics.median(times)
    row: dict[str, Any] = {
        "riddle": riddle_name,
        "planner": planner,
        "status": status,
        "runs": len(times),
        "budget_s": budget_s,
        "fastest_s": round(min(times), 6),
        "slowest_s": round(max(times), 6),
        "median_s": round(median, 6),
        "verify_s": round(statistics.median(verify), 6) if verify else None,
        "expanded": sol.stats.get("expanded") if sol else None,
        "generated": sol.stats.get("generated") if sol else None,
        "moves": len(sol.moves) if sol and sol.status == "solved" else None,
        "thesis_fastest_s": thesis[0] if thesis else None,
        "thesis_slowest_s": thesis[1] if thesis else None,
        "thesis_median_s": thesis[2] if thesis else THESIS_NOTES.get((short, planner)),
        "ratio": round(thesis[2] / median, 1)
        if thesis and median > 0 and status == "solved"
        else None,
        "times_s": [round(t, 6) for t in times],
    }
    return row


def run_thesis(
    riddles: Iterable[str] | None = None,
    planners: Iterable[str] = PLANNERS,
    *,
    runs: int = 10,
    budget_s: float = 60.0,
    overrides: dict[str, tuple[int, float]] | None = None,
    log: Callable[[str], None] | None = None,
) -> list[dict[str, Any]]:
    """Every riddle x planner case; ``overrides`` maps a planner to its own (runs, budget).

    Each planner first solves a small riddle once, untimed, so that the first case
    timed does not pay for the process's first calls (lazy imports, numpy's
    first-use set-up) while the others do not.
    """
    planners = list(planners)
    for planner in planners:
        get_planner(planner)(load_riddle(WARM_UP)).solve(budget=Budget(seconds=10))
    rows = []
    for name in riddles or THESIS_RIDDLES:
        for planner in planners:
            n, b = (overrides or {}).get(planner, (runs, budget_s))
            rows.append(run_case(name, planner, runs=n, budget_s=b, log=log))
    return rows


def _fmt(v: Any, width: int = 9) -> str:
    if v is None:
        return "-".rjust(width)
    if isinstance(v, str):
        return v.rjust(width)
    if isinstance(v, float):
        if v >= 1000:
            s = f"{v:.1f}"
        elif v >= 1:
            s = f"{v:.3f}"
        else:
            s = f"{v:.4f}"
        return s.rjust(width)
    return str(v).rjust(width)


def format_table(rows: Sequence[dict[str, Any]]) -> str:
    """The rows in the thesis's layout: per riddle, ours and the thesis's fastest/slowest/median.

    >>> row = dict.fromkeys(COLUMNS)
    >>> row.update(riddle="thesis/x", planner="auto", status="solved", runs=2, fastest_s=0.01,
    ...            slowest_s=0.02, median_s=0.015, expanded=3, moves=2)
    >>> print(format_table([row]).splitlines()[0])
    == thesis/x ==
    """
    head = (
        f"{'planner':8} {'status':>8} {'runs':>4} {'fastest':>9} {'slowest':>9} {'median':>9}"
        f" | {'th.fast':>9} {'th.slow':>9} {'th.median':>9} {'ratio':>8}"
        f" | {'verify':>7} {'expanded':>8} {'moves':>5}"
    )
    out: list[str] = []
    for riddle, group in itertools.groupby(rows, key=lambda r: r["riddle"]):
        cases = list(group)
        if out:
            out.append("")
        out += [f"== {riddle} ==", head, *map(_table_row, cases), *_versus_best(cases)]
    out.append("")
    out.append(
        "seconds; ours = planner.solve alone (fresh planner per run), verify = verifier on its answer;"
        " ratio = thesis median / our median; thesis figures: thesis.md Tables 5.1-5.4;"
        " auto / best = auto's median over the fastest solving thesis planner's"
    )
    return "\n".join(out)


def _table_row(r: dict[str, Any]) -> str:
    """One case as a line of :func:`format_table`."""
    ratio = r.get("ratio")
    return (
        f"{r['planner']:8} {str(r['status'])[:8]:>8} {r['runs']:>4}"
        f" {_fmt(r['fastest_s'])} {_fmt(r['slowest_s'])} {_fmt(r['median_s'])}"
        f" | {_fmt(r.get('thesis_fastest_s'))} {_fmt(r.get('thesis_slowest_s'))}"
        f" {_fmt(r.get('thesis_median_s'), 9)} {_fmt(f'{ratio:g}x' if ratio else None, 8)}"
        f" | {_fmt(r.get('verify_s'), 7)} {_fmt(r.get('expanded'), 8)} {_fmt(r.get('moves'), 5)}"
    )


def _versus_best(rows: Sequence[dict[str, Any]]) -> list[str]:
    """One line comparing auto with the fastest of the thesis's planners that solved the riddle.

    >>> rows = [dict(planner="auto", status="solved", median_s=0.9),
    ...         dict(planner="flist", status="solved", median_s=1.2),
    ...         dict(planner="fcell", status="unsolvable", median_s=0.1)]
    >>> _versus_best(rows)
    ['auto / best = 0.75 (flist 1.2 s)']
    >>> _versus_best(rows[:1] + rows[2:])
    ['auto / best: auto solved it, no thesis planner did']
    """
    auto = [r for r in rows if r["planner"] == "auto"]
    others = [r for r in rows if r["planner"] != "auto" and r["status"] == "solved"]
    if not auto or auto[0]["status"] != "solved" or len(auto) == len(rows):
        return []
    if not others:
        return ["auto / best: auto solved it, no thesis planner did"]
    best = min(others, key=lambda r: r["median_s"])
    ratio = auto[0]["median_s"] / best["median_s"]
    return [f"auto / best = {ratio:.2f} ({best['planner']} {best['median_s']:.3g} s)"]


def write_results(
    rows: Sequence[dict[str, Any]],
    out_dir: Path,
    stem: str = "thesis",
    *,
    settings: dict[str, Any] | None = None,
) -> tuple[Path, Path]:
    """``stem.csv`` (one row per case) and ``stem.json`` (machine, settings, rows)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    csv_path, json_path = out_dir / f"{stem}.csv", out_dir / f"{stem}.json"
    meta = machine_info()
    with csv_path.open("w", newline="", encoding="utf-8") as fh:
        fh.write(
            "# " + "; ".join(f"{k}={v}" for k, v in meta.items() if k != "load_average") + "\n"
        )
        w = csv.DictWriter(fh, fieldnames=list(COLUMNS))
        w.writeheader()
        for r in rows:
            w.writerow(
                {k: (" ".join(map(str, r[k])) if k == "times_s" else r.get(k)) for k in COLUMNS}
            )
    doc = {
        "machine": meta,
        "settings": settings or {},
        "columns": list(COLUMNS),
        "rows": list(rows),
    }
    json_path.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    return csv_path, json_path


def plot_figure_55(rows: Sequence[dict[str, Any]], path: Path) -> Path | None:
    """Like the thesis's Figure 5.5: median seconds vs movable objects, one line per planner.

    Ours solid with filled markers, the thesis's dashed with hollow markers, log scale.
    Returns ``None`` when matplotlib is missing.
    """
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover
        return None
    colours = {"plist": "tab:red", "flist": "tab:blue", "fcell": "tab:orange", "auto": "tab:green"}
    marks = {"plist": "o", "flist": "s", "fcell": "^", "auto": "D"}
    fig, ax = plt.subplots(figsize=(7.5, 5))
    by: dict[str, dict[int, list[float]]] = {}
    gave: dict[str, list[tuple[int, float]]] = {}
    for r in rows:
        short = r["riddle"].split("/", 1)[-1]
        if not r["riddle"].startswith("thesis/") or short not in OBJECTS:
            continue
        if r["status"] == "solved":
            by.setdefault(r["planner"], {}).setdefault(OBJECTS[short], []).append(r["median_s"])
        else:
            gave.setdefault(r["planner"], []).append((OBJECTS[short], r["median_s"]))
    for planner, pts in by.items():
        xs = sorted(pts)
        ys = [statistics.median(pts[x]) for x in xs]
        ax.plot(
            xs,
            ys,
            "-",
            marker=marks.get(planner, "o"),
            color=colours.get(planner),
            label=f"{planner} (ours)",
        )
    for planner, pts in gave.items():
        xs, ys = zip(*pts, strict=True)
        ax.scatter(
            xs,
            ys,
            marker="x",
            color=colours.get(planner),
            s=60,
            label=f"{planner} (ours, gave up at budget)",
        )
    for planner in ("plist", "flist", "fcell"):
        pts = {}
        for short, n in OBJECTS.items():
            t = THESIS_TABLES.get(short, {}).get(planner)
            if t:
                pts.setdefault(n, []).append(t[2])
        xs = sorted(pts)
        ys = [statistics.median(pts[x]) for x in xs]
        ax.plot(
            xs,
            ys,
            "--",
            marker=marks[planner],
            mfc="none",
            color=colours[planner],
            label=f"{planner} (thesis)",
        )
    ax.set_yscale("log")
    ax.set_xlabel("movable objects besides the main piece (rotation/translation = 1)")
    ax.set_ylabel("median seconds (log)")
    ax.set_title(
        "Time vs objects, after thesis Figure 5.5 (1 object: median of rotation, translation)"
    )
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
