"""Without Chromium the browser tests skip loudly, or fail when ``DISPLACE_REQUIRE_BROWSER`` is set (CI)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).parent
ONE_TEST = f"{HERE / 'test_browser.py'}::test_address_opens_a_riddle_at_once"


def run_without_chromium(**env: str) -> subprocess.CompletedProcess[str]:
    clean = {k: v for k, v in os.environ.items() if k != "DISPLACE_REQUIRE_BROWSER"}
    clean |= {"DISPLACE_CHROMIUM": str(HERE / "no-such-chromium"), **env}
    return subprocess.run(
        [sys.executable, "-m", "pytest", ONE_TEST, "-o", "addopts=--import-mode=importlib",
         "-p", "no:cacheprovider", "-rs"],
        capture_output=True, text=True, env=clean, timeout=300,
    )  # fmt: skip


def test_a_missing_browser_is_a_loud_skip():
    run = run_without_chromium()
    assert run.returncode == 0, run.stdout + run.stderr
    assert "1 skipped" in run.stdout
    assert "THE BROWSER TESTS WERE SKIPPED" in run.stdout
    assert "no-such-chromium is not a file" in run.stdout


def test_a_missing_browser_fails_when_required():
    run = run_without_chromium(DISPLACE_REQUIRE_BROWSER="1")
    assert run.returncode == 1, run.stdout + run.stderr
    assert "1 error in" in run.stdout and " skipped" not in run.stdout.splitlines()[-1]
    assert "BROWSER TESTS CANNOT RUN (DISPLACE_REQUIRE_BROWSER is set)" in run.stdout
