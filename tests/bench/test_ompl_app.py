"""`displace bench ompl-app`: auto on OMPL.app's problems beside OMPL's times, written to a file."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from displace.bench.ompl_app import PROBLEMS, RESULT_STEM, peers_folder, recorded_rrtconnect
from displace.bench.ompl_peer import available
from displace.cli import app

runner = CliRunner()
PEERS = peers_folder()
needs_peers = pytest.mark.skipif(PEERS is None, reason="shared/peers/ompl-planar is not here")


@needs_peers
def test_recorded_times_cover_every_problem():
    recorded = recorded_rrtconnect(PEERS)
    assert set(recorded) == set(PROBLEMS) and all(len(v) == 10 for v in recorded.values())


@needs_peers
def test_bench_ompl_app_times_auto_and_writes_its_table(tmp_path):
    args = ["bench", "ompl-app", "--runs", "1", "--ompl-seeds", "0", "--out", str(tmp_path)]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    doc = json.loads((tmp_path / f"{RESULT_STEM}.json").read_text())
    assert [r["problem"] for r in doc["rows"]] == list(PROBLEMS)
    for row in doc["rows"]:
        assert row["auto"]["status"] == "solved" and row["auto"]["verified"], row
        assert row["ompl_recorded"]["median_s"] > 0 and "ompl_here" not in row
    table = (tmp_path / f"{RESULT_STEM}.txt").read_text()
    assert "OMPL recorded ms" in table and "ratio" in table and "UniqueSolutionMaze" in table


@needs_peers
@pytest.mark.skipif(not available()[0], reason="the bench extra (ompl) is not installed")
def test_rrtconnect_runs_here_on_the_easiest_problem():
    from displace.bench.ompl_app import rrtconnect_here
    from displace.riddle.io import load

    run = rrtconnect_here(load(str(PEERS / "BugTrap_planar.json")), seed=1, seconds=20.0)
    assert run["validity_checks"] > 0 and run["cpu_s"] > 0


def test_bench_ompl_app_names_a_missing_folder(tmp_path):
    result = runner.invoke(app, ["bench", "ompl-app", "--peers", str(tmp_path / "nowhere")])
    assert result.exit_code == 2 and "not found" in result.output
