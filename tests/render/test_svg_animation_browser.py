"""The animated SVG plays in a real browser, without scripts (headless Chromium, if installed).

Chromium's virtual time runs the SMIL animation to a chosen moment before the
screenshot: at the start the main piece is where the riddle puts it, after the
last move it covers its target's outline.
"""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest

from displace.motion.moves import Move
from displace.motion.solution import Solution
from displace.render.svg_animation import write_svg_animation
from displace.riddle.io import load
from displace.verifier import verify_solution

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="needs a chromium on the PATH")
Image = pytest.importorskip("PIL.Image")


def _screenshot(svg, png, milliseconds: int):
    subprocess.run(
        [
            CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--window-size=440,300", f"--virtual-time-budget={milliseconds}",
            f"--screenshot={png}", svg.as_uri(),
        ],
        check=True, capture_output=True, timeout=120,
    )  # fmt: skip
    return np.asarray(Image.open(png).convert("RGB")).astype(int)


def _centre(mask):
    ys, xs = np.nonzero(mask)
    assert len(xs) > 50, "the colour is not drawn"
    return np.array([xs.mean(), ys.mean()])


def _green(a):  # the thesis's main piece, filled
    return (a[..., 1] - a[..., 0] > 40) & (a[..., 1] - a[..., 2] > 40)


def _red(a):  # the target's outline
    return (a[..., 0] > 180) & (a[..., 1] < 80) & (a[..., 2] < 80)


def test_the_animation_moves_the_main_piece_onto_its_target_in_chromium(tmp_path):
    riddle = load("thesis/obstacles-2")
    moves = [Move.parse(m) for m in ("M +x 4", "O2 +x 7", "M by 6,2")]
    sol = Solution.from_moves(riddle, moves, status="solved")
    assert verify_solution(riddle, sol)
    svg = tmp_path / "play.svg"
    write_svg_animation(svg, riddle, sol, width=400, seconds_per_move=0.5, hold=2.0)
    # the middle of each hold: 1 s, and 2 + 3 × 0.5 + 1 = 4.5 s (page loading takes a little)
    start = _screenshot(svg, tmp_path / "start.png", 1000)
    end = _screenshot(svg, tmp_path / "end.png", 4500)
    target = _centre(_red(start))
    assert np.linalg.norm(_centre(_green(start)) - target) > 50  # far from the target at first
    assert np.linalg.norm(_centre(_green(end)) - target) < 4  # on it after the last move
