"""Write the thesis's showcase riddles (``scripts/showcase_riddles.py``) as bundled riddle files.

``intro/rings``, ``intro/boxes`` and ``intro/half-discs`` follow the three riddles of
the thesis's Figure 1.1, ``discussion/spiral`` its Figure 6.1.  Each becomes
``src/displace/riddle/bundled/GROUP/NAME.json`` in ``displace-riddle/1``; the files
are checked by reading them back (every problem is reported) before they are written.

Usage::

    python scripts/build_showcase_riddles.py [--segments N] [--out DIR]

``--segments`` is the number of segments of a full circle in the curved shapes
(default 64, a multiple of 4, at least 16).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from showcase_riddles import DEFAULT_SEGMENTS, showcase_riddles

from displace.riddle.io import dumps, loads

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src" / "displace" / "riddle" / "bundled"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--segments", type=int, default=DEFAULT_SEGMENTS)
    ap.add_argument("--out", type=Path, default=OUT, help="the riddle library folder")
    args = ap.parse_args(argv)
    for name, doc in showcase_riddles(args.segments).items():
        text = dumps(loads(json.dumps(doc)))  # raises listing every error
        path = args.out / f"{name}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path.relative_to(args.out.parent) if args.out == OUT else path}")


if __name__ == "__main__":
    main()
