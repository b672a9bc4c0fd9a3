"""Shared by every test folder: the reference data of the workplace, where it is."""

from __future__ import annotations

import pytest

from displace.bench.reference import RUSH_HOUR_SAMPLE, shared_path


@pytest.fixture(scope="session")
def sample_lines() -> list[str]:
    """The lines of the Rush Hour sample (``MOVES BOARD CLUSTER``); the test skips without it."""
    path = shared_path(*RUSH_HOUR_SAMPLE)
    if path is None:
        pytest.skip("the Rush Hour sample (shared/data/rush-hour) is not here")
    return path.read_text(encoding="ascii").splitlines()
