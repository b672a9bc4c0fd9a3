"""``solve --portfolio``: planners race in worker processes; the first verified answer wins."""

from __future__ import annotations

from typer.testing import CliRunner

from displace.batch import PORTFOLIO, solve_portfolio
from displace.cli import app
from displace.riddle.io import load
from displace.verifier import verify_solution

runner = CliRunner()


def test_the_first_answer_wins_and_the_others_are_stopped_or_done():
    riddle = load("thesis/obstacles-8")
    answer = solve_portfolio(riddle, time_limit=60)
    assert answer.solution.status == "solved" and answer.solution.stats.verified
    assert verify_solution(riddle, answer.solution)
    assert set(answer.ends) == set(PORTFOLIO)
    assert answer.ends[answer.winner] == "solved"
    assert (answer.solution.stats.planner, answer.solution.stats.search)[0] == answer.winner[0]


def test_best_waits_for_every_member_and_keeps_an_optimal_answer():
    members = (("auto", None), ("auto", "bfs"))  # weighted A* (3 moves, unproven) and bfs
    answer = solve_portfolio("thesis/obstacles-8", members, time_limit=60, best=True)
    assert set(answer.ends.values()) == {"solved"}
    assert answer.winner == ("auto", "bfs") and answer.solution.optimal


def test_an_exhausted_member_does_not_end_the_race():
    """flist's graph can be exhausted where auto still solves: unsolvable never wins over solved."""
    members = (("flist", "bfs"), ("auto", None))
    answer = solve_portfolio("thesis/obstacles-2", members, time_limit=60)
    assert answer.solution.status == "solved"


def test_the_command_line_says_who_won():
    result = runner.invoke(app, ["solve", "--portfolio", "thesis/obstacles-2"])
    assert result.exit_code == 0, result.output
    assert "solved obstacles-2" in result.output and "won" in result.output
    clash = runner.invoke(app, ["solve", "--portfolio", "--planner", "flist", "thesis/obstacles-2"])
    assert clash.exit_code == 2
