"""The caller's objects kept out of the garbage collections a solve sets off.

Shapely's geometries are tracked by Python's cyclic garbage collector, and the
verifier makes tens of thousands of them for one turn of a many-sided piece;
each full collection they set off walks every object of the process.  In a
small process that is a millisecond; in one that holds a large heap (a notebook,
a web server, a test run) it was 0.13–0.22 s a time, three times in a one-second
solve, and a collection cannot be interrupted: the hard deadline rang after it,
past the promised limit.  :func:`caller_objects_frozen` moves the objects that
exist when a solve starts to the collector's permanent generation
(:func:`gc.freeze`) and back when the last solve running ends
(:func:`gc.unfreeze`), so the solve's collections walk only what the solve made.
A process that froze objects of its own (a server that forks) is left alone.

Examples
--------
>>> import gc
>>> with caller_objects_frozen():
...     gc.get_freeze_count() > 0
True
>>> gc.get_freeze_count()
0
"""

from __future__ import annotations

import gc
import threading
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["caller_objects_frozen"]

_lock = threading.Lock()
_running = 0
_ours = False


@contextmanager
def caller_objects_frozen() -> Iterator[None]:
    """Freeze the process's objects for the collector while the block runs (nested and threaded).

    Solves in several threads share one freeze: the first to start freezes, the
    last to end unfreezes.  Objects made meanwhile are collected as usual.
    """
    global _running, _ours
    with _lock:
        if _running == 0:
            _ours = gc.get_freeze_count() == 0
            if _ours:
                gc.freeze()
        _running += 1
    try:
        yield
    finally:
        with _lock:
            _running -= 1
            if _running == 0 and _ours:
                gc.unfreeze()
                _ours = False
