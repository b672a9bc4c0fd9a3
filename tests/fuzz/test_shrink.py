"""Shrinking a finding: the smallest riddle that still shows a defect of the same kind."""

from __future__ import annotations

import json
from pathlib import Path

from displace.fuzz.checks import Outcome
from displace.fuzz.mutate import Case
from displace.fuzz.run import write_finding
from displace.fuzz.shrink import defect_kind, shrink

BASE = json.loads((Path(__file__).parents[1] / "riddle" / "valid_by_hand.json").read_text())


def _crowded() -> dict:
    """The base riddle with ten more walls and ten more pieces; piece O1 has 12 vertices."""
    doc = json.loads(json.dumps(BASE))
    doc["walls"] += [
        {"id": f"W{k}", "polygon": [[k, 0.1], [k + 0.5, 0.1], [k + 0.5, 0.5], [k, 0.5]]}
        for k in range(10)
    ]
    doc["pieces"] += [
        {"id": f"P{k}", "polygon": [[k + 1, 8.5], [k + 1.5, 8.5], [k + 1.5, 9], [k + 1, 9]]}
        for k in range(10)
    ]
    o1 = doc["pieces"][1]
    o1["polygon"] = [[7 + j / 4, 7] for j in range(4)] + [[8, 7 + j / 4] for j in range(4)] + [
        [8 - j / 2, 8] for j in range(2)
    ] + [[7, 8 - j / 2] for j in range(2)]  # fmt: skip
    return doc


def test_shrinking_keeps_only_what_the_defect_needs():
    calls = []

    def check(case: Case) -> tuple[str, ...]:
        calls.append(case)
        doc = json.loads(case.text)
        ids = [p["id"] for p in doc.get("pieces", [])]
        return ("solve raised KeyError: 'O1'",) if "O1" in ids else ()

    case = Case("c", "base", ("many-pieces",), json.dumps(_crowded()), known_solvable=False)
    small, tried = shrink(case, check, attempts=500, seconds=60)
    doc = json.loads(small.text)
    assert [p["id"] for p in doc["pieces"]] == ["M", "O1"]  # the main piece stays
    assert "walls" not in doc
    assert len(doc["pieces"][1]["polygon"]) == 3
    assert check(small) and 0 < tried < 500 and len(calls) == tried + 2
    assert small.mutations[-1] == "shrunk"


def test_a_different_defect_is_not_taken_for_the_same_one():
    def check(case: Case) -> tuple[str, ...]:
        doc = json.loads(case.text)
        if len(doc["pieces"]) == 12:
            return ("solve took 3.5 s for a limit of 1 s",)
        return ("render: PNG raised ValueError: x",)  # another kind: no smaller case counts

    case = Case("c", "base", (), json.dumps(_crowded()), known_solvable=False)
    small, _ = shrink(case, check, attempts=50, seconds=60)
    assert len(json.loads(small.text)["pieces"]) == 12


def test_a_known_solvable_riddle_keeps_its_shapes():
    case = Case("c", "base", (), json.dumps(_crowded()), known_solvable=True)
    small, _ = shrink(case, lambda c: ("solve raised X: y",), attempts=400, seconds=60)
    doc = json.loads(small.text)
    assert doc["border"] == BASE["border"] and len(doc["pieces"][0]["polygon"]) == 4


def test_defect_kinds():
    assert defect_kind("solve took 3.10 s for a limit of 1 s") == defect_kind("solve took 9 s")
    assert defect_kind("oracle: move 2 'M +x 1': ...") == "oracle"


def test_the_finding_holds_the_shrunk_riddle(tmp_path):
    case = Case("fuzz-1-2", "base", ("x",), json.dumps(_crowded()), known_solvable=False)
    outcome = Outcome(case.name, True, "crashed", "", 0.1, ("solve raised KeyError: 'O1'",))
    small = Case(case.name, "base", ("x", "shrunk"), json.dumps(BASE), known_solvable=False)
    path = write_finding(tmp_path, case, outcome, (small, 17))
    doc = json.loads(path.read_text())
    assert doc["shrink_attempts"] == 17 and doc["shrunk_bytes"][1] < doc["shrunk_bytes"][0]
    assert json.loads((tmp_path / doc["shrunk_file"]).read_text()) == BASE
