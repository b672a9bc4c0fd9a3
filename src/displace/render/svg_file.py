"""A riddle as an SVG file that :func:`~displace.riddle.svg_reader.read_svg` reads back.

The file is the riddle's picture (:func:`~displace.render.svg.drawing_svg` of
:func:`~displace.render.drawing.riddle_drawing`, thesis colours) with what the colours
cannot say written into attributes, so that the round trip is exact within the
riddle's tolerance:

* the border has ``id="border"``; walls and pieces carry their ids (as ``id`` when it is
  a valid XML id, else as ``inkscape:label``); a target's id is ``target-PIECE``;
* each piece has ``data-moves``, ``data-anchor`` (its rotation centre) and, when not 0,
  ``data-angle``; a fixed piece (drawn grey, the colour of walls) says
  ``data-role="obstacle"``; each target has ``data-angle`` (``any`` for any angle);
* each piece's anchor cross says ``data-anchor-of="PIECE"``: a drawn anchor, which an
  editor moves along with the drawing when it bakes a transform into coordinates (and
  which then wins over the number in ``data-anchor``); labels are text, which the
  reader skips;
* the root has ``<title>`` (name), ``<desc>`` (description) and, where they differ
  from the defaults, ``data-origin``, ``data-rotation-step`` and ``data-tolerance``;
* vertices keep 12 significant digits.

Examples
--------
>>> from displace.riddle.io import load
>>> from displace.riddle.svg_reader import read_svg
>>> r = load("thesis/obstacles-2")
>>> svg = riddle_svg_file(r)
>>> 'id="border"' in svg and 'data-moves="xy rotate"' in svg
True
>>> back = read_svg(svg).riddle
>>> [p.id for p in back.pieces], back.targets == r.targets
(['M', 'O1', 'O2'], True)
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import replace

from ..riddle.jsontext import tidy_number
from ..riddle.riddle import Riddle
from ..riddle.svg_reader import is_automatic_id
from .drawing import Item, riddle_drawing
from .svg import drawing_svg

__all__ = ["DIGITS", "riddle_svg_file"]

#: significant digits of the vertices in the file
DIGITS = 12
_XML_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9._-]*$")
_MOVE_ORDER = ("x", "y", "xy", "rotate")


def riddle_svg_file(riddle: Riddle, *, width: int = 800) -> str:
    """The riddle as an SVG document ``width`` pixels wide that reads back as the same riddle."""
    drawing = riddle_drawing(riddle, palette="thesis")
    names = _Names()
    seen: Counter[str] = Counter()
    items = []
    for item in drawing.items:
        k = seen[item.kind]
        seen[item.kind] += 1
        items.append(_with_attrs(riddle, item, k, names))
    bx = min(x for x, _ in riddle.border)
    by = min(y for _, y in riddle.border)
    root = []
    if (bx, by) != (0.0, 0.0):
        root.append(("data-origin", f"{_num(bx)} {_num(by)}"))
    if riddle.rotation_step != 1.0:
        root.append(("data-rotation-step", _num(riddle.rotation_step)))
    if riddle.tolerance != 1e-6:
        root.append(("data-tolerance", repr(riddle.tolerance)))
    return drawing_svg(
        replace(drawing, items=tuple(items)),
        width=width,
        digits=DIGITS,
        title=riddle.name,
        description=riddle.description,
        attrs=root,
    )


class _Names:
    """XML ids must be unique and well formed; other names go into ``inkscape:label``."""

    def __init__(self) -> None:
        self.used = {"border"}

    def attrs(self, name: str, label: str | None = None) -> tuple[tuple[str, str], ...]:
        if _XML_ID.match(name) and name not in self.used and not is_automatic_id(name):
            self.used.add(name)
            return (("id", name),)
        return (("inkscape:label", label if label is not None else name),)


def _with_attrs(riddle: Riddle, item: Item, k: int, names: _Names) -> Item:
    if item.kind == "border":
        return replace(item, attrs=(("id", "border"),))
    if item.kind == "wall":
        return replace(item, attrs=names.attrs(riddle.walls[k].id))
    if item.kind == "target":
        t = riddle.targets[k]
        angle = "any" if t.angle is None else _num(t.angle)
        return replace(
            item,
            attrs=(*names.attrs(f"target-{t.piece}", f"target {t.piece}"), ("data-angle", angle)),
        )
    if item.kind == "piece":
        p = riddle.pieces[k]
        moves = " ".join(m for m in _MOVE_ORDER if m in p.moves) or "none"
        attrs = [*names.attrs(p.id), ("data-moves", moves)]
        attrs.append(("data-anchor", f"{_num(p.anchor[0])} {_num(p.anchor[1])}"))
        if p.angle != 0.0:
            attrs.append(("data-angle", _num(p.angle)))
        if p.role != "main" and not p.moves:
            attrs.append(("data-role", "obstacle"))  # drawn grey, which reads as a wall
        return replace(item, attrs=tuple(attrs))
    if item.kind == "anchor":  # pieces' crosses, in the order of the pieces
        return replace(item, attrs=(("data-anchor-of", riddle.pieces[k].id),))
    return item


def _num(v: float) -> str:
    return repr(tidy_number(float(v)))
