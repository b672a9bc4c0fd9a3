"""Every defect the fuzzer (or a person) found stays fixed: one riddle file and its expectation each."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from displace.fuzz.checks import check_case
from displace.fuzz.mutate import Case
from displace.riddle.io import read_problems

FINDINGS = Path(__file__).parent / "findings"
EXPECT = json.loads((FINDINGS / "expectations.json").read_text(encoding="utf-8"))


def test_every_finding_file_has_an_expectation():
    files = {p.name for p in FINDINGS.glob("*.json")} - {"expectations.json"}
    assert files == set(EXPECT)


@pytest.mark.parametrize("name", sorted(EXPECT))
def test_finding_stays_fixed(name, tmp_path, monkeypatch):
    monkeypatch.setenv("DISPLACE_BUG_DIR", str(tmp_path))
    want = EXPECT[name]
    text = (FINDINGS / name).read_text(encoding="utf-8")
    case = Case(name, "finding", (), text, known_solvable=False)
    outcome = check_case(case, solve_seconds=10.0)
    assert outcome.defects == (), outcome
    if want["expect"] == "refused":
        riddle, problems = read_problems(FINDINGS / name)
        assert riddle is None
        assert any(
            p.severity == "error" and p.path == want["path"] and want["reason"] in p.message
            for p in problems
        ), problems
    elif want["expect"] == "solved":
        assert outcome.status == "solved", outcome
    else:
        assert outcome.status in ("solved", "unsolvable", "gave_up"), outcome
    assert not list(tmp_path.iterdir()), "a bug report was written"
