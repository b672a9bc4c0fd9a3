"""The project's single tolerance policy.

Geometry in displace is exact in intent: touching and sliding along a shared edge
are allowed, interior overlap is not.  Floating point needs one small length below
which two boundaries count as touching.  That length is *relative to the riddle's
size*: ``eps = relative * size``, where ``size`` is the diagonal of the riddle's
bounding box.  Every layer (kernel, planners, verifier) takes its tolerance from
here, so they agree on what "touching" means.  Features the tolerance cannot
represent (a part thinner than a few eps, vertices nearly coincident, a relative
tolerance outside ``1e-12 … 1e-2``) are refused when a riddle is read
(:mod:`displace.riddle.validation.degenerate` says where the line is, and why).

Examples
--------
>>> tol = Tolerance.for_size(16.0, relative=1e-6)
>>> tol.eps
1.6e-05
>>> tol.angular(radius=2.0)   # radians of turn that move a point at radius 2 by eps
8e-06
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["DEFAULT_RELATIVE_TOLERANCE", "Tolerance"]

DEFAULT_RELATIVE_TOLERANCE = 1e-6


@dataclass(frozen=True, slots=True)
class Tolerance:
    """An absolute length ``eps``: boundaries closer than this count as touching."""

    eps: float

    def __post_init__(self) -> None:
        if not (self.eps > 0.0) or self.eps != self.eps or self.eps == float("inf"):
            raise ValueError(f"tolerance must be a positive finite length, got {self.eps!r}")

    @classmethod
    def for_size(cls, size: float, relative: float = DEFAULT_RELATIVE_TOLERANCE) -> Tolerance:
        """The tolerance for a scene whose bounding-box diagonal is ``size``."""
        return cls(max(float(size), 1e-300) * float(relative))

    def angular(self, radius: float) -> float:
        """The turn (radians) that moves a point at ``radius`` from the centre by ``eps``."""
        return self.eps / max(float(radius), self.eps)
