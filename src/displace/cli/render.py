"""``displace render``: a solution file as an animation or one picture."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .app import (
    RiddleArg,
    app,
    check_names,
    draw_solution,
    fail,
    load_or_exit,
    load_solution_or_exit,
)


@app.command()
def render(
    riddle: RiddleArg,
    solution: Annotated[Path, typer.Argument(help="A displace-solution/1 file.")],
    output: Annotated[
        Path,
        typer.Option(
            "-o",
            "--output",
            help="Animation (.gif, .mp4; .svg with --animate) or picture (.png, .svg, .pdf).",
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
    animate: Annotated[
        bool,
        typer.Option(
            "--animate", help="With -o out.svg: an animated SVG (plays in a browser) instead."
        ),
    ] = False,
) -> None:
    """Draw a solution: an animation (.gif, .svg with --animate; .mp4 with ffmpeg) or one picture.

    The picture shows each piece's anchor trajectory, faint ghosts of the moved
    pieces' poses and the move numbers; with --step K, the riddle after K moves.
    """
    from ..render.drawing import resolve_palette
    from ..render.output import ANIMATION_CHOICES, ANIMATION_SUFFIXES, PICTURE_SUFFIXES

    check_names(palette=lambda: resolve_palette(palette))
    suffixes = ANIMATION_SUFFIXES + PICTURE_SUFFIXES
    if output.suffix.lower() not in suffixes:
        raise fail(f"{output}: choose a {', '.join(suffixes)} file name")
    if animate and output.suffix.lower() not in ANIMATION_CHOICES:
        raise fail(f"{output}: an animation is a {', '.join(ANIMATION_CHOICES)} file")
    r = load_or_exit(riddle, show_warnings=False)
    sol = load_solution_or_exit(solution)
    try:
        for m in sol.moves:
            r.index(m.piece)
    except KeyError as exc:
        raise fail(f"{solution}: {exc}") from None
    if step is not None and step > len(sol.moves):
        raise fail(f"--step {step}: the solution has {len(sol.moves)} moves")
    draw_solution(
        output, r, sol, step=step, width=width, fps=fps, seconds_per_move=seconds_per_move,
        hold=hold, palette=palette, animated=animate,
    )  # fmt: skip
