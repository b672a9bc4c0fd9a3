"""`displace generate`, `rate`, `hint`, `catalogue` and `solve --metric` from the command line."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from displace.cli import app

runner = CliRunner()


def _run(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_generate_writes_valid_verified_reproducible_files(tmp_path):
    for out in ("a", "b"):
        r = _run("generate", "rush-hour", "--count", 2, "--seed", 1, "--min-moves", 10,
                 "-o", tmp_path / out)
        assert r.exit_code == 0, r.output
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert names == ["rush-hour-1-01.json", "rush-hour-1-01.solution.json",
                     "rush-hour-1-02.json", "rush-hour-1-02.solution.json"]
    for name in names:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    for stem in ("rush-hour-1-01", "rush-hour-1-02"):
        riddle = tmp_path / "a" / f"{stem}.json"
        assert _run("validate", riddle).exit_code == 0
        assert _run("verify", riddle, tmp_path / "a" / f"{stem}.solution.json").exit_code == 0
        doc = json.loads((tmp_path / "a" / f"{stem}.solution.json").read_text())
        assert doc["optimal"] and len(doc["moves"]) >= 10


def test_generate_refuses_bad_bounds_and_families(tmp_path):
    r = _run("generate", "rush-hour", "--min-moves", 20, "--max-moves", 10, "-o", tmp_path)
    assert r.exit_code == 2 and "less than" in r.output
    r = _run("generate", "tangram", "-o", tmp_path)
    assert r.exit_code == 2 and "rush-hour" in r.output


@pytest.mark.parametrize(("metric", "count", "unit"), [("moves", 90, "moves"), ("path", 81, "moves"),
                                                        ("steps", 116, "steps")])
def test_solve_klotski_in_each_metric(metric, count, unit):
    r = _run("solve", "puzzles/klotski", "--metric", metric)
    assert r.exit_code == 0, r.output
    assert f"solved klotski in {count} {unit} (optimal in {metric})" in r.output


def test_solve_metric_off_the_lattice_says_why():
    r = _run("solve", "thesis/obstacles-2", "--metric", "path")
    assert r.exit_code == 2 and "sliding-block" in r.output


def test_rate_json_has_the_documented_keys():
    r = _run("rate", "puzzles/rush-hour-51", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    assert doc["moves"] == 51 and doc["optimal"] and doc["path_moves"] == 51 and doc["steps"] == 81
    assert doc["states"] == 4780 and doc["dead_ends"] == 0 and doc["branching"] > 1
    assert doc["score"] == 88


def test_hint_from_the_start_and_after_a_prefix(tmp_path):
    r = _run("hint", "thesis/translation")
    assert r.exit_code == 0 and "next:" in r.output
    prefix = tmp_path / "p.solution.json"
    r = _run("solve", "puzzles/rush-hour-51", "-o", prefix)
    doc = json.loads(prefix.read_text())
    doc["moves"] = doc["moves"][:10]
    prefix.write_text(json.dumps(doc))
    r = _run("hint", "puzzles/rush-hour-51", "--after", prefix, "--json")
    assert r.exit_code == 0, r.output
    assert json.loads(r.output)["remaining"] == 40


def test_catalogue_commands(tmp_path):
    db = tmp_path / "c.sqlite"
    r = _run("generate", "rush-hour", "--count", 2, "--seed", 2, "--min-moves", 6,
             "-o", tmp_path, "--catalogue", "--db", db)
    assert r.exit_code == 0, r.output
    assert _run("catalogue", "add", "thesis/translation", "--family", "thesis", "--db", db).exit_code == 0
    listing = _run("catalogue", "list", "--family", "rush-hour", "--order", "difficulty", "--db", db)
    assert "rush-hour-2-01" in listing.output and "translation" not in listing.output
    assert "score" in _run("catalogue", "show", "translation", "--db", db).output
    out = tmp_path / "t.json"
    assert _run("catalogue", "export", "translation", "-o", out, "--db", db).exit_code == 0
    assert _run("verify", out, tmp_path / "t.solution.json").exit_code == 0
    assert _run("catalogue", "remove", "translation", "--db", db).exit_code == 0
    assert _run("catalogue", "show", "translation", "--db", db).exit_code == 2
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(b"garbage" * 200)
    r = _run("catalogue", "list", "--db", bad)
    assert r.exit_code == 2 and "not a displace catalogue" in r.output
