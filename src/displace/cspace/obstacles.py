"""Configuration-space obstacles of one piece: Minkowski sums of convex parts, many at once.

A piece ``A`` (its convex parts relative to its anchor) placed with its anchor at
``p`` overlaps a convex part ``B`` exactly when ``p`` lies in the interior of
``B ⊕ (-A)``. The static parts are the walls' convex parts and those of the
region outside the border (:func:`~displace.geometry.decompose.outside_parts`), so
the border needs no special case. Walls are decomposed with GEOS's constrained
Delaunay triangulation merged by Hertel–Mehlhorn
(:func:`~displace.geometry.decompose.merge_triangles`): the same kind of convex
parts as the kernel's, in a fraction of the time on walls with hundreds of
vertices. All sums are computed together by merging edges by angle
(:func:`~displace.geometry.constructive.minkowski_sums`), one numpy pass for
every pair of parts.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely
from numpy.typing import ArrayLike, NDArray

from ..geometry.decompose import convex_parts, merge_triangles, outside_parts
from ..geometry.separating_axes import pack
from ..riddle.riddle import Riddle

__all__ = [
    "FRAME_MARGIN",
    "convex_walls",
    "padded",
    "piece_parts",
    "static_parts",
    "wall_hulls",
]

Array = NDArray[np.float64]

#: How far (relative to the riddle's size) the frame around the border reaches, as in World.
FRAME_MARGIN = 0.25


def padded(parts: Sequence[ArrayLike]) -> Array:
    """Convex CCW parts as one ``(P, K, 2)`` array, short parts repeating their last vertex.

    Examples
    --------
    >>> padded([[(0, 0), (1, 0), (0, 1)], [(0, 0), (1, 0), (1, 1), (0, 1)]])[0].tolist()
    [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]]
    """
    arrays = [np.asarray(p, dtype=np.float64).reshape(-1, 2) for p in parts]
    if not arrays:
        return pack(parts)[0]
    counts = np.fromiter((len(a) for a in arrays), dtype=np.intp, count=len(arrays))
    k = int(counts.max())
    starts = np.cumsum(counts) - counts
    index = starts[:, None] + np.minimum(np.arange(k), counts[:, None] - 1)
    return np.concatenate(arrays)[index]


def piece_parts(polygon: ArrayLike, anchor: ArrayLike) -> list[Array]:
    """Convex parts of a piece's polygon relative to its anchor (the piece at its start angle).

    Examples
    --------
    >>> [p.tolist() for p in piece_parts([(1, 1), (3, 1), (3, 2), (1, 2)], (2, 1.5))]
    [[[-1.0, -0.5], [1.0, -0.5], [1.0, 0.5], [-1.0, 0.5]]]
    """
    rel = np.asarray(polygon, dtype=np.float64) - np.asarray(anchor, dtype=np.float64)
    poly = shapely.Polygon(rel)
    if shapely.area(shapely.convex_hull(poly)) - poly.area <= 1e-12 * poly.area:
        return convex_parts(rel)  # convex: the kernel only normalises it
    ring = rel if shapely.is_ccw(poly.exterior) else rel[::-1].copy()
    corners = shapely.get_coordinates(shapely.constrained_delaunay_triangles(poly))
    return _merged_parts(ring, corners.reshape(-1, 4, 2)[:, :3].tolist())


def _merged_parts(ring: Array, corners: list[list[list[float]]]) -> list[Array]:
    """Convex parts of a non-convex simple CCW polygon from its triangles' corners, merged."""
    index = {(x, y): k for k, (x, y) in enumerate(ring.tolist())}
    if len(index) < len(ring):  # repeated vertices: let the kernel clean them up
        return convex_parts(ring)
    triangles = []
    for (ax, ay), (bx, by), (cx, cy) in corners:
        try:
            a, b, c = index[(ax, ay)], index[(bx, by)], index[(cx, cy)]
        except KeyError:  # GEOS added a vertex: fall back on the kernel's own decomposition
            return convex_parts(ring)
        ccw = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) >= 0
        triangles.append((a, b, c) if ccw else (c, b, a))
    return [ring[part] for part in merge_triangles(ring, triangles)]


def _wall_parts(riddle: Riddle) -> list[Array]:
    """Every wall's convex parts; convex walls (found for all walls at once) stay whole."""
    if not riddle.walls:
        return []
    rings, lines, polys = _wall_polygons(riddle)
    area = shapely.area(polys)
    convex = shapely.area(shapely.convex_hull(polys)) - area <= 1e-12 * area
    ccw = shapely.is_ccw(lines)
    bent = np.flatnonzero(~convex)
    tris, owner = shapely.get_parts(
        shapely.constrained_delaunay_triangles(polys[bent]), return_index=True
    )
    corners = shapely.get_coordinates(tris).reshape(-1, 4, 2)[:, :3].tolist()
    first = np.searchsorted(owner, np.arange(len(bent) + 1)).tolist()
    out: list[Array] = []
    for k, (ring, whole, forward) in enumerate(
        zip(rings, convex.tolist(), ccw.tolist(), strict=True)
    ):
        ring = ring if forward else ring[::-1].copy()
        if whole:
            out.append(ring)
        else:
            b = int(np.searchsorted(bent, k))
            out.extend(_merged_parts(ring, corners[first[b] : first[b + 1]]))
    return out


def _wall_polygons(riddle: Riddle) -> tuple[list[Array], NDArray[np.object_], NDArray[np.object_]]:
    rings = [np.asarray(w.polygon, dtype=np.float64) for w in riddle.walls]
    lines = shapely.linearrings(
        np.concatenate(rings), indices=np.repeat(np.arange(len(rings)), [len(r) for r in rings])
    )
    return rings, lines, shapely.polygons(lines)


def convex_walls(riddle: Riddle) -> tuple[NDArray[np.bool_], NDArray[np.object_]]:
    """Which walls are convex (their hull adds no area), and the walls' hulls, all at once.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> convex_walls(load("thesis/counterheuristic"))[0].tolist()
    [True, True, True]
    """
    if not riddle.walls:
        return np.zeros(0, dtype=bool), np.zeros(0, dtype=object)
    polys = _wall_polygons(riddle)[2]
    area = shapely.area(polys)
    hulls = shapely.convex_hull(polys)
    return shapely.area(hulls) - area <= 1e-12 * area, hulls


def wall_hulls(riddle: Riddle, hulls: NDArray[np.object_] | None = None) -> tuple[Array, ...]:
    """The convex hull of every wall, CCW (a superset of the walls, without decomposing them).

    ``hulls``: the walls' hulls as :func:`convex_walls` gives them, when already known.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> [len(h) for h in wall_hulls(load("thesis/counterheuristic"))]
    [4, 4, 4]
    """
    if not riddle.walls:
        return ()
    if hulls is None:
        hulls = convex_walls(riddle)[1]
    rings = shapely.get_exterior_ring(shapely.orient_polygons(hulls, exterior_cw=False))
    xy, owner = shapely.get_coordinates(rings, return_index=True)
    ends = np.searchsorted(owner, np.arange(1, len(rings) + 1)).tolist()
    starts = [0, *ends[:-1]]
    return tuple(xy[a : b - 1] for a, b in zip(starts, ends, strict=True))  # rings repeat the first


def static_parts(riddle: Riddle) -> tuple[tuple[Array, ...], tuple[Array, ...]]:
    """Convex parts of the walls and of the frame outside the border: ``(walls, frame)``.

    Examples
    --------
    >>> from displace.riddle.io import load
    >>> walls, frame = static_parts(load("thesis/counterheuristic"))
    >>> len(walls), len(frame)
    (3, 4)
    """
    walls = tuple(_wall_parts(riddle))
    frame = tuple(outside_parts(riddle.border, FRAME_MARGIN * riddle.size))
    return walls, frame
