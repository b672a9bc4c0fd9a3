"""The overlap rule's wedge depth: a lower bound the union and its pieces both give."""

from __future__ import annotations

import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from displace.riddle.validation.overlap import CORNER_SLACK, corner_depth, judge

EPS = 1.2806248474865697e-05


def _tip(width: float, length: float, cut: float) -> tuple[shapely.Polygon, shapely.Polygon]:
    """A needle's tip ``width`` across at its base, and a small triangle cut off its end."""
    tip = shapely.Polygon([(-width / 2, 0.0), (width / 2, 0.0), (0.0, length)])
    end = shapely.Polygon(
        [(-width * cut / 2, length * (1 - cut)), (width * cut / 2, length * (1 - cut)), (0, length)]
    )
    return tip, end


#: fuzz seed 1 case 67702: two parts of a sweep over a needle's tip (their overlaps with it)
TIP = shapely.Polygon(
    [(3.556516803656892, 6), (3.5565281685610963, 6.775627602458826), (3.5565395334653007, 6)]
)
END = shapely.Polygon(
    [
        (3.5565249581537364, 6.556524958153736),
        (3.5565281685610963, 6.775627602458826),
        (3.5565313788743764, 6.556531378874376),
    ]
)


def test_the_needle_tip_of_fuzz_case_67702_counts():
    """GEOS 3.14 finds 1.14 eps on the union (its extra vertices), 1.77 on TIP."""
    union = shapely.union_all([TIP, END])
    depth = corner_depth(union, EPS, [TIP, END])
    assert depth > CORNER_SLACK * EPS
    assert judge(union, EPS, perimeter=8.0, pieces=[TIP, END])[0]


@settings(max_examples=60, deadline=None)
@given(
    width=st.floats(0.5, 2.2).map(lambda w: w * EPS),
    length=st.floats(1e-3, 2.0),
    cut=st.floats(0.05, 0.9),
)
def test_the_pieces_never_make_a_wedge_shallower(width, length, cut):
    tip, end = _tip(width, length, cut)
    union = shapely.union_all([tip, end])
    assert corner_depth(union, EPS, [tip, end]) >= corner_depth(union, EPS)
    assert corner_depth(union, EPS, [tip, end]) >= corner_depth(tip, EPS)


def test_a_strip_made_of_pieces_stays_a_graze():
    halves = [shapely.box(0, 0, 1, 0.9 * EPS), shapely.box(1, 0, 2, 0.9 * EPS)]
    union = shapely.union_all(halves)
    assert corner_depth(union, EPS, halves) == 0.0
    assert not judge(union, EPS, perimeter=8.0, pieces=halves)[0]
