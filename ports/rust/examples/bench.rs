//! Throughput of the batch kernels, for `npm run bench` (not part of the tests).
//!
//! ```sh
//! cargo run --release --example bench -- [--rays FILE] [--sphere cx cy cz r]
//!     [--plane px py pz nx ny nz] [--min-ms 300]
//! ```
//!
//! `FILE` holds the rays as little-endian f64, structure of arrays: n values of ox, then n of
//! oy, oz, dx, dy, dz (so 48·n bytes); without it, a 512×512 pinhole camera at z = −5 looks
//! at the sphere. Each kernel (sphere and plane, f64 and f32 storage) runs on the same rays,
//! repeated until `--min-ms` have passed; one JSON line per kernel:
//! `{"port":"rust","kernel":"sphere-f64","rays":…,"hits":…,"nsPerRay":…}`.

use std::hint::black_box;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use rayhit::{
    BatchOut, Float, Plane, Range, RayBatch, Sphere, Vec3, intersect_plane_batch,
    intersect_sphere_batch,
};

struct Args {
    rays: Option<String>,
    sphere: [f64; 4],
    plane: [f64; 6],
    min: Duration,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        rays: None,
        sphere: [0.0, 0.0, 0.0, 1.0],
        plane: [0.0, 0.0, 0.0, 0.0, 0.0, -1.0],
        min: Duration::from_millis(300),
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--rays" => args.rays = Some(it.next().ok_or("--rays needs a file")?),
            "--sphere" => args
                .sphere
                .copy_from_slice(&numbers(&mut it, 4, "--sphere")?),
            "--plane" => args.plane.copy_from_slice(&numbers(&mut it, 6, "--plane")?),
            "--min-ms" => {
                let ms = numbers(&mut it, 1, "--min-ms")?[0];
                if !(ms > 0.0 && ms.is_finite()) {
                    return Err(format!("--min-ms must be > 0, got {ms}"));
                }
                args.min = Duration::from_secs_f64(ms / 1000.0);
            }
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    Ok(args)
}

/// The next `n` arguments as numbers, for `flag`.
fn numbers(
    it: &mut impl Iterator<Item = String>,
    n: usize,
    flag: &str,
) -> Result<Vec<f64>, String> {
    (0..n)
        .map(|_| {
            let s = it.next().ok_or(format!("{flag} needs {n} numbers"))?;
            s.parse::<f64>().map_err(|e| format!("{flag}: {s:?}: {e}"))
        })
        .collect()
}

/// Six component arrays: ox, oy, oz, dx, dy, dz.
type Soa = [Vec<f64>; 6];

fn read_rays(path: &str) -> Result<Soa, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    if bytes.is_empty() || bytes.len() % 48 != 0 {
        return Err(format!(
            "{path}: {} bytes is not a positive multiple of 48",
            bytes.len()
        ));
    }
    let n = bytes.len() / 48;
    let values: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("chunks of 8")))
        .collect();
    Ok(std::array::from_fn(|k| values[k * n..(k + 1) * n].to_vec()))
}

/// A 512×512 pinhole camera at (0, 0, −5) with a 40° field of view, looking down +z.
fn camera_rays() -> Soa {
    let side = 512;
    let half = (20.0f64).to_radians().tan();
    let mut soa: Soa = Default::default();
    for j in 0..side {
        for i in 0..side {
            let u = ((i as f64 + 0.5) / side as f64 * 2.0 - 1.0) * half;
            let v = ((j as f64 + 0.5) / side as f64 * 2.0 - 1.0) * half;
            for (k, x) in [0.0, 0.0, -5.0, u, v, 1.0].into_iter().enumerate() {
                soa[k].push(x);
            }
        }
    }
    soa
}

/// Runs `pass` until `min` has elapsed; returns (ns per ray, hits of one pass).
fn time(n: usize, min: Duration, mut pass: impl FnMut() -> usize) -> (f64, usize) {
    let hits = pass(); // warm-up, and the hit count
    let (start, mut passes) = (Instant::now(), 0u32);
    while start.elapsed() < min || passes == 0 {
        black_box(pass());
        passes += 1;
    }
    (
        start.elapsed().as_nanos() as f64 / (f64::from(passes) * n as f64),
        hits,
    )
}

fn bench<F: Float>(name: &str, soa: &Soa, args: &Args) {
    let c = args.plane.map(F::from_f64);
    let comp: Vec<Vec<F>> = soa
        .iter()
        .map(|v| v.iter().map(|&x| F::from_f64(x)).collect())
        .collect();
    let rays = RayBatch {
        ox: &comp[0],
        oy: &comp[1],
        oz: &comp[2],
        dx: &comp[3],
        dy: &comp[4],
        dz: &comp[5],
    };
    let n = comp[0].len();
    let (mut t, mut code) = (vec![F::ZERO; n], vec![0u8; n]);
    let s = args.sphere.map(F::from_f64);
    let sphere = Sphere::new(Vec3::new(s[0], s[1], s[2]), s[3]);
    let plane = Plane::new(Vec3::new(c[0], c[1], c[2]), Vec3::new(c[3], c[4], c[5]));
    let range = Range::default();
    let (ns, hits) = time(n, args.min, || {
        let out = BatchOut {
            t: &mut t,
            code: &mut code,
        };
        intersect_sphere_batch(&rays, black_box(sphere), range, out).expect("lengths fit")
    });
    println!(
        r#"{{"port":"rust","kernel":"sphere-{name}","rays":{n},"hits":{hits},"nsPerRay":{ns:.3}}}"#
    );
    let (ns, hits) = time(n, args.min, || {
        let out = BatchOut {
            t: &mut t,
            code: &mut code,
        };
        intersect_plane_batch(&rays, black_box(plane), range, out).expect("lengths fit")
    });
    println!(
        r#"{{"port":"rust","kernel":"plane-{name}","rays":{n},"hits":{hits},"nsPerRay":{ns:.3}}}"#
    );
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(args) => args,
        Err(e) => {
            eprintln!("bench: {e}");
            return ExitCode::from(2);
        }
    };
    let soa = match &args.rays {
        Some(path) => match read_rays(path) {
            Ok(soa) => soa,
            Err(e) => {
                eprintln!("bench: {e}");
                return ExitCode::from(2);
            }
        },
        None => camera_rays(),
    };
    bench::<f64>("f64", &soa, &args);
    bench::<f32>("f32", &soa, &args);
    ExitCode::SUCCESS
}
