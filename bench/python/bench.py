"""Python side of `npm run bench`: the pure-Python port (ports/python), one call per ray.

    python3 bench/python/bench.py RAYS_FILE STRIDE REPS cx cy cz r px py pz nx ny nz

RAYS_FILE holds little-endian float64, n values of ox, then oy, oz, dx, dy, dz; every STRIDE-th
ray is used (pure Python takes microseconds per call; a stride keeps the mix of cases). Each kernel
runs REPS passes round-robin after one warm-up pass, timed in process CPU time (the machine is
shared). One JSON line per kernel, as the C benchmark prints them.
"""

from __future__ import annotations

import json
import math
import statistics
import sys
import time
from array import array
from pathlib import Path

sys.path.insert(
    0, str(Path(__file__).resolve().parents[2] / "ports" / "python" / "src")
)

from rayhit import intersect_ray_plane, intersect_ray_sphere


def main() -> int:
    if len(sys.argv) != 14:
        print(__doc__, file=sys.stderr)
        return 2
    values = array("d")
    raw = Path(sys.argv[1]).read_bytes()
    if not raw or len(raw) % 48:
        print(
            f"bench: {sys.argv[1]}: {len(raw)} bytes is not a positive multiple of 48",
            file=sys.stderr,
        )
        return 2
    values.frombytes(raw)
    if sys.byteorder != "little":
        values.byteswap()
    stride, reps = int(sys.argv[2]), int(sys.argv[3])
    cx, cy, cz, r, px, py, pz, nx, ny, nz = (float(v) for v in sys.argv[4:14])
    total = len(values) // 6
    cols = [values[k * total : (k + 1) * total : stride] for k in range(6)]
    n = len(cols[0])
    origins = list(zip(cols[0], cols[1], cols[2]))
    directions = list(zip(cols[3], cols[4], cols[5]))
    centre, point, normal = (cx, cy, cz), (px, py, pz), (nx, ny, nz)
    out_t = [0.0] * n
    out_reason = bytearray(n)

    def sphere() -> int:
        hits = 0
        for i in range(n):
            res = intersect_ray_sphere(origins[i], directions[i], centre, r)
            out_t[i] = res.t if res.hit else math.nan
            out_reason[i] = res.reason
            hits += res.hit
        return hits

    def plane() -> int:
        hits = 0
        for i in range(n):
            res = intersect_ray_plane(origins[i], directions[i], point, normal)
            out_t[i] = res.t if res.hit else math.nan
            out_reason[i] = res.reason
            hits += res.hit
        return hits

    kernels = {"port-sphere-f64": sphere, "port-plane-f64": plane}
    hits = {name: run() for name, run in kernels.items()}
    samples: dict[str, list[float]] = {name: [] for name in kernels}
    for _ in range(reps):
        for name, run in kernels.items():
            start = time.process_time_ns()
            run()
            samples[name].append((time.process_time_ns() - start) / n)
    for name in kernels:
        line = {
            "kernel": name,
            "rays": n,
            "hits": hits[name],
            "nsPerRay": statistics.median(samples[name]),
            "min": min(samples[name]),
        }
        print(json.dumps(line))
    return 0


if __name__ == "__main__":
    sys.exit(main())
