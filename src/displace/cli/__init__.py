"""Layer 9, the command line: ``displace solve|verify|render|show|list|validate|export|import|bench|serve|batch``.

Each command is a thin layer over the library, in a module of its own:
:mod:`.riddles` (list, validate), :mod:`.convert` (export, import svg|grid|rush-hour),
:mod:`.solve`, :mod:`.verify`, :mod:`.show`, :mod:`.render`, :mod:`.bench`,
:mod:`.serve`, :mod:`.batch`; :mod:`.app` holds the typer
application and what the commands share (loading input or exiting 2, exit codes,
printing errors).  Heavy modules (numpy, shapely, Pillow) are imported inside the
commands, so the command line starts fast.  Exit codes: 0 success, 1 a negative
answer (unsolvable with a proof, invalid solution), 2 invalid input, 3 gave up
(a limit was reached, or a move model was searched to the end: no proof).
"""

from .app import app, main

# each module registers its commands, in the order `displace --help` lists them
# isort: off
from . import riddles, convert, show, solve, render, verify, bench, serve, batch  # noqa: F401
from . import generate, rate, catalogue  # noqa: F401
# isort: on

__all__ = ["app", "main"]
