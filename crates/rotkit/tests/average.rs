//! Averaging: chordal mean, geodesic mean, L1 median.

mod common;
use common::Rng;

use rotkit::uses::average::{chordal_mean, geodesic_mean, median};
use rotkit::{Error, UnitQuaternion, UnitVector3};

type Mean = fn(&[UnitQuaternion], Option<&[f64]>) -> rotkit::Result<UnitQuaternion>;
const METHODS: [(&str, Mean); 3] = [
    ("chordal", chordal_mean),
    ("geodesic", geodesic_mean),
    ("median", median),
];

#[test]
fn symmetric_sets_have_the_known_mean() {
    let mut rng = Rng(1);
    for _ in 0..50 {
        let c = rng.quaternion();
        let mut qs = Vec::new();
        for _ in 0..4 {
            let d = rng.small(1.0);
            qs.push(c * d);
            qs.push(c * d.inverse());
        }
        for (name, f) in METHODS {
            let m = f(&qs, None).unwrap();
            assert!(m.angle_to(c) < 1e-13, "{name}: {}", m.angle_to(c));
        }
    }
}

#[test]
fn methods_agree_on_tight_clusters_and_ignore_signs() {
    let mut rng = Rng(2);
    for _ in 0..30 {
        let c = rng.quaternion();
        let qs: Vec<UnitQuaternion> = (0..20).map(|_| c * rng.small(1e-3)).collect();
        let a = chordal_mean(&qs, None).unwrap();
        let b = geodesic_mean(&qs, None).unwrap();
        assert!(a.angle_to(b) < 1e-9, "{}", a.angle_to(b));
        // The median is a different point; it is checked to a few eps against a 192-bit
        // reference, with and without outliers, in tests/weights.rs.
        let flipped: Vec<UnitQuaternion> = qs
            .iter()
            .enumerate()
            .map(|(i, q)| if i % 2 == 0 { q.negated() } else { *q })
            .collect();
        for (name, f) in METHODS {
            assert!(
                f(&flipped, None).unwrap().angle_to(f(&qs, None).unwrap()) < 1e-13,
                "{name}"
            );
        }
    }
}

#[test]
fn invariant_under_left_and_right_multiplication() {
    let mut rng = Rng(3);
    for _ in 0..20 {
        let c = rng.quaternion();
        let qs: Vec<UnitQuaternion> = (0..10).map(|_| c * rng.small(0.8)).collect();
        let w: Vec<f64> = (0..10).map(|_| rng.range(0.1, 2.0)).collect();
        let (g, h) = (rng.quaternion(), rng.quaternion());
        let moved: Vec<UnitQuaternion> = qs.iter().map(|q| g * *q * h).collect();
        for (name, f) in METHODS {
            let m = f(&qs, Some(&w)).unwrap();
            let mm = f(&moved, Some(&w)).unwrap();
            assert!(
                mm.angle_to(g * m * h) < 1e-12,
                "{name}: {}",
                mm.angle_to(g * m * h)
            );
        }
    }
}

#[test]
fn median_ignores_forty_percent_outliers_where_the_means_do_not() {
    let mut rng = Rng(4);
    let c = rng.quaternion();
    let mut qs: Vec<UnitQuaternion> = (0..30).map(|_| c * rng.small(0.02)).collect();
    for _ in 0..20 {
        // 40%: scattered far away on one side.
        qs.push(c * UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), rng.range(1.5, 2.5)));
    }
    let m = median(&qs, None).unwrap();
    let g = geodesic_mean(&qs, None).unwrap();
    let ch = chordal_mean(&qs, None).unwrap();
    assert!(m.angle_to(c) < 0.03, "median is off by {}", m.angle_to(c));
    assert!(
        g.angle_to(c) > 0.5 && ch.angle_to(c) > 0.5,
        "means: {} {}",
        g.angle_to(c),
        ch.angle_to(c)
    );
}

#[test]
fn weights_are_respected() {
    let z: UnitVector3 = UnitVector3::z_axis();
    let qs = [
        UnitQuaternion::from_axis_angle(z, 0.0),
        UnitQuaternion::from_axis_angle(z, 1.0),
    ];
    let m = geodesic_mean(&qs, Some(&[1.0, 3.0])).unwrap();
    assert!((m.angle() - 0.75).abs() < 1e-15);
    let m = chordal_mean(&qs, Some(&[0.0, 2.0])).unwrap();
    assert!((m.angle() - 1.0).abs() < 1e-15);
}

#[test]
fn errors_say_what_is_wrong() {
    let q = UnitQuaternion::<f64>::identity();
    let half_x = UnitQuaternion::from_axis_angle(UnitVector3::x_axis(), std::f64::consts::PI);
    for (name, f) in METHODS {
        assert!(
            matches!(f(&[], None), Err(Error::EmptyInput { .. })),
            "{name}"
        );
        assert_eq!(
            f(&[q, q], Some(&[0.0, 0.0])).unwrap_err(),
            Error::ZeroTotalWeight,
            "{name}"
        );
        assert!(
            matches!(
                f(&[q, q], Some(&[1.0, -1.0])),
                Err(Error::BadWeight { index: 1, .. })
            ),
            "{name}"
        );
        assert!(
            matches!(
                f(&[q, q], Some(&[1.0, f64::NAN])),
                Err(Error::BadWeight { index: 1, .. })
            ),
            "{name}"
        );
        for bad in [f64::INFINITY, f64::NEG_INFINITY, -0.5] {
            let e = f(&[q, q, q], Some(&[1.0, 1.0, bad]));
            assert!(
                matches!(e, Err(Error::BadWeight { index: 2, weight }) if weight == bad),
                "{name}: {e:?}"
            );
        }
        assert!(
            matches!(f(&[q, q], Some(&[1.0])), Err(Error::WrongLength { .. })),
            "{name}"
        );
        let e = f(&[q, half_x], None).unwrap_err();
        assert!(matches!(e, Error::MeanNotUnique { .. }), "{name}: {e}");
        assert!(e.to_string().contains("add data"), "{e}");
    }
}
