"""Every rule of the riddle format has a broken file that the validator must reject clearly."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from displace.cli import app
from displace.riddle.format import MAX_FILE_BYTES
from displace.riddle.io import read_problems

BROKEN = Path(__file__).parent / "broken"
CASES = json.loads((BROKEN / "cases.json").read_text())
runner = CliRunner()


def test_corpus_is_large_enough():
    assert len(CASES) >= 25
    assert {p.name for p in BROKEN.glob("*.json")} - {"cases.json"} == set(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
def test_broken_file_is_rejected_with_path_and_reason(name):
    expected = CASES[name]
    result = runner.invoke(app, ["validate", str(BROKEN / name)])
    out = result.output
    assert result.exit_code == 2, out
    assert "Traceback" not in out
    assert result.exception is None or isinstance(result.exception, SystemExit)
    errors = [line for line in out.splitlines() if ": error: " in line]
    wanted = f"error: {expected['path']}: " if expected["path"] else "error: "
    assert any(wanted in line and expected["reason"] in line for line in errors), out


def test_library_reports_the_same_problems():
    riddle, problems = read_problems(BROKEN / "pieces_overlap.json")
    assert riddle is None
    [p] = [p for p in problems if p.severity == "error"]
    assert p.path == "pieces[1].polygon"
    assert "'O1'" in p.message and "'M'" in p.message and "0.5" in p.message


def test_every_problem_is_reported_not_only_the_first(tmp_path):
    doc = json.loads((Path(__file__).parent / "valid_by_hand.json").read_text())
    doc["pieces"][1]["moves"] = ["fly"]
    doc["pieces"][0]["polygon"] = [[2, 4], [3, 6], [3, 4], [2, 6]]
    doc["targets"][0]["piece"] = "nobody"
    f = tmp_path / "many.json"
    f.write_text(json.dumps(doc))
    _, problems = read_problems(f)
    paths = {p.path for p in problems if p.severity == "error"}
    assert {"pieces[1].moves[0]", "pieces[0].polygon", "targets[0].piece"} <= paths


def test_file_over_the_size_limit(tmp_path):
    f = tmp_path / "huge.json"
    f.write_text(" " * (MAX_FILE_BYTES + 1))
    result = runner.invoke(app, ["validate", str(f)])
    assert result.exit_code == 2
    assert "limit" in result.output and "Traceback" not in result.output


def test_missing_file():
    result = runner.invoke(app, ["validate", "no/such/riddle"])
    assert result.exit_code == 2
    assert "no such file or bundled riddle" in result.output


def test_not_utf8(tmp_path):
    f = tmp_path / "latin1.json"
    f.write_bytes(b'{"name": "\xe9"}')
    result = runner.invoke(app, ["validate", str(f)])
    assert result.exit_code == 2 and "UTF-8" in result.output
