"""Where a one-piece plan should end: a pose, an area for the anchor, or clear of a region.

A goal answers two questions for the planner, at any angle the piece may end at:
which angles are acceptable (:meth:`angles`), and which anchor positions of a free
component are acceptable there (:meth:`area`). Touching is always allowed: a piece
that ends exactly on the edge of a region it must clear has cleared it.

Examples
--------
>>> goal = PoseGoal(3.0, 4.0, 90.0)
>>> goal.angles(0.0)
[90.0]
>>> ClearOf(shapely.box(0, 0, 1, 1)).angles(30.0)
[30.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np
import shapely

from ..geometry.constructive import minkowski_sums
from ..geometry.decompose import convex_parts
from ..riddle.pose import Pose
from ..riddle.riddle import Target
from .obstacles import padded

if TYPE_CHECKING:
    from .space import FreeRegion, PieceSpace

__all__ = ["ClearOf", "Goal", "PoseGoal", "RegionGoal", "as_goal"]


def _gap(a: float, b: float) -> float:
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


class Goal(Protocol):
    """What :func:`~displace.cspace.planner.plan_piece` accepts as a goal."""

    def angles(self, current: float) -> list[float]:
        """The end angles to try, best first (the current one first when any will do)."""
        ...

    def area(self, space: PieceSpace, free: FreeRegion, component: int) -> shapely.Geometry:
        """The acceptable anchor positions in one component of a free region (may be empty)."""
        ...

    def holds(self, space: PieceSpace, pose: Pose) -> bool:
        """Whether the piece at ``pose`` satisfies the goal (within the riddle's tolerance)."""
        ...


@dataclass(frozen=True, slots=True)
class PoseGoal:
    """The anchor at ``(x, y)``; at ``angle`` (degrees), or at any angle when it is ``None``."""

    x: float
    y: float
    angle: float | None = None

    def angles(self, current: float) -> list[float]:
        return [current] if self.angle is None else [float(self.angle)]

    def area(self, space: PieceSpace, free: FreeRegion, component: int) -> shapely.Geometry:
        point = shapely.Point(self.x, self.y)
        comp = free.components[component]
        return point if shapely.distance(comp, point) <= free.slack else shapely.Point()

    def holds(self, space: PieceSpace, pose: Pose) -> bool:
        eps = space.eps
        near = abs(pose.x - self.x) <= eps and abs(pose.y - self.y) <= eps
        return near and (self.angle is None or _gap(pose.angle, self.angle) <= 1e-6)


@dataclass(frozen=True)
class RegionGoal:
    """The anchor anywhere in ``region`` (a shapely geometry), at ``angle`` or any angle."""

    region: shapely.Geometry
    angle: float | None = None

    def angles(self, current: float) -> list[float]:
        return [current] if self.angle is None else [float(self.angle)]

    def area(self, space: PieceSpace, free: FreeRegion, component: int) -> shapely.Geometry:
        return shapely.intersection(free.components[component], self.region)

    def holds(self, space: PieceSpace, pose: Pose) -> bool:
        inside = shapely.distance(self.region, shapely.Point(pose.x, pose.y)) <= space.eps
        return inside and (self.angle is None or _gap(pose.angle, self.angle) <= 1e-6)


@dataclass(frozen=True)
class ClearOf:
    """The piece's body clear of ``region`` (touching allowed), at ``angle`` or any angle.

    E.g. an obstacle out of the main piece's corridor: ``region`` is the corridor.
    """

    region: shapely.Geometry
    angle: float | None = None

    def angles(self, current: float) -> list[float]:
        return [current] if self.angle is None else [float(self.angle)]

    def _parts(self) -> np.ndarray:
        polys = [g for g in shapely.get_parts(self.region) if isinstance(g, shapely.Polygon)]
        parts = []
        for g in polys:
            ring = shapely.get_coordinates(g.exterior)[:-1]
            parts.extend(convex_parts(ring))
        return padded(parts)

    def area(self, space: PieceSpace, free: FreeRegion, component: int) -> shapely.Geometry:
        sums = minkowski_sums(self._parts(), -space.parts_at(free.angle))
        forbidden = shapely.union_all(shapely.polygons(sums))
        return shapely.difference(free.components[component], forbidden)

    def holds(self, space: PieceSpace, pose: Pose) -> bool:
        if self.angle is not None and _gap(pose.angle, self.angle) > 1e-6:
            return False
        overlap = shapely.intersection(space.polygon_at(pose), self.region)
        return overlap.area <= space.eps * max(overlap.length, 1.0)


def as_goal(goal: Goal | Target | Pose) -> Goal:
    """A :class:`Target` or :class:`Pose` as a :class:`PoseGoal`; goals pass through.

    Examples
    --------
    >>> as_goal(Target("M", (1.0, 2.0), None))
    PoseGoal(x=1.0, y=2.0, angle=None)
    """
    if isinstance(goal, Target):
        return PoseGoal(float(goal.anchor[0]), float(goal.anchor[1]), goal.angle)
    if isinstance(goal, Pose):
        return PoseGoal(goal.x, goal.y, goal.angle)
    return goal
