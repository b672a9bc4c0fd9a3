"""Convert the thesis's test riddles (``shared/thesis/riddles.json``) into bundled riddle files.

The transcription holds the thesis's chapter-5 riddles in thesis units.  Each
becomes ``src/displace/riddle/bundled/thesis/NAME.json`` in ``displace-riddle/1``:
the main piece may slide in any direction and rotate (``["xy", "rotate"]``), the
obstacles keep the moves the thesis lists, the rotation step is the thesis's 1°.

Usage::

    python scripts/build_thesis_riddles.py [../shared/thesis/riddles.json]
"""

from __future__ import annotations

import sys
from pathlib import Path

from displace.riddle.io import dumps, loads

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src" / "displace" / "riddle" / "bundled" / "thesis"

SUMMARY = {
    "rotation": "One 1x6 obstacle stands between the main piece and its target; it may only "
    "rotate about its centre, so it must be turned out of the way.",
    "translation": "The same scene as thesis/rotation, but the obstacle may only slide along x and y.",
    "obstacles-2": "Two square obstacles that slide and rotate stand in the main piece's way.",
    "obstacles-4": "Four obstacles that slide and rotate stand in the main piece's way.",
    "obstacles-6": "Six obstacles that slide and rotate stand in the main piece's way.",
    "obstacles-8": "Eight obstacles that slide and rotate stand in the main piece's way (Figure 5.4).",
    "obstacles-12": "Twelve obstacles that slide and rotate; defined in the thesis's driver "
    "script but left out of its results.",
    "counterheuristic": "Only the main piece moves; three fixed walls force it first away from "
    "the target (down, right, up, left, up, right), which misleads a distance heuristic.",
}


def _fmt_times(times: dict) -> str:
    parts = []
    for planner in ("pList", "fList", "fCell"):
        if planner in times:
            v = times[planner]
            parts.append(f"{planner} {v} s" if isinstance(v, int | float) else f"{planner} {v}")
    return ", ".join(parts)


def convert(entry: dict, medians: dict) -> str:
    import json

    name = entry["name"]
    desc = f"{SUMMARY[name]} From the master thesis, chapter 5 ({entry['thesis_table']})."
    if name in medians:
        desc += f" Thesis median solve times: {_fmt_times(medians[name])}."
    main = entry["main"]
    pieces = [
        {
            "id": main["id"],
            "role": "main",
            "polygon": main["polygon"],
            "anchor": main["anchor"],
            "angle": main.get("angle_deg", 0),
            "moves": ["xy", "rotate"],
        }
    ] + [
        {
            "id": o["id"],
            "polygon": o["polygon"],
            "anchor": o["anchor"],
            "angle": o.get("angle_deg", 0),
            "moves": o["moves"],
        }
        for o in entry["obstacles"]
    ]
    target = entry["target"]
    doc = {
        "format": "displace-riddle/1",
        "name": name,
        "description": desc,
        "border": entry["border"],
        "walls": [{"id": w["id"], "polygon": w["polygon"]} for w in entry["walls"]],
        "pieces": pieces,
        "targets": [
            {"piece": main["id"], "anchor": target["anchor"], "angle": target.get("angle_deg", 0)}
        ],
        "rotation_step": entry.get("rotation_step_deg", 1),
        "tolerance": 1e-6,
    }
    return dumps(loads(json.dumps(doc)))


def main(argv: list[str]) -> int:
    import json

    src = Path(argv[1]) if len(argv) > 1 else ROOT.parent / "shared" / "thesis" / "riddles.json"
    data = json.loads(src.read_text(encoding="utf-8"))
    OUT.mkdir(parents=True, exist_ok=True)
    for entry in data["riddles"]:
        (OUT / f"{entry['name']}.json").write_text(
            convert(entry, data["thesis_median_s"]), encoding="utf-8"
        )
        print("wrote", OUT / f"{entry['name']}.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
