"""Hypothesis properties: metamorphic relations that must hold bit for bit, and agreement with an
exact rational reference (fractions.Fraction on the doubles' exact values) outside the documented
grazing band. The seed is printed in pytest's header (test.sh passes --hypothesis-seed)."""

from __future__ import annotations

import math
from fractions import Fraction

from exact import distance_from_sphere, fsqrt, sphere_exact
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from rayhit import Hit, Miss, Reason, intersect_ray_plane, intersect_ray_sphere

V3 = tuple[float, float, float]
U = 2.0**-53  # unit roundoff of binary64
INF = math.inf

# Coordinates 0 or of magnitude 1e-6 .. 1e3, so that scaling by 2^±300 never reaches subnormals.
magnitude = st.floats(min_value=1e-6, max_value=1e3)
coord = st.one_of(st.just(0.0), magnitude, magnitude.map(lambda x: -x))
point = st.tuples(coord, coord, coord)
direction = point.filter(lambda v: v != (0.0, 0.0, 0.0))
radius = st.floats(min_value=1e-3, max_value=1e3)
power = st.integers(min_value=-300, max_value=300)
small_int = st.integers(min_value=-64, max_value=64).map(float)
int_point = st.tuples(small_int, small_int, small_int)
int_direction = int_point.filter(lambda v: v != (0.0, 0.0, 0.0))

PROPERTY = settings(max_examples=500, deadline=None)


def scale(v: V3, k: int) -> V3:
    return (math.ldexp(v[0], k), math.ldexp(v[1], k), math.ldexp(v[2], k))


def norm(v: V3) -> float:
    return math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)


def neg(v: V3) -> V3:
    return (-v[0], -v[1], -v[2])


# ---- metamorphic: exact, bit for bit -------------------------------------------------------------


@PROPERTY
@given(point, direction, point, radius, power)
def test_sphere_scaling_the_direction_by_2k_scales_t_by_exactly_2_minus_k(
    o: V3, d: V3, c: V3, r: float, k: int
) -> None:
    a = intersect_ray_sphere(o, d, c, r)
    b = intersect_ray_sphere(o, scale(d, k), c, r)
    assert type(a) is type(b) and a.reason is b.reason
    if isinstance(a, Hit) and isinstance(b, Hit):
        assert b.t == math.ldexp(a.t, -k)
        assert b.normal == a.normal and b.front_face == a.front_face


@PROPERTY
@given(point, direction, point, direction, power)
def test_plane_scaling_the_direction_by_2k_scales_t_by_exactly_2_minus_k(
    o: V3, d: V3, p: V3, n: V3, k: int
) -> None:
    a = intersect_ray_plane(o, d, p, n)
    b = intersect_ray_plane(o, scale(d, k), p, n)
    assert a.reason is b.reason
    if isinstance(a, Hit) and isinstance(b, Hit):
        assert b.t == math.ldexp(a.t, -k) and b.normal == a.normal and b.front_face == a.front_face


@PROPERTY
@given(point, direction, point, direction)
def test_plane_flipping_the_normal_keeps_t_and_flips_front_face(o: V3, d: V3, p: V3, n: V3) -> None:
    a = intersect_ray_plane(o, d, p, n, t_min=-INF)
    b = intersect_ray_plane(o, d, p, neg(n), t_min=-INF)
    assert a.reason is b.reason
    if isinstance(a, Hit) and isinstance(b, Hit):
        assert b.t == a.t and b.front_face == (not a.front_face) and b.normal == neg(a.normal)


@PROPERTY
@given(point, direction, point, radius)
def test_sphere_reversing_the_ray_negates_its_roots(o: V3, d: V3, c: V3, r: float) -> None:
    # with half_b = D·L = 0 both directions take the same branch, and t0 = q/a, t1 = c/q are then
    # two formulas for ±√(−c/a), equal in magnitude only to rounding
    big_l = (o[0] - c[0], o[1] - c[1], o[2] - c[2])
    assume(d[0] * big_l[0] + d[1] * big_l[1] + d[2] * big_l[2] != 0.0)
    fwd = intersect_ray_sphere(o, d, c, r, t_min=-INF)
    back = intersect_ray_sphere(o, neg(d), c, r, t_min=-INF)
    assert fwd.reason is back.reason
    if isinstance(fwd, Hit) and isinstance(back, Hit):
        # the reversed ray's first root is minus our last one, which the closed range [t, t] finds
        last = intersect_ray_sphere(o, d, c, r, t_min=-back.t, t_max=-back.t)
        assert isinstance(last, Hit) and last.t == -back.t and -back.t >= fwd.t


# ---- against the exact rational reference --------------------------------------------------------


def grazing_band(o: V3, c: V3, r: float) -> float:
    """B = 64·u·S/r with S = |O − C| + r: inside |ρ| <= B the discriminant's sign is rounding."""
    s = norm((o[0] - c[0], o[1] - c[1], o[2] - c[2])) + r
    return 64 * U * s / r


@PROPERTY
@given(point, direction, point, radius)
def test_sphere_classification_agrees_with_the_exact_discriminant_sign(o: V3, d: V3, c: V3, r: float) -> None:
    ex = sphere_exact(o, d, c, r)
    assume(abs(ex.rho) > grazing_band(o, c, r))
    got = intersect_ray_sphere(o, d, c, r, t_min=-INF)
    assert bool(got) == (ex.disc > 0), f"exact disc {float(ex.disc):.3e}, rho {ex.rho:.3e}, got {got!r}"
    if not got:
        assert got == Miss(Reason.NO_REAL_ROOTS)


aim = st.tuples(*[st.floats(-0.99, 0.99)] * 3)  # where inside the sphere the ray is pointed, in radii


@PROPERTY
@given(point, aim, point, radius, st.floats(-2e3, 2e3), st.floats(0, 4e3), st.floats(1e-3, 1e3))
def test_sphere_hit_is_the_smallest_exact_root_in_range_and_lies_on_the_surface(
    o: V3, toward: V3, c: V3, r: float, t_min: float, width: float, speed: float
) -> None:
    # a ray aimed at a point inside the sphere (most of them hit), with |D| from 1e-3 to 1e3
    target = (c[0] + toward[0] * r, c[1] + toward[1] * r, c[2] + toward[2] * r)
    d = (target[0] - o[0], target[1] - o[1], target[2] - o[2])
    assume(norm(d) > 1e-9)
    s = speed / norm(d)
    d = (d[0] * s, d[1] * s, d[2] * s)
    t_max = t_min + width
    ex = sphere_exact(o, d, c, r)
    band = grazing_band(o, c, r)
    assume(abs(ex.rho) > band and ex.roots is not None)
    assert ex.roots is not None
    s = norm((o[0] - c[0], o[1] - c[1], o[2] - c[2])) + r
    along = 64 * math.ulp(s) + r * band / math.sqrt(abs(ex.rho) + band)  # the vectors' tolerance
    tol_t = along / norm(d)
    # a root within the tolerance of a bound may land on either side of it
    for root in ex.roots:
        assume(all(abs(float(root) - bound) > tol_t for bound in (t_min, t_max) if math.isfinite(bound)))
    inside = [x for x in ex.roots if Fraction(t_min) <= x <= Fraction(t_max)]
    got = intersect_ray_sphere(o, d, c, r, t_min=t_min, t_max=t_max)
    if not inside:
        want = Reason.BEHIND if ex.roots[1] < Fraction(t_min) else Reason.BEYOND
        assert got == Miss(want)
        return
    assert isinstance(got, Hit), f"expected a hit near {float(inside[0])}, got {got!r}"
    assert abs(got.t - float(inside[0])) <= tol_t
    tol_point = along + 4 * math.ulp(max(map(abs, o)) + abs(got.t) * max(map(abs, d)))
    assert distance_from_sphere(got.point, c, r) <= tol_point
    assert abs(norm(got.normal) - 1) <= 16 * U + 2 * tol_point / r


@PROPERTY
@given(int_point, int_direction, int_point, st.integers(1, 64).map(float), power, power)
def test_integer_scenes_classify_exactly_at_every_power_of_two_scale(
    o: V3, d: V3, c: V3, r: float, k_scene: int, k_dir: int
) -> None:
    # small integers: the exact discriminant is an integer and the RTG error is far below 1
    ex = sphere_exact(o, d, c, r)
    a = intersect_ray_sphere(o, d, c, r, t_min=-INF)
    if ex.disc != 0:
        assert bool(a) == (ex.disc > 0)
    b = intersect_ray_sphere(
        scale(o, k_scene), scale(d, k_dir), scale(c, k_scene), math.ldexp(r, k_scene), t_min=-INF
    )
    assert a.reason is b.reason
    if isinstance(a, Hit) and isinstance(b, Hit):
        assert b.t == math.ldexp(a.t, k_scene - k_dir) and b.normal == a.normal


@PROPERTY
@given(int_point, int_direction, int_point, int_direction, st.booleans(), power, power)
def test_integer_planes_classify_exactly_and_t_is_correctly_rounded(
    o: V3, d: V3, p: V3, n: V3, on_plane: bool, k_scene: int, k_dir: int
) -> None:
    if on_plane:
        o = p
    denom = sum(x * y for x, y in zip(n, d, strict=True))  # exact: small integers
    numer = sum(x * (y - z) for x, y, z in zip(n, p, o, strict=True))
    got = intersect_ray_plane(o, d, p, n, t_min=-INF)
    if denom == 0:
        assert got == Miss(Reason.IN_PLANE if numer == 0 else Reason.PARALLEL)
    else:
        assert isinstance(got, Hit) and got.t == numer / denom and got.front_face == (denom < 0)
    b = intersect_ray_plane(scale(o, k_scene), scale(d, k_dir), scale(p, k_scene), n, t_min=-INF)
    assert b.reason is got.reason
    if isinstance(got, Hit) and isinstance(b, Hit):
        assert b.t == math.ldexp(got.t, k_scene - k_dir)


# ---- the range and hostile input ----------------------------------------------------------------


@PROPERTY
@given(point, direction, point, radius, st.floats(-2e3, 2e3), st.floats(0, 4e3))
def test_sphere_reasons_name_the_side_of_the_range_the_roots_are_on(
    o: V3, d: V3, c: V3, r: float, t_min: float, width: float
) -> None:
    t_max = t_min + width
    got = intersect_ray_sphere(o, d, c, r, t_min=t_min, t_max=t_max)
    if isinstance(got, Hit):
        assert t_min <= got.t <= t_max
        again = intersect_ray_sphere(o, d, c, r, t_min=got.t, t_max=got.t)
        assert isinstance(again, Hit) and again.t == got.t
    elif got.reason is Reason.BEHIND:
        earlier = intersect_ray_sphere(o, d, c, r, t_min=-INF, t_max=t_min)
        assert isinstance(earlier, Hit) and earlier.t < t_min
    elif got.reason is Reason.BEYOND:
        later = intersect_ray_sphere(o, d, c, r, t_min=t_min)
        assert isinstance(later, Hit) and later.t > t_max
    else:
        assert got.reason is Reason.NO_REAL_ROOTS


anything = st.floats()  # NaN, ±inf, subnormals, ±1.8e308
any_vec = st.tuples(anything, anything, anything)


@settings(max_examples=1500, deadline=None)
@given(any_vec, any_vec, any_vec, any_vec, anything, anything, anything)
def test_hostile_input_never_raises_and_never_hits_with_a_non_finite_t(
    o: V3, d: V3, p: V3, n: V3, r: float, t_min: float, t_max: float
) -> None:
    for got in (
        intersect_ray_sphere(o, d, p, r, t_min=t_min, t_max=t_max),
        intersect_ray_plane(o, d, p, n, t_min=t_min, t_max=t_max),
    ):
        if isinstance(got, Hit):
            assert math.isfinite(got.t) and t_min <= got.t <= t_max
            assert all(map(math.isfinite, got.point)) and all(map(math.isfinite, got.normal))
    finite = all(map(math.isfinite, (*o, *d, *p)))
    if not finite or math.isnan(t_min) or math.isnan(t_max) or t_min > t_max:
        assert intersect_ray_sphere(o, d, p, r, t_min=t_min, t_max=t_max) == Miss(Reason.INVALID_INPUT)


def test_fsqrt_is_accurate_to_its_bits() -> None:
    for x in (Fraction(2), Fraction(1, 3), Fraction(10) ** 300, Fraction(1, 10**300)):
        s = fsqrt(x)
        assert s * s <= x < (s * (1 + Fraction(1, 2**158))) ** 2
