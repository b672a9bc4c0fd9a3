"""Layer 1, the geometry kernel: polygons, convex parts, overlap, exact contact and sweeps.

It knows nothing about riddles or search.  Modules by what they hold:

* :mod:`.rigid` — the one rigid motion (turn about a point, then translate; exact at quarter turns);
* :mod:`.polygon`, :mod:`.shape` — polygons and unions of convex parts;
* :mod:`.congruence`, :mod:`.curves` — the rigid motion carrying one polygon onto
  another; Bézier curves and arcs as vertices within a chord error;
* :mod:`.decompose`, :mod:`.constructive`, :mod:`.outlines` — convex parts, hulls,
  Minkowski sums, edge lines; outlines of rings, half discs and unions of boxes;
* :mod:`.predicates`, :mod:`.measurement` — overlap tests; distances and depths;
* :mod:`.separating_axes`, :mod:`.turns`, :mod:`.contact` — the vectorised kernels:
  free travel of slides, free angle of turns, depth per angle;
* :mod:`.scene` — every body's free slides and turns at once;
* :mod:`.regions` — boxes, sweeps and overlap of small regions in plain Python;
* :mod:`.tolerance` — the one tolerance policy.
"""

from .constructive import convex_hull, edge_lines, minkowski_sum, side_of_lines
from .contact import free_angle, free_travel, shape_free_angle, shape_free_travel
from .decompose import convex_parts, outside_parts, triangulate
from .measurement import distance, penetration_depth
from .polygon import (
    Polygon,
    area,
    bounds,
    centroid,
    first_self_intersection,
    is_convex,
    signed_area,
    transformed,
)
from .predicates import convex_overlap, point_in_polygon, shapes_overlap
from .regions import Box, Part, Region, overlaps, swept_region
from .rigid import cos_sin, placed
from .scene import AXIS_DIRECTIONS, FreeMotions, Scene
from .shape import Shape
from .tolerance import Tolerance

__all__ = [
    "AXIS_DIRECTIONS", "Box", "FreeMotions", "Part", "Polygon", "Region", "Scene", "Shape",
    "Tolerance", "area", "bounds", "centroid", "convex_hull", "convex_overlap", "convex_parts",
    "cos_sin", "distance", "edge_lines", "first_self_intersection", "free_angle", "free_travel",
    "is_convex", "minkowski_sum", "outside_parts", "overlaps", "penetration_depth", "placed",
    "point_in_polygon", "shape_free_angle", "shape_free_travel", "shapes_overlap",
    "side_of_lines", "signed_area", "swept_region", "transformed", "triangulate",
]
