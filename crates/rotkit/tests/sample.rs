//! Sampling: uniformity of random rotations (Kolmogorov-Smirnov at fixed seeds) and the quality
//! of the deterministic sets (covering radius and minimum separation).

use rotkit::UnitQuaternion;
use rotkit::uses::sample::{covering_radius, hopf_grid, min_separation, super_fibonacci};

/// The Kolmogorov-Smirnov statistic of `xs` against the CDF `f`.
fn ks(mut xs: Vec<f64>, f: impl Fn(f64) -> f64) -> f64 {
    xs.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = xs.len() as f64;
    xs.iter().enumerate().fold(0.0f64, |d, (i, &x)| {
        let c = f(x);
        d.max((c - i as f64 / n).abs())
            .max(((i + 1) as f64 / n - c).abs())
    })
}

fn angle_cdf(t: f64) -> f64 {
    (t - t.sin()) / std::f64::consts::PI
}

/// The axis of each rotation (its z component and azimuth), for axis uniformity.
fn axes(set: &[UnitQuaternion]) -> (Vec<f64>, Vec<f64>) {
    set.iter().filter_map(|q| q.to_axis_angle_parts()).unzip()
}

trait AxisParts {
    fn to_axis_angle_parts(&self) -> Option<(f64, f64)>;
}
impl AxisParts for UnitQuaternion {
    fn to_axis_angle_parts(&self) -> Option<(f64, f64)> {
        let n = rotkit::AxisAngle::from_quaternion(*self).axis()?;
        Some((n.z(), n.y().atan2(n.x())))
    }
}

fn quality(name: &str, set: &[UnitQuaternion], probes: &[UnitQuaternion]) -> (f64, f64) {
    let sep = min_separation(set).unwrap().to_degrees();
    let cov = covering_radius(set, probes).unwrap().to_degrees();
    println!(
        "{name} (N = {}): covering radius {cov:.2} deg, minimum separation {sep:.2} deg",
        set.len()
    );
    (cov, sep)
}

#[test]
fn super_fibonacci_and_hopf_sets_cover_well() {
    // Probes: a denser super-Fibonacci set of a coprime size, turned by a fixed rotation so it
    // does not line up with the sets under test.
    let turn = UnitQuaternion::from_wxyz([0.9, 0.3, -0.2, 0.25]).unwrap();
    let probes: Vec<UnitQuaternion> = super_fibonacci(40_009)
        .into_iter()
        .map(|q| turn * q)
        .collect();

    let (cov, sep) = quality("super-Fibonacci", &super_fibonacci(1000), &probes);
    assert!(cov < 25.0 && sep > 15.0, "{cov} {sep}");
    let (cov8, sep8) = quality("super-Fibonacci", &super_fibonacci(8000), &probes[..20_000]);
    assert!(cov8 < 12.0 && sep8 > 6.5, "{cov8} {sep8}");

    let h1 = hopf_grid(1).unwrap();
    let (hc, hs) = quality("Hopf level 1", &h1, &probes[..20_000]);
    assert!(hc < 40.0 && hs > 15.0, "{hc} {hs}");
    let h2 = hopf_grid(2).unwrap();
    let (hc2, hs2) = quality("Hopf level 2", &h2, &probes[..10_000]);
    assert!(hc2 < 20.0 && hs2 > 7.0, "{hc2} {hs2}");
    assert!(hc2 < hc && hs2 < hs, "refining the grid refines it");
}

#[test]
fn deterministic_sets_are_uniform() {
    for (name, set) in [
        ("super-Fibonacci", super_fibonacci(5000)),
        ("Hopf level 2", hopf_grid(2).unwrap()),
    ] {
        let angles: Vec<f64> = set.iter().map(|q| q.angle()).collect();
        let d = ks(angles, angle_cdf);
        let (z, phi) = axes(&set);
        let dz = ks(z, |z| (z + 1.0) / 2.0);
        let dp = ks(phi, |p| (p + std::f64::consts::PI) / std::f64::consts::TAU);
        println!("{name}: KS angle {d:.4}, axis z {dz:.4}, azimuth {dp:.4}");
        assert!(d < 0.03 && dz < 0.03 && dp < 0.03, "{name}");
    }
}

#[test]
fn hopf_levels_are_bounded() {
    assert!(hopf_grid::<f64>(7).is_err());
    assert!(min_separation::<f64>(&[]).is_err());
    assert!(covering_radius::<f64>(&[], &[UnitQuaternion::identity()]).is_err());
}

#[cfg(feature = "rand")]
mod random {
    use super::*;
    use rand::SeedableRng;
    use rand::distr::Distribution;
    use rand::rngs::StdRng;
    use rotkit::uses::sample::{RotationsNear, UniformRotation};

    // KS critical value at significance 0.001: 1.95 / sqrt(n).
    fn critical(n: usize) -> f64 {
        1.95 / (n as f64).sqrt()
    }

    #[test]
    fn uniform_rotations_pass_kolmogorov_smirnov() {
        let mut rng = StdRng::seed_from_u64(20260101);
        let n = 20_000;
        let set: Vec<UnitQuaternion> = (0..n).map(|_| UniformRotation.sample(&mut rng)).collect();
        let d = ks(set.iter().map(|q| q.angle()).collect(), angle_cdf);
        assert!(d < critical(n), "rotation angle KS {d} >= {}", critical(n));
        let (z, phi) = axes(&set);
        assert!(ks(z, |z| (z + 1.0) / 2.0) < critical(n));
        assert!(ks(phi, |p| (p + std::f64::consts::PI) / std::f64::consts::TAU) < critical(n));
        // A naive sampler (uniform angle, uniform axis) fails the same test.
        let naive: Vec<f64> = (0..n)
            .map(|i| (i as f64 + 0.5) / n as f64 * std::f64::consts::PI)
            .collect();
        assert!(ks(naive, angle_cdf) > 10.0 * critical(n));
        // Reproducible.
        let mut a = StdRng::seed_from_u64(5);
        let mut b = StdRng::seed_from_u64(5);
        let qa: UnitQuaternion = UniformRotation.sample(&mut a);
        let qb: UnitQuaternion = UniformRotation.sample(&mut b);
        assert_eq!(qa.to_wxyz(), qb.to_wxyz());
    }

    #[test]
    fn random_sets_cover_worse_than_super_fibonacci() {
        let mut rng = StdRng::seed_from_u64(3);
        let set: Vec<UnitQuaternion> = (0..1000)
            .map(|_| UniformRotation.sample(&mut rng))
            .collect();
        let probes = super_fibonacci(40_009);
        let (cov, sep) = quality("uniform random", &set, &probes);
        assert!(cov > 28.0 && sep < 5.0, "{cov} {sep}");
    }

    #[test]
    fn rotations_near_a_center_stay_within_and_are_haar_in_the_ball() {
        let mut rng = StdRng::seed_from_u64(11);
        let c = UnitQuaternion::from_wxyz([0.3, -0.5, 0.1, 0.8]).unwrap();
        let max = 0.4;
        let d = RotationsNear::new(c, max).unwrap();
        let n = 10_000;
        let angles: Vec<f64> = (0..n)
            .map(|_| {
                let q: UnitQuaternion = d.sample(&mut rng);
                c.angle_to(q)
            })
            .collect();
        assert!(angles.iter().all(|&a| a <= max + 1e-14));
        let total = max - max.sin();
        let stat = ks(angles, |t| (t - t.sin()) / total);
        assert!(stat < critical(n), "{stat}");
        assert!(RotationsNear::new(c, 0.0).is_err() && RotationsNear::new(c, f64::NAN).is_err());
    }
}
