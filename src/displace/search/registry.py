"""Name -> search function registry, for command lines and configuration files."""

from __future__ import annotations

from types import MappingProxyType

from displace.exceptions import UnknownNameError
from displace.search.bestfirst import astar, dijkstra, greedy, weighted_astar
from displace.search.bfs import bfs
from displace.search.interface import SearchFunction
from displace.search.realtime import lrta_star, rta_star

__all__ = ["ALGORITHMS", "get"]

ALGORITHMS: MappingProxyType[str, SearchFunction] = MappingProxyType(
    {
        "bfs": bfs,
        "dijkstra": dijkstra,
        "astar": astar,
        "wastar": weighted_astar,
        "greedy": greedy,
        "rta": rta_star,
        "lrta": lrta_star,
    }
)
"""Every search algorithm by short name (read-only)."""


def get(name: str) -> SearchFunction:
    """The search function called ``name`` (case-insensitive); :class:`UnknownNameError` if none.

    Examples
    --------
    >>> get("astar").__name__
    'astar'
    >>> get("dfs")
    Traceback (most recent call last):
    ...
    displace.exceptions.UnknownNameError: unknown search algorithm 'dfs'; valid names: astar, bfs, ...
    """
    try:
        return ALGORITHMS[name.strip().lower()]
    except (KeyError, AttributeError):
        valid = ", ".join(sorted(ALGORITHMS))
        raise UnknownNameError(f"unknown search algorithm {name!r}; valid names: {valid}") from None
