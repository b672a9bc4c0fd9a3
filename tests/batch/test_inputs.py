"""Inputs of a batch: files, folders (recursively), bundled names, Rush Hour lists with bad lines."""

from __future__ import annotations

import json

from displace.batch import read_inputs
from displace.riddle.io import bundled_text


def test_mixed_inputs_become_tasks_and_bad_ones_problems_with_their_line(tmp_path):
    nested = tmp_path / "set" / "deeper"
    nested.mkdir(parents=True)
    (tmp_path / "set" / "a.json").write_text(bundled_text("thesis/obstacles-2") or "")
    (nested / "b.json").write_text(bundled_text("thesis/translation") or "")
    (nested / "broken.json").write_text('{"format": "displace-riddle/1"')
    (nested / "notes.md").write_text("not a riddle: ignored in a folder")
    text = tmp_path / "positions.txt"
    text.write_text(
        "# a comment, then a blank line\n"
        "\n"
        "01 ooooooooooooAAoooooooooooooooooooooo 5\n"
        "07 ooooooooooooAoAooooooooooooooooooooo 3\n"  # a broken car: not a board
        "ooBoooooBoooAABooooooooooooooooooooo\n"  # a bare board: nothing expected
        "01 ooooooooooooAAoooooooooooooooooooooo 5\n"  # the same board again: dropped
    )
    tasks, problems = read_inputs(
        [str(tmp_path / "set"), str(text), "thesis/obstacles-8", "no/such/thing"]
    )
    assert [t.id for t in tasks] == [
        str(tmp_path / "set" / "a.json"),
        str(nested / "b.json"),
        "ooooooooooooAAoooooooooooooooooooooo",
        "ooBoooooBoooAABooooooooooooooooooooo",
        "thesis/obstacles-8",
    ]
    assert [t.name for t in tasks][:2] == ["obstacles-2", "translation"]
    assert [t.expected for t in tasks] == [None, None, 1, None, None]
    assert tasks[2].source == f"{text}:3"
    wheres = [p.where for p in problems]
    assert wheres == [str(nested / "broken.json"), f"{text}:4", "no/such/thing"]
    assert "not a valid riddle file" in problems[0].message
    assert "straight line" in problems[1].message
    assert "bundled riddles" in problems[2].message


def test_an_empty_folder_and_an_unreadable_list_are_problems(tmp_path):
    (tmp_path / "empty").mkdir()
    binary = tmp_path / "positions.bin"
    binary.write_bytes(b"\xff\xfe\x00")
    tasks, problems = read_inputs([str(tmp_path / "empty"), str(binary)])
    assert not tasks
    assert "without riddle files" in problems[0].message
    assert "cannot read" in problems[1].message
    json.dumps([str(p) for p in problems])  # printable as they are
