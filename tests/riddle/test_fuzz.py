"""Random bytes and random JSON never make the reader raise."""

from __future__ import annotations

import copy
import json
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from displace.riddle.io import _from_text

BASE = json.loads((Path(__file__).parent / "valid_by_hand.json").read_text())

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda children: (
        st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=8), children, max_size=5)
    ),
    max_leaves=30,
)


@settings(max_examples=300, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=300))
def test_random_bytes(data):
    riddle, problems = _from_text(data.decode("utf-8", "replace"))
    assert riddle is None or problems is not None


@settings(max_examples=300, derandomize=True)
@given(json_values)
def test_random_json_documents(value):
    riddle, problems = _from_text(json.dumps(value))
    assert riddle is None and problems


def _paths(doc, prefix=()):
    yield prefix
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, (*prefix, i))


ALL_PATHS = [p for p in _paths(BASE) if p]


@settings(max_examples=400, derandomize=True)
@given(st.lists(st.tuples(st.sampled_from(ALL_PATHS), json_values), min_size=1, max_size=3))
def test_mutated_valid_documents(edits):
    doc = copy.deepcopy(BASE)
    for path, value in edits:
        cur = doc
        try:
            for k in path[:-1]:
                cur = cur[k]
            cur[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue
    riddle, problems = _from_text(json.dumps(doc))
    if riddle is None:
        assert any(p.severity == "error" for p in problems)
