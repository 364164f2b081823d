"""Every case of the shared vectors, in float64 (`expected`). Python floats are binary64 and the
language has no float32 arithmetic, so `expected32` does not apply to this port."""

from __future__ import annotations

import math
from collections import Counter

import pytest

from rayhit import Intersection, intersect_ray_plane, intersect_ray_sphere
from vector_cases import CASES, JSON_PATH, TXT_PATH, Case, judge, txt_ids


def run(case: Case) -> Intersection:
    if case.primitive == "sphere":
        o, d, c, r = case.args
        return intersect_ray_sphere(o, d, c, r, t_min=case.t_min, t_max=case.t_max)
    o, d, p, n = case.args
    return intersect_ray_plane(o, d, p, n, t_min=case.t_min, t_max=case.t_max)


def test_the_vector_files_exist_and_list_the_same_ids() -> None:
    assert JSON_PATH.exists(), f"missing {JSON_PATH}"
    assert TXT_PATH.exists(), f"missing {TXT_PATH}"
    ids = [c.id for c in CASES]
    duplicates = [i for i, n in Counter(ids).items() if n > 1]
    assert not duplicates, f"duplicate ids: {duplicates}"
    assert len(ids) > 0
    assert sorted(ids) == sorted(txt_ids()), "the JSON and the line form list different case ids"


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_vector(case: Case) -> None:
    got = run(case)
    if got.hit:
        assert math.isfinite(got.t), "a hit with a non-finite t"
    how = judge(case, got)
    if how not in (None, "expected"):
        print(f"note {case.id} passed as {how}")
    assert how is not None, (
        f"{case.id}: got {got!r}\nexpected {case.expected!r}"
        + (f"\nor {case.alternative!r}" if case.alternative else "")
        + f"\ntolerance {case.tolerance!r}"
    )
