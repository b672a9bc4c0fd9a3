"""Problems found in a riddle document: each has a severity, a JSON path and a reason.

Examples
--------
>>> str(Problem("error", "pieces[2].polygon", "fewer than 3 distinct vertices"))
'error: pieces[2].polygon: fewer than 3 distinct vertices'
>>> json_path(("pieces", 2, "polygon", 0))
'pieces[2].polygon[0]'
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Literal

__all__ = ["Problem", "json_path"]

Severity = Literal["error", "warning"]


@dataclass(frozen=True, slots=True)
class Problem:
    """One finding: ``severity`` is ``"error"`` (the file is rejected) or ``"warning"``."""

    severity: Severity
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.path}: " if self.path else ""
        return f"{self.severity}: {where}{self.message}"


def json_path(loc: Iterable[str | int]) -> str:
    """A pydantic-style location tuple as a JSON path (``walls[0].polygon``)."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out
