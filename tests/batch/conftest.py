"""Shared by the batch tests: a few lines of the Rush Hour sample as an input file."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture
def positions(tmp_path, sample_lines):
    """Write ``count`` positions to a text file: of every depth, or (``shallow``) of 3 to 9 moves.

    The sample is sorted by moves; a shallow position is solved in a few
    milliseconds, so a test of the machinery spends its time on the machinery.
    """

    def write(count: int = 200, *, shallow: bool = False, name: str = "positions.txt") -> Path:
        picked = sample_lines[:3000:15] if shallow else sample_lines[::90]
        path = tmp_path / name
        path.write_text("\n".join(picked[:count]) + "\n", encoding="ascii")
        return path

    return write
