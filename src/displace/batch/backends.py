"""Where chunks are solved: in this process, on a pool of worker processes, or on a Dask cluster.

Every backend has ``workers`` and ``map_chunks(chunks, options)``, which yields
each chunk's result lines as soon as they are back (in any order).  The same
function, :func:`~displace.batch.work.solve_chunk`, runs everywhere, so the
lines are the same whatever the backend (their ``seconds`` aside).

A worker that dies (killed, out of memory, its machine lost) loses only the
chunk it held: the chunk is solved again, up to ``retries`` more times; a
chunk that kills its worker every time comes back as ``error`` lines saying so.
Closing the iterator (Ctrl-C in the driver) stops the workers at once.

* :class:`InProcess` — ``--jobs 1``: no other process at all.
* :class:`ProcessPool` — ``--jobs N``: N processes here, each fed one chunk at a
  time over its own pipe, so the driver always knows which chunk a dead worker held.
* :class:`DaskCluster` — ``--dask tcp://host:8786`` or ``--dask local``: the chunks
  are Dask tasks; the scheduler resubmits those of a lost worker (Dask's own
  ``allowed-failures``), and one that still fails comes back as ``error`` lines.
  Needs ``pip install 'displace[dask]'`` here and on every worker.

Examples
--------
>>> from displace.batch.tasks import Task
>>> from displace.batch.work import Options
>>> chunks = [[Task(id=b, source="-", board=b)] for b in (
...     "ooooooooooooAAoooooooooooooooooooooo", "ooBoooooBoooAABooooooooooooooooooooo")]
>>> with ProcessPool(2) as pool:
...     lines = [line for done in pool.map_chunks(chunks, Options()) for line in done]
>>> sorted(line["moves"] for line in lines)
[1, 2]
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import multiprocessing
import os
import signal
import uuid
from collections import deque
from collections.abc import Iterator
from multiprocessing.connection import wait
from types import TracebackType
from typing import Any

from .tasks import Task
from .work import Options, solve_chunk, unanswered_lines

__all__ = ["RETRIES", "DaskCluster", "InProcess", "ProcessPool", "default_jobs"]

#: how many more times a chunk whose worker died is tried
RETRIES = 2

Chunk = list[Task]
Lines = list[dict[str, Any]]


def default_jobs() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


class _Backend:
    workers = 1

    def __enter__(self) -> Any:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        """Release the backend's workers (nothing by default)."""

    def map_chunks(self, chunks: list[Chunk], options: Options) -> Iterator[Lines]:
        raise NotImplementedError


class InProcess(_Backend):
    """Solve every chunk here, one after the other."""

    def map_chunks(self, chunks: list[Chunk], options: Options) -> Iterator[Lines]:
        for chunk in chunks:
            yield solve_chunk(chunk, options)


def _serve(conn: Any, options: Options) -> None:
    """A pool worker: solve each ``(index, chunk)`` received, send ``(index, lines)`` back."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the driver handles Ctrl-C and stops us
    while True:
        try:
            item = conn.recv()
        except (EOFError, OSError):
            return
        if item is None:
            return
        index, chunk = item
        conn.send((index, solve_chunk(chunk, options)))


class _Worker:
    """One pool process, its pipe, and the index of the chunk it holds (``None``: idle)."""

    def __init__(self, ctx: Any, options: Options) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child, options), daemon=True)
        self.process.start()
        child.close()
        self.chunk: int | None = None

    def stop(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)
        self.conn.close()


class ProcessPool(_Backend):
    """``jobs`` worker processes on this machine; a dead one is replaced and its chunk retried."""

    def __init__(self, jobs: int | None = None, *, retries: int = RETRIES) -> None:
        self.workers = max(jobs or default_jobs(), 1)
        self.retries = retries
        methods = multiprocessing.get_all_start_methods()
        # forkserver: workers start from a clean process (no driver threads), fast after the first
        self._ctx = multiprocessing.get_context(
            "forkserver" if "forkserver" in methods else "spawn"
        )
        #: the worker processes of the running ``map_chunks`` (tests kill one of them)
        self.processes: list[Any] = []

    def map_chunks(self, chunks: list[Chunk], options: Options) -> Iterator[Lines]:
        queue = deque(range(len(chunks)))
        tries = [0] * len(chunks)
        pool = [_Worker(self._ctx, options) for _ in range(min(self.workers, len(chunks)))]
        self.processes = [w.process for w in pool]
        try:
            while queue or any(w.chunk is not None for w in pool):
                for w in pool:
                    if w.chunk is None and queue:
                        w.chunk = queue.popleft()
                        with contextlib.suppress(OSError):  # dead: seen below, chunk retried
                            w.conn.send((w.chunk, chunks[w.chunk]))
                busy = [w for w in pool if w.chunk is not None]
                ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
                for k, w in enumerate(pool):
                    if w.chunk is None or not (w.conn in ready or w.process.sentinel in ready):
                        continue
                    index = w.chunk
                    try:
                        got, lines = w.conn.recv()
                    except (EOFError, OSError):  # the worker died with the chunk
                        w.stop()
                        pool[k] = _Worker(self._ctx, options)
                        self.processes = [p.process for p in pool]
                        tries[index] += 1
                        if tries[index] <= self.retries:
                            queue.appendleft(index)
                        else:
                            yield unanswered_lines(
                                chunks[index], options, f"its worker died {tries[index]} times"
                            )
                        continue
                    assert got == index
                    w.chunk = None
                    yield lines
        finally:
            for w in pool:
                if w.chunk is None and w.process.is_alive():
                    with contextlib.suppress(OSError):
                        w.conn.send(None)
                w.stop()
            self.processes = []


class DaskCluster(_Backend):
    """Chunks as tasks of a Dask distributed cluster: a scheduler's address, or ``"local"``.

    ``"local"`` starts a :class:`distributed.LocalCluster` of ``jobs`` single-threaded
    worker processes (closed with the backend); a ``client`` given is used as it is.
    """

    def __init__(
        self, scheduler: str = "local", *, jobs: int | None = None, client: Any = None
    ) -> None:
        try:
            import distributed
        except ImportError:
            from ..exceptions import DisplaceError

            raise DisplaceError(
                "--dask needs Dask distributed: pip install 'displace[dask]'"
            ) from None
        self._cluster = None
        self._own_client = client is None
        if client is None:
            if scheduler == "local":
                self._cluster = distributed.LocalCluster(
                    n_workers=max(jobs or default_jobs(), 1),
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    silence_logs=logging.ERROR,  # not a warning per worker stopped at the end
                )
                client = distributed.Client(self._cluster)
            else:
                client = distributed.Client(scheduler)
        self.client = client
        self.workers = max(sum(client.nthreads().values()), 1)

    def close(self) -> None:
        if self._own_client:
            self.client.close()
        if self._cluster is not None:
            self._cluster.close()

    def map_chunks(self, chunks: list[Chunk], options: Options) -> Iterator[Lines]:
        import distributed

        run = uuid.uuid4().hex[:8]
        futures = {
            self.client.submit(
                solve_chunk, chunk, options, key=f"displace-chunk-{run}-{k}", pure=False
            ): k
            for k, chunk in enumerate(chunks)
        }
        try:
            for future in distributed.as_completed(list(futures)):
                if future.status == "finished":
                    yield future.result()
                    continue
                exc = future.exception()
                if not isinstance(exc, distributed.KilledWorker):
                    raise exc
                yield unanswered_lines(
                    chunks[futures[future]], options, "its workers died (Dask: KilledWorker)"
                )
        finally:
            self.client.cancel(list(futures))


def chunked(tasks: list[Task], size: int) -> list[Chunk]:
    """``tasks`` in chunks of ``size`` (the last one shorter)."""
    it = iter(tasks)
    return [list(c) for c in iter(lambda: tuple(itertools.islice(it, size)), ())]


def chunk_size(tasks: int, workers: int) -> int:
    """About eight chunks per worker, 1 to 32 riddles each: cheap to schedule, balanced at the end.

    >>> chunk_size(18_053, 2), chunk_size(100, 4), chunk_size(3, 2)
    (32, 3, 1)
    """
    return max(1, min(32, tasks // (8 * max(workers, 1))))
