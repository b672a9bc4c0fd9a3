"""``displace list`` and ``validate``: the riddle files themselves (``export``: :mod:`.convert`)."""

from __future__ import annotations

from typing import Annotated

import typer

from .app import app, console, lit


@app.command("list")
def list_cmd() -> None:
    """List the bundled riddles: name, pieces, walls and one line of description."""
    import json

    from rich.table import Table

    from ..riddle.io import bundled_names, bundled_text

    table = Table(box=None, pad_edge=False)
    for col in ("name", "pieces", "walls", "description"):
        table.add_column(col, overflow="fold")
    for name in bundled_names():
        doc = json.loads(bundled_text(name) or "{}")
        first = doc.get("description", "").split(". ")[0].rstrip(".")
        table.add_row(name, str(len(doc.get("pieces", []))), str(len(doc.get("walls", []))), first)
    console().print(table)


@app.command()
def validate(
    files: Annotated[list[str], typer.Argument(help="Riddle files or bundled names.")],
) -> None:
    """Check riddle files; print every problem with its JSON path. Exit 2 if any is invalid."""
    from ..riddle.io import read_problems

    out, err = console(), console(stderr=True)
    bad = 0
    for source in files:
        riddle, problems = read_problems(source)
        for p in problems:
            style = "red" if p.severity == "error" else "yellow"
            err.print(f"[{style}]{lit(source)}: {lit(p)}[/{style}]")
        if riddle is None:
            bad += 1
            out.print(f"{lit(source)}: [red]invalid[/red]")
        else:
            warn = sum(p.severity == "warning" for p in problems)
            tail = f" ({warn} warning{'s' if warn != 1 else ''})" if warn else ""
            out.print(
                f"{lit(source)}: [green]valid[/green] — {lit(riddle.name)}, {len(riddle.pieces)} pieces, "
                f"{len(riddle.walls)} walls{tail}"
            )
    if bad:
        raise typer.Exit(2)
