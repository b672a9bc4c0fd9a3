"""Shared by the batch tests: the Rush Hour sample beside the repository, a few of its lines."""

from __future__ import annotations

from pathlib import Path

import pytest


def _sample() -> Path:
    """``shared/data/rush-hour/rush-hour-sample.txt`` beside the repository (or an ancestor)."""
    rel = Path("shared", "data", "rush-hour", "rush-hour-sample.txt")
    for folder in Path(__file__).resolve().parents[2:]:
        if (folder / rel).is_file():
            return folder / rel
    return rel


SAMPLE = _sample()


@pytest.fixture(scope="session")
def sample_lines() -> list[str]:
    if not SAMPLE.is_file():
        pytest.skip("the Rush Hour sample is not here")
    return SAMPLE.read_text(encoding="ascii").splitlines()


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
