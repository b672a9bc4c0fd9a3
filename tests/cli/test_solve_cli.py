"""`displace solve` and `displace verify`: verdicts, exit codes, solution files."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from displace.cli import app

runner = CliRunner()


def test_solve_prints_moves_and_verdict():
    result = runner.invoke(app, ["solve", "thesis/obstacles-2"])
    assert result.exit_code == 0, result.output
    assert "solved obstacles-2" in result.output
    assert "M +x 4" in result.output and "verified" in result.output


def test_solve_json_is_a_solution_document():
    result = runner.invoke(app, ["solve", "thesis/translation", "--json"])
    assert result.exit_code == 0
    doc = json.loads(result.output)
    assert doc["format"] == "displace-solution/1" and doc["status"] == "solved"
    assert doc["stats"]["verified"] is True and doc["stats"]["planner"] == "auto"
    assert all(m["kind"] in ("translate", "rotate") and len(m["to"]) == 3 for m in doc["moves"])


def test_solution_file_round_trip_through_verify(tmp_path):
    out = tmp_path / "sol.json"
    assert runner.invoke(app, ["solve", "thesis/counterheuristic", "-o", str(out)]).exit_code == 0
    ok = runner.invoke(app, ["verify", "thesis/counterheuristic", str(out)])
    assert ok.exit_code == 0 and "valid" in ok.output
    # tamper: drop the last move, the target is missed
    doc = json.loads(out.read_text())
    doc["moves"] = doc["moves"][:-1]
    out.write_text(json.dumps(doc))
    bad = runner.invoke(app, ["verify", "thesis/counterheuristic", str(out)])
    assert bad.exit_code == 1 and "invalid" in bad.output


def test_verify_bad_input(tmp_path):
    f = tmp_path / "x.json"
    f.write_text("{nope")
    assert runner.invoke(app, ["verify", "thesis/rotation", str(f)]).exit_code == 2
    f.write_text(
        json.dumps({"format": "displace-solution/1", "status": "solved", "moves": [{"piece": 3}]})
    )
    result = runner.invoke(app, ["verify", "thesis/rotation", str(f)])
    assert result.exit_code == 2 and "moves[0]" in result.output


def test_unsolvable_exits_1_with_its_proof_and_exhausted_exits_3(tmp_path):
    doc = {
        "format": "displace-riddle/1",
        "name": "boxed",
        "border": [[0, 0], [6, 0], [6, 4], [0, 4]],
        "walls": [{"id": "W", "polygon": [[3, 0], [3.5, 0], [3.5, 4], [3, 4]]}],
        "pieces": [
            {
                "id": "M",
                "role": "main",
                "polygon": [[1, 1], [2, 1], [2, 2], [1, 2]],
                "moves": ["x", "y"],
            }
        ],
        "targets": [{"piece": "M", "anchor": [5, 1.5]}],
    }
    f = tmp_path / "boxed.json"
    f.write_text(json.dumps(doc))
    out = tmp_path / "boxed.solution.json"
    result = runner.invoke(app, ["solve", str(f), "-o", str(out)])
    assert result.exit_code == 1, result.output
    assert "unsolvable" in result.output and "proof (translation-only)" in result.output
    doc = json.loads(out.read_text())
    assert doc["status"] == "unsolvable" and doc["proof"]["kind"] == "translation-only"
    assert "M cannot turn" in doc["proof"]["detail"] and "proof" not in doc["stats"]
    # fList proves nothing: it searches its moves to the end and says so
    result = runner.invoke(app, ["solve", str(f), "--planner", "flist", "-o", str(out)])
    assert result.exit_code == 3, result.output
    assert "gave up" in result.output and "searched to the end" in result.output
    assert "does not prove the riddle impossible" in result.output
    assert "move model:" in result.output
    doc = json.loads(out.read_text())
    assert doc["status"] == "gave_up" and doc["stats"]["reason"] == "exhausted"
    assert "proof" not in doc


def test_limit_reached_exits_3():
    result = runner.invoke(
        app, ["solve", "thesis/counterheuristic", "--planner", "flist", "--max-nodes", "2"]
    )
    assert result.exit_code == 3
    assert "gave up" in result.output and "nothing was proven" in result.output


def test_unknown_options_exit_2():
    assert runner.invoke(app, ["solve", "thesis/rotation", "--planner", "magic"]).exit_code == 2
    assert runner.invoke(app, ["solve", "thesis/rotation", "--search", "dfs"]).exit_code == 2
    assert runner.invoke(app, ["solve", "no/such/riddle"]).exit_code == 2


def test_show_search_draws_the_expanded_states(tmp_path):
    out = tmp_path / "search.svg"
    result = runner.invoke(app, ["show", "thesis/obstacles-2", "--search", "fcell", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "expansions, solved" in result.output
    svg = out.read_text()
    assert svg.count("<circle") >= 3  # one dot per expanded state of the main piece
    assert (
        runner.invoke(
            app, ["show", "thesis/rotation", "--search", "magic", "-o", str(out)]
        ).exit_code
        == 2
    )
