"""Layer 8, solving: the verifier in the loop, one clock for everything, and never a crash.

:func:`~.verified.verified_solve` is what :func:`displace.solve` runs: the
planner's search, the independent verifier's replay and the clean-up, all within
one budget (the hard deadline and Ctrl-C: :mod:`.alarm`; the garbage collector
kept to the solve's own objects: :mod:`.collector`).  A move the verifier
rejects is a bug: its evidence goes to a file (:mod:`.bug_report`), and the
search goes on without the move.
"""

from .verified import verified_solve

__all__ = ["verified_solve"]
