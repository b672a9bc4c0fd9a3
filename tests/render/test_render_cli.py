"""`displace render`, `solve --animate/--picture` and `show --cells/--cobstacle`."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from displace.cli import app
from displace.motion.moves import Move
from displace.motion.solution import Solution
from displace.riddle.io import load

PIL = pytest.importorskip("PIL.Image")
runner = CliRunner()


@pytest.fixture
def solution_file(tmp_path):
    riddle = load("thesis/translation")
    moves = [Move.parse("O -y 2"), Move.parse("M +y 2"), Move.parse("M +x 10")]
    path = tmp_path / "s.json"
    path.write_text(Solution.from_moves(riddle, moves, status="solved").dumps())
    return path


def test_render_gif_and_picture(tmp_path, solution_file):
    out = tmp_path / "a.gif"
    args = ["render", "thesis/translation", str(solution_file), "-o", str(out)]
    result = runner.invoke(
        app, [*args, "--width", "120", "--fps", "5", "--seconds-per-move", "0.4"]
    )
    assert result.exit_code == 0, result.output
    assert PIL.open(out).n_frames == 3 * 2 + 1
    for suffix in ("png", "svg", "pdf"):
        pic = tmp_path / f"p.{suffix}"
        result = runner.invoke(
            app,
            ["render", "thesis/translation", str(solution_file), "-o", str(pic), "--width", "200"],
        )
        assert result.exit_code == 0, result.output
        assert pic.stat().st_size > 100
    step = tmp_path / "step.svg"
    result = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(step), "--step", "2"]
    )
    assert result.exit_code == 0
    root = ET.parse(step).getroot()
    [main] = [e for e in root.iter() if e.get("class") == "piece" and e.get("fill") == "#1a9e1a"]
    assert main.get("points") == "2,6 3,6 3,8 2,8"  # M after "M +y 2"


def test_render_refuses_bad_input(tmp_path, solution_file):
    bad = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(tmp_path / "x.bmp")]
    )
    assert bad.exit_code == 2 and ".gif" in bad.output
    other = runner.invoke(
        app, ["render", "thesis/obstacles-2", str(solution_file), "-o", str(tmp_path / "x.png")]
    )
    assert other.exit_code == 2 and "no piece" in other.output


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="ffmpeg is installed here")
def test_mp4_without_ffmpeg_says_so(tmp_path, solution_file):
    result = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(tmp_path / "a.mp4")]
    )
    assert result.exit_code == 2 and "ffmpeg" in result.output and ".gif" in result.output
    assert not (tmp_path / "a.mp4").exists()


def test_solve_animate_and_picture(tmp_path, monkeypatch):
    import displace.render.animate as animate

    monkeypatch.setattr(animate, "frames_per_move", lambda fps, spm: 2)  # keep the test fast
    gif, svg = tmp_path / "s.gif", tmp_path / "s.svg"
    result = runner.invoke(
        app, ["solve", "thesis/obstacles-2", "--animate", str(gif), "--picture", str(svg)]
    )
    assert result.exit_code == 0, result.output
    moves = [line for line in result.output.splitlines() if line.strip()[:2].rstrip(".").isdigit()]
    assert PIL.open(gif).n_frames == 2 * len(moves) + 1
    root = ET.parse(svg).getroot()
    assert any(e.get("class") == "ghost" for e in root.iter())
    bad = runner.invoke(app, ["solve", "thesis/obstacles-2", "--animate", str(tmp_path / "x.png")])
    assert bad.exit_code == 2


def test_show_cells_and_cobstacle(tmp_path):
    out = tmp_path / "c.svg"
    result = runner.invoke(app, ["show", "thesis/obstacles-2", "--cells", "M", "-o", str(out)])
    assert result.exit_code == 0, result.output
    texts = [e.text for e in ET.parse(out).getroot().iter() if e.get("class") == "text"]
    assert texts == [str(k) for k in range(1, 16)]
    out = tmp_path / "o.png"
    result = runner.invoke(app, ["show", "thesis/obstacles-2", "--cobstacle", "O1", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert PIL.open(out).size[0] == 800
    bad = runner.invoke(app, ["show", "thesis/obstacles-2", "--cells", "Q", "-o", str(out)])
    assert bad.exit_code == 2 and "no piece" in bad.output
