"""The bundled thesis riddles: present, valid, faithful to the transcription, round-tripping."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from displace.bench.thesis import THESIS_RIDDLES
from displace.cli import app
from displace.riddle.format import json_schema
from displace.riddle.io import bundled_names, dumps, load, loads

THESIS = list(THESIS_RIDDLES)
ROOT = Path(__file__).resolve().parents[2]
runner = CliRunner()


def test_all_thesis_riddles_are_bundled():
    assert set(THESIS) <= set(bundled_names())


@pytest.mark.parametrize("name", THESIS)
def test_export_then_validate(name, tmp_path):
    f = tmp_path / "r.json"
    assert runner.invoke(app, ["export", name, "-o", str(f)]).exit_code == 0
    result = runner.invoke(app, ["validate", str(f)])
    assert result.exit_code == 0, result.output
    assert "valid" in result.output and "warning" not in result.output


@pytest.mark.parametrize("name", THESIS)
def test_round_trip(name):
    r = load(name)
    assert loads(dumps(r)) == r
    assert r.main is not None and r.main.moves == frozenset({"xy", "rotate"})
    assert r.rotation_step == 1.0
    assert ("thesis" in r.description and "Table" in r.description) or name.endswith("-12")


def test_counts_match_the_thesis():
    counts = {n: (len(load(n).obstacles), len(load(n).walls)) for n in THESIS}
    assert counts == {
        "thesis/rotation": (1, 0),
        "thesis/translation": (1, 0),
        "thesis/obstacles-2": (2, 0),
        "thesis/obstacles-4": (4, 0),
        "thesis/obstacles-6": (6, 0),
        "thesis/obstacles-8": (8, 0),
        "thesis/obstacles-12": (12, 0),
        "thesis/counterheuristic": (0, 3),
    }
    assert load("thesis/rotation").piece("O").moves == frozenset({"rotate"})
    assert load("thesis/translation").piece("O").moves == frozenset({"x", "y"})


def test_schema_file_is_in_step_with_the_model():
    published = (ROOT / "docs" / "riddle.schema.json").read_text()
    assert published == json_schema(), (
        "regenerate: python -m displace.riddle.format > docs/riddle.schema.json"
    )
    schema = json.loads(published)
    assert set(schema["required"]) == {"format", "name", "border", "pieces", "targets"}
