"""The batch driver and its backends: resume, dead workers, identical lines whatever the backend."""

from __future__ import annotations

import os
import signal
from collections import Counter

import pytest

from displace.batch import InProcess, Options, ProcessPool, read_inputs, read_results, run_batch
from displace.batch.backends import chunked
from displace.batch.tasks import Task

BFS = Options(search="bfs")


def _same(lines):
    """The lines without their timings, by id: what every backend must agree on."""
    return {line["id"]: {k: v for k, v in line.items() if k != "seconds"} for line in lines}


class Interrupted(InProcess):
    """Solves ``chunks`` chunks, then raises KeyboardInterrupt as Ctrl-C would; counts what it solved."""

    def __init__(self, chunks: int | None = None) -> None:
        self.chunks = chunks
        self.solved: Counter[str] = Counter()

    def map_chunks(self, chunks, options):
        for k, lines in enumerate(super().map_chunks(chunks, options)):
            if self.chunks is not None and k == self.chunks:
                raise KeyboardInterrupt
            self.solved.update(line["id"] for line in lines)
            yield lines


def test_a_resumed_run_solves_nothing_twice_and_loses_nothing(tmp_path, positions):
    tasks, _ = read_inputs([str(positions(40, shallow=True))])
    out = tmp_path / "results.jsonl"
    first = Interrupted(chunks=3)
    stopped = run_batch(tasks, BFS, out, first, chunk=5)
    assert stopped.interrupted and stopped.summary.missing == 40 - 15
    assert stopped.summary.exit_code == 3  # not every riddle was answered
    assert len(read_results(out)) == 15
    second = Interrupted()
    resumed = run_batch(tasks, BFS, out, second, chunk=5)
    assert resumed.skipped == 15 and not resumed.interrupted
    assert not set(first.solved) & set(second.solved)
    ids = Counter(line["id"] for line in read_results(out))
    assert set(ids) == {t.id for t in tasks} and set(ids.values()) == {1}
    assert resumed.summary.solved == 40 and resumed.summary.exit_code == 0


def test_a_line_torn_by_a_crash_is_solved_again(tmp_path, positions):
    tasks, _ = read_inputs([str(positions(6, shallow=True))])
    out = tmp_path / "results.jsonl"
    run_batch(tasks[:3], BFS, out, InProcess())
    with out.open("a") as fh:
        fh.write('{"id": "' + tasks[3].id + '", "status": "sol')
    run = run_batch(tasks, BFS, out, InProcess())
    assert run.skipped == 3 and run.summary.solved == 6
    assert [line["id"] for line in read_results(out)] == [t.id for t in tasks]


def test_a_pool_worker_killed_midway_loses_only_its_chunk(tmp_path, positions):
    tasks, _ = read_inputs([str(positions(60, shallow=True))])
    expected = _same(InProcess().map_chunks([tasks], BFS).__next__())
    pool = ProcessPool(2)
    lines, pids = [], set()
    for k, got in enumerate(pool.map_chunks(chunked(tasks, 4), BFS)):
        lines.extend(got)
        pids.update(p.pid for p in pool.processes)
        if k == 1:
            os.kill(pool.processes[0].pid, signal.SIGKILL)
    assert len(pids) == 3  # the killed worker was replaced
    assert _same(lines) == expected
    assert all(line["matched"] for line in lines)


class _Killer:
    """A riddle that kills the worker that unpickles it (a chunk no worker survives)."""

    name = "killer"

    def __reduce__(self):
        return (os._exit, (9,))


def test_a_chunk_that_kills_every_worker_comes_back_as_errors(tmp_path, positions):
    tasks, _ = read_inputs([str(positions(6, shallow=True))])
    killer = Task(id="killer", source="test", riddle=_Killer())  # type: ignore[arg-type]
    out = tmp_path / "results.jsonl"
    run = run_batch([*tasks[:3], killer, *tasks[3:]], BFS, out, ProcessPool(2, retries=1), chunk=1)
    by_id = {line["id"]: line for line in read_results(out)}
    assert by_id["killer"]["status"] == "error"
    assert "died 2 times" in by_id["killer"]["reason"]
    assert all(by_id[t.id]["matched"] for t in tasks)
    assert run.summary.errors == 1 and run.summary.exit_code == 3


def test_the_pool_and_this_process_give_the_same_lines(tmp_path, positions):
    tasks, problems = read_inputs([str(positions(30)), "thesis/obstacles-2", "thesis/translation"])
    assert not problems
    here = run_batch(tasks, Options(), tmp_path / "here.jsonl", InProcess())
    pool = run_batch(tasks, Options(), tmp_path / "pool.jsonl", ProcessPool(2), chunk=3)
    assert here.summary.solved == pool.summary.solved == 32
    assert _same(read_results(tmp_path / "here.jsonl")) == _same(
        read_results(tmp_path / "pool.jsonl")
    )


def test_a_local_dask_cluster_survives_a_killed_worker(tmp_path, positions):
    """A LocalCluster in this process; one worker is killed midway; every answer still comes."""
    distributed = pytest.importorskip("distributed")
    from displace.batch import DaskCluster

    tasks, _ = read_inputs([str(positions(200, shallow=True))])
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        backend = DaskCluster(client=client)
        assert backend.workers == 2
        pids = client.run(os.getpid)
        lines = []
        for k, got in enumerate(backend.map_chunks(chunked(tasks, 5), BFS)):
            lines.extend(got)
            if k == 2:
                os.kill(next(iter(pids.values())), signal.SIGKILL)
        backend.close()  # leaves a client it did not make open
        assert client.status == "running"
        assert set(client.run(os.getpid).values()) != set(pids.values())  # one was restarted
    assert len(lines) == 200
    assert {line["id"] for line in lines} == {t.id for t in tasks}
    assert all(line["matched"] for line in lines)
    here = InProcess().map_chunks([tasks[::10]], BFS).__next__()
    assert {k: v for k, v in _same(lines).items() if k in _same(here)} == _same(here)
