"""NumPy batch kernels: many rays against one sphere or one plane (optional: ``pip install rayhit[numpy]``).

Each function does the scalar kernel's arithmetic (``rayhit.intersect_ray_sphere`` /
``intersect_ray_plane``) element by element, in the same order, rescaling the same rows by the same
powers of two, so every t, point, normal and reason is bit-identical to the scalar result.
Rays are an (N, 3) array of origins and an (N, 3) array of directions; a ray with a non-finite
number or a zero direction gets ``Reason.INVALID_INPUT`` like the scalar call. A bad shape is a
programming error and raises ValueError naming the argument.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rayhit import Reason, Vec3Like, _finite_vec, _range, _real

__all__ = ["BatchResult", "intersect_plane_batch", "intersect_sphere_batch"]

F64 = NDArray[np.float64]
_WIN = 2.0**200
_WIN_INV = 2.0**-200


class BatchResult(NamedTuple):
    """Per ray: t (NaN on a miss), the Reason code (0 = hit), point and normal (NaN rows on a miss)."""

    t: F64
    reason: NDArray[np.uint8]
    point: F64
    normal: F64
    front_face: NDArray[np.bool_]


def _rays(origins: ArrayLike, directions: ArrayLike) -> tuple[F64, F64]:
    o = np.asarray(origins, dtype=np.float64)
    d = np.asarray(directions, dtype=np.float64)
    if o.ndim != 2 or o.shape[1] != 3:
        raise ValueError(f"rayhit: origins must have shape (N, 3), got {o.shape}")
    if d.shape != o.shape:
        raise ValueError(f"rayhit: directions must have the shape of origins {o.shape}, got {d.shape}")
    return o, d


def _dot(a: F64, b: F64) -> F64:
    # written out: the scalar kernel's ((x·x + y·y) + z·z), not NumPy's pairwise sum
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _maxabs(v: F64) -> F64:
    return np.maximum(np.maximum(np.abs(v[:, 0]), np.abs(v[:, 1])), np.abs(v[:, 2]))


def _in_window(m: F64) -> NDArray[np.bool_]:
    return (m >= _WIN_INV) & (m <= _WIN)


def _in_plane_window(m: F64) -> NDArray[np.bool_]:
    """The scalar kernel's plane window, 2^±500 (see __init__.py)."""
    return (m >= 2.0**-500) & (m <= 2.0**500)


def _ilog2(m: F64, where: NDArray[np.bool_]) -> NDArray[np.int64]:
    """e with 2^e <= m < 2^(e+1) on the rows in `where`, 0 elsewhere."""
    e = np.frexp(np.where(where, m, 1.0))[1].astype(np.int64) - 1
    return np.where(where, e, 0)


def _result(
    reason: NDArray[np.uint8], t: F64, point: F64, normal: F64, front: NDArray[np.bool_]
) -> BatchResult:
    hit = reason == Reason.HIT
    return BatchResult(
        t=np.where(hit, t + 0.0, np.nan),  # −0 → +0, as the scalar kernels
        reason=reason,
        point=np.where(hit[:, None], point, np.nan),
        normal=np.where(hit[:, None], normal, np.nan),
        front_face=hit & front,
    )


def _all_invalid(n: int) -> BatchResult:
    nan3 = np.full((n, 3), np.nan)
    return BatchResult(
        np.full(n, np.nan),
        np.full(n, Reason.INVALID_INPUT, np.uint8),
        nan3,
        nan3.copy(),
        np.zeros(n, np.bool_),
    )


def intersect_sphere_batch(
    origins: ArrayLike,
    directions: ArrayLike,
    center: Vec3Like,
    radius: float,
    *,
    t_min: float = 0.0,
    t_max: float = math.inf,
) -> BatchResult:
    """``intersect_ray_sphere`` for every ray (row) against one sphere, bit for bit."""
    o, d0 = _rays(origins, directions)
    n = o.shape[0]
    c0, r0, rng = _finite_vec(center), _real(radius), _range(t_min, t_max)
    if c0 is None or r0 is None or rng is None or not (math.isfinite(r0) and r0 > 0.0):
        return _all_invalid(n)
    lo, hi = rng
    with np.errstate(all="ignore"):
        valid = np.isfinite(o).all(axis=1) & np.isfinite(d0).all(axis=1) & (d0 != 0.0).any(axis=1)
        big_l = o - np.asarray(c0)
        valid &= np.isfinite(big_l).all(axis=1)
        r = np.full(n, r0)
        m = np.maximum(_maxabs(big_l), r)
        slow = valid & ~(_in_window(m) & _in_window(_maxabs(d0)) & (r >= m * _WIN_INV))
        e_l = _ilog2(m, slow)
        e_d = _ilog2(_maxabs(d0), slow)
        big_l = np.ldexp(big_l, -e_l[:, None])
        r = np.ldexp(r, -e_l)
        d = np.ldexp(d0, -e_d[:, None])
        valid &= r != 0.0  # a radius below 2^-1074 of the distance

        a = _dot(d, d)
        half_b = _dot(d, big_l)
        c = _dot(big_l, big_l) - r * r
        k = half_b / a
        f = big_l - k[:, None] * d
        m = np.maximum(_maxabs(f), r)
        tiny = valid & (m < 2.0**-400)
        e_s = _ilog2(m, tiny)
        f = np.ldexp(f, -e_s[:, None])
        rs = np.ldexp(r, -e_s)
        disc = rs * rs - _dot(f, f)
        roots = valid & (disc >= 0.0)
        sqrt_disc_s = np.sqrt(a * np.where(roots, disc, 0.0))
        sqrt_disc = np.ldexp(sqrt_disc_s, e_s)

        q = -(half_b + np.where(half_b >= 0.0, sqrt_disc, -sqrt_disc))
        u0 = q / a
        u1 = np.where(q != 0.0, c / np.where(q != 0.0, q, 1.0), u0)
        u0, u1 = np.minimum(u0, u1), np.maximum(u0, u1)
        t0 = np.ldexp(u0, e_l - e_d)
        t1 = np.ldexp(u1, e_l - e_d)
        in0 = (t0 >= lo) & (t0 <= hi)
        in1 = ~in0 & (t1 >= lo) & (t1 <= hi)
        t = np.where(in0, t0, t1) + 0.0
        point = o + t[:, None] * d0
        # the chosen root's t overflows: behind (-inf) or beyond (+inf), never the other root
        lost = roots & (in0 | in1) & ~np.isfinite(t)
        hit = roots & (in0 | in1) & ~lost
        overflow = hit & ~np.isfinite(point).all(axis=1)  # a hit past 1.8e308: beyond the supported range
        h = np.where(in0, -1.0, 1.0) * sqrt_disc_s / a
        normal = (f + h[:, None] * d) / rs[:, None]
        front = _dot(d, normal) < 0.0

    reason = np.select(
        [~valid | overflow, ~roots, hit, lost & (t < 0.0), lost, t1 < lo],
        [
            Reason.INVALID_INPUT,
            Reason.NO_REAL_ROOTS,
            Reason.HIT,
            Reason.BEHIND,
            Reason.BEYOND,
            Reason.BEHIND,
        ],
        Reason.BEYOND,
    ).astype(np.uint8)
    return _result(reason, t, point, normal, front)


def intersect_plane_batch(
    origins: ArrayLike,
    directions: ArrayLike,
    point: Vec3Like,
    normal: Vec3Like,
    *,
    t_min: float = 0.0,
    t_max: float = math.inf,
) -> BatchResult:
    """``intersect_ray_plane`` for every ray (row) against one plane, bit for bit."""
    o, d0 = _rays(origins, directions)
    n_rays = o.shape[0]
    p0, n0, rng = _finite_vec(point), _finite_vec(normal), _range(t_min, t_max)
    if p0 is None or n0 is None or rng is None or n0 == (0.0, 0.0, 0.0):
        return _all_invalid(n_rays)
    lo, hi = rng
    with np.errstate(all="ignore"):
        valid = np.isfinite(o).all(axis=1) & np.isfinite(d0).all(axis=1) & (d0 != 0.0).any(axis=1)
        w = np.asarray(p0) - o
        valid &= np.isfinite(w).all(axis=1)
        nrm = np.broadcast_to(np.asarray(n0), (n_rays, 3))
        m_w = _maxabs(w)
        slow = valid & ~(
            _in_plane_window(_maxabs(nrm))
            & _in_plane_window(_maxabs(d0))
            & ((m_w == 0.0) | _in_plane_window(m_w))
        )
        nrm = np.ldexp(nrm, -_ilog2(_maxabs(nrm), slow)[:, None])
        e_d = _ilog2(_maxabs(d0), slow)
        d = np.ldexp(d0, -e_d[:, None])
        e_w = _ilog2(m_w, slow & (m_w != 0.0))
        w = np.ldexp(w, -e_w[:, None])

        denom = _dot(nrm, d)
        numer = _dot(nrm, w)
        parallel = denom == 0.0
        t = np.ldexp(numer / np.where(parallel, 1.0, denom), e_w - e_d) + 0.0
        finite = ~parallel & np.isfinite(t)
        hit = valid & finite & (t >= lo) & (t <= hi)
        pt = o + t[:, None] * d0
        overflow = hit & ~np.isfinite(pt).all(axis=1)
        length = np.sqrt(_dot(nrm, nrm))
        unit = nrm / length[:, None]

    reason = np.select(
        [~valid | overflow, parallel & (numer == 0.0), parallel | ~finite, t < lo, t > hi],
        [Reason.INVALID_INPUT, Reason.IN_PLANE, Reason.PARALLEL, Reason.BEHIND, Reason.BEYOND],
        Reason.HIT,
    ).astype(np.uint8)
    return _result(reason, t, pt, unit, denom < 0.0)
