"""The thesis's own figures, transcribed: Tables 5.1-5.4 and the object counts of Figure 5.5.

From ``shared/thesis/thesis.md``, chapter 5: Tables 5.1 (rotation, translation),
5.2 (2 and 4 objects), 5.3 (6 and 8 objects) and 5.4 (counterheuristic; the
thesis's "fList with cells" row is fCell); the pList figure for counterheuristic
(">57600, abandoned") is from ``shared/thesis/riddles.json`` ``thesis_median_s``.
The thesis has no obstacles-12 figures.
"""

from __future__ import annotations

__all__ = ["OBJECTS", "THESIS_NOTES", "THESIS_TABLES"]

#: (fastest, slowest, median) seconds per riddle and planner, from thesis.md Tables 5.1-5.4
THESIS_TABLES: dict[str, dict[str, tuple[float, float, float]]] = {
    "rotation": {
        "plist": (18.8819, 22.8457, 21.0269),
        "flist": (0.1176, 0.1635, 0.1296),
        "fcell": (0.3404, 0.4012, 0.3698),
    },
    "translation": {
        "plist": (0.1211, 0.1272, 0.1231),
        "flist": (0.0291, 0.0504, 0.0367),
        "fcell": (0.2894, 0.4112, 0.3358),
    },
    "obstacles-2": {
        "plist": (4.7801, 5.1930, 4.9305),
        "flist": (0.6242, 0.8082, 0.6747),
        "fcell": (0.1362, 0.1591, 0.1472),
    },
    "obstacles-4": {
        "plist": (85.1726, 90.9629, 89.3621),
        "flist": (7.3608, 8.1557, 7.7242),
        "fcell": (13.2560, 14.0114, 13.5623),
    },
    "obstacles-6": {
        "plist": (395.0670, 415.7986, 403.9329),
        "flist": (32.6039, 34.4411, 33.7001),
        "fcell": (49.1205, 51.2846, 50.3155),
    },
    "obstacles-8": {
        "plist": (1790.5, 1972.5, 1855.4),
        "flist": (30.4606, 33.9077, 32.1049),
        "fcell": (95.5828, 106.6468, 100.63497),
    },
    "counterheuristic": {
        "flist": (34234.0, 35599.0, 34917.0),
        "fcell": (24.036, 27.8225, 25.001),
    },
}
#: thesis figures that are not numbers
THESIS_NOTES = {("counterheuristic", "plist"): ">57600 (abandoned)"}

#: number of movable objects besides the main piece, for Figure 5.5
OBJECTS = {
    "rotation": 1,
    "translation": 1,
    "obstacles-2": 2,
    "obstacles-4": 4,
    "obstacles-6": 6,
    "obstacles-8": 8,
    "obstacles-12": 12,
}
