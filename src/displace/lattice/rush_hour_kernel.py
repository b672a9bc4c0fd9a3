"""The compiled kernel of a Rush Hour cluster: both passes of the explorer over flat arrays (numba).

:func:`~displace.lattice.rush_hour_cluster.rush_hour_cluster` explores a board's
whole cluster in two passes (collect it, then run breadth-first from every
solved position).  A generator of hard boards rates thousands of clusters a
board, so those passes are worth compiling: this module does them over arrays,
a position being one ``uint64`` (three bits per vehicle, as in
:class:`~displace.lattice.rush_hour_cluster.RushHourLayout`), the positions
found kept in an open-addressing hash table, each position's moves in one flat
array of indices.  It needs numba (``pip install 'displace[fast]'``); without
it, or with the environment variable ``DISPLACE_PURE_PYTHON=1``, :func:`kernel`
is ``None`` and the explorer runs its pure-Python passes, which give the same
cluster (tests/lattice/test_rush_hour_cluster.py holds the two to each other),
10 to 25 times slower on clusters of hundreds to thousands of positions
(``benchmarks/bench_generate.py``).

``explore(own, last, bits, start, occupied, red_out, capacity)``: ``own[i, p]``
is the mask of the cells vehicle ``i`` covers at offset ``p`` (``last[i]`` its
largest offset), ``bits`` the bits of a position per vehicle, ``occupied`` the
cells of the start position, walls included; ``red_out`` the red car's offset
when it is out.  Returns ``(positions,
distance, edges, solved)``, ``distance[k]`` the optimal number of moves from
``positions[k]`` to the exit (``-1`` when none is solved); ``edges`` is ``-1``
(and the arrays empty) when the cluster has more than ``capacity`` positions.

Examples
--------
>>> from displace.lattice.rush_hour_cluster import rush_hour_cluster
>>> rush_hour_cluster("GBBoLoGHIoLMGHIAAMCCCKoMooJKDDEEJFFo").radius
51
"""

from __future__ import annotations

import os
from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np

__all__ = ["PURE_PYTHON_ENV", "kernel"]

#: set to ``1`` to run without compiled kernels (to compare, or where numba misbehaves)
PURE_PYTHON_ENV = "DISPLACE_PURE_PYTHON"

_EMPTY = np.uint64(0xFFFF_FFFF_FFFF_FFFF)  # no position: at most 18 vehicles × 3 bits are used
_GOLDEN = np.uint64(0x9E37_79B9_7F4A_7C15)  # Fibonacci hashing's multiplier


def _explore(own, last, bits_each, start, occupied, red_out, capacity):  # pragma: no cover
    n = own.shape[0]
    bits = 4
    while (1 << bits) < 2 * capacity + 2:
        bits += 1
    size = 1 << bits
    mask = np.uint64(size - 1)
    shift_hash = np.uint64(64 - bits)
    table = np.full(size, _EMPTY, dtype=np.uint64)
    slot_of = np.empty(size, dtype=np.int32)
    positions = np.empty(capacity, dtype=np.uint64)
    occupancy = np.empty(capacity, dtype=np.uint64)
    max_degree = 0
    for i in range(n):
        max_degree += last[i]
    first_edge = np.empty(capacity + 1, dtype=np.int64)
    neighbours = np.empty(capacity * max_degree, dtype=np.int32)

    positions[0] = start
    occupancy[0] = occupied
    h = (start * _GOLDEN) >> shift_hash
    table[h] = start
    slot_of[h] = 0
    count = 1
    edges = 0
    done = 0
    offset_mask = np.uint64((1 << bits_each) - 1)
    while done < count:
        s = positions[done]
        occ = occupancy[done]
        first_edge[done] = edges
        for i in range(n):
            sh = np.uint64(bits_each * i)
            p = np.int64((s >> sh) & offset_mask)
            rest = occ & ~own[i, p]
            base = s - (np.uint64(p) << sh)  # the position with vehicle i at offset 0
            for direction in (-1, 1):
                q = p + direction
                while 0 <= q <= last[i] and (own[i, q] & rest) == 0:
                    t = base + (np.uint64(q) << sh)
                    h = (t * _GOLDEN) >> shift_hash
                    while table[h] != _EMPTY and table[h] != t:
                        h = (h + np.uint64(1)) & mask
                    if table[h] == _EMPTY:
                        if count == capacity:
                            return positions[:0].copy(), np.empty(0, dtype=np.int16), -1, 0
                        table[h] = t
                        slot_of[h] = count
                        positions[count] = t
                        occupancy[count] = rest | own[i, q]
                        count += 1
                    neighbours[edges] = slot_of[h]
                    edges += 1
                    q += direction
        done += 1
    first_edge[count] = edges

    distance = np.full(count, -1, dtype=np.int16)
    queue = np.empty(count, dtype=np.int32)
    tail = 0
    for k in range(count):
        if (positions[k] & offset_mask) == red_out:
            distance[k] = 0
            queue[tail] = k
            tail += 1
    solved = tail
    head = 0
    while head < tail:
        k = queue[head]
        head += 1
        for e in range(first_edge[k], first_edge[k + 1]):
            m = neighbours[e]
            if distance[m] < 0:
                distance[m] = distance[k] + 1
                queue[tail] = m
                tail += 1
    return positions[:count].copy(), distance, edges, solved


@cache
def kernel() -> Callable[..., Any] | None:
    """The compiled ``explore`` (see the module's text), or ``None`` without numba or by choice.

    Compiled on first use and cached on disk beside this module (numba's
    ``cache=True``), so only a process's first call pays for it.  ``None`` when
    numba is not installed or :data:`PURE_PYTHON_ENV` is ``1``.
    """
    if os.environ.get(PURE_PYTHON_ENV) == "1":
        return None
    try:
        import numba
    except ImportError:
        return None
    return numba.njit(cache=True, nogil=True)(_explore)
