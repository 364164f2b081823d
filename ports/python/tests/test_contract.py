"""One test per row of the contract's case table (issue "rayhit core"), plus the API's shape."""

from __future__ import annotations

import math
from dataclasses import FrozenInstanceError

import pytest

from rayhit import Hit, Miss, Reason, Vec3, intersect_ray_plane, intersect_ray_sphere

INF = math.inf
NAN = math.nan
UNIT = (0.0, 0.0, 0.0)


def hit(r: Hit | Miss) -> Hit:
    assert isinstance(r, Hit), f"expected a hit, got {r!r}"
    return r


def approx3(v: Vec3, w: tuple[float, float, float], tol: float = 1e-15) -> bool:
    return all(abs(a - b) <= tol for a, b in zip(v, w, strict=True))


# ---- plane ---------------------------------------------------------------------------------------


def test_plane_hits_ahead_at_n_dot_p0_minus_o_over_n_dot_d() -> None:
    h = hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, -2)))
    assert h.t == 5.0 and h.point == (0, 0, 5) and h.normal == (0, 0, -1) and h.front_face


def test_plane_t_is_in_units_of_the_direction_length() -> None:
    assert hit(intersect_ray_plane((0, 0, 0), (0, 0, 2), (0, 0, 5), (0, 0, 1))).t == 2.5


def test_plane_oblique_hit_has_the_normalised_normal() -> None:
    h = hit(intersect_ray_plane((1, 2, 3), (1, 1, 0), (4, 0, 0), (3, 4, 0)))
    assert h.t == 1 / 7 and approx3(h.normal, (0.6, 0.8, 0.0)) and not h.front_face
    assert approx3(h.point, (1 + 1 / 7, 2 + 1 / 7, 3))


def test_plane_behind_the_origin_is_behind_and_past_t_max_is_beyond() -> None:
    assert intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, -5), (0, 0, 1)) == Miss(Reason.BEHIND)
    assert intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, 1), t_max=4) == Miss(Reason.BEYOND)


def test_plane_range_is_closed_at_both_ends() -> None:
    assert hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, 1), t_max=5)).t == 5
    assert hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, 1), t_min=5, t_max=5)).t == 5


def test_plane_parallel_off_the_plane_is_parallel_never_infinity() -> None:
    assert intersect_ray_plane((0, 0, 0), (1, 0, 0), (0, 0, 5), (0, 0, 1)) == Miss(Reason.PARALLEL)


def test_plane_parallel_in_the_plane_is_in_plane_never_nan() -> None:
    assert intersect_ray_plane((7, 1, 5), (1, 2, 0), (0, 0, 5), (0, 0, 1)) == Miss(Reason.IN_PLANE)


def test_plane_near_parallel_with_an_overflowing_t_is_parallel() -> None:
    got = intersect_ray_plane((0, 0, 0), (1, 0, 1e-300), (0, 0, 1e300), (0, 0, 1))
    assert got == Miss(Reason.PARALLEL)


def test_plane_origin_on_the_plane_hits_at_zero_and_is_behind_with_positive_t_min() -> None:
    assert hit(intersect_ray_plane((0, 0, 5), (0, 1, 1), (0, 0, 5), (0, 0, 1))).t == 0.0
    got = intersect_ray_plane((0, 0, 5), (0, 1, 1), (0, 0, 5), (0, 0, 1), t_min=1e-9)
    assert got == Miss(Reason.BEHIND)


def test_plane_flipping_the_normal_keeps_t_and_flips_front_face() -> None:
    a = hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, -1)))
    b = hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, 1)))
    assert a.t == b.t and a.front_face and not b.front_face and b.normal == (0, 0, 1)


def test_plane_extreme_magnitudes_give_the_right_t() -> None:
    big = hit(intersect_ray_plane((0, 0, -5e150), (0, 0, 1e150), (0, 0, 5e150), (0, 1e150, -1e150)))
    assert abs(big.t - 10) <= 1e-14 and abs(big.normal[1] - math.sqrt(0.5)) <= 1e-15
    small = hit(intersect_ray_plane((0, 0, -5e-150), (0, 0, 1e-150), (0, 0, 5e-150), (0, 1e-150, -1e-150)))
    assert abs(small.t - 10) <= 1e-14
    far = hit(intersect_ray_plane((0, 0, 0), (0, 0, 1e-150), (0, 0, 1e150), (0, 0, 1)))
    assert abs(far.t - 1e300) <= 1e286
    tiny_n = hit(intersect_ray_plane((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, 1e-300)))
    assert tiny_n.t == 5 and tiny_n.normal == (0, 0, 1)


# ---- sphere --------------------------------------------------------------------------------------


def test_sphere_negative_discriminant_is_no_real_roots() -> None:
    assert intersect_ray_sphere((0, 2, -5), (0, 0, 1), UNIT, 1) == Miss(Reason.NO_REAL_ROOTS)


def test_sphere_tangent_hits_at_the_double_root() -> None:
    h = hit(intersect_ray_sphere((0, 1, -5), (0, 0, 1), UNIT, 1))
    assert h.t == 5 and h.point == (0, 1, 0) and h.normal == (0, 1, 0)


def test_sphere_both_roots_ahead_hits_the_nearer_on_the_front_face() -> None:
    h = hit(intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1))
    assert h.t == 4 and h.point == (0, 0, -1) and h.normal == (0, 0, -1) and h.front_face
    assert hit(intersect_ray_sphere((0, 0, -5), (0, 0, 4), UNIT, 1)).t == 1


def test_sphere_origin_inside_returns_the_exit_root_on_the_back_face() -> None:
    h = hit(intersect_ray_sphere((0, 0, 0), (0, 0, 1), UNIT, 2))
    assert h.t == 2 and h.normal == (0, 0, 1) and not h.front_face


def test_sphere_both_roots_before_t_min_is_behind() -> None:
    assert intersect_ray_sphere((0, 0, 5), (0, 0, 1), UNIT, 1) == Miss(Reason.BEHIND)


def test_sphere_roots_outside_the_range_but_after_t_min_is_beyond() -> None:
    assert intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1, t_max=3) == Miss(Reason.BEYOND)
    assert intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1, t_min=4.5, t_max=5.5) == Miss(Reason.BEYOND)


def test_sphere_range_is_closed_and_t_min_past_t0_gives_t1() -> None:
    assert hit(intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1, t_max=4)).t == 4
    assert hit(intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1, t_min=4.5)).t == 6
    assert hit(intersect_ray_sphere((0, 0, 5), (0, 0, 1), UNIT, 1, t_min=-INF, t_max=0)).t == -6


def test_sphere_origin_on_the_surface_hits_at_zero_or_the_far_root_with_positive_t_min() -> None:
    assert hit(intersect_ray_sphere((0, 0, -1), (0, 0, 1), UNIT, 1)).t == 0
    assert hit(intersect_ray_sphere((0, 0, -1), (0, 0, 1), UNIT, 1, t_min=1e-9)).t == 2
    assert hit(intersect_ray_sphere((0, 0, 1), (0, 0, 1), UNIT, 1)).t == 0
    assert intersect_ray_sphere((0, 0, 1), (0, 0, 1), UNIT, 1, t_min=1e-9) == Miss(Reason.BEHIND)


def test_sphere_root_whose_t_overflows_is_behind_or_beyond_never_the_other_root() -> None:
    # |D| = 2^-1020: t = distance · 2^1020; the entry t0 ~ -2^1025 rounds to -inf (behind every
    # finite t), and the exit t1 = 2^1013 is not the smallest root in [-inf, inf]
    d = (2.0**-1020, 0, 0)
    inside = (16 - 2.0**-7, 0, 0)
    assert intersect_ray_sphere(inside, d, UNIT, 16, t_min=-INF) == Miss(Reason.BEHIND)
    # with t_min = -MAX the exact entry lies before t_min: the exit is the hit
    h = hit(intersect_ray_sphere(inside, d, UNIT, 16, t_min=-1.7976931348623157e308))
    assert (h.t, h.point, h.normal) == (2.0**1013, (16, 0, 0), (1, 0, 0))
    assert intersect_ray_sphere((40, 0, 0), d, UNIT, 8, t_min=-INF) == Miss(Reason.BEHIND)
    assert intersect_ray_sphere((-32, 0, 0), d, UNIT, 8) == Miss(Reason.BEYOND)


def test_sphere_small_and_far_keeps_its_hits_where_the_textbook_formula_loses_them() -> None:
    h = hit(intersect_ray_sphere((0, 0, 0), (0.9e-8, 0, 1), (0, 0, 1e8), 1))
    assert abs(h.t - (1e8 - math.sqrt(1 - 0.81) / math.sqrt(1 + 0.81e-16))) <= 1e-6
    assert intersect_ray_sphere((0, 0, 0), (1.1e-8, 0, 1), (0, 0, 1e8), 1) == Miss(Reason.NO_REAL_ROOTS)


def test_sphere_extreme_magnitudes_give_the_right_t() -> None:
    big = hit(intersect_ray_sphere((0, 0, -5e150), (0, 0, 1e150), (0, 3e150, 0), 5e150))
    assert abs(big.t - 1) <= 1e-15 and abs(big.normal[1] + 0.6) <= 1e-15
    small = hit(intersect_ray_sphere((0, 0, -5e-150), (0, 0, 1e-150), (0, 3e-150, 0), 5e-150))
    assert abs(small.t - 1) <= 1e-15 and abs(small.normal[1] + 0.6) <= 1e-15
    aimed = hit(intersect_ray_sphere((0, 0, 0), (0, 0, 1), (0, 0, 1e150), 1e-150))
    assert abs(aimed.t - 1e150) <= 1e136 and aimed.normal == (0, 0, -1)
    off = intersect_ray_sphere((0, 0, 0), (1e-150, 0, 1), (0, 0, 1e150), 1e-150)
    assert off == Miss(Reason.NO_REAL_ROOTS)
    assert abs(hit(intersect_ray_sphere((0, 0, 0), (0, 0, 1e-150), (0, 0, 1e150), 1)).t - 1e300) <= 1e286


# ---- invalid input -------------------------------------------------------------------------------

INVALID_SPHERES = [
    pytest.param(((NAN, 0, -5), (0, 0, 1), UNIT, 1.0, 0.0, INF), id="NaN origin"),
    pytest.param(((0, 0, -5), (0, INF, 1), UNIT, 1.0, 0.0, INF), id="infinite direction"),
    pytest.param(((0, 0, -5), (0, 0, 0), UNIT, 1.0, 0.0, INF), id="zero direction"),
    pytest.param(((0, 0, -5), (0, 0, 1), (0, NAN, 0), 1.0, 0.0, INF), id="NaN center"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, 0.0, 0.0, INF), id="radius 0"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, -1.0, 0.0, INF), id="radius < 0"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, NAN, 0.0, INF), id="radius NaN"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, INF, 0.0, INF), id="radius Infinity"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, 1.0, 2.0, 1.0), id="tMin > tMax"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, 1.0, NAN, INF), id="tMin NaN"),
    pytest.param(((0, 0, -5), (0, 0, 1), UNIT, 1.0, 0.0, NAN), id="tMax NaN"),
    pytest.param(((0, 0), (0, 0, 1), UNIT, 1.0, 0.0, INF), id="a 2-vector"),
    pytest.param(((0, 0, "5"), (0, 0, 1), UNIT, 1.0, 0.0, INF), id="a string coordinate"),
    pytest.param(((0, 0, True), (0, 0, 1), UNIT, 1.0, 0.0, INF), id="a bool coordinate"),
    pytest.param((None, (0, 0, 1), UNIT, 1.0, 0.0, INF), id="None origin"),
    pytest.param(((0, 0, 10**400), (0, 0, 1), UNIT, 1.0, 0.0, INF), id="an int too big for a float"),
]


@pytest.mark.parametrize("args", INVALID_SPHERES)
def test_sphere_invalid_input_is_the_invalid_reason_never_an_exception(args: tuple[object, ...]) -> None:
    o, d, c, r, lo, hi = args
    assert intersect_ray_sphere(o, d, c, r, t_min=lo, t_max=hi) == Miss(Reason.INVALID_INPUT)  # type: ignore[arg-type]


INVALID_PLANES = [
    pytest.param(((0, 0, -5), (0, 0, 1), (0, 0, 0), (0, 0, 0), 0.0, INF), id="zero normal"),
    pytest.param(((0, 0, -5), (0, 0, 0), (0, 0, 0), (0, 0, 1), 0.0, INF), id="zero direction"),
    pytest.param(((0, 0, -5), (0, 0, 1), (0, 0, -INF), (0, 0, 1), 0.0, INF), id="infinite point"),
    pytest.param(((0, 0, -5), (0, 0, 1), (0, 0, 0), (NAN, 0, 1), 0.0, INF), id="NaN normal"),
    pytest.param(((0, 0, -5), (0, 0, 1), (0, 0, 0), (0, 0, 1), 1.0, -1.0), id="tMin > tMax"),
    pytest.param(((0, 0, -5), (0, 0, 1), (0, 0, 0), (0, 0, 1), NAN, 1.0), id="tMin NaN"),
    pytest.param(((0, 0, -1.5e308), (0, 0, 1), (0, 0, 1.5e308), (0, 0, 1), 0.0, INF), id="P0 - O overflows"),
    pytest.param(
        (
            (0, 0, 0),
            (0, 1.7650645341524988e275, 1.4182880966192912e16),
            (0, 0, -1.4445062632079126e49),
            (0, 0, 53),
            -1.0184857834251844e33,
            0.0,
        ),
        id="a hit whose point overflows",
    ),
]


@pytest.mark.parametrize("args", INVALID_PLANES)
def test_plane_invalid_input_is_the_invalid_reason_never_an_exception(args: tuple[object, ...]) -> None:
    o, d, p, n, lo, hi = args
    assert intersect_ray_plane(o, d, p, n, t_min=lo, t_max=hi) == Miss(Reason.INVALID_INPUT)  # type: ignore[arg-type]


# ---- the API's shape -----------------------------------------------------------------------------


def test_reasons_have_the_vectors_codes_and_labels() -> None:
    assert [(r.value, r.label) for r in Reason] == [
        (0, "hit"),
        (1, "parallel"),
        (2, "in-plane"),
        (3, "no-real-roots"),
        (4, "behind"),
        (5, "beyond"),
        (6, "invalid-input"),
    ]
    assert Reason.from_label("in-plane") is Reason.IN_PLANE
    with pytest.raises(ValueError, match="unknown reason label 'sideways'"):
        Reason.from_label("sideways")


def test_results_are_frozen_and_a_miss_is_falsy() -> None:
    h = hit(intersect_ray_sphere((0, 0, -5), (0, 0, 1), UNIT, 1))
    m = intersect_ray_sphere((0, 5, -5), (0, 0, 1), UNIT, 1)
    assert h and not m and h.hit and not m.hit and h.reason is Reason.HIT
    assert isinstance(h.point, Vec3) and h.point.z == -1
    with pytest.raises(FrozenInstanceError):
        h.t = 1.0  # type: ignore[misc]
