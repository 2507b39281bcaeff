//! Finite in, finite out beyond the keyframes: `RigidSlerp` and `RigidSpline` extend their end
//! segments, where the translation grows without bound. Every `Ok` is finite; where the value
//! would leave the float range the error is `TooLarge` with the time past the end (`value`)
//! and a time up to which the value is certainly a float (`limit`), and that limit is true:
//! evaluating just inside it succeeds.

use rotkit::rigid::interpolate::{RigidPath, RigidSlerp, RigidSpline};
use rotkit::{
    Displacement3, Error, Real, Twist3, UnitQuaternion, UnitVector3, Vector3, VelocityFrame,
};

const FRAMES: [VelocityFrame; 2] = [VelocityFrame::Body, VelocityFrame::Space];

fn keys<T: Real>(size: T) -> Vec<Displacement3<T>> {
    let z = UnitVector3::z_axis();
    vec![
        Displacement3::new(
            UnitQuaternion::from_axis_angle(z, T::from_f64(0.1)),
            Vector3::new(size, T::ZERO, T::ZERO),
        ),
        Displacement3::new(
            UnitQuaternion::from_axis_angle(z, T::from_f64(0.4)),
            Vector3::new(T::ZERO, size, size * T::HALF),
        ),
        Displacement3::new(
            UnitQuaternion::from_axis_angle(z, T::from_f64(0.5)),
            Vector3::new(-size, size, T::ZERO),
        ),
    ]
}

// An `Err` must be `TooLarge` for a time past the end beyond its stated limit, and the time
// just inside that limit must evaluate to a finite value.
fn check_err<T: Real, V>(
    r: rotkit::Result<V>,
    end: T,
    dir: f64,
    finite: impl Fn(&V) -> bool,
    again: impl Fn(T) -> rotkit::Result<V>,
) -> bool {
    match r {
        Ok(v) => {
            assert!(finite(&v));
            false
        }
        Err(Error::TooLarge { value, limit, .. }) => {
            assert!(
                value > limit && limit.is_finite() && limit >= 0.0,
                "{value} {limit}"
            );
            let inside = T::from_f64(end.to_f64() + dir * limit * 0.99);
            if (inside.to_f64() - end.to_f64()).abs() <= limit {
                let v = again(inside).unwrap_or_else(|e| panic!("inside the limit {limit}: {e}"));
                assert!(finite(&v));
            }
            true
        }
        Err(e) => panic!("{e}"),
    }
}

fn sweep<T: Real>(size: T, times: &[T]) -> usize {
    let ks = keys(size);
    let n = times.len();
    let mut errs = 0;
    let slerps = [RigidPath::Screw, RigidPath::Decoupled]
        .map(|p| RigidSlerp::with_path(times, &ks, p).unwrap());
    let spline = RigidSpline::new(times, &ks).unwrap();
    for k in 0..=38 {
        let far = 10f64.powi(k * 8).min(T::MAX.to_f64() / 4.0);
        for (end, dir) in [(times[n - 1], 1.0), (times[0], -1.0)] {
            let t = T::from_f64(end.to_f64() + dir * far);
            for s in &slerps {
                let fin = |d: &Displacement3<T>| d.is_finite();
                errs += usize::from(check_err(s.displacement(t), end, dir, fin, |u| {
                    s.displacement(u)
                }));
                for f in FRAMES {
                    let fin = |x: &Twist3<T>| x.is_finite();
                    errs += usize::from(check_err(s.twist(t, f), end, dir, fin, |u| s.twist(u, f)));
                }
            }
            let fin = |d: &Displacement3<T>| d.is_finite();
            errs += usize::from(check_err(spline.displacement(t), end, dir, fin, |u| {
                spline.displacement(u)
            }));
            for f in FRAMES {
                let fin = |x: &Twist3<T>| x.is_finite();
                errs += usize::from(check_err(spline.twist(t, f), end, dir, fin, |u| {
                    spline.twist(u, f)
                }));
                // The rate has no term in the translation beyond the ends: always a float.
                assert!(spline.twist_rate(t, f).unwrap().is_finite());
                // And the body twists never grow.
                assert!(spline.twist(t, VelocityFrame::Body).is_ok());
            }
            for s in &slerps {
                assert!(s.twist(t, VelocityFrame::Body).is_ok());
            }
        }
    }
    errs
}

#[test]
fn translations_1e300_times_1e300_past_the_end_are_errors() {
    let ks = keys(1e300);
    let times = [0.0, 1.0, 2.0];
    for path in [RigidPath::Screw, RigidPath::Decoupled] {
        let s = RigidSlerp::with_path(&times, &ks, path).unwrap();
        for t in [2.0 + 1e300, -1e300] {
            match s.displacement(t) {
                Err(Error::TooLarge { value, limit, .. }) => {
                    assert!(
                        (value - 1e300).abs() <= 1e285 && limit < 1e10,
                        "{value} {limit}"
                    );
                }
                other => panic!("{path:?} {t}: {other:?}"),
            }
        }
        // Between the keyframes: Ok in both frames.
        for f in FRAMES {
            assert!(s.twist(1.5, f).unwrap().is_finite());
        }
        assert!(s.displacement(1.5).unwrap().is_finite());
    }
    let s = RigidSpline::new(&times, &ks).unwrap();
    assert!(matches!(
        s.displacement(2.0 + 1e300),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        s.twist(-1e300, VelocityFrame::Space),
        Err(Error::TooLarge { .. })
    ));
    let e = s.displacement(1e300).unwrap_err().to_string();
    assert!(
        e.contains("time past the end keyframe") && e.contains("too large"),
        "{e}"
    );
}

#[test]
fn every_ok_is_finite_and_every_limit_true_f64() {
    // Errors at 1e300 translations, none at 1e-300 (the extension stays in range up to the
    // largest time), across the whole range of times.
    assert!(sweep(1e300, &[0.0, 1.0, 2.0]) > 0);
    assert!(sweep(1.0, &[-1e-3, 0.0, 1e-3]) > 0);
    assert_eq!(sweep(1e-300, &[0.0, 1.0, 2.0]), 0);
}

#[test]
fn every_ok_is_finite_and_every_limit_true_f32() {
    assert!(sweep(1e30f32, &[0.0, 1.0, 2.0]) > 0);
    assert_eq!(sweep(1e-30f32, &[0.0, 1.0, 2.0]), 0);
}

#[test]
fn moderate_extrapolation_is_the_extended_segment() {
    // A constant twist: the curve beyond the end is the same screw motion.
    let xi = Twist3::from_array([0.0, 0.0, 1.0, 1.0, 0.0, 0.5]);
    let ks = [0.0, 1.0].map(|t| Displacement3::exp(xi * t));
    let s = RigidSlerp::new(&[0.0, 1.0], &ks).unwrap();
    let d = s.displacement(3.0).unwrap();
    assert!((d.log() - Displacement3::exp(xi * 3.0).log()).max_abs() < 1e-14);
    // A pure translation: the space twist has no term in the translation (exactly zero turn),
    // so it is Ok even where the translation itself is beyond the float range.
    let ks = [0.0, 1e300].map(|x| Displacement3::from_translation(Vector3::new(x, 0.0, 0.0)));
    for path in [RigidPath::Screw, RigidPath::Decoupled] {
        let s = RigidSlerp::with_path(&[0.0, 1.0], &ks, path).unwrap();
        assert!(s.displacement(1e300).is_err());
        let v = s.twist(1e300, VelocityFrame::Space).unwrap();
        assert_eq!(v.linear, Vector3::new(1e300, 0.0, 0.0));
    }
    let s = RigidSpline::new(&[0.0, 1.0], &ks).unwrap();
    assert_eq!(
        s.twist(1e300, VelocityFrame::Space).unwrap().linear,
        Vector3::new(1e300, 0.0, 0.0)
    );
}
