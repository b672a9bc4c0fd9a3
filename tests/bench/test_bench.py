"""Fast checks of the benchmark package (no timed assertions)."""

from __future__ import annotations

import csv
import json

import pytest

from displace.bench import thesis
from displace.bench.machine import machine_info


def test_thesis_bench_writes_csv_and_json(tmp_path):
    rows = thesis.run_thesis(["thesis/translation"], ["auto", "flist"], runs=2, budget_s=10)
    csv_path, json_path = thesis.write_results(rows, tmp_path, "t", settings={"runs": 2})
    lines = csv_path.read_text().splitlines()
    assert lines[0].startswith("# platform=")
    table = list(csv.DictReader(lines[1:]))
    assert list(table[0]) == list(thesis.COLUMNS)
    assert [r["planner"] for r in table] == ["auto", "flist"]
    for r in table:
        assert r["status"] == "solved" and int(r["runs"]) == 2
        assert 0 < float(r["fastest_s"]) <= float(r["median_s"]) <= float(r["slowest_s"]) < 10
        assert int(r["moves"]) >= 1 and int(r["expanded"]) >= 1
    doc = json.loads(json_path.read_text())
    assert {"platform", "cpu", "cores", "date", "python", "numpy", "shapely", "displace"} <= set(
        doc["machine"]
    )
    flist = doc["rows"][1]
    assert flist["thesis_median_s"] == 0.0367 and flist["ratio"] > 0
    assert len(flist["times_s"]) == 2


def test_gave_up_is_not_repeated():
    row = thesis.run_case("thesis/obstacles-8", "plist", runs=5, budget_s=0.05)
    assert row["status"] == "gave_up" and row["runs"] == 1 and row["ratio"] is None


def test_format_table_layout():
    row = dict.fromkeys(thesis.COLUMNS)
    row.update(riddle="thesis/obstacles-2", planner="flist", status="solved", runs=3,
               fastest_s=0.006, slowest_s=0.009, median_s=0.007, verify_s=0.002, expanded=4,
               moves=4, thesis_fastest_s=0.6242, thesis_slowest_s=0.8082, thesis_median_s=0.6747,
               ratio=96.4)
    text = thesis.format_table([row, {**row, "planner": "plist", "status": "gave_up",
                                      "ratio": None, "moves": None}])
    lines = text.splitlines()
    assert lines[0] == "== thesis/obstacles-2 =="
    assert "fastest" in lines[1] and "th.median" in lines[1] and "ratio" in lines[1]
    assert "96.4x" in lines[2] and "0.6747" in lines[2]
    assert "gave_up" in lines[3]


def test_thesis_tables_match_riddles_json_medians():
    assert thesis.THESIS_TABLES["obstacles-8"]["plist"][2] == 1855.4
    assert thesis.THESIS_TABLES["counterheuristic"]["fcell"][2] == 25.001
    for t in thesis.THESIS_TABLES.values():
        for fast, slow, med in t.values():
            assert fast <= med <= slow


def test_resolve_riddles():
    assert thesis.resolve_riddles(None) == list(thesis.THESIS_RIDDLES)
    names = thesis.resolve_riddles(["all"])
    assert any(n.startswith("puzzles/") for n in names)
    with pytest.raises(ValueError):
        thesis.resolve_riddles(["no-such-riddle"])


def test_machine_info():
    info = machine_info()
    assert info["cores"] >= 1 and info["cpu"]


def test_ompl_adapter_on_translation():
    pytest.importorskip("ompl")
    from displace.bench import ompl_peer
    from displace.riddle.io import load

    riddle = load("thesis/translation")
    run = ompl_peer.plan(riddle, planner="RRTConnect", seed=1, seconds=5)
    assert run.validity_checks > 0
    assert ompl_peer.step_length(riddle) <= ompl_peer.MAX_STEP


def test_ompl_validity_rejects_overlap():
    pytest.importorskip("ompl")
    from displace.bench.ompl_peer import _Problem
    from displace.riddle.io import load
    from displace.riddle.pose import Pose

    riddle = load("thesis/obstacles-2")
    prob = _Problem(riddle)
    start = list(riddle.start_state())
    assert prob.valid_poses(start)
    moved = list(start)
    moved[0] = Pose(start[1].x, start[1].y, start[0].angle)  # main onto an obstacle
    assert not prob.valid_poses(moved)
