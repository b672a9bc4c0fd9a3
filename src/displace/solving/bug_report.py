"""Bug reports: when displace catches itself in an error, it writes the evidence to a file.

A report is one JSON file (``displace-bug/1``) holding what went wrong, the riddle
itself (a ``displace-riddle/1`` document, so the case can be replayed with
``displace solve``), the planner's settings, the rejected answer and the
versions of displace and its engines.  Reports go to ``$DISPLACE_BUG_DIR`` when
that is set, else to ``displace-bugs`` in the system's temporary folder.

Examples
--------
>>> import json, os, tempfile
>>> from displace.riddle.io import load
>>> os.environ["DISPLACE_BUG_DIR"] = tempfile.mkdtemp()
>>> path = write_bug_report("example", load("thesis/rotation"), {"note": "a test"})
>>> doc = json.loads(path.read_text())
>>> doc["format"], doc["what"], doc["riddle"]["name"], doc["details"]["note"]
('displace-bug/1', 'example', 'rotation', 'a test')
>>> del os.environ["DISPLACE_BUG_DIR"]
"""

from __future__ import annotations

import json
import os
import platform
import re
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from ..riddle.io import document_of
from ..riddle.riddle import Riddle

__all__ = ["BUG_DIR_ENV", "BUG_FORMAT", "bug_dir", "write_bug_report"]

BUG_FORMAT = "displace-bug/1"
BUG_DIR_ENV = "DISPLACE_BUG_DIR"


def bug_dir() -> Path:
    """The folder bug reports are written to (created when missing)."""
    where = os.environ.get(BUG_DIR_ENV) or os.path.join(tempfile.gettempdir(), "displace-bugs")
    path = Path(where)
    path.mkdir(parents=True, exist_ok=True)
    return path


def write_bug_report(what: str, riddle: Riddle, details: dict[str, Any]) -> Path:
    """Write one report (``what`` in a few words, ``details`` JSON-able) and return its path."""
    doc = {
        "format": BUG_FORMAT,
        "what": what,
        "when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "versions": _versions(),
        "details": details,
        "riddle": document_of(riddle),
    }
    slug = re.sub(r"[^A-Za-z0-9_.-]+", "-", riddle.name).strip("-")[:60] or "riddle"
    fd, name = tempfile.mkstemp(prefix=f"{slug}-", suffix=".json", dir=bug_dir())
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        json.dump(doc, fh, indent=1, default=str)
        fh.write("\n")
    return Path(name)


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    import numpy
    import shapely

    try:
        displace = version("displace")
    except PackageNotFoundError:  # run from a source tree that was never installed
        displace = "unknown"
    return {
        "displace": displace,
        "python": sys.version.split()[0],
        "numpy": numpy.__version__,
        "shapely": shapely.__version__,
        "platform": platform.platform(),
    }
