"""The package's front door: ``import displace`` offers the user's names, lazily, and one error tree."""

from __future__ import annotations

import json
import pydoc
import subprocess
import sys

import pytest

import displace
from displace import exceptions, search


def test_import_displace_loads_nothing_heavy():
    code = (
        "import sys, displace; "
        "print(sorted(m for m in ('numpy', 'shapely', 'pydantic', 'PIL', 'matplotlib') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_every_front_name_resolves():
    for name in displace.__all__:
        assert getattr(displace, name) is not None, name
    with pytest.raises(AttributeError):
        displace.no_such_name  # noqa: B018


def test_solve_takes_a_riddle_a_path_or_a_bundled_name(tmp_path):
    riddle = displace.load("thesis/obstacles-8")
    path = tmp_path / "r.json"
    path.write_text(displace.dumps(riddle), encoding="utf-8")
    answers = [displace.solve(x) for x in (riddle, str(path), path, "thesis/obstacles-8")]
    assert {a.status for a in answers} == {displace.Verdict.SOLVED}
    assert len({tuple(map(str, a.moves)) for a in answers}) == 1
    assert all(a.stats.verified and a.stats.planner == "auto" for a in answers)
    assert displace.verify(riddle, answers[0]) and displace.verify(path, answers[0].moves)


def test_solve_says_what_is_wrong_with_its_input():
    with pytest.raises(displace.RiddleFormatError):
        displace.solve("no/such/riddle")
    with pytest.raises(displace.UnknownNameError, match="choose from auto"):
        displace.solve("thesis/rotation", planner="magic")


def test_help_lists_the_api_first():
    text = pydoc.render_doc(displace, renderer=pydoc.plaintext)
    head = "\n".join(text.splitlines()[:40])  # the first screen
    for name in ("load(", "solve(", "verify(", "Riddle", "Solution", "Budget", "PLANNERS",
                 "ALGORITHMS", "write_picture", "DisplaceError"):  # fmt: skip
        assert name in head, name


def test_the_solution_file_keeps_its_shape():
    """``stats`` is a dataclass in Python and the same JSON object in the file."""
    sol = displace.solve("thesis/obstacles-2")
    doc = json.loads(sol.dumps())
    assert list(doc) == ["format", "riddle", "status", "optimal", "metric", "moves", "stats", "model"]
    assert list(doc["stats"]) == [
        "planner", "search", "heuristic", "expanded", "generated", "peak_frontier", "distinct",
        "seconds", "reason", "node", "tiers", "found_moves", "verified", "total_seconds",
    ]  # fmt: skip
    assert doc["status"] == "solved" and doc["stats"]["verified"] is True
    back = displace.Solution.from_document(doc)
    assert back.stats == sol.stats and back.status is displace.Verdict.SOLVED
    flist = displace.get_planner("flist")(displace.load("thesis/obstacles-2")).solve()
    assert "tiers" not in json.loads(flist.dumps())["stats"]  # set only by auto


@pytest.mark.parametrize(
    ("make", "kind", "builtin"),
    [
        (lambda: displace.get_planner("dfs"), exceptions.UnknownNameError, ValueError),
        (lambda: displace.get_heuristic("magic"), exceptions.UnknownNameError, ValueError),
        (lambda: search.get("dfs"), exceptions.UnknownNameError, ValueError),
        (lambda: displace.MoveModel({"teleport"}), exceptions.UnknownNameError, ValueError),
        (lambda: displace.load("thesis/rotation").index("Q"), exceptions.UnknownPieceError, KeyError),
        (lambda: displace.Move.parse("M jump"), exceptions.InvalidMoveError, ValueError),
    ],
)
def test_every_deliberate_error_is_a_displace_error(make, kind, builtin):
    with pytest.raises(kind) as info:
        make()
    assert isinstance(info.value, exceptions.DisplaceError) and isinstance(info.value, builtin)


def test_renderer_errors_are_in_the_tree():
    assert issubclass(displace.RendererNotAvailable, ImportError)
    assert issubclass(displace.FFmpegNotFound, displace.FFmpegError)
    for name in exceptions.__all__:
        assert issubclass(getattr(exceptions, name), exceptions.DisplaceError)
