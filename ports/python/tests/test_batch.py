"""The NumPy batch kernels equal the scalar kernels bit for bit: on every vector case and on random
batches. NumPy is optional for users; without it this module is skipped loudly, and under CI fails."""

from __future__ import annotations

import math
import os

import pytest

try:
    import numpy as np
except ImportError:  # pragma: no cover - depends on the machine
    if os.environ.get("CI"):
        raise
    pytest.skip("numpy is not installed: the optional batch kernels are NOT tested", allow_module_level=True)

from hypothesis import given, settings
from hypothesis import strategies as st

from rayhit import Hit, Intersection, Miss, Reason, intersect_ray_plane, intersect_ray_sphere
from rayhit.batch import BatchResult, intersect_plane_batch, intersect_sphere_batch
from vector_cases import CASES, Case, judge

V3 = tuple[float, float, float]


def same(x: float, y: float) -> bool:
    """Bit-identical floats (NaN equals NaN)."""
    return (math.isnan(x) and math.isnan(y)) or (x == y and math.copysign(1, x) == math.copysign(1, y))


def row(b: BatchResult, i: int) -> Intersection:
    """Row i of a batch as the scalar result type."""
    reason = Reason(int(b.reason[i]))
    if reason is not Reason.HIT:
        assert math.isnan(b.t[i]) and np.isnan(b.point[i]).all() and np.isnan(b.normal[i]).all()
        assert not b.front_face[i]
        return Miss(reason)
    return Hit(
        t=float(b.t[i]),
        point=tuple(float(x) for x in b.point[i]),  # type: ignore[arg-type]
        normal=tuple(float(x) for x in b.normal[i]),  # type: ignore[arg-type]
        front_face=bool(b.front_face[i]),
    )


def assert_same(got: Intersection, want: Intersection) -> None:
    assert got.reason is want.reason, f"batch {got!r} != scalar {want!r}"
    if isinstance(got, Hit) and isinstance(want, Hit):
        assert same(got.t, want.t) and got.front_face == want.front_face
        assert all(
            same(x, y) for x, y in zip((*got.point, *got.normal), (*want.point, *want.normal), strict=True)
        )


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_batch_of_one_equals_the_scalar_kernel_on_every_vector(case: Case) -> None:
    o, d = case.args[0], case.args[1]
    if case.primitive == "sphere":
        b = intersect_sphere_batch([o], [d], case.args[2], case.args[3], t_min=case.t_min, t_max=case.t_max)
        want = intersect_ray_sphere(*case.args, t_min=case.t_min, t_max=case.t_max)
    else:
        b = intersect_plane_batch([o], [d], case.args[2], case.args[3], t_min=case.t_min, t_max=case.t_max)
        want = intersect_ray_plane(*case.args, t_min=case.t_min, t_max=case.t_max)
    assert_same(row(b, 0), want)
    assert judge(case, row(b, 0)) is not None


def mixed() -> st.SearchStrategy[float]:
    """Zero, moderate, tiny and huge magnitudes (both rescaling paths), and now and then a NaN or ±inf."""
    mag = st.one_of(
        st.floats(1e-3, 1e3), st.floats(1e-160, 1e-140), st.floats(1e140, 1e160), st.floats(1e-300, 1e300)
    )
    signed = st.tuples(mag, st.booleans()).map(lambda p: -p[0] if p[1] else p[0])
    return st.one_of(st.just(0.0), signed, signed, signed, st.sampled_from([math.nan, math.inf, -math.inf]))


vec = st.tuples(mixed(), mixed(), mixed())
unit = st.floats(-1.5, 1.5)
aim = st.tuples(unit, unit, unit)
# a ray is (origin, direction, aim): when aim is given, the direction points at center + aim·size
# instead, so that most rays hit and t, point and normal are compared on real hits
rays = st.lists(st.tuples(vec, vec, st.one_of(st.none(), aim)), min_size=1, max_size=40)
bounds = st.sampled_from([(0.0, math.inf), (-math.inf, math.inf), (1.0, 2.0), (-1e150, 1e150)])


def directions(rs: list[tuple[V3, V3, V3 | None]], center: V3, size: float) -> list[V3]:
    out: list[V3] = []
    for o, d, a in rs:
        if a is None:
            out.append(d)
        else:
            x, y, z = (center[i] + a[i] * size - o[i] for i in range(3))
            out.append((x, y, z))
    return out


@settings(max_examples=300, deadline=None)
@given(rays, vec, st.one_of(st.floats(1e-3, 1e3), st.floats(1e-160, 1e160)), bounds)
def test_sphere_batch_equals_the_scalar_kernel_row_by_row(
    rs: list[tuple[V3, V3, V3 | None]], c: V3, r: float, rng: tuple[float, float]
) -> None:
    ds = directions(rs, c, r)
    b = intersect_sphere_batch([o for o, _, _ in rs], ds, c, r, t_min=rng[0], t_max=rng[1])
    for i, ((o, _, _), d) in enumerate(zip(rs, ds, strict=True)):
        assert_same(row(b, i), intersect_ray_sphere(o, d, c, r, t_min=rng[0], t_max=rng[1]))


@settings(max_examples=300, deadline=None)
@given(rays, vec, vec, bounds)
def test_plane_batch_equals_the_scalar_kernel_row_by_row(
    rs: list[tuple[V3, V3, V3 | None]], p: V3, n: V3, rng: tuple[float, float]
) -> None:
    ds = directions(rs, p, 1.0)
    b = intersect_plane_batch([o for o, _, _ in rs], ds, p, n, t_min=rng[0], t_max=rng[1])
    for i, ((o, _, _), d) in enumerate(zip(rs, ds, strict=True)):
        assert_same(row(b, i), intersect_ray_plane(o, d, p, n, t_min=rng[0], t_max=rng[1]))


def test_invalid_shared_arguments_make_every_ray_invalid() -> None:
    o, d = [(0, 0, -5), (0, 1, -5)], [(0, 0, 1), (0, 0, 1)]
    for b in (
        intersect_sphere_batch(o, d, (0, 0, 0), 0.0),
        intersect_sphere_batch(o, d, (0, 0, 0), 1.0, t_min=2, t_max=1),
        intersect_plane_batch(o, d, (0, 0, 0), (0, 0, 0)),
        intersect_plane_batch(o, d, (0, math.nan, 0), (0, 0, 1)),
    ):
        assert b.reason.tolist() == [Reason.INVALID_INPUT] * 2 and np.isnan(b.t).all()


def test_a_bad_shape_raises_a_value_error_naming_the_argument() -> None:
    with pytest.raises(ValueError, match=r"origins must have shape \(N, 3\)"):
        intersect_sphere_batch([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], (0, 0, 0), 1.0)
    with pytest.raises(ValueError, match="directions must have the shape of origins"):
        intersect_plane_batch([(0, 0, 0)], [(0, 0, 1), (0, 1, 0)], (0, 0, 0), (0, 0, 1))
