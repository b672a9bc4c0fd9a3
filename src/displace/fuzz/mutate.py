# Over 400 lines: one small function per mutation, in one table: the fuzzer's vocabulary in one file.
"""Structure-aware mutations of riddle documents: the fuzzer's cases.

A case starts from a valid riddle — a bundled one, or one generated backwards
from a goal (:func:`displace.generate.backward.backward_riddle`, solvable by
construction) — and applies one to three mutations.  Each mutation knows the
structure of ``displace-riddle/1``, so most cases stay close to valid and reach
the deep layers (geometry, planners, verifier) instead of bouncing off the
parser.  The families:

* geometry: nudged, duplicated and nearly duplicated vertices, points inserted on
  edges, needles, dropped vertices, thin walls (slivers), scaled pieces,
  reversed orientation, another first vertex, anchors moved (also outside
  the piece), pieces shifted;
* types: a value replaced by one of another type, a field removed or added;
* limits: polygons subdivided to the vertex limit and past it, pieces and walls
  multiplied, coordinates made huge;
* tolerances and rotation steps: edge values, out of range values;
* targets: moved, turned, removed, added for an obstacle, naming nobody;
* moves: other move sets, none, repeated, unknown names.

A mutation that keeps the riddle the same riddle (reversing a polygon, another
first vertex, an exact repeat, a point exactly on an edge) is *preserving*: a
case made only of those keeps its base's known solvability, which the runner
checks.

Examples
--------
>>> case = make_case(seed=1, index=3)
>>> case.name, isinstance(case.text, str), len(case.mutations) <= 3
('fuzz-1-3', True, True)
>>> make_case(seed=1, index=3).text == case.text   # a case is a function of (seed, index)
True
"""

from __future__ import annotations

import contextlib
import copy
import json
import math
import random
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

__all__ = ["BACKWARD_SEEDS", "MUTATIONS", "PRESERVING", "Case", "base_documents", "make_case"]

Doc = dict[str, Any]


@dataclass(frozen=True, slots=True)
class Case:
    """One fuzz case: the document's text, where it came from and what was done to it."""

    name: str
    base: str
    mutations: tuple[str, ...]
    text: str
    #: the base is solvable (backward-generated) and every mutation preserves the riddle
    known_solvable: bool


@cache
def _bundled() -> tuple[tuple[str, str], ...]:
    from ..riddle.io import bundled_names, bundled_text

    return tuple((name, bundled_text(name) or "") for name in bundled_names())


#: backward-generated bases are drawn from this many seeds (per piece count), each made once
BACKWARD_SEEDS = 100


@cache
def _backward(seed: int, pieces: int) -> str:
    """The document of a riddle generated backwards (solvable by construction), as text."""
    from ..generate.backward import backward_riddle
    from ..riddle.io import document_of

    riddle, _ = backward_riddle(seed, pieces=pieces)
    return json.dumps(document_of(riddle))


def base_documents(rng: random.Random) -> tuple[str, Doc, bool]:
    """A valid riddle to start from: ``(name, document, known solvable)``.

    Six in ten are generated backwards (from :data:`BACKWARD_SEEDS` seeds, so that a
    long run makes each once and spends its time on the cases), the rest bundled.
    """
    if rng.random() < 0.6:
        seed = rng.randrange(BACKWARD_SEEDS)
        pieces = rng.randint(2, 6)
        return f"backward-{seed}-{pieces}", json.loads(_backward(seed, pieces)), True
    name, text = rng.choice(_bundled())
    return name, json.loads(text), False


# ---------------------------------------------------------------- helpers
def _polygons(doc: Doc) -> list[tuple[str, list]]:
    """Every polygon of the document with a label: the border, walls, pieces."""
    out: list[tuple[str, list]] = []
    if isinstance(doc.get("border"), list):
        out.append(("border", doc["border"]))
    for key in ("walls", "pieces"):
        for k, item in enumerate(_items(doc, key)):
            if isinstance(item, dict) and isinstance(item.get("polygon"), list):
                out.append((f"{key}[{k}]", item["polygon"]))
    return out


def _size(doc: Doc) -> float:
    try:
        xs = [float(p[0]) for p in doc["border"]]
        ys = [float(p[1]) for p in doc["border"]]
        return math.hypot(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
    except (KeyError, TypeError, ValueError, IndexError):
        return 10.0


def _log_uniform(rng: random.Random, lo: float, hi: float) -> float:
    return 10 ** rng.uniform(math.log10(lo), math.log10(hi))


def _points(poly: list) -> bool:
    return len(poly) >= 3 and all(
        isinstance(p, list) and len(p) == 2 and all(isinstance(c, int | float) for c in p)
        for p in poly
    )


def _pick_polygon(rng: random.Random, doc: Doc, pieces_only: bool = False) -> list | None:
    found = [
        p for label, p in _polygons(doc) if _points(p) and (label[0] == "p" or not pieces_only)
    ]
    return rng.choice(found) if found else None


def _pieces(doc: Doc) -> list[Doc]:
    return [p for p in _items(doc, "pieces") if isinstance(p, dict)]


def _items(doc: Doc, key: str) -> list:
    """``doc[key]`` when it is a list (a mutation may have made it anything), else ``[]``."""
    value = doc.get(key)
    return value if isinstance(value, list) else []


def _targets(doc: Doc) -> list[Doc]:
    return [t for t in _items(doc, "targets") if isinstance(t, dict)]


# ---------------------------------------------------------------- geometry
def nudge_vertex(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        d = _log_uniform(rng, 1e-12, 1e-2) * _size(doc)
        a = rng.uniform(0, 2 * math.pi)
        poly[k] = [poly[k][0] + d * math.cos(a), poly[k][1] + d * math.sin(a)]


def duplicate_vertex(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        poly.insert(k, list(poly[k]))


def near_duplicate_vertex(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        d = _log_uniform(rng, 1e-13, 1e-4) * _size(doc)
        poly.insert(k + 1, [poly[k][0] + d, poly[k][1] + d * rng.uniform(-1, 1)])


def point_on_edge(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        a, b = poly[k], poly[(k + 1) % len(poly)]
        poly.insert(k + 1, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2])


def needle(rng: random.Random, doc: Doc) -> None:
    """A spike out of an edge: out to a far point and back, very thin at its base."""
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        a, b = poly[k], poly[(k + 1) % len(poly)]
        t = rng.uniform(0.2, 0.8)
        base = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        half = _log_uniform(rng, 1e-9, 1e-3) * _size(doc)
        ex, ey = b[0] - a[0], b[1] - a[1]
        length = math.hypot(ex, ey) or 1.0
        ux, uy = ex / length, ey / length
        reach = rng.uniform(0.01, 0.3) * _size(doc) * rng.choice([1, -1])
        tip = [base[0] + uy * reach, base[1] - ux * reach]
        poly[k + 1 : k + 1] = [
            [base[0] - ux * half, base[1] - uy * half],
            tip,
            [base[0] + ux * half, base[1] + uy * half],
        ]


def drop_vertex(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly and len(poly) > 2:
        del poly[rng.randrange(len(poly))]


def sliver_wall(rng: random.Random, doc: Doc) -> None:
    """A thin rectangle (1e-9 to 1e-2 of the size wide) across the box, at any angle."""
    try:
        xs = [float(p[0]) for p in doc["border"]]
        ys = [float(p[1]) for p in doc["border"]]
    except (KeyError, TypeError, ValueError, IndexError):
        return
    x, y = rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))
    width = _log_uniform(rng, 1e-9, 1e-2) * _size(doc)
    length = rng.uniform(0.05, 1.0) * _size(doc)
    a = rng.choice([0.0, math.pi / 2, rng.uniform(0, math.pi)])
    ux, uy, vx, vy = math.cos(a), math.sin(a), -math.sin(a) * width, math.cos(a) * width
    poly = [
        [x, y], [x + ux * length, y + uy * length],
        [x + ux * length + vx, y + uy * length + vy], [x + vx, y + vy],
    ]  # fmt: skip
    walls = doc.setdefault("walls", [])
    if isinstance(walls, list):
        walls.append({"id": f"FZ{rng.randrange(10**4)}", "polygon": poly})


def scale_piece(rng: random.Random, doc: Doc) -> None:
    pieces = [p for p in _pieces(doc) if _points(p.get("polygon", []))]
    if not pieces:
        return
    p = rng.choice(pieces)
    f = _log_uniform(rng, 1e-9, 2.0)
    poly = p["polygon"]
    cx = sum(q[0] for q in poly) / len(poly)
    cy = sum(q[1] for q in poly) / len(poly)
    p["polygon"] = [[cx + (q[0] - cx) * f, cy + (q[1] - cy) * f] for q in poly]
    if isinstance(p.get("anchor"), list) and len(p["anchor"]) == 2:
        ax, ay = p["anchor"]
        if isinstance(ax, int | float) and isinstance(ay, int | float):
            p["anchor"] = [cx + (ax - cx) * f, cy + (ay - cy) * f]


def reverse_polygon(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        poly.reverse()


def rotate_start(rng: random.Random, doc: Doc) -> None:
    poly = _pick_polygon(rng, doc)
    if poly:
        k = rng.randrange(len(poly))
        poly[:] = poly[k:] + poly[:k]


def move_anchor(rng: random.Random, doc: Doc) -> None:
    """The anchor somewhere else, often outside the piece (turns about a far centre)."""
    pieces = _pieces(doc)
    if pieces:
        p = rng.choice(pieces)
        s = _size(doc)
        poly = p.get("polygon")
        if _points(poly or []):
            q = rng.choice(poly)
            p["anchor"] = [q[0] + rng.uniform(-0.5, 0.5) * s, q[1] + rng.uniform(-0.5, 0.5) * s]


def shift_piece(rng: random.Random, doc: Doc) -> None:
    pieces = [p for p in _pieces(doc) if _points(p.get("polygon", []))]
    if pieces:
        p = rng.choice(pieces)
        d = _log_uniform(rng, 1e-10, 0.2) * _size(doc)
        dx, dy = rng.choice([(d, 0), (-d, 0), (0, d), (0, -d), (d, d)])
        p["polygon"] = [[q[0] + dx, q[1] + dy] for q in p["polygon"]]
        if isinstance(p.get("anchor"), list) and len(p["anchor"]) == 2:
            with contextlib.suppress(TypeError):
                p["anchor"] = [p["anchor"][0] + dx, p["anchor"][1] + dy]


def start_angle(rng: random.Random, doc: Doc) -> None:
    pieces = _pieces(doc)
    if pieces:
        rng.choice(pieces)["angle"] = rng.choice(
            [90, -90, 45, 30.5, 720, 1e-9, rng.uniform(-400, 400)]
        )


# ---------------------------------------------------------------- types
_ODD_VALUES: tuple[Any, ...] = (
    None, True, "x", "", [], {}, [1], -1, 0, 1e308, -1e308, 2**70, 0.5, [[0, 0]], {"a": 1},
    [[0, 0], [1, 0]], "NaN",
)  # fmt: skip


def _paths(value: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix] if prefix else []
    if isinstance(value, dict):
        for k, v in value.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(value, list) and len(value) <= 50:
        for i, v in enumerate(value):
            out += _paths(v, (*prefix, i))
    return out


def _set(doc: Any, path: tuple, value: Any) -> None:
    cur = doc
    for k in path[:-1]:
        cur = cur[k]
    cur[path[-1]] = value


def wrong_type(rng: random.Random, doc: Doc) -> None:
    paths = _paths(doc)
    if paths:
        _set(doc, rng.choice(paths), copy.deepcopy(rng.choice(_ODD_VALUES)))


def remove_field(rng: random.Random, doc: Doc) -> None:
    paths = [p for p in _paths(doc) if isinstance(p[-1], str)]
    if paths:
        path = rng.choice(paths)
        cur = doc
        for k in path[:-1]:
            cur = cur[k]
        del cur[path[-1]]


def extra_field(rng: random.Random, doc: Doc) -> None:
    targets = [doc, *_pieces(doc)]
    rng.choice(targets)[rng.choice(["colour", "speed", "Anchor", "z"])] = rng.choice(_ODD_VALUES)


# ---------------------------------------------------------------- limits
def many_vertices(rng: random.Random, doc: Doc) -> None:
    """Subdivide a polygon's edges up to the vertex limit (2000) or just past it."""
    poly = _pick_polygon(rng, doc)
    if not poly:
        return
    want = rng.choice([500, 1999, 2000, 2001])
    per = max(1, want // len(poly))
    out = []
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        out += [
            [a[0] + (b[0] - a[0]) * j / per, a[1] + (b[1] - a[1]) * j / per] for j in range(per)
        ]
    poly[:] = out[:want]


def many_pieces(rng: random.Random, doc: Doc) -> None:
    """Copies of a small piece in a grid of free cells, up to the piece limit (200) or past it."""
    pieces = [p for p in _pieces(doc) if _points(p.get("polygon", []))]
    if not pieces:
        return
    want = rng.choice([20, 100, 200, 201])
    template = rng.choice(pieces)
    s = _size(doc)
    for k in range(want - len(doc["pieces"])):
        q = copy.deepcopy(template)
        q["id"] = f"C{k}"
        q["role"] = "obstacle"
        dx, dy = (k % 20 + 1) * 0.02 * s, (k // 20 + 1) * 0.02 * s
        q["polygon"] = [[x + dx, y + dy] for x, y in q["polygon"]]
        q.pop("anchor", None)
        doc["pieces"].append(q)


def many_walls(rng: random.Random, doc: Doc) -> None:
    """Small square walls in a grid, up to the wall limit (2000) or past it."""
    try:
        x0 = min(float(p[0]) for p in doc["border"])
        y0 = min(float(p[1]) for p in doc["border"])
    except (KeyError, TypeError, ValueError, IndexError):
        return
    want = rng.choice([100, 2000, 2001])
    side = 1e-3 * _size(doc)
    walls = doc.setdefault("walls", [])
    if not isinstance(walls, list):
        return
    for k in range(want - len(walls)):
        x, y = x0 + (k % 60) * 3 * side, y0 + (k // 60) * 3 * side
        walls.append(
            {"id": f"G{k}", "polygon": [[x, y], [x + side, y], [x + side, y + side], [x, y + side]]}
        )


def huge_coordinates(rng: random.Random, doc: Doc) -> None:
    """Move the whole riddle far from the origin (float64 resolution shrinks there)."""
    by = rng.choice([1e6, 1e9, 1e12, 1e15])
    for _, poly in _polygons(doc):
        for q in poly:
            if isinstance(q, list) and q and isinstance(q[0], int | float):
                q[0] += by
    for item in _pieces(doc) + _targets(doc):
        a = item.get("anchor")
        if isinstance(a, list) and a and isinstance(a[0], int | float):
            a[0] += by


# ---------------------------------------------------------------- tolerances, steps
def tolerance(rng: random.Random, doc: Doc) -> None:
    doc["tolerance"] = rng.choice(
        [1e-308, 1e-15, 1e-13, 1e-12, 1e-10, 1e-9, 1e-7, 1e-6, 1e-4, 1e-3, 1e-2, 0.011, 0, -1e-6]
    )


def rotation_step(rng: random.Random, doc: Doc) -> None:
    doc["rotation_step"] = rng.choice(
        [1e-9, 1e-4, 0.001, 0.5, 1, 7, 7.3, 15, 45, 90, 120, 359, 360, 361, 0, -5]
    )


# ---------------------------------------------------------------- targets
def move_target(rng: random.Random, doc: Doc) -> None:
    targets = _targets(doc)
    try:
        xs = [float(p[0]) for p in doc["border"]]
        ys = [float(p[1]) for p in doc["border"]]
    except (KeyError, TypeError, ValueError, IndexError):
        return
    if targets:
        t = rng.choice(targets)
        t["anchor"] = [rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))]


def turn_target(rng: random.Random, doc: Doc) -> None:
    targets = _targets(doc)
    if targets:
        t = rng.choice(targets)
        choice = rng.choice([None, 90, -90, 180, 45, 720, 0.001])
        if choice is None:
            t.pop("angle", None)
        else:
            t["angle"] = choice


def target_for_obstacle(rng: random.Random, doc: Doc) -> None:
    pieces = [p for p in _pieces(doc) if p.get("role") != "main" and isinstance(p.get("id"), str)]
    if pieces and isinstance(doc.get("targets"), list):
        p = rng.choice(pieces)
        poly = p.get("polygon")
        if _points(poly or []):
            doc["targets"].append({"piece": p["id"], "anchor": list(p.get("anchor") or poly[0])})


def target_nobody(rng: random.Random, doc: Doc) -> None:
    if isinstance(doc.get("targets"), list):
        doc["targets"].append({"piece": "NOBODY", "anchor": [0, 0]})


def drop_target(rng: random.Random, doc: Doc) -> None:
    if isinstance(doc.get("targets"), list) and doc["targets"]:
        del doc["targets"][rng.randrange(len(doc["targets"]))]


# ---------------------------------------------------------------- moves
def piece_moves(rng: random.Random, doc: Doc) -> None:
    pieces = _pieces(doc)
    if pieces:
        rng.choice(pieces)["moves"] = rng.choice(
            [[], ["x"], ["y"], ["xy"], ["rotate"], ["x", "y"], ["xy", "rotate"],
             ["x", "x"], ["fly"], ["x", "y", "xy", "rotate"]]
        )  # fmt: skip


Mutation = Callable[[random.Random, Doc], None]
MUTATIONS: dict[str, Mutation] = {
    f.__name__.replace("_", "-"): f
    for f in (
        nudge_vertex, duplicate_vertex, near_duplicate_vertex, point_on_edge, needle,
        drop_vertex, sliver_wall, scale_piece, reverse_polygon, rotate_start, move_anchor,
        shift_piece, start_angle, wrong_type, remove_field, extra_field, many_vertices,
        many_pieces, many_walls, huge_coordinates, tolerance, rotation_step, move_target,
        turn_target, target_for_obstacle, target_nobody, drop_target, piece_moves,
    )
}  # fmt: skip
#: mutations after which the riddle is the same riddle (its solvability is kept)
PRESERVING = frozenset({"duplicate-vertex", "point-on-edge", "reverse-polygon", "rotate-start"})
#: how often each family is drawn: geometry most, the costly limits least
_WEIGHTS = {name: 3.0 for name in MUTATIONS} | {
    "many-vertices": 0.5, "many-pieces": 0.3, "many-walls": 0.2, "huge-coordinates": 0.5,
    "wrong-type": 2.0, "remove-field": 1.0, "extra-field": 0.5, "target-nobody": 0.5,
}  # fmt: skip


def make_case(seed: int, index: int) -> Case:
    """Case ``index`` of the run ``seed``: a base riddle and 0 to 3 mutations."""
    rng = random.Random(f"displace-fuzz:{seed}:{index}")
    base, doc, solvable = base_documents(rng)
    count = rng.choices([0, 1, 2, 3], weights=[1, 6, 3, 2])[0]
    names = rng.choices(list(_WEIGHTS), weights=list(_WEIGHTS.values()), k=count)
    for name in names:
        # an earlier mutation may have made this part something this one cannot work on
        with contextlib.suppress(TypeError, ValueError, KeyError, IndexError, AttributeError):
            MUTATIONS[name](rng, doc)
    text = json.dumps(doc)
    if rng.random() < 0.01:  # a few texts broken below the JSON level
        cut = rng.randrange(len(text))
        text = rng.choice([text[:cut], text.replace("0", "NaN", 1), text + "}"])
        names.append("broken-text")
    return Case(
        name=f"fuzz-{seed}-{index}",
        base=base,
        mutations=tuple(names),
        text=text,
        known_solvable=solvable and all(n in PRESERVING for n in names),
    )
