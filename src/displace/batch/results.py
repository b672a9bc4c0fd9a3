"""The results file: one JSON object per line, appended by the driver only, read back to resume.

A run appends each line as soon as its chunk is back and flushes, so an
interrupted run (Ctrl-C, a crash, a lost machine) keeps everything it wrote.
Running the same command again reads the file first: the ids in it are done and
skipped.  A last line cut short by a crash is dropped from the file (it is
solved again), never half-read.

Examples
--------
>>> import pathlib, tempfile
>>> path = pathlib.Path(tempfile.mkdtemp()) / "results.jsonl"
>>> with ResultsFile(path) as out:
...     out.write({"id": "a", "status": "solved"})
>>> _ = path.open("a").write('{"id": "b", "sta')   # a crash mid-line
>>> [line["id"] for line in read_results(path)]
['a']
>>> path.read_text()
'{"id": "a", "status": "solved"}\\n'
"""

from __future__ import annotations

import json
from pathlib import Path
from types import TracebackType
from typing import Any

__all__ = ["ResultsFile", "read_results", "solution_path"]


def read_results(path: Path) -> list[dict[str, Any]]:
    """The complete lines of a results file (none if it does not exist); drops a torn last line."""
    if not path.exists():
        return []
    data = path.read_bytes()
    lines: list[dict[str, Any]] = []
    good = 0  # bytes of complete, readable lines
    for raw in data.splitlines(keepends=True):
        if not raw.endswith(b"\n"):
            break
        try:
            line = json.loads(raw)
        except ValueError:
            break
        if not isinstance(line, dict) or "id" not in line:
            break
        lines.append(line)
        good += len(raw)
    if good < len(data):
        with path.open("r+b") as fh:
            fh.truncate(good)
    return lines


class ResultsFile:
    """Appends result lines to ``path`` (created with its folder), one flush per :meth:`write`."""

    def __init__(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self._fh = path.open("a", encoding="utf-8")

    def write(self, *lines: dict[str, Any]) -> None:
        for line in lines:
            self._fh.write(json.dumps(line, ensure_ascii=False) + "\n")
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()

    def __enter__(self) -> ResultsFile:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


def solution_path(folder: Path, line: dict[str, Any]) -> Path:
    """Where ``--solutions`` puts a line's solution: its id made a file name.

    >>> solution_path(Path("out"), {"id": "riddles/a b.json"}).as_posix()
    'out/riddles_a_b.solution.json'
    """
    stem = line["id"].removesuffix(".json")
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in stem).strip("._") or "riddle"
    return folder / f"{safe}.solution.json"
