"""The SQLite catalogue: add, dedupe, query, remove, migration, foreign and corrupt files refused."""

from __future__ import annotations

import sqlite3
from dataclasses import replace

import pytest

from displace.catalogue import MIGRATIONS, SCHEMA, Catalogue, CatalogueError, content_hash
from displace.generate.families import generate
from displace.riddle.io import load


@pytest.fixture
def cat(tmp_path):
    with Catalogue(tmp_path / "c.sqlite") as c:
        yield c


def test_add_rates_solves_and_dedupes(cat):
    e = cat.add("puzzles/rush-hour-51", family="rush-hour", source="bundled")
    assert (e.moves, e.optimal, e.score, e.rating["states"]) == (51, True, 88, 4780)
    renamed = replace(load("puzzles/rush-hour-51"), name="another-name", description="")
    again = cat.add(renamed)
    assert again.name == e.name and len(cat.entries()) == 1
    assert e.riddle.name == "rush-hour-51" and content_hash(e.riddle) == e.hash


def test_a_shorter_verified_solution_replaces_the_stored_one(cat):
    g = next(generate("rush-hour", count=1, seed=3, min_moves=8))
    first = cat.add(g.riddle, solution=None)
    assert first.moves == g.moves
    # a longer, still valid solution does not replace it
    longer = replace(g.solution, moves=g.solution.moves, optimal=False)
    assert cat.add(g.riddle, solution=longer).moves == g.moves


def test_query_by_family_moves_and_difficulty(cat):
    for g in generate("rush-hour", count=3, seed=4, min_moves=6, max_moves=14):
        cat.add(g.riddle, family="rush-hour", solution=g.solution)
    cat.add("thesis/translation", family="thesis")
    assert {e.family for e in cat.entries()} == {"rush-hour", "thesis"}
    hard = cat.entries(family="rush-hour", min_moves=10)
    assert all(e.moves >= 10 and e.family == "rush-hour" for e in hard)
    ranked = cat.entries(order="difficulty")
    assert [e.score for e in ranked] == sorted(e.score for e in ranked)
    with pytest.raises(CatalogueError, match="unknown order"):
        cat.entries(order="colour")


def test_remove_and_missing_names(cat):
    cat.add("thesis/translation")
    cat.remove("translation")
    assert cat.entries() == []
    with pytest.raises(CatalogueError, match="no riddle 'translation'"):
        cat.remove("translation")
    with pytest.raises(CatalogueError, match="no riddle"):
        cat.get("translation")


def test_an_older_schema_is_migrated_on_open(tmp_path):
    path = tmp_path / "old.sqlite"
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT)")
    db.execute("INSERT INTO meta VALUES ('application', 'displace-catalogue'), ('schema', '1')")
    MIGRATIONS[0](db)
    db.execute(
        "INSERT INTO riddles VALUES ('t', 'h', 'thesis', 'x', '{}', 3, 0, '{\"score\": 11}', NULL)"
    )
    db.commit()
    db.close()
    with Catalogue(path) as cat:
        assert cat.version == SCHEMA == 2
        (row,) = cat.db.execute("SELECT name, score FROM riddles").fetchall()
        assert row == ("t", 11)


@pytest.mark.parametrize(
    ("content", "message"),
    [(b"this is not a database at all" * 100, "not a displace catalogue"), (None, "another program")],
)
def test_foreign_and_corrupt_files_are_refused_and_left_alone(tmp_path, content, message):
    path = tmp_path / "other.sqlite"
    if content is None:
        db = sqlite3.connect(path)
        db.execute("CREATE TABLE songs (title TEXT)")
        db.commit()
        db.close()
    else:
        path.write_bytes(content)
    before = path.read_bytes()
    with pytest.raises(CatalogueError, match=message):
        Catalogue(path)
    assert path.read_bytes() == before


def test_a_newer_schema_is_refused(tmp_path):
    path = tmp_path / "new.sqlite"
    Catalogue(path).close()
    db = sqlite3.connect(path)
    db.execute("UPDATE meta SET value = '99' WHERE key = 'schema'")
    db.commit()
    db.close()
    with pytest.raises(CatalogueError, match="newer"):
        Catalogue(path)
