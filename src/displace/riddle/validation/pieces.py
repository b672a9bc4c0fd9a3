"""The checker of the pieces: valid polygons, inside the border, clear of the walls and of each other."""

from __future__ import annotations

from typing import Any

from ..format import PieceSpec
from ..problems import Problem
from .outline import area_eps, check_polygon, outside_area, overlap_area

__all__ = ["check_pieces"]


def check_pieces(
    pieces: list[tuple[int, PieceSpec]],
    border: Any,
    walls: list[tuple[str, Any]],
    eps: float,
) -> tuple[list[tuple[int, PieceSpec, Any]], list[Problem]]:
    """``(index, piece, shapely polygon)`` of every valid piece, and the pieces' problems.

    Errors: a bad polygon, a piece partly outside the border, a piece overlapping a
    wall or another piece at the start (both named, with the overlap area), two
    main pieces.  Warnings: a move listed twice, a piece that can never move.
    """
    problems: list[Problem] = []
    geoms: list[tuple[int, PieceSpec, Any]] = []
    mains = []
    for i, p in pieces:
        geom, probs = check_polygon(f"pieces[{i}].polygon", p.polygon)
        problems += probs
        if p.role == "main":
            mains.append(i)
        if len(set(p.moves)) != len(p.moves):
            problems.append(Problem("warning", f"pieces[{i}].moves", "a move is listed twice"))
        if geom is None:
            continue
        geoms.append((i, p, geom))
        if border is not None:
            out = outside_area(geom, border)
            if out > area_eps(geom, eps):
                problems.append(
                    Problem(
                        "error",
                        f"pieces[{i}].polygon",
                        f"piece {p.id!r} lies partly outside the border (area {out:.6g} outside)",
                    )
                )
        for wid, wg in walls:
            a = overlap_area(geom, wg)
            if a > area_eps(geom, eps):
                problems.append(
                    Problem(
                        "error",
                        f"pieces[{i}].polygon",
                        f"piece {p.id!r} overlaps wall {wid!r} at the start (overlap area {a:.6g})",
                    )
                )
        if not p.moves:
            problems.append(
                Problem(
                    "warning", f"pieces[{i}].moves", f"piece {p.id!r} can never move (moves is [])"
                )
            )
    for a_idx, (i, p, g) in enumerate(geoms):
        for j, q, h in geoms[a_idx + 1 :]:
            a = overlap_area(g, h)
            if a > area_eps(g, eps):
                problems.append(
                    Problem(
                        "error",
                        f"pieces[{j}].polygon",
                        f"piece {q.id!r} overlaps piece {p.id!r} (pieces[{i}]) at the start "
                        f"(overlap area {a:.6g})",
                    )
                )
    if len(mains) > 1:
        problems.append(
            Problem("error", f"pieces[{mains[1]}].role", 'more than one piece has role "main"')
        )
    return geoms, problems
