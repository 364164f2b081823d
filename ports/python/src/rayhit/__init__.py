"""rayhit — ray–plane and ray–sphere intersection in pure Python (binary64 floats).

The contract, the same as the rayhit TypeScript library and every port:

- A ray is R(t) = origin + t·direction; t is in units of |direction| (it need not be unit).
- The hit is the smallest root t with t_min <= t <= t_max (a closed range, default [0, inf]).
- ``normal`` is the unit geometric normal (the plane's normal normalised, the sphere's outward
  normal); ``front_face`` is dot(direction, normal) < 0.
- A miss carries its reason and a hit never has a non-finite t. The functions never raise:
  a non-finite number, a zero direction or normal, a radius <= 0, t_min > t_max or a NaN bound
  is ``Miss(Reason.INVALID_INPUT)``.
- Coordinates from 1e-150 to 1e150 give correct results: the kernels rescale by exact powers
  of two wherever a square could overflow or underflow.

Sphere: the discriminant of Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller), which
does not cancel for a small, distant sphere, and the numerically stable pair of roots.
Plane: an exact D·n = 0 test, no epsilon.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum
from typing import ClassVar, Final, Literal, NamedTuple, TypeAlias

__all__ = [
    "Hit",
    "Intersection",
    "Miss",
    "Reason",
    "Vec3",
    "Vec3Like",
    "intersect_ray_plane",
    "intersect_ray_sphere",
]


class Vec3(NamedTuple):
    """A point or vector."""

    x: float
    y: float
    z: float


Vec3Like: TypeAlias = tuple[float, float, float]
"""What the functions take: a Vec3 or any 3-tuple of real numbers."""


class Reason(IntEnum):
    """Why a query missed, or HIT. The codes and their order are those of vectors/README.md."""

    HIT = 0  # a root t with t_min <= t <= t_max
    PARALLEL = 1  # plane: D·n = 0 (or t not finite), origin off the plane
    IN_PLANE = 2  # plane: D·n = 0, origin on the plane: every t solves it
    NO_REAL_ROOTS = 3  # sphere: discriminant < 0
    BEHIND = 4  # every root < t_min, or the picked root's t rounds to -inf
    BEYOND = 5  # roots exist, none in range, some >= t_min (so > t_max), or the picked t rounds to +inf
    INVALID_INPUT = 6  # non-finite number, zero direction or normal, radius <= 0, bad range

    @property
    def label(self) -> str:
        """The name as the vectors and the TypeScript library spell it: "in-plane", ..."""
        return _LABELS[self.value]

    @classmethod
    def from_label(cls, label: str) -> Reason:
        """The reason whose label is ``label``; ValueError names an unknown one."""
        try:
            return cls(_LABELS.index(label))
        except ValueError:
            raise ValueError(f"rayhit: unknown reason label {label!r}") from None


_LABELS: Final = ("hit", "parallel", "in-plane", "no-real-roots", "behind", "beyond", "invalid-input")


@dataclass(frozen=True, slots=True)
class Hit:
    """The nearest intersection in range: R(t) = point, unit geometric normal there."""

    t: float
    point: Vec3
    normal: Vec3
    front_face: bool
    hit: ClassVar[Literal[True]] = True
    reason: ClassVar[Reason] = Reason.HIT

    def __bool__(self) -> Literal[True]:
        return True


@dataclass(frozen=True, slots=True)
class Miss:
    """No intersection in range, and why. A Miss is falsy, a Hit truthy."""

    reason: Reason
    hit: ClassVar[Literal[False]] = False

    def __bool__(self) -> Literal[False]:
        return False


Intersection: TypeAlias = Hit | Miss

# Magnitudes outside [2^-200, 2^200] take the rescaling path; inside it no product in the
# kernels can overflow or lose bits to underflow, and both paths give the same bits.
_WIN: Final = 2.0**200
_WIN_INV: Final = 2.0**-200
_INVALID: Final = Miss(Reason.INVALID_INPUT)

_V3: TypeAlias = tuple[float, float, float]


def _real(x: object) -> float | None:
    """x as a float if it is a real number (not a bool), else None."""
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        return None
    try:
        return float(x)
    except (OverflowError, ValueError):
        return None


def _finite_vec(v: object) -> _V3 | None:
    """v as three finite floats, or None."""
    if not isinstance(v, Iterable):
        return None
    items = tuple(v)
    if len(items) != 3:
        return None
    x, y, z = (_real(c) for c in items)
    if x is None or y is None or z is None:
        return None
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        return None
    return (x, y, z)


def _range(t_min: object, t_max: object) -> tuple[float, float] | None:
    """The closed range when neither bound is NaN and t_min <= t_max (infinities allowed)."""
    lo, hi = _real(t_min), _real(t_max)
    if lo is None or hi is None or not lo <= hi:
        return None
    return (lo, hi)


def _dot(a: _V3, b: _V3) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _sub(a: _V3, b: _V3) -> _V3:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _maxabs(v: _V3) -> float:
    return max(abs(v[0]), abs(v[1]), abs(v[2]))


def _is_finite(v: _V3) -> bool:
    return math.isfinite(v[0]) and math.isfinite(v[1]) and math.isfinite(v[2])


def _in_window(m: float) -> bool:
    return _WIN_INV <= m <= _WIN


# The plane's dot products multiply two inputs only: components inside 2^±500 (inputs from
# 1e-150 to 1e150, mixed within one vector) are used unscaled, so a small component next to a
# large one keeps its digits.
_PLANE_WIN: Final = 2.0**500
_PLANE_WIN_INV: Final = 2.0**-500


def _in_plane_window(m: float) -> bool:
    return _PLANE_WIN_INV <= m <= _PLANE_WIN


def _ilog2(m: float) -> int:
    """e with 2^e <= m < 2^(e+1), for finite m > 0 (frexp handles subnormals too)."""
    return math.frexp(m)[1] - 1


def _ldexp(x: float, e: int) -> float:
    """x·2^e rounded once, overflowing to ±inf (math.ldexp raises instead)."""
    try:
        return math.ldexp(x, e)
    except OverflowError:
        return math.copysign(math.inf, x)


def _ldexp3(v: _V3, e: int) -> _V3:
    return (_ldexp(v[0], e), _ldexp(v[1], e), _ldexp(v[2], e))


def intersect_ray_plane(
    origin: Vec3Like,
    direction: Vec3Like,
    point: Vec3Like,
    normal: Vec3Like,
    *,
    t_min: float = 0.0,
    t_max: float = math.inf,
) -> Intersection:
    """The plane (X − point)·normal = 0 hit by origin + t·direction: t = n·(P0 − O) / (n·D).

    The exact D·n = 0 test decides parallel or in-plane; then t must be finite and in range.
    """
    o, d0, p0, n = _finite_vec(origin), _finite_vec(direction), _finite_vec(point), _finite_vec(normal)
    rng = _range(t_min, t_max)
    if o is None or d0 is None or p0 is None or n is None or rng is None:
        return _INVALID
    lo, hi = rng
    if d0 == (0.0, 0.0, 0.0) or n == (0.0, 0.0, 0.0):
        return _INVALID
    d = d0
    w = _sub(p0, o)
    if not _is_finite(w):
        return _INVALID  # only for coordinates near 1e308
    e_w = e_d = 0
    m_w = _maxabs(w)
    if (
        not _in_plane_window(_maxabs(n))
        or not _in_plane_window(_maxabs(d))
        or (m_w != 0.0 and not _in_plane_window(m_w))
    ):
        # each dot product multiplies two input magnitudes: bring n, D and W to [1, 2) by exact
        # powers of two (t does not depend on |n|; the scales of D and W come back in t)
        n = _ldexp3(n, -_ilog2(_maxabs(n)))
        e_d = _ilog2(_maxabs(d))
        d = _ldexp3(d, -e_d)
        if m_w != 0.0:
            e_w = _ilog2(m_w)
            w = _ldexp3(w, -e_w)

    denom = _dot(n, d)
    numer = _dot(n, w)
    if denom == 0.0:
        return Miss(Reason.IN_PLANE if numer == 0.0 else Reason.PARALLEL)
    t = numer / denom
    if e_w != e_d:
        t = _ldexp(t, e_w - e_d)
    if not math.isfinite(t):
        return Miss(Reason.PARALLEL)  # so near parallel that t overflows
    t += 0.0  # −0 → +0
    if t < lo:
        return Miss(Reason.BEHIND)
    if t > hi:
        return Miss(Reason.BEYOND)
    hit_point = Vec3(o[0] + t * d0[0], o[1] + t * d0[1], o[2] + t * d0[2])
    if not _is_finite(hit_point):
        return _INVALID  # the hit lies past 1.8e308: beyond the supported range, never a wrong hit
    length = math.sqrt(_dot(n, n))
    return Hit(
        t=t,
        point=hit_point,
        normal=Vec3(n[0] / length, n[1] / length, n[2] / length),
        front_face=denom < 0.0,  # dot(D, normal) has the sign of dot(D, n)
    )


def intersect_ray_sphere(
    origin: Vec3Like,
    direction: Vec3Like,
    center: Vec3Like,
    radius: float,
    *,
    t_min: float = 0.0,
    t_max: float = math.inf,
) -> Intersection:
    """The sphere |X − center| = radius hit by origin + t·direction.

    With L = O − C, a = D·D, half_b = D·L, c = L·L − r²: the smallest root of
    a t² + 2 half_b t + c = 0 inside [t_min, t_max].
    """
    o, d0, c0, r0 = _finite_vec(origin), _finite_vec(direction), _finite_vec(center), _real(radius)
    rng = _range(t_min, t_max)
    if o is None or d0 is None or c0 is None or r0 is None or rng is None:
        return _INVALID
    lo, hi = rng
    if not (math.isfinite(r0) and r0 > 0.0) or d0 == (0.0, 0.0, 0.0):
        return _INVALID
    big_l = _sub(o, c0)
    if not _is_finite(big_l):
        return _INVALID  # only for coordinates near 1e308
    d, r = d0, r0
    e_l = e_d = e_s = 0
    m = max(_maxabs(big_l), r)
    if not _in_window(m) or not _in_window(_maxabs(d)) or r < m * _WIN_INV:
        # t is unchanged when L and r scale together and scales as 1/|D|: bring both to [1, 2)
        # by exact powers of two, so that a, half_b² and a·disc can neither overflow nor underflow
        e_l = _ilog2(m)
        big_l = _ldexp3(big_l, -e_l)
        r = _ldexp(r, -e_l)
        e_d = _ilog2(_maxabs(d))
        d = _ldexp3(d, -e_d)
        if r == 0.0:
            return _INVALID  # a radius below 2^-1074 of the distance

    a = _dot(d, d)
    half_b = _dot(d, big_l)
    c = _dot(big_l, big_l) - r * r
    # RTG ch. 7: disc = r² − |f|² with f = L − (half_b/a)·D, the centre-to-ray offset, so a far
    # small sphere does not lose the discriminant to cancellation
    k = half_b / a
    f = (big_l[0] - k * d[0], big_l[1] - k * d[1], big_l[2] - k * d[2])
    rs = r
    m = max(_maxabs(f), rs)
    if m < 2.0**-400:
        # a sphere tiny beside its distance: square r and f after scaling by their largest magnitude
        e_s = _ilog2(m)
        f = _ldexp3(f, -e_s)
        rs = _ldexp(rs, -e_s)
    disc = rs * rs - _dot(f, f)
    if disc < 0.0:
        return Miss(Reason.NO_REAL_ROOTS)
    sqrt_disc_s = math.sqrt(a * disc)
    sqrt_disc = _ldexp(sqrt_disc_s, e_s) if e_s != 0 else sqrt_disc_s

    # stable roots: q has no cancellation; t0 = q/a and t1 = c/q, then ordered
    q = -(half_b + (sqrt_disc if half_b >= 0.0 else -sqrt_disc))
    u0 = q / a
    u1 = c / q if q != 0.0 else u0  # q = 0 only for half_b = disc = 0: the double root 0
    u0, u1 = min(u0, u1), max(u0, u1)
    t0 = _ldexp(u0, e_l - e_d) if e_l != e_d else u0
    t1 = _ldexp(u1, e_l - e_d) if e_l != e_d else u1

    # the smallest root in range, ±inf included: one whose t overflows lies before (behind) or past
    # (beyond) every finite t, and the other root is not tried (it is not the smallest in range)
    if lo <= t0 <= hi:
        t, side = t0, -1.0
    elif lo <= t1 <= hi:
        t, side = t1, 1.0
    else:
        return Miss(Reason.BEHIND if t1 < lo else Reason.BEYOND)
    if not math.isfinite(t):
        return Miss(Reason.BEHIND if t < 0.0 else Reason.BEYOND)
    t += 0.0  # −0 → +0
    # the outward normal (L + tD)/r = (f ± (√disc/a)·D)/r: from the accurate offset f, not from
    # L + tD, which cancels to nothing for a sphere far smaller than its distance
    hit_point = Vec3(o[0] + t * d0[0], o[1] + t * d0[1], o[2] + t * d0[2])
    if not _is_finite(hit_point):
        return _INVALID  # the hit lies past 1.8e308: beyond the supported range, never a wrong hit
    h = side * sqrt_disc_s / a
    normal = Vec3((f[0] + h * d[0]) / rs, (f[1] + h * d[1]) / rs, (f[2] + h * d[2]) / rs)
    return Hit(
        t=t,
        point=hit_point,
        normal=normal,
        front_face=_dot(d, normal) < 0.0,
    )
