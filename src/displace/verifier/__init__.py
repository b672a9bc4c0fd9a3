"""Layer 6, the verifier: independent replay of solutions with shapely (GEOS).

The verifier replays moves continuously (sweeps, not end poses).  It never
imports displace's geometry kernel, planners or search (``tests/test_layers.py``
holds it); it shares with them only the riddle layer's definition of where a pose
puts a piece (:func:`displace.riddle.pose.place`).

Examples
--------
>>> from displace.riddle.io import load
>>> r = load("thesis/translation")
>>> report = verify_moves(r, ["O -y 2", "M +y 2", "M +x 10"])
>>> report.valid, report.checked_moves, report.final_state[0].as_tuple()
(True, 3, (12.5, 7.0, 0.0))
"""

from .checker import Verifier, assert_valid, verify_moves, verify_solution
from .report import Report

__all__ = ["Report", "Verifier", "assert_valid", "verify_moves", "verify_solution"]
