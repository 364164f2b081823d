"""Exact rational arithmetic on the doubles' exact values (fractions.Fraction), for the properties."""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

V3 = tuple[float, float, float]


def fr3(v: V3) -> tuple[Fraction, Fraction, Fraction]:
    return (Fraction(v[0]), Fraction(v[1]), Fraction(v[2]))


def fdot(a: tuple[Fraction, ...], b: tuple[Fraction, ...]) -> Fraction:
    return sum((x * y for x, y in zip(a, b, strict=True)), Fraction(0))


def fsqrt(x: Fraction, bits: int = 160) -> Fraction:
    """√x for x >= 0, truncated to `bits` significant bits (relative error < 2^-(bits-1))."""
    if x < 0:
        raise ValueError("fsqrt of a negative number")
    if x == 0:
        return Fraction(0)
    half_log = (x.numerator.bit_length() - x.denominator.bit_length()) // 2
    shift = bits - half_log  # √(x·4^shift) has about `bits` bits
    scaled = x * Fraction(4) ** shift
    return Fraction(math.isqrt(scaled.numerator // scaled.denominator)) / Fraction(2) ** shift


@dataclass(frozen=True)
class SphereExact:
    """The exact quadratic a t² + 2 half_b t + c of a scene, its quarter discriminant and roots."""

    a: Fraction
    half_b: Fraction
    c: Fraction
    disc: Fraction
    r: Fraction
    roots: tuple[Fraction, Fraction] | None  # t0 <= t1 to 160 bits, when disc >= 0

    @property
    def rho(self) -> float:
        """(r² − h²)/r² = disc/(a r²): 1 through the centre, 0 tangent, < 0 a miss."""
        return float(self.disc / (self.a * self.r * self.r))


def sphere_exact(o: V3, d: V3, c: V3, r: float) -> SphereExact:
    big_l = tuple(x - y for x, y in zip(fr3(o), fr3(c), strict=True))
    dd = fr3(d)
    rr = Fraction(r)
    a = fdot(dd, dd)
    half_b = fdot(dd, big_l)
    cc = fdot(big_l, big_l) - rr * rr
    disc = half_b * half_b - a * cc
    roots = None
    if disc >= 0:
        s = fsqrt(disc)
        roots = ((-half_b - s) / a, (-half_b + s) / a)
    return SphereExact(a, half_b, cc, disc, rr, roots)


def distance_from_sphere(p: V3, c: V3, r: float) -> float:
    """| |P − C| − r | exactly, rounded: (|P−C|² − r²) / (|P−C| + r)."""
    dp = tuple(x - y for x, y in zip(fr3(p), fr3(c), strict=True))
    d2 = fdot(dp, dp)
    rr = Fraction(r)
    return float(abs(d2 - rr * rr) / (fsqrt(d2) + rr))
