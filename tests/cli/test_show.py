"""`displace show` draws what the riddle holds: colours are checked at the pieces' positions."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from displace.cli import app
from displace.render.drawing import riddle_drawing
from displace.render.palette import PALETTES, hex_to_rgb
from displace.render.png import world_to_pixel
from displace.riddle.io import load

PIL = pytest.importorskip("PIL.Image")
runner = CliRunner()


def _close(rgb, target, tol=40):
    return all(abs(a - b) <= tol for a, b in zip(rgb, target, strict=True))


def _blend(colour, opacity):
    return tuple(round(c * opacity + 255 * (1 - opacity)) for c in hex_to_rgb(colour))


def test_png_of_obstacles_8_has_the_thesis_colours(tmp_path):
    out = tmp_path / "x.png"
    result = runner.invoke(app, ["show", "thesis/obstacles-8", "-o", str(out), "--width", "600"])
    assert result.exit_code == 0, result.output
    img = PIL.open(out).convert("RGB")
    riddle = load("thesis/obstacles-8")
    to_px, height = world_to_pixel(riddle_drawing(riddle), 600)
    assert img.size == (600, height)
    pal = PALETTES["thesis"]

    def at(x, y):
        px, py = to_px((x, y))
        return img.getpixel((int(px), int(py)))

    # inside each piece, a quarter of the way from a corner to the anchor: its fill colour
    for piece in riddle.pieces:
        (cx, cy), (vx, vy) = piece.anchor, piece.polygon[0]
        colour = pal.main if piece.role == "main" else pal.obstacle
        rgb = at(vx + 0.3 * (cx - vx), vy + 0.3 * (cy - vy))
        assert _close(rgb, _blend(colour, pal.fill_opacity)), (piece.id, rgb)

    def near(x, y, colour, tol=40):
        """Some pixel within 2 px of (x, y) has ``colour`` (outlines are thin)."""
        px, py = to_px((x, y))
        return any(
            _close(img.getpixel((int(px) + dx, int(py) + dy)), colour, tol)
            for dx in range(-2, 3)
            for dy in range(-2, 3)
        )

    # the target is outlined red, empty inside; the border is black; free space is white
    assert near(12.0, 7.0, hex_to_rgb(pal.target))
    assert _close(at(12.5, 6.5), (255, 255, 255), tol=5)
    assert near(0.0, 5.0, (0, 0, 0))
    assert _close(at(4.5, 8.5), (255, 255, 255), tol=5)


def test_svg_has_one_polygon_per_piece_with_its_colour(tmp_path):
    out = tmp_path / "x.svg"
    assert runner.invoke(app, ["show", "thesis/counterheuristic", "-o", str(out)]).exit_code == 0
    root = ET.parse(out).getroot()
    polys = [e for e in root.iter() if e.tag.endswith("polygon")]
    kinds = [e.get("class") for e in polys]
    assert kinds.count("wall") == 3 and kinds.count("piece") == 1 and kinds.count("target") == 1
    [main] = [e for e in polys if e.get("class") == "piece"]
    assert main.get("fill") == PALETTES["thesis"].main


def test_bad_output_suffix(tmp_path):
    result = runner.invoke(app, ["show", "thesis/rotation", "-o", str(tmp_path / "x.bmp")])
    assert result.exit_code == 2 and ".png, .svg, .pdf" in result.output


def test_a_riddle_as_pdf_goes_through_the_one_output_dispatch(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "x.pdf"
    result = runner.invoke(app, ["show", "thesis/obstacles-2", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert out.read_bytes().startswith(b"%PDF")
