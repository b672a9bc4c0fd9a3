"""The ``displace`` command line (typer + rich).

Every command that takes a riddle takes a file path or a bundled name
(``displace list`` shows those).  Exit codes: 0 success, 1 a negative answer (no
solution, invalid solution), 2 invalid input, 3 a limit was reached.  Heavy
modules (shapely, numpy, Pillow) are imported inside the commands that use them,
so the command line starts fast.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

__all__ = ["app", "main"]

app = typer.Typer(
    name="displace",
    help="Solve, verify and draw 2D object displacement riddles.",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)

RiddleArg = Annotated[
    str, typer.Argument(help="A riddle file, or a bundled riddle's name (see `displace list`).")
]


def _console(stderr: bool = False):
    from rich.console import Console

    return Console(stderr=stderr, highlight=False, soft_wrap=True)


def _load(source: str, *, show_warnings: bool = True):
    """Load a riddle or exit 2 after printing every problem."""
    from .model.io import read_problems

    riddle, problems = read_problems(source)
    err = _console(stderr=True)
    for p in problems:
        if p.severity == "error" or show_warnings:
            style = "red" if p.severity == "error" else "yellow"
            err.print(f"[{style}]{source}: {p}[/{style}]", markup=True, highlight=False)
    if riddle is None:
        raise typer.Exit(2)
    return riddle


def _load_solution(path: Path):
    """Read a solution file or exit 2 after saying what is wrong with it."""
    import json

    from .exceptions import RiddleFormatError
    from .motion.solution import Solution

    err = _console(stderr=True)
    try:
        return Solution.from_document(json.loads(path.read_text(encoding="utf-8")))
    except FileNotFoundError:
        err.print(f"[red]{path}: no such file[/red]")
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        err.print(f"[red]{path}: not JSON ({exc})[/red]")
    except RiddleFormatError as exc:
        for p in exc.problems:
            err.print(f"[red]{path}: {p}[/red]")
    raise typer.Exit(2)


@app.command("list")
def list_cmd() -> None:
    """List the bundled riddles: name, pieces, walls and one line of description."""
    import json

    from rich.table import Table

    from .model.io import _bundled_text, bundled_names

    table = Table(box=None, pad_edge=False)
    for col in ("name", "pieces", "walls", "description"):
        table.add_column(col, overflow="fold")
    for name in bundled_names():
        doc = json.loads(_bundled_text(name) or "{}")
        first = doc.get("description", "").split(". ")[0].rstrip(".")
        table.add_row(name, str(len(doc.get("pieces", []))), str(len(doc.get("walls", []))), first)
    _console().print(table)


@app.command()
def validate(
    files: Annotated[list[str], typer.Argument(help="Riddle files or bundled names.")],
) -> None:
    """Check riddle files; print every problem with its JSON path. Exit 2 if any is invalid."""
    from .model.io import read_problems

    out, err = _console(), _console(stderr=True)
    bad = 0
    for source in files:
        riddle, problems = read_problems(source)
        for p in problems:
            style = "red" if p.severity == "error" else "yellow"
            err.print(f"[{style}]{source}: {p}[/{style}]")
        if riddle is None:
            bad += 1
            out.print(f"{source}: [red]invalid[/red]")
        else:
            warn = sum(p.severity == "warning" for p in problems)
            tail = f" ({warn} warning{'s' if warn != 1 else ''})" if warn else ""
            out.print(
                f"{source}: [green]valid[/green] — {riddle.name}, {len(riddle.pieces)} pieces, "
                f"{len(riddle.walls)} walls{tail}"
            )
    if bad:
        raise typer.Exit(2)


@app.command()
def export(
    name: RiddleArg,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write here instead of stdout.")
    ] = None,
) -> None:
    """Print (or write) the riddle file of a bundled riddle or any riddle file."""
    from .model.io import dumps_riddle

    text = dumps_riddle(_load(name, show_warnings=False))
    if output is None:
        sys.stdout.write(text)
    else:
        output.write_text(text, encoding="utf-8")
        _console(stderr=True).print(f"wrote {output}")


@app.command()
def show(
    riddle: RiddleArg,
    output: Annotated[Path, typer.Option("-o", "--output", help="Picture to write: .png or .svg.")],
    width: Annotated[int, typer.Option(help="Width in pixels.", min=50, max=8000)] = 800,
    palette: Annotated[
        str, typer.Option(help="thesis (default) or cb (colour-blind safe).")
    ] = "thesis",
    cells: Annotated[
        str | None,
        typer.Option(
            "--cells",
            metavar="PIECE",
            help="Draw PIECE's cells instead: the other objects' extended edges, cells numbered.",
        ),
    ] = None,
    cobstacle: Annotated[
        str | None,
        typer.Option(
            "--cobstacle",
            metavar="PIECE",
            help="Draw PIECE's C-obstacles instead (Minkowski sums) with their extended edges.",
        ),
    ] = None,
    search: Annotated[
        str | None,
        typer.Option(
            "--search",
            metavar="PLANNER",
            help="Run PLANNER and draw its search instead: the main piece's expanded "
            "positions coloured by order, the path on top (60 s budget).",
        ),
    ] = None,
) -> None:
    """Draw a riddle at its start: main piece green, obstacles blue, walls black, target red.

    With --cells or --cobstacle, draw the thesis's diagrams for one piece instead;
    with --search, the search a planner ran (.png, .svg or .pdf).
    """
    from .render.palette import PALETTES

    if palette not in PALETTES:
        _console(stderr=True).print(
            f"[red]unknown palette {palette!r}; choose {', '.join(PALETTES)}[/red]"
        )
        raise typer.Exit(2)
    r = _load(riddle)
    if search is not None:
        _show_search(r, output, search, palette=palette, width=width)
        return
    if cells is not None or cobstacle is not None:
        _show_diagram(r, output, cells, cobstacle, palette=palette, width=width)
        return
    suffix = output.suffix.lower()
    if suffix == ".svg":
        from .render.svg import riddle_svg

        output.write_text(riddle_svg(r, palette=palette, width=width), encoding="utf-8")
    elif suffix == ".png":
        from .render.png import RendererNotAvailable, riddle_image

        try:
            riddle_image(r, palette=palette, width=width).save(output)
        except RendererNotAvailable as exc:
            _console(stderr=True).print(f"[red]{exc}[/red]")
            raise typer.Exit(2) from None
    else:
        _console(stderr=True).print(f"[red]{output}: choose a .png or .svg file name[/red]")
        raise typer.Exit(2)
    _console().print(f"wrote {output} ({r.name}: {len(r.pieces)} pieces, {len(r.walls)} walls)")


def _show_diagram(r, output: Path, cells, cobstacle, *, palette: str, width: int) -> None:
    """`show --cells PIECE` / `--cobstacle PIECE`: one of the thesis's diagrams."""
    err = _console(stderr=True)
    if cells is not None and cobstacle is not None:
        err.print("[red]choose one of --cells and --cobstacle[/red]")
        raise typer.Exit(2)
    piece = cells if cells is not None else cobstacle
    if piece not in {p.id for p in r.pieces}:
        err.print(f"[red]{r.name} has no piece {piece!r}; its pieces: "
                  f"{', '.join(p.id for p in r.pieces)}[/red]")  # fmt: skip
        raise typer.Exit(2)
    from .render.output import PICTURE_SUFFIXES

    if output.suffix.lower() not in PICTURE_SUFFIXES:
        err.print(f"[red]{output}: choose a .png, .svg or .pdf file name[/red]")
        raise typer.Exit(2)
    from .render.diagrams import cells_scene, cobstacle_scene
    from .render.output import write_picture

    draw = cells_scene if cells is not None else cobstacle_scene
    scene = draw(r, piece=piece, palette=palette)
    _write_or_exit(lambda: write_picture(scene, output, width=width))
    _console().print(f"wrote {output} ({scene.caption})")


def _show_search(r, output: Path, planner: str, *, palette: str, width: int) -> None:
    """`show --search PLANNER`: the states a planner expanded, and its path."""
    from .planners.registry import PLANNERS
    from .render.output import PICTURE_SUFFIXES

    err = _console(stderr=True)
    if planner.lower() not in PLANNERS:
        err.print(f"[red]unknown planner {planner!r}; choose from {', '.join(PLANNERS)}[/red]")
        raise typer.Exit(2)
    if output.suffix.lower() not in PICTURE_SUFFIXES:
        err.print(f"[red]{output}: choose a .png, .svg or .pdf file name[/red]")
        raise typer.Exit(2)
    from .render.diagrams import record_search, search_scene
    from .render.output import write_picture
    from .search import Budget

    sol, seen = record_search(r, planner.lower(), budget=Budget(seconds=60))
    scene = search_scene(r, seen, sol if sol else None, palette=palette)
    _write_or_exit(lambda: write_picture(scene, output, width=width))
    _console().print(f"wrote {output} ({len(seen)} expansions, {sol.status})")


def _write_or_exit(write) -> None:
    """Run a renderer; a missing library or program is exit 2 with its message."""
    from .render.animate import FFmpegNotFound
    from .render.png import RendererNotAvailable

    try:
        write()
    except (RendererNotAvailable, FFmpegNotFound) as exc:
        _console(stderr=True).print(f"[red]{exc}[/red]")
        raise typer.Exit(2) from None


_EXIT = {"solved": 0, "unsolvable": 1, "gave_up": 3}


@app.command()
def solve(
    riddle: RiddleArg,
    planner: Annotated[str, typer.Option(help="auto (default), plist, flist or fcell.")] = "auto",
    search: Annotated[
        str | None,
        typer.Option(
            help="astar, dijkstra, bfs, wastar, greedy, rta or lrta; default: the planner's."
        ),
    ] = None,
    heuristic: Annotated[
        str | None,
        typer.Option(
            help="zero, thesis, straight-line, gauss or blockers; default: the planner's."
        ),
    ] = None,
    time_limit: Annotated[float, typer.Option(help="Seconds before giving up.", min=0)] = 60.0,
    max_nodes: Annotated[
        int | None, typer.Option(help="Expanded nodes before giving up.", min=1)
    ] = None,
    memory_limit: Annotated[
        float | None, typer.Option(help="MB of memory growth before giving up.")
    ] = None,
    as_json: Annotated[
        bool, typer.Option("--json", help="Print the solution document on stdout.")
    ] = False,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write the solution file here.")
    ] = None,
    cleanup: Annotated[bool, typer.Option(help="Shorten a found solution (re-verified).")] = True,
    animate: Annotated[
        Path | None,
        typer.Option(help="Write an animation of the solution: .gif (or .mp4 with ffmpeg)."),
    ] = None,
    picture: Annotated[
        Path | None,
        typer.Option(help="Write a picture of the solution: .png, .svg or .pdf."),
    ] = None,
) -> None:
    """Solve a riddle: print the moves, the verdict and the statistics.

    Exit code 0 solved, 1 unsolvable (the move model's graph was exhausted),
    2 invalid input, 3 a limit was reached (or Ctrl-C).
    """
    from .api import solve as run
    from .planners.heuristics import HEURISTICS
    from .planners.registry import PLANNERS
    from .search import ALGORITHMS, Budget

    err = _console(stderr=True)
    for value, allowed, what in (
        (planner, PLANNERS, "planner"),
        (search, ALGORITHMS, "search"),
        (heuristic, HEURISTICS, "heuristic"),
    ):
        if value is not None and value.lower() not in allowed:
            err.print(f"[red]unknown {what} {value!r}; choose from {', '.join(allowed)}[/red]")
            raise typer.Exit(2)
    _check_drawing_names(animate, picture)
    r = _load(riddle)
    budget = Budget(seconds=time_limit or None, nodes=max_nodes, memory_mb=memory_limit)
    progress, status = _progress(err)
    try:
        sol = run(
            r,
            planner=planner.lower(),
            search=search.lower() if search else None,
            heuristic=heuristic,
            budget=budget,
            progress=progress,
            cleanup=cleanup,
        )
    finally:
        if status is not None:
            status.stop()
    if output is not None:
        output.write_text(sol.dumps(), encoding="utf-8")
    if as_json:
        sys.stdout.write(sol.dumps())
    else:
        _print_solution(r, sol)
        if output is not None:
            _console().print(f"wrote {output}")
    if animate is not None or picture is not None:
        _draw_solution(r, sol, animate=animate, picture=picture, quiet=as_json)
    raise typer.Exit(_EXIT[sol.status])


def _check_drawing_names(animate: Path | None, picture: Path | None) -> None:
    """Exit 2 before solving when --animate or --picture has the wrong suffix."""
    err = _console(stderr=True)
    if animate is not None and animate.suffix.lower() not in (".gif", ".mp4"):
        err.print(f"[red]{animate}: an animation is a .gif or .mp4 file[/red]")
        raise typer.Exit(2)
    if picture is not None and picture.suffix.lower() not in (".png", ".svg", ".pdf"):
        err.print(f"[red]{picture}: a picture is a .png, .svg or .pdf file[/red]")
        raise typer.Exit(2)


def _draw_solution(
    r,
    sol,
    *,
    animate: Path | None = None,
    picture: Path | None = None,
    step: int | None = None,
    width: int | None = None,
    fps: float = 20.0,
    seconds_per_move: float = 1.0,
    hold: float = 1.0,
    palette: str = "thesis",
    quiet: bool = False,
) -> None:
    """Write the animation and/or picture of a solution (`solve --animate/--picture`, `render`)."""
    say = _console(stderr=quiet)
    if sol.status != "solved":
        say.print("[yellow]no solution to draw[/yellow]")
        return
    if animate is not None:
        from .render.animate import write_animation

        def write_anim() -> None:
            n = write_animation(
                animate, r, sol, width=width or 640, fps=fps,
                seconds_per_move=seconds_per_move, hold=hold, palette=palette,
            )  # fmt: skip
            say.print(f"wrote {animate} ({len(sol.moves)} moves, {n} frames at {fps:g} fps)")

        _write_or_exit(write_anim)
    if picture is not None:
        from .motion.solution import replay_poses
        from .render.output import write_picture
        from .render.picture import solution_scene
        from .render.scene import riddle_scene

        if step is None:
            scene = solution_scene(r, sol, palette=palette)
        else:
            state = replay_poses(r, sol.moves)[step]
            scene = riddle_scene(r, state, palette=palette)
        _write_or_exit(lambda: write_picture(scene, picture, width=width or 800))
        say.print(f"wrote {picture}")


def _progress(err):
    """A progress callback that updates a spinner on stderr, only when stderr is a terminal."""
    if not err.is_terminal:
        return None, None
    status = err.status("searching…")
    status.start()

    def progress(stats) -> None:
        status.update(
            f"searching… {stats.expanded} expanded, {stats.generated} generated, "
            f"{stats.seconds:.1f} s"
        )

    return progress, status


def _print_solution(riddle, sol) -> None:
    out = _console()
    st = sol.stats
    if sol.status == "solved":
        out.print(f"[green]solved[/green] {riddle.name} in {len(sol.moves)} moves", end="")
        out.print(
            f" ([bold]optimal[/bold] in {sol.metric})" if sol.optimal else " (not proven optimal)"
        )
        width = len(str(len(sol.moves)))
        for k, (m, pose) in enumerate(zip(sol.moves, sol.poses, strict=True), 1):
            out.print(f"  {k:>{width}}. {m!s:<24} → {pose}")
    elif sol.status == "unsolvable":
        out.print(
            f"[red]unsolvable[/red] {riddle.name}: every state reachable under this move model was explored"
        )
        out.print(f"  move model: {sol.model}")
    else:
        why = "interrupted (Ctrl-C)" if st.get("reason") in ("interrupted", "cancelled") else (
            f"its {st.get('reason')} limit was reached"
        )
        out.print(f"[yellow]gave up[/yellow] {riddle.name}: {why}; nothing was proven")
    tail = ""
    if "found_moves" in st and st["found_moves"] != len(sol.moves):
        tail = f", {st['found_moves']} moves before clean-up"
    out.print(
        f"  {st['planner']} + {st['search']} ({st['heuristic']}): {st['expanded']} expanded, "
        f"{st['generated']} generated, {st.get('total_seconds', st['seconds']):.3f} s"
        + (", verified" if st.get("verified") else "")
        + tail
    )


@app.command()
def render(
    riddle: RiddleArg,
    solution: Annotated[Path, typer.Argument(help="A displace-solution/1 file.")],
    output: Annotated[
        Path,
        typer.Option(
            "-o", "--output", help="Animation (.gif, .mp4) or picture (.png, .svg, .pdf)."
        ),
    ],
    width: Annotated[
        int | None,
        typer.Option(help="Width in pixels (animation 640, picture 800).", min=50, max=8000),
    ] = None,
    fps: Annotated[float, typer.Option(help="Frames per second.", min=1, max=120)] = 20.0,
    seconds_per_move: Annotated[
        float, typer.Option(help="Seconds each move takes.", min=0.05, max=60)
    ] = 1.0,
    hold: Annotated[
        float, typer.Option(help="Seconds the first and last frames are shown.", min=0, max=60)
    ] = 1.0,
    step: Annotated[
        int | None,
        typer.Option(help="Picture only: draw the state after this many moves instead.", min=0),
    ] = None,
    palette: Annotated[
        str, typer.Option(help="thesis (default) or cb (colour-blind safe).")
    ] = "thesis",
) -> None:
    """Draw a solution: an animation (.gif; .mp4 where ffmpeg is installed) or one picture.

    The picture shows each piece's anchor trajectory, faint ghosts of the moved
    pieces' poses and the move numbers; with --step K, the riddle after K moves.
    """

    from .render.palette import PALETTES

    err = _console(stderr=True)
    if palette not in PALETTES:
        err.print(f"[red]unknown palette {palette!r}; choose {', '.join(PALETTES)}[/red]")
        raise typer.Exit(2)
    suffix = output.suffix.lower()
    if suffix not in (".gif", ".mp4", ".png", ".svg", ".pdf"):
        err.print(f"[red]{output}: choose a .gif, .mp4, .png, .svg or .pdf file name[/red]")
        raise typer.Exit(2)
    r = _load(riddle, show_warnings=False)
    sol = _load_solution(solution)
    try:
        for m in sol.moves:
            r.index(m.piece)
    except KeyError as exc:
        err.print(f"[red]{solution}: {exc.args[0]}[/red]")
        raise typer.Exit(2) from None
    if step is not None and step > len(sol.moves):
        err.print(f"[red]--step {step}: the solution has {len(sol.moves)} moves[/red]")
        raise typer.Exit(2)
    animation = suffix in (".gif", ".mp4")
    _draw_solution(
        r, sol, animate=output if animation else None, picture=None if animation else output,
        step=step, width=width, fps=fps, seconds_per_move=seconds_per_move, hold=hold,
        palette=palette,
    )  # fmt: skip


@app.command()
def verify(
    riddle: RiddleArg,
    solution: Annotated[Path, typer.Argument(help="A displace-solution/1 file.")],
) -> None:
    """Replay a solution independently (shapely sweeps). Exit 0 valid, 1 invalid, 2 bad input."""
    from .verify import verify_solution

    r = _load(riddle, show_warnings=False)
    sol = _load_solution(solution)
    report = verify_solution(r, sol)
    if report:
        _console().print(f"[green]valid[/green]: {len(sol.moves)} moves solve {r.name}")
        return
    for p in report.problems:
        _console().print(f"[red]invalid[/red]: {p}")
    raise typer.Exit(1)


bench_app = typer.Typer(help="Benchmarks: the thesis's tables, OMPL as a peer, scaling.",
                         no_args_is_help=True)
app.add_typer(bench_app, name="bench")


def _split(values: list[str] | None) -> list[str] | None:
    if not values:
        return None
    return [v.strip() for item in values for v in item.split(",") if v.strip()]


@bench_app.command("thesis")
def bench_thesis(
    runs: Annotated[int, typer.Option(help="Runs per case (fresh planner each).", min=1)] = 10,
    budget: Annotated[float, typer.Option(help="Seconds per run before giving up.", min=0)] = 60.0,
    planners: Annotated[
        list[str] | None, typer.Option(help="plist, flist, fcell, auto (comma list).")
    ] = None,
    riddles: Annotated[
        list[str] | None,
        typer.Option(
            help="Riddle names (default: the thesis's); 'showcase' the four of Figures 1.1 "
            "and 6.1; 'all' every bundled one."
        ),
    ] = None,
    override: Annotated[
        list[str] | None,
        typer.Option(help="PLANNER=RUNSxBUDGET, e.g. plist=3x120: own runs and budget."),
    ] = None,
    out: Annotated[Path, typer.Option(help="Directory for CSV, JSON and PNG.")] = Path(
        "benchmarks/results"
    ),
    stem: Annotated[str, typer.Option(help="File name stem.")] = "thesis",
    plot: Annotated[bool, typer.Option(help="Draw the Figure 5.5 plot.")] = True,
) -> None:
    """The thesis's riddles x planners x runs, printed like its Tables 5.1-5.4."""
    from .bench import thesis

    err = _console(stderr=True)
    names = thesis.resolve_riddles(_split(riddles))
    chosen = [p.lower() for p in (_split(planners) or list(thesis.PLANNERS))]
    extra: dict[str, tuple[int, float]] = {}
    for item in override or []:
        name, _, spec = item.partition("=")
        n, _, b = spec.partition("x")
        extra[name.lower()] = (int(n), float(b))
    rows = thesis.run_thesis(
        names, chosen, runs=runs, budget_s=budget, overrides=extra,
        log=lambda m: err.print(m, markup=False),
    )
    text = thesis.format_table(rows)
    _console().print(text, markup=False)
    settings = {"runs": runs, "budget_s": budget, "planners": chosen, "riddles": names,
                "overrides": {k: list(v) for k, v in extra.items()}}
    paths = list(thesis.write_results(rows, out, stem, settings=settings))
    (out / f"{stem}.txt").write_text(text + "\n", encoding="utf-8")
    paths.append(out / f"{stem}.txt")
    if plot:
        png = thesis.plot_figure_55(rows, out / f"{stem}-figure-5.5.png")
        if png:
            paths.append(png)
    for p in paths:
        _console().print(f"wrote {p}", markup=False)


@bench_app.command("ompl")
def bench_ompl(
    seeds: Annotated[int, typer.Option(help="OMPL seeds 1..N.", min=1)] = 10,
    time_limit: Annotated[float, typer.Option(help="OMPL seconds per run.", min=0)] = 20.0,
    budget: Annotated[float, typer.Option(help="auto's seconds per run.", min=0)] = 60.0,
    planners: Annotated[
        list[str] | None, typer.Option(help="OMPL geometric planners (default RRTConnect,RRT).")
    ] = None,
    riddles: Annotated[list[str] | None, typer.Option(help="Riddle names.")] = None,
    peers: Annotated[
        Path | None, typer.Option(help="Directory of OMPL.app peer riddles + timing jsonl.")
    ] = None,
    peer_budget: Annotated[float, typer.Option(help="auto's seconds per peer riddle.")] = 60.0,
    out: Annotated[Path, typer.Option(help="Output directory.")] = Path("benchmarks/results"),
) -> None:
    """OMPL (all pieces at once: a relaxation) against auto on the same riddles."""
    from .bench import ompl_peer
    from .bench import peers as peer_mod

    err = _console(stderr=True)
    ok, why = ompl_peer.available()
    if not ok:
        err.print(f"OMPL skipped: {why}", markup=False)
    names = _split(riddles)
    report = peer_mod.run_ompl_bench(
        names, _split(planners) or ["RRTConnect", "RRT"], seeds=seeds, time_limit=time_limit,
        budget_s=budget, peers_dir=peers, peer_budget=peer_budget, out_dir=out,
        run_ompl=ok, log=lambda m: err.print(m, markup=False),
    )
    _console().print(report, markup=False)


@bench_app.command("scaling")
def bench_scaling(
    pieces: Annotated[str, typer.Option(help="Piece counts.")] = "2,5,10,20,30,50",
    seeds: Annotated[int, typer.Option(help="Seeds per count.", min=1)] = 3,
    budget: Annotated[float, typer.Option(help="auto's seconds per riddle.", min=0)] = 60.0,
    walk_per_piece: Annotated[int, typer.Option(help="Backward-walk moves per piece.")] = 3,
    out: Annotated[Path, typer.Option(help="Output directory.")] = Path("benchmarks/results"),
) -> None:
    """auto and the kernel's batch on synthetic riddles of 2 to 50 pieces."""
    from .bench import scaling

    err = _console(stderr=True)
    counts = [int(x) for x in pieces.split(",") if x.strip()]
    text = scaling.run_scaling(counts, seeds=seeds, budget_s=budget, out_dir=out,
                               walk_per_piece=walk_per_piece,
                               log=lambda m: err.print(m, markup=False))
    _console().print(text, markup=False)


def main(argv: list[str] | None = None) -> int:
    """Run the command line with ``argv`` (default: ``sys.argv[1:]``); return the exit code."""
    try:
        app(args=argv, prog_name="displace")
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return 0
