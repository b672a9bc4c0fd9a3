"""``displace bench speed``: the table of issue 14's goals, written with the machine (no timed assertions)."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from displace.bench import speed
from displace.cli import app


def test_speed_rows_hold_the_answer_the_spread_and_the_goal(tmp_path):
    rows = speed.run_speed(runs=2, cases=[speed.CASES[0], speed.CASES[-1]])
    first, unsolvable = rows
    assert first["riddle"] == "thesis/translation" and first["answer"] == "2 moves"
    assert unsolvable["answer"] == "unsolvable"
    for r in rows:
        assert r["runs"] == 2 and 0 < r["min_s"] <= r["median_s"] <= r["max_s"]
        assert r["goal_ratio"] == r["goal_s"] / r["median_s"]
        assert r["meets_goal"] == (r["median_s"] <= r["goal_s"])
    text = speed.format_speed(rows)
    assert "goal / median" in text and "8-puzzle 213456780 (unsolvable)" in text
    txt, js = speed.write_speed(rows, tmp_path)
    assert txt.name == "solve-speed-goals.txt" and "machine:" in txt.read_text()
    doc = json.loads(js.read_text())
    assert {"cpu", "cores", "python", "numpy", "displace"} <= set(doc["machine"])
    assert [r["riddle"] for r in doc["rows"]] == [r["riddle"] for r in rows]


def test_the_cli_prints_the_table_and_writes_it(tmp_path, monkeypatch):
    monkeypatch.setattr(speed, "CASES", speed.CASES[:1])
    result = CliRunner().invoke(app, ["bench", "speed", "--runs", "1", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "thesis/translation" in result.output and "goal / median" in result.output
    assert (tmp_path / "solve-speed-goals.json").is_file()
