"""``displace import rush-hour`` and ``export --rush-hour``: every line of the sample round-trips."""

from __future__ import annotations

import json
import random

import pytest
from typer.testing import CliRunner

from displace.cli import app
from displace.lattice.rush_hour import board_string, parse_line, rush_hour_riddle
from displace.riddle.format import RiddleDocument
from displace.riddle.io import document_of, dumps, riddle_from_document

runner = CliRunner()


@pytest.mark.slow
def test_every_line_of_the_sample_round_trips_through_the_riddle_file(sample_lines):
    """What `import rush-hour` writes, read back as the file format, is the same board."""
    assert len(sample_lines) == 18_053
    for line in sample_lines:
        board = parse_line(line).board
        riddle = rush_hour_riddle(board)
        text = json.dumps(document_of(riddle))
        again = riddle_from_document(RiddleDocument.model_validate_json(text))
        assert again == riddle and board_string(again) == board, line


def test_the_commands_round_trip_seeded_lines(tmp_path, sample_lines):
    """The commands themselves, file and validation included, on 40 lines of every depth."""
    for k, line in enumerate(random.Random(17).sample(sample_lines, 40)):
        board = parse_line(line).board
        path = tmp_path / f"{k}.json"
        made = runner.invoke(app, ["import", "rush-hour", board, "-o", str(path)])
        assert made.exit_code == 0, made.output
        assert path.read_text() == dumps(rush_hour_riddle(board))
        back = runner.invoke(app, ["export", "--rush-hour", str(path)])
        assert back.exit_code == 0, back.output
        assert back.stdout == board + "\n"


def test_a_whole_database_line_and_a_name_are_accepted():
    out = runner.invoke(
        app, ["import", "rush-hour", "02 ooBoooooBoooAABooooooooooooooooooooo 14", "--name", "two"]
    )
    doc = json.loads(out.stdout)
    assert doc["name"] == "two" and [p["id"] for p in doc["pieces"]] == ["A", "B"]


def test_bad_boards_and_other_riddles_exit_2_saying_why():
    bad = runner.invoke(app, ["import", "rush-hour", "o" * 12 + "AoA" + "o" * 21])
    assert bad.exit_code == 2 and "straight line" in bad.output
    other = runner.invoke(app, ["export", "--rush-hour", "puzzles/klotski"])
    assert other.exit_code == 2 and "does not fit a Rush Hour board" in other.output
    bundled = runner.invoke(app, ["export", "--rush-hour", "puzzles/rush-hour-51"])
    assert bundled.stdout == "GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo\n"
