"""The checker of the walls: each a valid polygon, and (a warning) inside the border."""

from __future__ import annotations

from typing import Any

from ..format import WallSpec
from ..problems import Problem
from .outline import area_eps, check_polygon, outside_area

__all__ = ["check_walls"]


def check_walls(
    walls: list[tuple[int, WallSpec]], border: Any, eps: float
) -> tuple[list[tuple[str, Any]], list[Problem]]:
    """``(id, shapely polygon)`` of every valid wall, and the walls' problems."""
    problems: list[Problem] = []
    geoms: list[tuple[str, Any]] = []
    for i, w in walls:
        geom, probs = check_polygon(f"walls[{i}].polygon", w.polygon)
        problems += probs
        if geom is not None:
            geoms.append((w.id, geom))
            if border is not None and outside_area(geom, border) > area_eps(geom, eps):
                problems.append(
                    Problem("warning", f"walls[{i}]", f"wall {w.id!r} reaches outside the border")
                )
    return geoms, problems
