"""Odd but legal riddles are accepted with warnings."""

from __future__ import annotations

import json
from pathlib import Path

from displace.riddle.io import loads, read_problems

BASE = json.loads((Path(__file__).parent / "valid_by_hand.json").read_text())


def _problems(doc, tmp_path):
    f = tmp_path / "r.json"
    f.write_text(json.dumps(doc))
    return read_problems(f)


def test_hand_written_file_is_valid(tmp_path):
    riddle, problems = _problems(BASE, tmp_path)
    assert riddle is not None and problems == []
    assert riddle.piece("O1").moves == frozenset({"x", "y", "rotate"})
    assert riddle.piece("O1").anchor == (7.5, 7.5)  # default: the centroid


def test_target_inside_a_wall_is_a_warning(tmp_path):
    doc = json.loads(json.dumps(BASE))
    doc["targets"][0]["anchor"] = [5.25, 7]
    riddle, problems = _problems(doc, tmp_path)
    assert riddle is not None
    [w] = problems
    assert w.severity == "warning" and w.path == "targets[0]" and "wall 'R1'" in w.message


def test_piece_that_never_moves_is_a_warning(tmp_path):
    doc = json.loads(json.dumps(BASE))
    doc["pieces"][1]["moves"] = []
    riddle, problems = _problems(doc, tmp_path)
    assert riddle is not None
    assert [p.path for p in problems] == ["pieces[1].moves"]
    assert "never move" in problems[0].message


def test_touching_pieces_are_legal(tmp_path):
    doc = json.loads(json.dumps(BASE))
    doc["pieces"][1]["polygon"] = [[3, 4], [4, 4], [4, 5], [3, 5]]  # shares M's right edge
    riddle, problems = _problems(doc, tmp_path)
    assert riddle is not None and problems == []


def test_non_convex_pieces_and_border_are_legal():
    doc = json.loads(json.dumps(BASE))
    doc["border"] = [[0, 0], [15, 0], [15, 10], [10, 10], [10, 8], [0, 8]]
    doc["pieces"][1]["polygon"] = [[7, 5], [9, 5], [9, 7], [8, 7], [8, 6], [7, 6]]  # an L
    riddle = loads(json.dumps(doc))
    assert len(riddle.piece("O1").polygon) == 6
