"""One exception tree for the whole library.

Every error displace raises on purpose derives from :class:`DisplaceError`, so a
caller can catch the library's own failures in one place and let real bugs
through.  Each also derives from the built-in error a Python caller would expect
(``ValueError`` for bad input, ``KeyError`` for an unknown piece, ``ImportError``
for a missing optional library).  Arguments out of their documented range
(a negative budget, a zero direction) raise the plain built-in errors, as Python
functions do.

::

    DisplaceError
    ├── RiddleFormatError      (ValueError)  a riddle or solution document breaks its format
    ├── InvalidMoveError       (ValueError)  a move's text cannot be parsed
    ├── IllegalMoveError       (ValueError)  a well-formed move not allowed where it is made
    ├── UnknownNameError       (ValueError)  a planner, search, heuristic, palette, stop, format…
    ├── UnknownPieceError      (KeyError)    a riddle has no piece of that id
    ├── UnsupportedRiddleError (ValueError)  a move model or planner cannot handle this riddle
    ├── GeneratorError         (RuntimeError) a riddle generator could not build what was asked
    ├── VerificationError                    a solution failed independent verification
    ├── VerificationTimeout    (TimeoutError) a replay ran past its deadline (a solve's time limit)
    ├── RendererNotAvailable   (ImportError) Pillow or matplotlib is not installed
    ├── ReaderNotAvailable     (ImportError) svgelements (reading SVG) is not installed
    └── FFmpegError            (RuntimeError) ffmpeg failed
        └── FFmpegNotFound                   ffmpeg is not on the PATH

Examples
--------
>>> from displace.planners.registry import get_planner
>>> try:
...     get_planner("dfs")
... except DisplaceError as exc:
...     print(type(exc).__name__, isinstance(exc, ValueError))
UnknownNameError True
"""

from __future__ import annotations

__all__ = [
    "DisplaceError",
    "FFmpegError",
    "FFmpegNotFound",
    "GeneratorError",
    "IllegalMoveError",
    "InvalidMoveError",
    "ReaderNotAvailable",
    "RendererNotAvailable",
    "RiddleFormatError",
    "UnknownNameError",
    "UnknownPieceError",
    "UnsupportedRiddleError",
    "VerificationError",
    "VerificationTimeout",
]


class DisplaceError(Exception):
    """Root of every error raised by displace."""


class RiddleFormatError(DisplaceError, ValueError):
    """A riddle (or solution) document breaks the file format.

    ``problems`` holds every problem found, not only the first, so a person can fix
    the file in one go.
    """

    def __init__(self, problems: list, source: str = "") -> None:
        self.problems = list(problems)
        self.source = source
        head = f"{source}: " if source else ""
        lines = [f"{head}{len(self.problems)} problem(s)"] + [f"  {p}" for p in self.problems]
        super().__init__("\n".join(lines))


class InvalidMoveError(DisplaceError, ValueError):
    """A move's text form cannot be parsed (syntax)."""


class IllegalMoveError(DisplaceError, ValueError):
    """A move is well formed but not allowed in the given state (collision, forbidden motion)."""


class UnknownNameError(DisplaceError, ValueError):
    """A name displace does not know (planner, search, heuristic, palette, stop, file format);
    the message lists the valid ones."""


class UnknownPieceError(DisplaceError, KeyError):
    """A riddle has no piece of the given id."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class UnsupportedRiddleError(DisplaceError, ValueError):
    """A move model or planner cannot handle this riddle (and says why)."""


class GeneratorError(DisplaceError, RuntimeError):
    """A riddle generator could not build a riddle with the properties asked for."""


class VerificationError(DisplaceError):
    """A solution failed independent verification: always a bug when a planner produced it."""


class VerificationTimeout(DisplaceError, TimeoutError):
    """A replay ran past the deadline it was given (the time limit of a solve): nothing was proven."""


class RendererNotAvailable(DisplaceError, ImportError):
    """An output needs an optional library: ``pip install 'displace[render]'``."""


class ReaderNotAvailable(DisplaceError, ImportError):
    """An input format needs an optional library: ``pip install 'displace[svg]'``."""


class FFmpegError(DisplaceError, RuntimeError):
    """ffmpeg (MP4 output) failed."""


class FFmpegNotFound(FFmpegError):
    """MP4 output needs the ``ffmpeg`` program on the PATH."""
