"""The caller's objects stay out of the collections a solve sets off, and are given back after."""

from __future__ import annotations

import gc
import threading
from pathlib import Path

from displace import solve
from displace.riddle.io import load
from displace.search import Budget
from displace.solving.collector import caller_objects_frozen

BAR = Path(__file__).parents[1] / "limits" / "many-vertex-bar-turn.json"


def test_a_solve_collects_only_what_it_made():
    # the bar's turn makes tens of thousands of polygons: full collections come during the solve
    riddle = load(BAR)
    heap = [[i] for i in range(100_000)]  # the caller's objects
    seen: list[int] = []

    def watch(phase: str, info: dict) -> None:
        if phase == "start" and info["generation"] == 2:
            seen.append(gc.get_freeze_count())

    gc.callbacks.append(watch)
    try:
        solve(riddle, budget=Budget(seconds=1.0))
    finally:
        gc.callbacks.remove(watch)
    assert seen, "no full collection came during the solve"
    assert min(seen) >= len(heap)
    assert gc.get_freeze_count() == 0


def test_a_process_that_froze_objects_itself_is_left_alone():
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with caller_objects_frozen():
            made = [[i] for i in range(1000)]
        assert gc.get_freeze_count() == frozen, "neither frozen more nor given back"
        assert made
    finally:
        gc.unfreeze()


def test_solves_in_threads_share_one_freeze_until_the_last_ends():
    first_in, second_in, first_out = threading.Event(), threading.Event(), threading.Event()
    counts: dict[str, int] = {}

    def first() -> None:
        with caller_objects_frozen():
            first_in.set()
            second_in.wait(5)
        first_out.set()

    def second() -> None:
        first_in.wait(5)
        with caller_objects_frozen():
            second_in.set()
            first_out.wait(5)
            counts["after the first ended"] = gc.get_freeze_count()

    threads = [threading.Thread(target=first), threading.Thread(target=second)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(10)
    assert counts["after the first ended"] > 0
    assert gc.get_freeze_count() == 0
