"""Messages that name an extra, a program or a file print it literally, and say what to install."""

from __future__ import annotations

import json
import sys

import pytest
from typer.testing import CliRunner

from displace.cli import app

runner = CliRunner()
INSTALL = "pip install 'displace[render]'"


@pytest.fixture
def solution_file(tmp_path):
    out = tmp_path / "sol.json"
    result = runner.invoke(app, ["solve", "thesis/translation", "-o", str(out)])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture
def no_pillow(monkeypatch):
    """Pillow made unimportable (``None`` in ``sys.modules`` stops an import)."""
    for name in [m for m in sys.modules if m == "PIL" or m.startswith("PIL.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "PIL", None)


def test_png_without_pillow_names_the_extra_literally(tmp_path, no_pillow):
    result = runner.invoke(app, ["show", "thesis/rotation", "-o", str(tmp_path / "r.png")])
    assert result.exit_code == 2
    assert "PNG output needs Pillow" in result.output
    assert INSTALL in result.output, result.output  # rich used to eat "[render]"


def test_gif_without_pillow_says_what_to_install(tmp_path, no_pillow, solution_file):
    result = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(tmp_path / "a.gif")]
    )
    assert result.exit_code == 2
    assert "animation" in result.output and "Pillow" in result.output
    assert INSTALL in result.output


def test_pdf_without_matplotlib_says_what_to_install(tmp_path, monkeypatch, solution_file):
    for name in [m for m in sys.modules if m == "matplotlib" or m.startswith("matplotlib.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(tmp_path / "a.pdf")]
    )
    assert result.exit_code == 2
    assert "PDF output needs matplotlib" in result.output and INSTALL in result.output


def test_mp4_without_ffmpeg_says_what_to_install(tmp_path, monkeypatch, solution_file):
    import displace.render.animate as animate

    real_which = animate.shutil.which
    monkeypatch.setattr(
        animate.shutil, "which", lambda name: None if name == "ffmpeg" else real_which(name)
    )
    result = runner.invoke(
        app, ["render", "thesis/translation", str(solution_file), "-o", str(tmp_path / "a.mp4")]
    )
    assert result.exit_code == 2
    assert "apt-get install ffmpeg" in result.output and "brew install ffmpeg" in result.output
    assert ".gif" in result.output
    assert not (tmp_path / "a.mp4").exists()


def test_names_with_brackets_print_literally(tmp_path):
    doc = json.loads(json.dumps({
        "format": "displace-riddle/1", "name": "box[red]",
        "border": [[0, 0], [4, 0], [4, 2], [0, 2]],
        "pieces": [{"id": "M[x]", "role": "main", "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}],
        "targets": [{"piece": "nobody[bold]", "anchor": [3.5, 0.5]}],
    }))  # fmt: skip
    f = tmp_path / "[render].json"
    f.write_text(json.dumps(doc))
    result = runner.invoke(app, ["validate", str(f)])
    assert result.exit_code == 2
    assert "[render].json" in result.output
    assert "'nobody[bold]'" in result.output and "M[x]" in result.output
    doc["targets"][0]["piece"] = "M[x]"
    f.write_text(json.dumps(doc))
    solved = runner.invoke(app, ["solve", str(f)])
    assert solved.exit_code == 0, solved.output
    assert "box[red]" in solved.output and "M[x] +x 3" in solved.output
