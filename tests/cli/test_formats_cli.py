"""import svg / import grid / export --svg --grid / render --animate, run in-process."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

from typer.testing import CliRunner

from displace.cli import app
from displace.riddle.io import load

runner = CliRunner()

DRAWING = """<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 60">
  <rect x="0" y="0" width="100" height="60" fill="none" stroke="black"/>
  <rect id="M" x="5" y="40" width="10" height="10" fill="green"/>
  <rect id="O1" x="40" y="20" width="10" height="30" fill="blue" data-moves="y"/>
  <rect x="60" y="0" width="5" height="20" fill="black"/>
  <rect x="85" y="40" width="10" height="10" fill="none" stroke="red"/>
</svg>
"""


def test_import_svg_writes_the_riddle_and_a_summary(tmp_path):
    src = tmp_path / "yard.svg"
    src.write_text(DRAWING, encoding="utf-8")
    out = tmp_path / "yard.json"
    result = runner.invoke(app, ["import", "svg", str(src), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "2 pieces (main M), 1 wall, a target for M; wrote" in result.output
    r = load(out)
    assert (r.name, r.main.id, r.piece("O1").moves) == ("yard", "M", frozenset({"y"}))
    printed = runner.invoke(app, ["import", "svg", str(src)])
    assert printed.exit_code == 0 and json.loads(printed.stdout)["name"] == "yard"


def test_import_svg_refuses_broken_drawings_and_writes_nothing(tmp_path):
    src = tmp_path / "broken.svg"
    src.write_text(DRAWING.replace('fill="blue"', 'fill="#ffd700"').replace(
        '<rect x="60"', '<path id="open" d="M 1 1 L 5 5" fill="black"/><rect x="60"'
    ), encoding="utf-8")  # fmt: skip
    out = tmp_path / "broken.json"
    result = runner.invoke(app, ["import", "svg", str(src), "-o", str(out)])
    assert result.exit_code == 2 and not out.exists()
    assert "rect#O1: unknown colour #ffd700 (fill)" in result.output
    assert "path#open: open path" in result.output
    roles = tmp_path / "roles.json"
    roles.write_text('{"gold": "obstacle", "#000": "wall"}', encoding="utf-8")
    fixed = src.read_text().replace('<path id="open" d="M 1 1 L 5 5" fill="black"/>', "")
    src.write_text(fixed, encoding="utf-8")
    ok = runner.invoke(app, ["import", "svg", str(src), "--roles", str(roles), "-o", str(out)])
    assert ok.exit_code == 0, ok.output
    roles.write_text('{"gold": "piece"}', encoding="utf-8")
    bad = runner.invoke(app, ["import", "svg", str(src), "--roles", str(roles)])
    assert bad.exit_code == 2 and "role 'piece' is not one of" in bad.output


def test_import_svg_options(tmp_path):
    src = tmp_path / "rough.svg"
    src.write_text(DRAWING.replace('x="5" y="40"', 'x="5.3" y="39.8"'), encoding="utf-8")
    out = tmp_path / "r.json"
    assert (
        runner.invoke(app, ["import", "svg", str(src), "--snap", "1", "-o", str(out)]).exit_code
        == 0
    )
    assert load(out).main.anchor == (10, 15)
    neg = runner.invoke(app, ["import", "svg", str(src), "--chord-error", "-1"])
    assert neg.exit_code == 2 and "--chord-error must be positive" in neg.output


def test_export_svg_reads_back(tmp_path):
    drawing = tmp_path / "o8.svg"
    result = runner.invoke(app, ["export", "thesis/obstacles-8", "--svg", str(drawing)])
    assert result.exit_code == 0 and ET.parse(drawing)
    out = tmp_path / "o8.json"
    again = runner.invoke(app, ["import", "svg", str(drawing), "-o", str(out)])
    assert again.exit_code == 0, again.output
    assert "9 pieces (main M), a target for M" in again.output
    assert load(out).targets == load("thesis/obstacles-8").targets


def test_export_and_import_grid(tmp_path):
    result = runner.invoke(app, ["export", "puzzles/klotski", "--grid"])
    assert result.exit_code == 0 and "ABBC\nABBC\nDEEF\nDGHF\nI..J\ntarget B 1 3\n" in result.stdout
    grid = tmp_path / "klotski.txt"
    grid.write_text(result.stdout, encoding="utf-8")
    out = tmp_path / "k.json"
    back = runner.invoke(app, ["import", "grid", str(grid), "-o", str(out)])
    assert back.exit_code == 0 and "10 blocks (main B), 0 wall cells" in back.output
    assert load(out).main.polygon == load("puzzles/klotski").main.polygon
    refused = runner.invoke(app, ["export", "intro/rings", "--grid"])
    assert refused.exit_code == 2
    assert "does not fit a grid: wall 'W' is not an axis-aligned rectangle" in refused.output
    grid.write_text("AB\nA*\ntarget A 0 0\n", encoding="utf-8")
    bad = runner.invoke(app, ["import", "grid", str(grid)])
    assert bad.exit_code == 2 and "line 2, column 2: unexpected character '*'" in bad.output


def test_render_animate_writes_an_animated_svg(tmp_path):
    solution = tmp_path / "sol.json"
    solved = runner.invoke(app, ["solve", "thesis/translation", "-o", str(solution)])
    assert solved.exit_code == 0
    animated = tmp_path / "anim.svg"
    result = runner.invoke(
        app,
        [
            "render",
            "thesis/translation",
            str(solution),
            "-o",
            str(animated),
            "--animate",
            "--seconds-per-move",
            "0.5",
            "--hold",
            "0.25",
        ],
    )
    assert result.exit_code == 0 and "an animated SVG of 1.5 s" in result.output
    assert 'dur="1.5s"' in animated.read_text()
    picture = tmp_path / "pic.svg"
    assert (
        runner.invoke(
            app, ["render", "thesis/translation", str(solution), "-o", str(picture)]
        ).exit_code
        == 0
    )
    assert "<animateTransform" not in picture.read_text()
    png = runner.invoke(
        app,
        ["render", "thesis/translation", str(solution), "-o", str(tmp_path / "x.png"), "--animate"],
    )
    assert png.exit_code == 2 and "an animation is a .gif, .mp4, .svg file" in png.output
    from_solve = runner.invoke(
        app, ["solve", "thesis/translation", "--animate", str(tmp_path / "s.svg")]
    )
    assert from_solve.exit_code == 0 and (tmp_path / "s.svg").exists()


def test_every_command_reads_drawings_and_grids_by_their_suffix(tmp_path):
    """`displace solve x.svg` and `x.txt` need no import step (the default options)."""
    drawing = tmp_path / "yard.svg"
    drawing.write_text(DRAWING, encoding="utf-8")
    solved = runner.invoke(app, ["solve", str(drawing)])
    assert solved.exit_code == 0 and "solved" in solved.output, solved.output
    grid = tmp_path / "slide.txt"
    grid.write_text("; B must step down\nAB.\n.B.\n...\ntarget A 2 0\nmoves B y\n", encoding="utf-8")
    assert load(grid).main.id == "A" and load(grid).piece("B").moves == frozenset({"y"})
    solved = runner.invoke(app, ["solve", str(grid)])
    assert solved.exit_code == 0 and "B -y 1" in solved.output, solved.output
    bad = tmp_path / "bad.txt"
    bad.write_text("AA\nA.\ntarget A 0 0\n", encoding="utf-8")
    refused = runner.invoke(app, ["validate", str(bad)])
    assert refused.exit_code == 2 and "line 2, column 2: block A" in refused.output
    broken = tmp_path / "broken.svg"
    broken.write_text(DRAWING.replace('fill="blue"', 'fill="#ff0"'), encoding="utf-8")
    refused = runner.invoke(app, ["solve", str(broken)])
    assert refused.exit_code == 2 and "rect#O1: unknown colour #ffff00" in refused.output
