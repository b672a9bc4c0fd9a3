"""``displace batch`` on the command line: exit codes, bad lines, solutions, Ctrl-C and resume."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections import Counter

import pytest
from typer.testing import CliRunner

from displace.batch import read_results
from displace.cli import app
from displace.motion.solution import Solution
from displace.riddle.io import bundled_text
from displace.verifier import verify_solution

runner = CliRunner()


def _batch(*args: str):
    return runner.invoke(app, ["batch", *args])


def test_mixed_inputs_are_solved_and_a_malformed_line_is_named_and_skipped(tmp_path, positions):
    folder = tmp_path / "riddles" / "more"
    folder.mkdir(parents=True)
    (folder / "two.json").write_text(bundled_text("thesis/obstacles-2") or "")
    text = positions(5, shallow=True)
    with text.open("a") as fh:
        fh.write("12 not-a-board 40\n")
        fh.write("03 ooooooooooooAAoooooooooooooooooooooo\n")
    out = tmp_path / "results.jsonl"
    result = _batch(
        str(tmp_path / "riddles"), str(text), "thesis/translation", "--jobs", "1", "--out", str(out)
    )
    assert result.exit_code == 2, result.output
    assert f"{text}:6: a board has 36 characters" in result.output
    assert f"{text}:7: expected 'MOVES BOARD CLUSTER'" in result.output
    lines = read_results(out)
    assert len(lines) == 7 and {line["status"] for line in lines} == {"solved"}
    assert all(line["matched"] for line in lines if "expected" in line)
    assert {"obstacles-2", "translation"} <= {line["riddle"] for line in lines}
    assert "bad inputs" in result.output


def test_a_wrong_expected_count_is_a_mismatch_and_exit_1(tmp_path):
    text = tmp_path / "wrong.txt"
    text.write_text(
        "01 ooooooooooooAAoooooooooooooooooooooo 5\n"
        "05 ooBoooooBoooAABooooooooooooooooooooo 14\n"  # the database says 02
    )
    out = tmp_path / "results.jsonl"
    result = _batch(str(text), "--search", "bfs", "--jobs", "1", "--out", str(out))
    assert result.exit_code == 1, result.output
    assert "mismatch ooBoooooBoooAABooooooooooooooooooooo" in result.output
    assert "expected 5, got 2" in result.output
    wrong = [line for line in read_results(out) if line["matched"] is False]
    assert [(w["expected"], w["moves"], w["optimal"]) for w in wrong] == [(5, 2, True)]


def test_a_riddle_that_gives_up_makes_exit_3(tmp_path):
    out = tmp_path / "results.jsonl"
    result = _batch("puzzles/rush-hour-51", "--max-nodes", "5", "--jobs", "1", "--out", str(out))
    assert result.exit_code == 3, result.output
    (line,) = read_results(out)
    assert line["status"] == "gave_up" and line["reason"] == "nodes"


def test_solutions_are_written_and_verify(tmp_path):
    out, folder = tmp_path / "results.jsonl", tmp_path / "solutions"
    result = _batch(
        "thesis/obstacles-2", "puzzles/rush-hour-51", "--search", "bfs", "--jobs", "2",
        "--out", str(out), "--solutions", str(folder),
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in folder.iterdir())
    assert files == ["puzzles_rush-hour-51.solution.json", "thesis_obstacles-2.solution.json"]
    sol = Solution.from_document(json.loads((folder / files[0]).read_text()))
    from displace.riddle.io import load

    assert len(sol.moves) == 51 and verify_solution(load("puzzles/rush-hour-51"), sol)
    assert all("solution" not in line for line in read_results(out))


def test_unknown_names_and_metrics_are_bad_input(tmp_path):
    out = str(tmp_path / "r.jsonl")
    assert _batch("thesis/obstacles-2", "--planner", "nope", "--out", out).exit_code == 2
    assert _batch("thesis/obstacles-2", "--metric", "miles", "--out", out).exit_code == 2
    bad = _batch("thesis/obstacles-2", "--metric", "steps", "--planner", "flist", "--out", out)
    assert bad.exit_code == 2 and "auto planner" in bad.output


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_ctrl_c_keeps_what_is_done_and_the_same_command_resumes(tmp_path, positions, jobs):
    """A real Ctrl-C (SIGINT to the whole process group), in this process and on a pool."""
    text = positions(80, shallow=True)
    out = tmp_path / "results.jsonl"
    command = [sys.executable, "-m", "displace", "batch", str(text), "--search", "bfs",
               "--jobs", jobs, "--chunk", "2", "--out", str(out)]  # fmt: skip
    proc = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if out.exists() and out.read_text().count("\n") >= 6:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    done = read_results(out)
    assert proc.returncode == 3, stdout + stderr
    assert "run the same command again" in stdout
    assert "Traceback" not in stderr
    assert 6 <= len(done) < 80
    again = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stdout + again.stderr
    assert f"resuming: {len(done)} riddles already done" in again.stderr
    ids = Counter(line["id"] for line in read_results(out))
    assert len(ids) == 80 and set(ids.values()) == {1}


def test_another_metric_is_counted_and_not_compared_with_the_move_counts(tmp_path):
    text = tmp_path / "two.txt"
    text.write_text("02 ooBoooooBoooAABooooooooooooooooooooo 14\n")
    out = tmp_path / "results.jsonl"
    result = _batch(
        str(text), "--search", "bfs", "--metric", "steps", "--jobs", "1", "--out", str(out)
    )
    assert result.exit_code == 0, result.output
    (line,) = read_results(out)
    assert (line["metric"], line["optimal"], line["expected"]) == ("steps", True, 2)
    assert line["matched"] is None and line["cost"] == line["moves"] == 7  # one cell a step
