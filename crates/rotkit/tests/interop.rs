//! Optional features: serde (through serde_json), approx, mint, nalgebra and glam.
//!
//! Each section is compiled only with its feature (`cargo test -p rotkit --all-features` runs
//! them all). Conversions must keep the rotation, which is checked by comparing point images
//! with the other library's *own* rotation of the point, and must respect each library's
//! component order (glam stores `x, y, z, w`; nalgebra's constructor takes `w, i, j, k` and
//! stores `i, j, k, w`; mint has `s` and `v`).

#![allow(dead_code, unused_imports)]

use core::f64::consts::{FRAC_PI_2, PI};
use rotkit::{
    AngularVelocity, AxisAngle, Error, Matrix3, Mrp, Rotation, RotationMatrix, RotationVector,
    UnitQuaternion, UnitVector3, Vector3,
};

/// Rotations with the hard cases: identity, small angles, near and at pi, coordinate axes,
/// and a generic one; in f64.
fn rotations() -> Vec<UnitQuaternion> {
    let axes = [
        UnitVector3::x_axis(),
        UnitVector3::y_axis(),
        UnitVector3::z_axis(),
        -UnitVector3::y_axis(),
        UnitVector3::new(1.0, 2.0, 3.0).unwrap(),
        UnitVector3::new(-0.3, 1e-9, 0.7).unwrap(),
    ];
    let angles = [
        0.0,
        1e-17,
        1e-8,
        0.5,
        FRAC_PI_2,
        2.0,
        PI - 1e-9,
        PI,
        -1.0,
        4.0,
    ];
    let mut out = vec![UnitQuaternion::identity()];
    for a in axes {
        for t in angles {
            out.push(UnitQuaternion::from_axis_angle(a, t));
        }
    }
    out.push(UnitQuaternion::from_wxyz([0.5, -0.5, 0.5, 0.5]).unwrap());
    out.push(UnitQuaternion::from_wxyz([-0.1, 0.2, -0.3, 0.9]).unwrap());
    out
}

fn points() -> [Vector3; 4] {
    [
        Vector3::X,
        Vector3::new(1.0, 2.0, 3.0),
        Vector3::new(-1e3, 0.5, 1e-3),
        Vector3::new(0.0, -7.0, 2.0),
    ]
}

fn qdist(a: UnitQuaternion, b: UnitQuaternion) -> f64 {
    let (a, b) = (a.to_wxyz(), b.to_wxyz());
    let same = (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    let opposite = (0..4).map(|i| (a[i] + b[i]).abs()).fold(0.0, f64::max);
    same.min(opposite)
}

fn mdist(a: &RotationMatrix, b: &RotationMatrix) -> f64 {
    (a.matrix() - b.matrix()).max_abs()
}

const EPS: f64 = f64::EPSILON;
const EPS32: f32 = f32::EPSILON;

// ---------------------------------------------------------------------------------------------
#[cfg(feature = "serde")]
mod serde_round_trips {
    //! The shapes of docs/SERDE.md; tests/serde.rs has the 10^4-value sweeps.
    use super::*;
    use serde::{Serialize, de::DeserializeOwned};

    fn round_trip<T: Serialize + DeserializeOwned>(x: &T) -> (String, T) {
        let s = serde_json::to_string(x).expect("serialise");
        let back = serde_json::from_str(&s).unwrap_or_else(|e| panic!("deserialise {s}: {e}"));
        (s, back)
    }

    #[test]
    fn quaternions() {
        for q in rotations() {
            let (s, back): (_, UnitQuaternion) = round_trip(&q);
            // The components, named, in the stored sign, and read back bit for bit.
            let v: serde_json::Value = serde_json::from_str(&s).unwrap();
            for (k, c) in ["w", "x", "y", "z"].iter().zip(q.to_wxyz()) {
                let got = v[k].as_f64().unwrap_or_else(|| panic!("{s} lacks {k}"));
                assert_eq!(got.to_bits(), c.to_bits(), "{s}: {k}");
            }
            assert_eq!(back.to_wxyz(), q.to_wxyz(), "{s}");
            let q32: UnitQuaternion<f32> = q.cast();
            let (s, b32): (_, UnitQuaternion<f32>) = round_trip(&q32);
            assert_eq!(b32.to_wxyz(), q32.to_wxyz(), "{s}");
        }
    }

    #[test]
    fn matrices_and_other_representations() {
        for q in rotations() {
            let r = q.to_rotation_matrix();
            let (s, back): (_, RotationMatrix) = round_trip(&r);
            assert_eq!(back.to_rows(), r.to_rows(), "{s}");
            let rows: [[f64; 3]; 3] = serde_json::from_str(&s).unwrap();
            assert_eq!(rows, r.to_rows(), "{s}");

            let aa = AxisAngle::from_quaternion(q);
            let (s, back): (_, AxisAngle) = round_trip(&aa);
            assert_eq!(back, aa, "{s}");

            let rv = RotationVector::from_quaternion(q);
            assert_eq!(round_trip(&rv).1, rv);

            let m = Mrp::from_quaternion(q);
            assert_eq!(round_trip(&m).1, m);
        }
        let v = Vector3::new(1.5, -2.25, 1e-300);
        assert_eq!(round_trip(&v).1, v);
        let n = UnitVector3::new(0.0, 0.6, 0.8).unwrap();
        assert_eq!(round_trip(&n).1, n);
        let m = Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]]);
        let (s, back) = round_trip(&m);
        assert_eq!(
            (back, s.as_str()),
            (m, "[[1.0,2.0,3.0],[4.0,5.0,6.0],[7.0,8.0,10.0]]")
        );
        let w = AngularVelocity::new(Vector3::new(0.0, 0.5, -2.0));
        assert_eq!(round_trip(&w).1, w);
        let id = AxisAngle::<f64>::identity();
        let (s, back): (_, AxisAngle) = round_trip(&id);
        assert_eq!(back, id, "{s}");
    }

    #[test]
    fn nearly_unit_quaternions_are_normalised_and_others_refused() {
        // Within the default tolerance (1e-6 on |q|^2 - 1): normalised, as `from_wxyz` does.
        let q: UnitQuaternion =
            serde_json::from_str(r#"{"w":0,"x":0,"y":0.6,"z":0.8000001}"#).unwrap();
        let [w, x, y, z] = q.to_wxyz();
        assert!((w * w + x * x + y * y + z * z - 1.0).abs() <= 2.0 * EPS);
        // Beyond it: refused, where `from_wxyz` would normalise (data must say what they mean).
        let e = serde_json::from_str::<UnitQuaternion>(r#"{"w":0,"x":0,"y":3,"z":4}"#);
        let msg = e.unwrap_err().to_string();
        assert!(msg.contains("|q|^2 25 is outside"), "{msg}");
    }

    #[test]
    fn invalid_input_is_an_error() {
        let zero_q = serde_json::from_str::<UnitQuaternion>(r#"{"w":0,"x":0,"y":0,"z":0}"#);
        let msg = zero_q.unwrap_err().to_string();
        assert!(msg.contains("zero length"), "{msg}");
        assert!(serde_json::from_str::<UnitQuaternion>(r#"{"w":1,"x":0,"y":0}"#).is_err());
        assert!(
            serde_json::from_str::<UnitQuaternion>(r#"{"w":1e999,"x":0,"y":0,"z":0}"#).is_err()
        );
        assert!(
            serde_json::from_str::<UnitQuaternion<f32>>(r#"{"w":0,"x":0,"y":0,"z":0}"#).is_err()
        );

        let rows = |r: [[f64; 3]; 3]| serde_json::to_string(&r).unwrap();
        // The format is the one serialisation produces.
        let id = serde_json::to_string(&RotationMatrix::<f64>::identity()).unwrap();
        let parsed: RotationMatrix = serde_json::from_str(&id).unwrap();
        assert_eq!(parsed, RotationMatrix::identity());
        let ok: RotationMatrix =
            serde_json::from_str(&rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]))
                .unwrap();
        assert_eq!(ok * Vector3::X, Vector3::Y);
        let reflection = rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
        let msg = serde_json::from_str::<RotationMatrix>(&reflection)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("reflection"), "{msg}");
        let sheared = rows([[1.0, 0.0, 0.0], [0.1, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        let msg = serde_json::from_str::<RotationMatrix>(&sheared)
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("not a rotation") && msg.contains("columns 1 and 2"),
            "{msg}"
        );
        let singular = rows([[0.0; 3]; 3]);
        assert!(serde_json::from_str::<RotationMatrix>(&singular).is_err());

        let msg = serde_json::from_str::<UnitVector3>(r#"{"x":0,"y":0,"z":0}"#)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("zero length"), "{msg}");
        let zero_axis = r#"{"axis":{"x":0,"y":0,"z":0},"angle":1.0}"#;
        assert!(serde_json::from_str::<AxisAngle>(zero_axis).is_err());
        assert!(serde_json::from_str::<RotationVector>(r#"{"x":1,"y":2}"#).is_err());
        assert!(serde_json::from_str::<Mrp>(r#"[1,2,3,4]"#).is_err());
    }

    #[test]
    fn axis_angle_without_axis_must_have_angle_zero() {
        // `angle()` would say 1 while the rotation (no axis) is the identity.
        let r = serde_json::from_str::<AxisAngle>(r#"{"axis":null,"angle":1.0}"#);
        assert!(r.is_err(), "{r:?}");
    }
}

// ---------------------------------------------------------------------------------------------
#[cfg(feature = "approx")]
mod approx_comparisons {
    use super::*;
    use approx::{
        abs_diff_eq, abs_diff_ne, assert_relative_eq, assert_ulps_eq, relative_eq, ulps_eq,
    };

    #[test]
    fn q_and_minus_q_compare_equal() {
        for q in rotations() {
            let n = q.negated();
            assert!(abs_diff_eq!(q, n));
            assert!(relative_eq!(q, n));
            assert!(ulps_eq!(q, n));
            assert_relative_eq!(q, n);
            assert_ulps_eq!(n, q);
            let q32: UnitQuaternion<f32> = q.cast();
            assert!(abs_diff_eq!(q32, q32.negated()));
            assert!(relative_eq!(q32.negated(), q32));
            assert!(ulps_eq!(q32, q32.negated()));
        }
    }

    #[test]
    fn tolerances_are_respected() {
        let axis: UnitVector3 = UnitVector3::new(1.0, -2.0, 0.5).unwrap();
        let a = UnitQuaternion::from_axis_angle(axis, 1.0);
        let b = UnitQuaternion::from_axis_angle(axis, 1.0 + 1e-10);
        // Components differ by about 5e-11.
        assert!(abs_diff_ne!(a, b));
        assert!(!relative_eq!(a, b));
        assert!(abs_diff_eq!(a, b, epsilon = 1e-10));
        assert!(abs_diff_eq!(a, b.negated(), epsilon = 1e-10));
        assert!(relative_eq!(a, b, epsilon = 0.0, max_relative = 1e-9));
        assert!(relative_eq!(
            a.negated(),
            b,
            epsilon = 0.0,
            max_relative = 1e-9
        ));
        assert!(!abs_diff_eq!(a, b, epsilon = 1e-12));
        // Different rotations are different whatever the sign.
        let c = UnitQuaternion::from_axis_angle(axis, 1.5);
        assert!(!abs_diff_eq!(a, c, epsilon = 1e-3));
        assert!(!abs_diff_eq!(a, c.negated(), epsilon = 1e-3));
        // One ulp apart is ulps-equal.
        let w = a.w();
        let next = UnitQuaternion::from_wxyz_unchecked([
            f64::from_bits(w.to_bits() + 1),
            a.x(),
            a.y(),
            a.z(),
        ]);
        assert!(ulps_eq!(a, next));
        assert!(ulps_eq!(a.negated(), next));
        assert!(!ulps_eq!(a, next, epsilon = 0.0, max_ulps = 0));
    }
}

// ---------------------------------------------------------------------------------------------
#[cfg(feature = "mint")]
mod mint_conversions {
    use super::*;

    #[test]
    fn quaternions_keep_scalar_and_vector_parts() {
        for q in rotations() {
            let m: mint::Quaternion<f64> = q.into();
            assert_eq!(m.s, q.w());
            assert_eq!([m.v.x, m.v.y, m.v.z], [q.x(), q.y(), q.z()]);
            let back = UnitQuaternion::try_from(m).unwrap();
            assert!((0..4).all(|i| (back.to_wxyz()[i] - q.to_wxyz()[i]).abs() <= EPS));
            let m32: mint::Quaternion<f32> = q.cast::<f32>().into();
            assert!(UnitQuaternion::try_from(m32).is_ok());
        }
        let zero = mint::Quaternion {
            s: 0.0,
            v: mint::Vector3 {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
        };
        assert_eq!(
            UnitQuaternion::try_from(zero),
            Err(Error::ZeroNorm { what: "quaternion" })
        );
        let nan = mint::Quaternion {
            s: 1.0,
            v: mint::Vector3 {
                x: f64::NAN,
                y: 0.0,
                z: 0.0,
            },
        };
        assert_eq!(
            UnitQuaternion::try_from(nan),
            Err(Error::NotFinite { what: "quaternion" })
        );
        // Scalar part is `s`: s = 0, v = x is the half turn about x.
        let half_x = mint::Quaternion {
            s: 0.0,
            v: mint::Vector3 {
                x: 2.0,
                y: 0.0,
                z: 0.0,
            },
        };
        assert_eq!(
            UnitQuaternion::try_from(half_x).unwrap().to_wxyz(),
            [0.0, 1.0, 0.0, 0.0]
        );
    }

    #[test]
    fn vectors_and_matrices() {
        let v = Vector3::new(1.0, -2.0, 3.5);
        let m: mint::Vector3<f64> = v.into();
        assert_eq!([m.x, m.y, m.z], [1.0, -2.0, 3.5]);
        assert_eq!(Vector3::from(m), v);
        for q in rotations() {
            let r = q.to_rotation_matrix();
            let c: mint::ColumnMatrix3<f64> = r.into();
            // Column x is the image of the x axis.
            let img = r * Vector3::X;
            assert_eq!([c.x.x, c.x.y, c.x.z], img.to_array());
            assert_eq!([c.z.x, c.z.y, c.z.z], (r * Vector3::Z).to_array());
            let back = RotationMatrix::try_from(c).unwrap();
            assert!(mdist(&back, &r) <= 4.0 * EPS);
        }
        let reflection = mint::ColumnMatrix3 {
            x: mint::Vector3 {
                x: 1.0,
                y: 0.0,
                z: 0.0,
            },
            y: mint::Vector3 {
                x: 0.0,
                y: -1.0,
                z: 0.0,
            },
            z: mint::Vector3 {
                x: 0.0,
                y: 0.0,
                z: 1.0,
            },
        };
        assert_eq!(
            RotationMatrix::try_from(reflection),
            Err(Error::Reflection { determinant: -1.0 })
        );
    }
}

// ---------------------------------------------------------------------------------------------
#[cfg(feature = "nalgebra")]
mod nalgebra_conversions {
    use super::*;
    use nalgebra as na;

    fn na_vec(v: Vector3) -> na::Vector3<f64> {
        na::Vector3::new(v.x, v.y, v.z)
    }

    #[test]
    fn quaternions_keep_the_rotation_and_the_order() {
        for q in rotations() {
            let nq: na::UnitQuaternion<f64> = q.into();
            // nalgebra names w, i, j, k and stores them as [i, j, k, w].
            assert_eq!([nq.w, nq.i, nq.j, nq.k], q.to_wxyz());
            let c = nq.quaternion().coords;
            assert_eq!([c[0], c[1], c[2], c[3]], q.to_xyzw());
            for p in points() {
                let theirs = nq * na_vec(p);
                let ours = q * p;
                let d = (Vector3::from(theirs) - ours).norm() / p.norm();
                assert!(d <= 8.0 * EPS, "{q:?} on {p:?}: {d:e}");
            }
            let back = UnitQuaternion::try_from(nq).unwrap();
            assert!((0..4).all(|i| (back.to_wxyz()[i] - q.to_wxyz()[i]).abs() <= EPS));
            // The matrices agree, entry by entry (nalgebra indexes (row, column)).
            let nr: na::Rotation3<f64> = q.to_rotation_matrix().into();
            let theirs = nq.to_rotation_matrix();
            for i in 0..3 {
                for j in 0..3 {
                    assert_eq!(nr.matrix()[(i, j)], q.to_rotation_matrix().get(i, j));
                    assert!((theirs.matrix()[(i, j)] - nr.matrix()[(i, j)]).abs() <= 4.0 * EPS);
                }
            }
            let r = RotationMatrix::try_from(theirs).unwrap();
            assert!(mdist(&r, &q.to_rotation_matrix()) <= 4.0 * EPS);
            for p in points() {
                let d = (Vector3::from(nr * na_vec(p)) - r * p).norm() / p.norm();
                assert!(d <= 8.0 * EPS);
            }
        }
    }

    #[test]
    fn constructors_and_composition_agree() {
        let axis: UnitVector3 = UnitVector3::new(1.0, -2.0, 0.5).unwrap();
        let na_axis = na::Unit::new_normalize(na_vec(axis.into_inner()));
        for t in [0.0, 1e-9, 0.7, PI - 1e-9, PI, 5.0] {
            let theirs =
                UnitQuaternion::try_from(na::UnitQuaternion::from_axis_angle(&na_axis, t)).unwrap();
            let ours = UnitQuaternion::from_axis_angle(axis, t);
            assert!(qdist(theirs, ours) <= 4.0 * EPS, "{t}");
        }
        // Quaternion::new takes w first: (0, 1, 0, 0) is the half turn about x.
        let half_x = na::UnitQuaternion::from_quaternion(na::Quaternion::new(0.0, 1.0, 0.0, 0.0));
        assert_eq!(
            UnitQuaternion::try_from(half_x).unwrap().to_wxyz(),
            [0.0, 1.0, 0.0, 0.0]
        );
        // Both libraries compose `a * b` as "b first".
        let rs = rotations();
        for (a, b) in rs.iter().zip(rs.iter().rev()) {
            let (na_a, na_b): (na::UnitQuaternion<f64>, na::UnitQuaternion<f64>) =
                ((*a).into(), (*b).into());
            let theirs = UnitQuaternion::try_from(na_a * na_b).unwrap();
            assert!(qdist(theirs, *a * *b) <= 4.0 * EPS);
        }
        let v = Vector3::new(1.0, 2.0, 3.0);
        assert_eq!(Vector3::from(na::Vector3::from(v)), v);
    }

    #[test]
    fn f32_too() {
        for q in rotations() {
            let q: UnitQuaternion<f32> = q.cast();
            let nq: na::UnitQuaternion<f32> = q.into();
            assert_eq!([nq.w, nq.i, nq.j, nq.k], q.to_wxyz());
            let p = Vector3::new(1.0f32, -2.0, 0.5);
            let theirs = nq * na::Vector3::new(p.x, p.y, p.z);
            let d = (Vector3::from(theirs) - q * p).norm() / p.norm();
            assert!(d <= 8.0 * EPS32);
            let nr: na::Rotation3<f32> = q.to_rotation_matrix().into();
            // Checked and projected onto the nearest rotation, as `from_rows` does.
            let (back, orig) = (
                RotationMatrix::<f32>::try_from(nr).unwrap().to_rows(),
                q.to_rotation_matrix().to_rows(),
            );
            assert!((0..9).all(|k| (back[k / 3][k % 3] - orig[k / 3][k % 3]).abs() <= 2.0 * EPS32));
        }
    }

    // A NaN quaternion used to come back as the identity (a plausible wrong rotation).
    #[test]
    fn non_finite_or_non_rotation_values_are_errors_not_guesses() {
        let nan = na::UnitQuaternion::new_unchecked(na::Quaternion::new(f64::NAN, 0.0, 0.0, 0.0));
        assert_eq!(
            UnitQuaternion::try_from(nan),
            Err(Error::NotFinite { what: "quaternion" })
        );
        let zero = na::UnitQuaternion::new_unchecked(na::Quaternion::new(0.0, 0.0, 0.0, 0.0));
        assert!(matches!(
            UnitQuaternion::try_from(zero),
            Err(Error::ZeroNorm { .. })
        ));
        // A slightly long quaternion is renormalised (nalgebra's own arithmetic drifts).
        let long =
            na::UnitQuaternion::new_unchecked(na::Quaternion::new(1.0 + 1e-9, 0.0, 0.0, 0.0));
        assert_eq!(
            UnitQuaternion::try_from(long).unwrap(),
            UnitQuaternion::IDENTITY
        );
        let scaled = na::Rotation3::from_matrix_unchecked(na::Matrix3::identity() * 2.0);
        assert!(matches!(
            RotationMatrix::try_from(scaled),
            Err(Error::NotOrthonormal { .. })
        ));
        let nan_r = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_element(f64::NAN));
        assert!(matches!(
            RotationMatrix::try_from(nan_r),
            Err(Error::NotFinite { .. })
        ));
    }
}

// ---------------------------------------------------------------------------------------------
#[cfg(feature = "glam")]
mod glam_conversions {
    use super::*;
    use glam::{DMat3, DQuat, DVec3, Mat3, Quat, Vec3};

    fn g(v: Vector3) -> DVec3 {
        DVec3::new(v.x, v.y, v.z)
    }

    #[test]
    fn quaternions_keep_the_rotation_and_the_order() {
        for q in rotations() {
            let gq: DQuat = q.into();
            // glam is scalar-last.
            assert_eq!(gq.to_array(), q.to_xyzw());
            assert_eq!([gq.w, gq.x, gq.y, gq.z], q.to_wxyz());
            for p in points() {
                let theirs = gq * g(p);
                let d = (Vector3::from(theirs) - q * p).norm() / p.norm();
                assert!(d <= 8.0 * EPS, "{q:?} on {p:?}: {d:e}");
                let theirs = gq.mul_vec3(g(p));
                assert!((Vector3::from(theirs) - q * p).norm() / p.norm() <= 8.0 * EPS);
            }
            let back = UnitQuaternion::try_from(gq).unwrap();
            assert!((0..4).all(|i| (back.to_wxyz()[i] - q.to_wxyz()[i]).abs() <= EPS));
        }
    }

    #[test]
    fn matrices_keep_the_rotation_and_the_order() {
        for q in rotations() {
            let r = q.to_rotation_matrix();
            let gm: DMat3 = r.into();
            // glam is column-major: its columns are ours.
            assert_eq!(gm.to_cols_array_2d(), r.to_cols());
            assert_eq!(Vector3::from(gm.x_axis), r * Vector3::X);
            for p in points() {
                let d = (Vector3::from(gm * g(p)) - r * p).norm() / p.norm();
                assert!(d <= 8.0 * EPS);
            }
            // glam's own quaternion-to-matrix agrees, and comes back as a rotation.
            let theirs = DMat3::from_quat(q.into());
            let back = RotationMatrix::try_from(theirs).unwrap();
            assert!(mdist(&back, &r) <= 4.0 * EPS);
        }
        let reflection = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        assert_eq!(
            RotationMatrix::try_from(reflection),
            Err(Error::Reflection { determinant: -1.0 })
        );
        let scaled = DMat3::from_diagonal(DVec3::new(1.0, 1.01, 1.0));
        assert!(matches!(
            RotationMatrix::try_from(scaled),
            Err(Error::NotOrthonormal { .. })
        ));
        let nan = DMat3::from_diagonal(DVec3::new(1.0, f64::NAN, 1.0));
        assert_eq!(
            RotationMatrix::try_from(nan),
            Err(Error::NotFinite { what: "matrix" })
        );
    }

    #[test]
    fn constructors_and_composition_agree() {
        let axis: UnitVector3 = UnitVector3::new(1.0, -2.0, 0.5).unwrap();
        for t in [0.0, 1e-9, 0.7, PI - 1e-9, PI, 5.0] {
            let theirs =
                UnitQuaternion::try_from(DQuat::from_axis_angle(g(axis.into_inner()), t)).unwrap();
            let ours = UnitQuaternion::from_axis_angle(axis, t);
            assert!(qdist(theirs, ours) <= 4.0 * EPS, "{t}");
        }
        // from_xyzw(1, 0, 0, 0) is the half turn about x.
        let half_x = UnitQuaternion::try_from(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0)).unwrap();
        assert_eq!(half_x.to_wxyz(), [0.0, 1.0, 0.0, 0.0]);
        let rs = rotations();
        for (a, b) in rs.iter().zip(rs.iter().rev()) {
            let (ga, gb): (DQuat, DQuat) = ((*a).into(), (*b).into());
            let theirs = UnitQuaternion::try_from(ga * gb).unwrap();
            assert!(qdist(theirs, *a * *b) <= 4.0 * EPS);
        }
        // glam does not enforce unit length: a non-unit DQuat is normalised, zero and NaN refused.
        let q = UnitQuaternion::try_from(DQuat::from_xyzw(0.0, 3.0, 0.0, 4.0)).unwrap();
        assert_eq!(q.to_wxyz(), [0.8, 0.0, 0.6, 0.0]);
        assert_eq!(
            UnitQuaternion::try_from(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
            Err(Error::ZeroNorm { what: "quaternion" })
        );
        assert_eq!(
            UnitQuaternion::try_from(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)),
            Err(Error::NotFinite { what: "quaternion" })
        );
        let v = Vector3::new(1.0, 2.0, 3.0);
        assert_eq!(Vector3::from(DVec3::from(v)), v);
    }

    #[test]
    fn f32_too() {
        for q in rotations() {
            let q: UnitQuaternion<f32> = q.cast();
            let gq: Quat = q.into();
            assert_eq!(gq.to_array(), q.to_xyzw());
            let p = Vector3::new(1.0f32, -2.0, 0.5);
            let theirs = gq * Vec3::new(p.x, p.y, p.z);
            let d = (Vector3::from(theirs) - q * p).norm() / p.norm();
            assert!(d <= 8.0 * EPS32);
            let gm: Mat3 = q.to_rotation_matrix().into();
            assert_eq!(gm.to_cols_array_2d(), q.to_rotation_matrix().to_cols());
            let back = RotationMatrix::try_from(Mat3::from_quat(gq)).unwrap();
            let d = (back.matrix() - q.to_rotation_matrix().matrix()).max_abs();
            assert!(d <= 8.0 * EPS32);
            assert!(UnitQuaternion::try_from(gq).is_ok());
        }
    }
}
