//! Shared inputs for the benchmarks in `benches/` and the report generator in `src/bin/`.
//!
//! Every benchmark runs rotkit, glam and nalgebra on the same numbers: the inputs here are
//! generated once, deterministically, as plain arrays, and each library converts them into its
//! own types outside the timed loop.

pub mod candidates;

/// The number of rotations (or points) each small-operation benchmark processes per iteration.
pub const BATCH: usize = 1024;

/// The number of inputs for the second run of the conversions with data-dependent branches:
/// more than a branch predictor can learn when the same sequence repeats.
pub const UNPREDICTABLE: usize = 65536;

/// A small deterministic generator (SplitMix64): the same inputs on every run and machine.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from a seed.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// `n` unit quaternions `[w, x, y, z]`, uniform over the rotations and over both signs (so a
/// conversion that canonicalises meets `w < 0` half the time, as real data does).
#[must_use]
pub fn quaternions(n: usize, seed: u64) -> Vec<[f64; 4]> {
    let mut g = SplitMix64::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let q = [
            g.range(-1.0, 1.0),
            g.range(-1.0, 1.0),
            g.range(-1.0, 1.0),
            g.range(-1.0, 1.0),
        ];
        let s = q.iter().map(|c| c * c).sum::<f64>();
        if (1e-4..=1.0).contains(&s) {
            let n = s.sqrt();
            out.push([q[0] / n, q[1] / n, q[2] / n, q[3] / n]);
        }
    }
    out
}

/// `n` points with coordinates uniform in `[-10, 10)`.
#[must_use]
pub fn points(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut g = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            [
                g.range(-10.0, 10.0),
                g.range(-10.0, 10.0),
                g.range(-10.0, 10.0),
            ]
        })
        .collect()
}

/// `n` (unit axis, angle) pairs: axes uniform on the sphere, angles uniform in `[-2 pi, 2 pi)`.
#[must_use]
pub fn axis_angles(n: usize, seed: u64) -> Vec<([f64; 3], f64)> {
    let mut g = SplitMix64::new(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let v = [g.range(-1.0, 1.0), g.range(-1.0, 1.0), g.range(-1.0, 1.0)];
        let s = v.iter().map(|c| c * c).sum::<f64>();
        if (1e-4..=1.0).contains(&s) {
            let n = s.sqrt();
            let angle = g.range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);
            out.push(([v[0] / n, v[1] / n, v[2] / n], angle));
        }
    }
    out
}

/// The rotation matrix of a unit quaternion `[w, x, y, z]`, as rows (computed once, in plain
/// f64, so every library starts from the same matrix).
#[must_use]
pub fn matrix_rows(q: [f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

// ---- the timing harness shared by the bench files ----

use criterion::{Bencher, BenchmarkGroup, Criterion, Throughput, measurement::WallTime};
use std::hint::black_box;
use std::time::Duration;

/// `out[i] = f(a[i])`: the timed kernel, one function per library and operation (never inlined
/// into criterion's closure, so every library's loop is compiled and placed the same way).
#[inline(never)]
pub fn map1<A: Copy, O>(out: &mut [O], a: &[A], f: &impl Fn(A) -> O) {
    for (o, &x) in out.iter_mut().zip(a) {
        *o = f(x);
    }
}

/// `out[i] = f(a[i], b[i])`, as [`map1`].
#[inline(never)]
pub fn map2<A: Copy, B: Copy, O>(out: &mut [O], a: &[A], b: &[B], f: &impl Fn(A, B) -> O) {
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = f(x, y);
    }
}

/// A benchmark to register: its function name and its body.
pub type Job<'a> = (
    &'static str,
    Box<dyn FnMut(&mut Bencher<'_, WallTime>) + 'a>,
);

/// Registers every job twice, the second pass in the reverse order and named `<name>_pass2`, so
/// that a slow spell of this shared machine does not land on one library only; the report takes
/// the faster pass of each.
pub fn run_passes(mut g: BenchmarkGroup<'_, WallTime>, mut jobs: Vec<Job<'_>>) {
    let n = jobs.len();
    for pass in [1, 2] {
        for i in 0..n {
            let k = if pass == 1 { i } else { n - 1 - i };
            let (name, f) = &mut jobs[k];
            let id = if pass == 1 {
                (*name).to_string()
            } else {
                format!("{name}_pass2")
            };
            g.bench_function(id, |b| f(b));
        }
    }
    g.finish();
}

/// Times `out[i] = f(a[i])` over the whole slice.
pub fn unary<'a, A: Copy, O: Copy + Default + 'a>(
    name: &'static str,
    a: &'a [A],
    f: impl Fn(A) -> O + 'a,
) -> Job<'a> {
    let mut out = vec![O::default(); a.len()];
    (
        name,
        Box::new(move |b| b.iter(|| map1(black_box(&mut out), black_box(a), &f))),
    )
}

/// Times `out[i] = f(a[i], b[i])` over the whole slices.
pub fn binary<'a, A: Copy, B: Copy, O: Copy + Default + 'a>(
    name: &'static str,
    a: &'a [A],
    b: &'a [B],
    f: impl Fn(A, B) -> O + 'a,
) -> Job<'a> {
    let mut out = vec![O::default(); a.len()];
    let body = move |bench: &mut Bencher<'_, WallTime>| {
        bench.iter(|| map2(black_box(&mut out), black_box(a), black_box(b), &f));
    };
    (name, Box::new(body))
}

pub fn small_group<'a>(c: &'a mut Criterion, name: &str, n: usize) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(n as u64));
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_secs(1));
    g.sample_size(40);
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_are_unit_and_deterministic() {
        let q = quaternions(100, 1);
        assert_eq!(q, quaternions(100, 1));
        assert!(
            q.iter()
                .all(|q| (q.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-15)
        );
        assert!(q.iter().any(|q| q[0] < 0.0) && q.iter().any(|q| q[0] > 0.0));
        let aa = axis_angles(100, 2);
        assert!(
            aa.iter()
                .all(|(n, _)| (n.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-15)
        );
        let r = matrix_rows(q[0]);
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
            - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        assert!((det - 1.0).abs() < 1e-14);
        assert_eq!(points(3, 5).len(), 3);
    }
}
