//! Rust side of `npm run bench`: the rayhit crate's batch kernels (f64 and f32) on the same
//! structure-of-arrays rays as every other language.
//!
//! ```sh
//! rayhit-bench RAYS_FILE REPS cx cy cz r px py pz nx ny nz
//! ```
//!
//! `RAYS_FILE` holds little-endian f64: n values of ox, then oy, oz, dx, dy, dz. Each kernel
//! runs `REPS` passes round-robin after one warm-up pass; a pass is timed in process CPU time
//! (the machine is shared: wall-clock time would count other processes). One JSON line per
//! kernel, in the format of the C benchmark.

use std::hint::black_box;
use std::process::ExitCode;

use rayhit::{
    BatchOut, Float, Plane, Range, RayBatch, Sphere, Vec3, intersect_plane_batch,
    intersect_sphere_batch,
};

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

unsafe extern "C" {
    fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
}

/// CLOCK_PROCESS_CPUTIME_ID on Linux.
const CLOCK_PROCESS_CPUTIME_ID: i32 = 2;

/// CPU time used by this process so far, in nanoseconds.
fn cpu_ns() -> f64 {
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec (two i64 on x86-64 and aarch64 Linux) into ts.
    let rc = unsafe { clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime failed");
    ts.tv_sec as f64 * 1e9 + ts.tv_nsec as f64
}

struct Columns<F> {
    c: [Vec<F>; 6],
}

impl<F: Float> Columns<F> {
    fn from_f64(values: &[f64], n: usize) -> Self {
        Self {
            c: std::array::from_fn(|k| {
                values[k * n..(k + 1) * n]
                    .iter()
                    .map(|&x| F::from_f64(x))
                    .collect()
            }),
        }
    }

    fn batch(&self) -> RayBatch<'_, F> {
        let [ox, oy, oz, dx, dy, dz] = &self.c;
        RayBatch {
            ox,
            oy,
            oz,
            dx,
            dy,
            dz,
        }
    }
}

type Pass<'a> = Box<dyn FnMut() -> usize + 'a>;

/// The sphere and the plane pass over one set of columns, each writing its own t and code.
fn kernels<'a, F: Float>(cols: &'a Columns<F>, params: &[f64; 10]) -> (Pass<'a>, Pass<'a>) {
    let n = cols.c[0].len();
    let p = params.map(F::from_f64);
    let sphere = Sphere::new(Vec3::new(p[0], p[1], p[2]), p[3]);
    let plane = Plane::new(Vec3::new(p[4], p[5], p[6]), Vec3::new(p[7], p[8], p[9]));
    let range = Range::default();
    let (mut ts, mut cs) = (vec![F::ZERO; n], vec![0u8; n]);
    let (mut tp, mut cp) = (vec![F::ZERO; n], vec![0u8; n]);
    let sphere_pass: Pass<'a> = Box::new(move || {
        let out = BatchOut {
            t: &mut ts,
            code: &mut cs,
        };
        intersect_sphere_batch(&cols.batch(), black_box(sphere), range, out).expect("lengths fit")
    });
    let plane_pass: Pass<'a> = Box::new(move || {
        let out = BatchOut {
            t: &mut tp,
            code: &mut cp,
        };
        intersect_plane_batch(&cols.batch(), black_box(plane), range, out).expect("lengths fit")
    });
    (sphere_pass, plane_pass)
}

fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    let m = xs.len() / 2;
    if xs.len() % 2 == 1 {
        xs[m]
    } else {
        (xs[m - 1] + xs[m]) / 2.0
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 12 {
        return Err("usage: rayhit-bench RAYS_FILE REPS cx cy cz r px py pz nx ny nz".into());
    }
    let reps: usize = args[1]
        .parse()
        .map_err(|e| format!("REPS {:?}: {e}", args[1]))?;
    if reps == 0 {
        return Err("REPS must be >= 1".into());
    }
    let mut params = [0.0; 10];
    for (k, s) in args[2..].iter().enumerate() {
        params[k] = s.parse().map_err(|e| format!("{s:?}: {e}"))?;
    }
    let bytes = std::fs::read(&args[0]).map_err(|e| format!("{}: {e}", args[0]))?;
    if bytes.is_empty() || bytes.len() % 48 != 0 {
        return Err(format!(
            "{}: {} bytes is not a positive multiple of 48",
            args[0],
            bytes.len()
        ));
    }
    let n = bytes.len() / 48;
    let values: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("chunks of 8")))
        .collect();

    let c64 = Columns::<f64>::from_f64(&values, n);
    let c32 = Columns::<f32>::from_f64(&values, n);
    let (s64, p64) = kernels(&c64, &params);
    let (s32, p32) = kernels(&c32, &params);
    let mut passes: Vec<(&str, Pass<'_>)> = vec![
        ("port-sphere-f64", s64),
        ("port-sphere-f32", s32),
        ("port-plane-f64", p64),
        ("port-plane-f32", p32),
    ];

    let hits: Vec<usize> = passes.iter_mut().map(|(_, pass)| pass()).collect();
    let mut samples = vec![Vec::with_capacity(reps); passes.len()];
    for _ in 0..reps {
        for (k, (name, pass)) in passes.iter_mut().enumerate() {
            let start = cpu_ns();
            let h = black_box(pass());
            samples[k].push((cpu_ns() - start) / n as f64);
            if h != hits[k] {
                return Err(format!("{name}: {} hits, then {h}", hits[k]));
            }
        }
    }
    for (k, (name, _)) in passes.iter().enumerate() {
        let min = samples[k].iter().copied().fold(f64::INFINITY, f64::min);
        let med = median(&mut samples[k]);
        println!(
            r#"{{"kernel":"{name}","rays":{n},"hits":{},"nsPerRay":{med:.4},"min":{min:.4}}}"#,
            hits[k]
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rayhit-bench: {e}");
            ExitCode::from(2)
        }
    }
}
