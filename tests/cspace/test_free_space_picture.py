"""The free-space picture: what it draws, and `displace show --free-space PIECE [--angle A]`."""

from __future__ import annotations

from typer.testing import CliRunner

from displace.cli import app
from displace.render.freespace import WINDOW, free_space_drawing
from displace.riddle.io import load

runner = CliRunner()


def test_the_picture_shows_free_space_path_and_windows():
    drawing = free_space_drawing(load("continuous/piano-corridor"), "M")
    kinds = [i.kind for i in drawing.items]
    assert "region" in kinds and "line" in kinds
    assert any(i.kind == "region" and i.fill == WINDOW for i in drawing.items)  # the turn's window
    assert any(i.kind == "dot" and i.fill == WINDOW for i in drawing.items)  # where it turns
    assert "1 component" in drawing.caption and "3 moves" in drawing.caption


def test_the_picture_at_another_angle_and_without_a_target():
    riddle = load("thesis/obstacles-2")
    drawing = free_space_drawing(riddle, "O1", angle=45)
    assert drawing.caption.startswith("O1 at 45°: free space")
    assert "path" not in drawing.caption


def test_show_free_space_writes_svg_and_png(tmp_path):
    for suffix in (".svg", ".png"):
        out = tmp_path / f"f{suffix}"
        result = runner.invoke(
            app,
            ["show", "continuous/couch-door", "--free-space", "M", "--angle", "0", "-o", str(out)],
        )
        assert result.exit_code == 0, result.output
        assert out.stat().st_size > 0 and "M at 0°" in result.output


def test_show_free_space_names_a_missing_piece_and_conflicting_options(tmp_path):
    out = tmp_path / "f.svg"
    result = runner.invoke(
        app, ["show", "continuous/couch-door", "--free-space", "Q", "-o", str(out)]
    )
    assert result.exit_code == 2 and "no piece 'Q'" in result.output
    result = runner.invoke(
        app, ["show", "thesis/rotation", "--free-space", "M", "--cells", "M", "-o", str(out)]
    )
    assert result.exit_code == 2 and "choose one of" in result.output
