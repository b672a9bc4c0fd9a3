"""State identity for duplicate detection, with interchangeable pieces merged.

Two states are the same search node when every piece's pose agrees within the
riddle's tolerance.  Congruent, interchangeable pieces — the same polygon about
the anchor, the same start angle, the same moves, no target of their own — are
indistinguishable, so their poses are compared as a set; without that,
sliding-block puzzles with many equal blocks explode.

Examples
--------
>>> from displace.riddle.io import load
>>> r = load("thesis/obstacles-2")
>>> key = StateKey(r)
>>> key.groups   # O1 and O2 are both unit squares with the same moves
((1, 2),)
>>> s = r.start_state()
>>> key((s[0], s[2], s[1])) == key(s)
True
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Hashable

from ..riddle.pose import Pose
from ..riddle.riddle import Riddle
from .world import State

__all__ = ["StateKey"]


class StateKey:
    """Callable mapping a state to a hashable key (quantised poses, interchangeable sets)."""

    def __init__(self, riddle: Riddle, *, merge_interchangeable: bool = True) -> None:
        self.quantum = riddle.tol.eps
        self.angle_quantum = 1e-6
        targeted = {t.piece for t in riddle.targets}
        classes: dict[Hashable, list[int]] = defaultdict(list)
        for i, p in enumerate(riddle.pieces):
            if not merge_interchangeable or p.id in targeted or p.role == "main":
                classes[("alone", i)].append(i)
                continue
            ax, ay = p.anchor
            shape = tuple(
                (round((x - ax) / self.quantum), round((y - ay) / self.quantum))
                for x, y in p.polygon
            )
            classes[(shape, round(p.angle % 360.0, 6), tuple(sorted(p.moves)))].append(i)
        self.groups = tuple(tuple(v) for v in classes.values() if len(v) > 1)
        self._turn = round(360.0 / self.angle_quantum)
        self._memo: dict[Pose, tuple[int, int, int]] = {}  # a search meets the same poses often
        self.singles = tuple(v[0] for v in classes.values() if len(v) == 1)

    def _pose_key(self, p: Pose) -> tuple[int, int, int]:
        if len(self._memo) > 500_000:
            self._memo.clear()
        hit = self._memo[p] = (
            round(p.x / self.quantum),
            round(p.y / self.quantum),
            round((p.angle % 360.0) / self.angle_quantum) % self._turn,
        )
        return hit

    def __call__(self, state: State) -> Hashable:
        memo, new = self._memo, self._pose_key
        keys = [memo.get(p) or new(p) for p in state]
        singles = tuple([keys[i] for i in self.singles])
        if not self.groups:
            return singles
        groups = tuple([tuple(sorted([keys[i] for i in g])) for g in self.groups])
        return singles, groups
