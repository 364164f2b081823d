"""Reading the shared vectors (vectors/rayhit-vectors.json) and judging a result against a case."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rayhit import Intersection, Reason

VECTORS_DIR = Path(__file__).resolve().parents[3] / "vectors"
JSON_PATH = VECTORS_DIR / "rayhit-vectors.json"
TXT_PATH = VECTORS_DIR / "rayhit-vectors.txt"


def num(x: Any) -> float:
    """A vector number: a JSON number, or one of the strings "NaN", "Infinity", "-Infinity"."""
    if isinstance(x, str):
        if x not in ("NaN", "Infinity", "-Infinity"):
            raise ValueError(f"vectors: not a number: {x!r}")
        return float(x.replace("Infinity", "inf"))
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ValueError(f"vectors: not a number: {x!r}")
    return float(x)


def vec(v: Any) -> tuple[float, float, float]:
    if not isinstance(v, list) or len(v) != 3:
        raise ValueError(f"vectors: not a 3-vector: {v!r}")
    return (num(v[0]), num(v[1]), num(v[2]))


@dataclass(frozen=True)
class Expected:
    reason: Reason
    t: float = math.nan
    point: tuple[float, float, float] = (math.nan, math.nan, math.nan)
    normal: tuple[float, float, float] = (math.nan, math.nan, math.nan)
    front_face: bool = False

    @staticmethod
    def parse(j: Any) -> Expected:
        reason = Reason.from_label(j["reason"])
        if bool(j["hit"]) != (reason is Reason.HIT):
            raise ValueError(f"vectors: hit flag and reason disagree: {j!r}")
        if reason is not Reason.HIT:
            return Expected(reason)
        return Expected(reason, num(j["t"]), vec(j["point"]), vec(j["normal"]), bool(j["frontFace"]))


@dataclass(frozen=True)
class Tolerance:
    t: float
    point: float
    normal: float


@dataclass(frozen=True)
class Case:
    id: str
    primitive: str
    flags: tuple[str, ...]
    args: tuple[Any, ...]
    t_min: float
    t_max: float
    expected: Expected
    alternative: Expected | None
    tolerance: Tolerance

    @staticmethod
    def parse(j: Any) -> Case:
        inp = j["input"]
        ray = inp["ray"]
        if j["primitive"] == "sphere":
            args: tuple[Any, ...] = (
                vec(ray["origin"]),
                vec(ray["direction"]),
                vec(inp["sphere"]["center"]),
                num(inp["sphere"]["radius"]),
            )
        elif j["primitive"] == "plane":
            args = (
                vec(ray["origin"]),
                vec(ray["direction"]),
                vec(inp["plane"]["point"]),
                vec(inp["plane"]["normal"]),
            )
        else:
            raise ValueError(f"vectors: unknown primitive {j['primitive']!r}")
        flags = tuple(j.get("flags", []))
        alt = j.get("alternative")
        if ("either-acceptable" in flags) != (alt is not None):
            raise ValueError(f"vectors: {j['id']}: either-acceptable and alternative must come together")
        tol = j["tolerance"]
        return Case(
            id=j["id"],
            primitive=j["primitive"],
            flags=flags,
            args=args,
            t_min=num(inp["range"]["tMin"]),
            t_max=num(inp["range"]["tMax"]),
            expected=Expected.parse(j["expected"]),
            alternative=Expected.parse(alt) if alt is not None else None,
            tolerance=Tolerance(num(tol["t"]), num(tol["point"]), num(tol["normal"])),
        )


def load_cases() -> list[Case]:
    doc = json.loads(JSON_PATH.read_text(encoding="utf-8"))
    if doc.get("format") != "rayhit-vectors":
        raise ValueError(f"vectors: {JSON_PATH} is not a rayhit-vectors file")
    if list(doc["reasons"]) != [r.label for r in Reason]:
        raise ValueError(f"vectors: reason order {doc['reasons']} differs from rayhit.Reason")
    return [Case.parse(c) for c in doc["cases"]]


def txt_ids() -> list[str]:
    """The case ids of the line form: the first field of every non-comment line."""
    lines = TXT_PATH.read_text(encoding="utf-8").splitlines()
    return [ln.split(" ", 1)[0] for ln in lines if ln.strip() and not ln.startswith("#")]


def matches(got: Intersection, want: Expected, tol: Tolerance, front_face_either: bool) -> bool:
    """got equals want within the case's absolute tolerances."""
    if want.reason is not Reason.HIT:
        return (not got.hit) and got.reason is want.reason
    if not got.hit:
        return False
    return (
        abs(got.t - want.t) <= tol.t
        and all(abs(g - w) <= tol.point for g, w in zip(got.point, want.point, strict=True))
        and all(abs(g - w) <= tol.normal for g, w in zip(got.normal, want.normal, strict=True))
        and (front_face_either or got.front_face == want.front_face)
    )


def judge(case: Case, got: Intersection) -> str | None:
    """How got passes — "expected", "alternative" (the case allows either), "any" (a plane in the
    near-parallel band: any valid result) — or None when it fails."""
    ff_either = "front-face-either" in case.flags
    if matches(got, case.expected, case.tolerance, ff_either):
        return "expected"
    if case.alternative is not None and matches(got, case.alternative, case.tolerance, ff_either):
        return "alternative"
    if "any-acceptable" in case.flags and (
        got.reason in (Reason.PARALLEL, Reason.BEHIND, Reason.BEYOND) or (got.hit and math.isfinite(got.t))
    ):
        return "any"
    return None


CASES: list[Case] = load_cases() if JSON_PATH.exists() else []
"""Every case of the JSON (empty when the file is missing: test_vectors then fails on that)."""
