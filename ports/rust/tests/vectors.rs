//! Runs every case of `vectors/rayhit-vectors.json` in f64 (against `expected`) and in f32
//! (against `expected32`), and fails on any failure or any case id it could not run.
//! A plain `main` (harness = false) so it can print one `N passed, M failed` line.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::ExitCode;

use rayhit::{
    Float, Intersection, Plane, Range, Ray, Reason, Sphere, Vec3, intersect_ray_plane,
    intersect_ray_sphere,
};
use serde_json::Value;

fn vectors_dir() -> PathBuf {
    match std::env::var_os("RAYHIT_VECTORS_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vectors"),
    }
}

/// A JSON number, or one of the strings the format uses for non-finite values.
fn num(v: &Value) -> Result<f64, String> {
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| format!("not a float: {n}")),
        Value::String(s) => match s.as_str() {
            "NaN" => Ok(f64::NAN),
            "Infinity" => Ok(f64::INFINITY),
            "-Infinity" => Ok(f64::NEG_INFINITY),
            other => Err(format!("not a number: {other:?}")),
        },
        other => Err(format!("not a number: {other}")),
    }
}

fn field<'a>(v: &'a Value, key: &str) -> Result<&'a Value, String> {
    v.get(key).ok_or_else(|| format!("missing field {key:?}"))
}

fn vec3(v: &Value) -> Result<[f64; 3], String> {
    match v.as_array().map(Vec::as_slice) {
        Some([x, y, z]) => Ok([num(x)?, num(y)?, num(z)?]),
        _ => Err(format!("not a 3-vector: {v}")),
    }
}

/// Rounds an f64 input to F, as the generator does with Math.fround for the f32 expectation.
fn to<F: Float>(v: [f64; 3]) -> Vec3<F> {
    Vec3::new(F::from_f64(v[0]), F::from_f64(v[1]), F::from_f64(v[2]))
}

/// Runs the case's input through the kernel in precision F.
fn run<F: Float>(primitive: &str, input: &Value) -> Result<Intersection<F>, String> {
    let ray = field(input, "ray")?;
    let ray = Ray::new(
        to(vec3(field(ray, "origin")?)?),
        to(vec3(field(ray, "direction")?)?),
    );
    let range = match input.get("range") {
        None => Range::default(),
        Some(r) => {
            let t_min = r.get("tMin").map(num).transpose()?.unwrap_or(0.0);
            let t_max = r.get("tMax").map(num).transpose()?.unwrap_or(f64::INFINITY);
            Range::new(F::from_f64(t_min), F::from_f64(t_max))
        }
    };
    match primitive {
        "plane" => {
            let p = field(input, "plane")?;
            let plane = Plane::new(
                to(vec3(field(p, "point")?)?),
                to(vec3(field(p, "normal")?)?),
            );
            Ok(intersect_ray_plane(ray, plane, range))
        }
        "sphere" => {
            let s = field(input, "sphere")?;
            let radius = F::from_f64(num(field(s, "radius")?)?);
            let sphere = Sphere::new(to(vec3(field(s, "center")?)?), radius);
            Ok(intersect_ray_sphere(ray, sphere, range))
        }
        other => Err(format!("unknown primitive {other:?}")),
    }
}

/// Whether `got` matches the expected result `exp` within `tol`; `Err` says how it differs.
fn matches<F: Float>(
    got: &Intersection<F>,
    exp: &Value,
    tol: &Value,
    any_face: bool,
) -> Result<(), String> {
    let want_hit = field(exp, "hit")?.as_bool().ok_or("hit is not a bool")?;
    let want_reason = field(exp, "reason")?
        .as_str()
        .ok_or("reason is not a string")?;
    match *got {
        Intersection::Miss(reason) => {
            if want_hit || reason.name() != want_reason {
                return Err(format!("got {reason}, expected {want_reason}"));
            }
            Ok(())
        }
        Intersection::Hit {
            t,
            point,
            normal,
            front_face,
        } => {
            if !want_hit || want_reason != "hit" {
                return Err(format!("got a hit at t = {t:?}, expected {want_reason}"));
            }
            let close = |name: &str, got: F, want: f64, tol: f64| {
                let err = (got.to_f64() - want).abs();
                if err <= tol {
                    Ok(())
                } else {
                    Err(format!(
                        "{name} = {got:?}, expected {want:e} ± {tol:e} (off by {err:e})"
                    ))
                }
            };
            close("t", t, num(field(exp, "t")?)?, num(field(tol, "t")?)?)?;
            let (tp, tn) = (num(field(tol, "point")?)?, num(field(tol, "normal")?)?);
            let (p, n) = (vec3(field(exp, "point")?)?, vec3(field(exp, "normal")?)?);
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                close(&format!("point.{axis}"), <[F; 3]>::from(point)[i], p[i], tp)?;
                close(
                    &format!("normal.{axis}"),
                    <[F; 3]>::from(normal)[i],
                    n[i],
                    tn,
                )?;
            }
            let want_face = field(exp, "frontFace")?
                .as_bool()
                .ok_or("frontFace is not a bool")?;
            if front_face != want_face && !any_face {
                return Err(format!("frontFace = {front_face}, expected {want_face}"));
            }
            Ok(())
        }
    }
}

/// What `any-acceptable` admits: `parallel`, `behind`, `beyond`, or a hit with a finite t.
fn any_valid<F: Float>(got: &Intersection<F>) -> bool {
    match *got {
        Intersection::Hit { t, .. } => t.is_finite(),
        Intersection::Miss(reason) => {
            matches!(reason, Reason::Parallel | Reason::Behind | Reason::Beyond)
        }
    }
}

/// Checks one precision of one case: `expected`, or `alternative` where the flag allows it.
/// Fields end in `suffix` (`""` or `"32"`), flags in `-suffix` (`either-acceptable-32`).
fn check<F: Float>(case: &Value, suffix: &str) -> Result<(), String> {
    let flags: Vec<&str> = field(case, "flags")?
        .as_array()
        .ok_or("flags is not an array")?
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let flag_suffix = if suffix.is_empty() {
        String::new()
    } else {
        format!("-{suffix}")
    };
    let has = |flag: &str| flags.contains(&format!("{flag}{flag_suffix}").as_str());
    let primitive = field(case, "primitive")?
        .as_str()
        .ok_or("primitive is not a string")?;
    let got = run::<F>(primitive, field(case, "input")?)?;
    let exp = field(case, &format!("expected{suffix}"))?;
    let tol = field(case, &format!("tolerance{suffix}"))?;
    let any_face = has("front-face-either");
    match matches(&got, exp, tol, any_face) {
        Ok(()) => Ok(()),
        // Near-parallel band: the sign of n·D is rounding, any valid result is correct.
        Err(_) if has("any-acceptable") && any_valid(&got) => Ok(()),
        Err(first) if has("either-acceptable") => {
            let alt = field(case, &format!("alternative{suffix}"))?;
            matches(&got, alt, tol, any_face)
                .map_err(|second| format!("{first}; alternative: {second}"))
        }
        Err(first) => Err(first),
    }
}

/// The ids of the line form, which must be the same set as the JSON's.
fn line_ids() -> Result<BTreeSet<String>, String> {
    let path = vectors_dir().join("rayhit-vectors.txt");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| l.split(' ').next().map(str::to_owned))
        .collect())
}

fn main() -> ExitCode {
    let path = vectors_dir().join("rayhit-vectors.json");
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("cannot read {}: {e}", path.display());
            println!("vectors: 0 passed, 1 failed");
            return ExitCode::FAILURE;
        }
    };
    let doc: Value = match serde_json::from_str(&text) {
        Ok(doc) => doc,
        Err(e) => {
            eprintln!("{}: invalid JSON: {e}", path.display());
            println!("vectors: 0 passed, 1 failed");
            return ExitCode::FAILURE;
        }
    };
    let cases = doc
        .get("cases")
        .and_then(Value::as_array)
        .map(Vec::as_slice)
        .unwrap_or(&[]);
    let (mut passed, mut failed) = (0usize, 0usize);
    let mut seen = BTreeSet::new();
    for (i, case) in cases.iter().enumerate() {
        let id = case
            .get("id")
            .and_then(Value::as_str)
            .map_or_else(|| format!("#{i}"), str::to_owned);
        let mut errors = Vec::new();
        if !seen.insert(id.clone()) {
            errors.push("duplicate id".to_owned());
        }
        if let Err(e) = check::<f64>(case, "") {
            errors.push(format!("f64: {e}"));
        }
        if let Err(e) = check::<f32>(case, "32") {
            errors.push(format!("f32: {e}"));
        }
        if errors.is_empty() {
            passed += 1;
        } else {
            failed += 1;
            println!("FAIL {id}: {}", errors.join("; "));
        }
    }
    if cases.is_empty() {
        println!("FAIL: no cases in {}", path.display());
        failed += 1;
    }
    match line_ids() {
        Ok(ids) => {
            for id in ids.difference(&seen) {
                println!("FAIL {id}: in rayhit-vectors.txt but not run (missing from the JSON)");
                failed += 1;
            }
            for id in seen.difference(&ids) {
                println!("FAIL {id}: missing from rayhit-vectors.txt");
                failed += 1;
            }
        }
        Err(e) => {
            println!("FAIL: {e}");
            failed += 1;
        }
    }
    println!("each case in f64 and f32: {}", path.display());
    println!("vectors: {passed} passed, {failed} failed");
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
