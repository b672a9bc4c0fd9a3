"""Where the workplace's reference data is: OMPL's planar problems, the Rush Hour sample.

The data is not part of displace: it lies in a folder ``shared/`` beside the
repository (or above it).  :func:`shared_path` finds a file or folder there,
looking upward from this package and from the working directory; the
environment variable ``DISPLACE_SHARED`` names the ``shared`` folder outright.
Benchmarks and tests that need the data skip, saying so, where it is absent.

Examples
--------
>>> p = shared_path("data", "rush-hour", "rush-hour-sample.txt")
>>> p is None or p.name == "rush-hour-sample.txt"
True
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["OMPL_PLANAR", "RUSH_HOUR_SAMPLE", "shared_path"]

OMPL_PLANAR = ("peers", "ompl-planar")
"""OMPL.app's five planar problems in displace's format, with OMPL's recorded times."""
RUSH_HOUR_SAMPLE = ("data", "rush-hour", "rush-hour-sample.txt")
"""18,053 Rush Hour positions with their proven optimal move counts (``MOVES BOARD CLUSTER``)."""


def shared_path(*parts: str) -> Path | None:
    """``shared/<parts>`` in the first folder above this package or the working directory that has it."""
    rel = Path(*parts)
    named = os.environ.get("DISPLACE_SHARED")
    if named:
        return Path(named, rel) if Path(named, rel).exists() else None
    for start in (Path(__file__).resolve(), Path.cwd().resolve()):
        for folder in start.parents:
            if (folder / "shared" / rel).exists():
                return folder / "shared" / rel
    return None
