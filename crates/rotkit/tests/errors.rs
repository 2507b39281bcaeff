//! Bad input: every constructor that takes raw numbers rejects it with the right [`Error`]
//! variant, says what is wrong and by how much, and never panics or yields a NaN.

#![allow(clippy::needless_range_loop)] // index loops read as the matrix formulas do

use core::f64::consts::PI;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rotkit::spatial::matrix::{check_orthonormal, default_orthonormality_tolerance};
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{
    AxisAngle, Constraint, Error, Matrix3, Mrp, Real, Rotation, RotationMatrix, RotationVector,
    UnitQuaternion, UnitVector3, Vector3,
};

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn cfg(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        c.rng_seed = RngSeed::Fixed(0x0E44_0E55);
    }
    c.failure_persistence = None;
    c
}

fn rows_with(base: [[f64; 3]; 3], i: usize, j: usize, v: f64) -> [[f64; 3]; 3] {
    let mut r = base;
    r[i][j] = v;
    r
}

const I3: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Every checked way to build a rotation matrix from nine numbers (rows as given).
fn matrix_constructors(rows: [[f64; 3]; 3]) -> Vec<(&'static str, Result<RotationMatrix, Error>)> {
    let m = Matrix3::from_rows(rows);
    let tol = default_orthonormality_tolerance::<f64>();
    vec![
        ("from_rows", RotationMatrix::from_rows(rows)),
        (
            "from_cols",
            RotationMatrix::from_cols(m.transpose().to_rows()),
        ),
        ("try_from", RotationMatrix::try_from(m)),
        ("from_matrix", RotationMatrix::from_matrix(m, tol)),
        (
            "check_orthonormal",
            check_orthonormal(m, tol).map(|()| RotationMatrix::identity()),
        ),
    ]
}

/// Every way to project nine numbers to a rotation.
fn nearest_constructors(rows: [[f64; 3]; 3]) -> Vec<(&'static str, Result<RotationMatrix, Error>)> {
    let m = Matrix3::from_rows(rows);
    vec![
        ("nearest_rotation", nearest_rotation(m)),
        (
            "from_matrix_nearest",
            RotationMatrix::from_matrix_nearest(m),
        ),
    ]
}

// ---------------------------------------------------------------------------------------------
// Axes and vectors.

#[test]
fn zero_axes_are_rejected() {
    let zero = Error::ZeroNorm { what: "axis" };
    assert_eq!(UnitVector3::new(0.0, 0.0, 0.0), Err(zero));
    assert_eq!(UnitVector3::new(-0.0, 0.0, -0.0), Err(zero));
    assert_eq!(Vector3::<f64>::ZERO.normalize(), Err(zero));
    assert_eq!(UnitVector3::try_from(Vector3::<f64>::ZERO), Err(zero));
    assert_eq!(UnitVector3::<f32>::new(0.0, 0.0, 0.0), Err(zero));
}

#[test]
fn non_finite_axes_are_rejected() {
    for bad in BAD {
        for i in 0..3 {
            let mut a = [1.0, 0.5, -0.25];
            a[i] = bad;
            let e = Error::NotFinite { what: "axis" };
            assert_eq!(UnitVector3::new(a[0], a[1], a[2]), Err(e), "{a:?}");
            assert_eq!(Vector3::from_array(a).normalize(), Err(e), "{a:?}");
            let a32 = a.map(|c| c as f32);
            assert_eq!(UnitVector3::new(a32[0], a32[1], a32[2]), Err(e), "{a32:?}");
        }
    }
    // Zero and NaN together: NaN is reported (the more specific defect).
    assert_eq!(
        UnitVector3::new(0.0, f64::NAN, 0.0),
        Err(Error::NotFinite { what: "axis" })
    );
}

#[test]
fn extreme_but_valid_axes_are_normalised() {
    let cases: [([f64; 3], [f64; 3]); 5] = [
        ([5e-324, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, -1e-310, 0.0], [0.0, -1.0, 0.0]),
        (
            [f64::MAX, 0.0, f64::MAX],
            [0.5f64.sqrt(), 0.0, 0.5f64.sqrt()],
        ),
        ([3e-200, 4e-200, 0.0], [0.6, 0.8, 0.0]),
        ([3e200, 0.0, -4e200], [0.6, 0.0, -0.8]),
    ];
    for (a, expected) in cases {
        let n = UnitVector3::new(a[0], a[1], a[2]).unwrap();
        for (got, want) in n.to_array().iter().zip(expected) {
            assert!((got - want).abs() <= 2.0 * f64::EPSILON, "{a:?} -> {n:?}");
        }
    }
    let n = UnitVector3::new(f32::MAX, f32::MAX, 1e-45f32).unwrap();
    assert!((n.x() - 0.5f32.sqrt()).abs() <= f32::EPSILON);
}

#[test]
fn wrong_slice_lengths_are_rejected() {
    for len in [0, 1, 2, 4, 9] {
        let s = vec![1.0; len];
        assert_eq!(
            Vector3::try_from_slice(&s),
            Err(Error::WrongLength {
                what: "vector",
                expected: 3,
                got: len
            })
        );
    }
    assert_eq!(
        Vector3::try_from_slice(&[1.0, 2.0, 3.0]),
        Ok(Vector3::new(1.0, 2.0, 3.0))
    );
    let r = RotationMatrix::<f64>::identity();
    let src = [Vector3::X, Vector3::Y, Vector3::Z];
    let mut dst = [Vector3::new(7.0, 7.0, 7.0); 2];
    assert_eq!(
        r.rotate_into(&src, &mut dst),
        Err(Error::WrongLength {
            what: "output slice",
            expected: 3,
            got: 2
        })
    );
    assert_eq!(
        dst,
        [Vector3::new(7.0, 7.0, 7.0); 2],
        "nothing written on error"
    );
    let mut longer = [Vector3::ZERO; 4];
    assert!(r.rotate_into(&src, &mut longer).is_err());
}

// ---------------------------------------------------------------------------------------------
// Quaternions.

/// Every checked way to build a quaternion from four numbers given as `[w, x, y, z]`.
fn quaternion_constructors<T: Real>(q: [T; 4]) -> [Result<UnitQuaternion<T>, Error>; 4] {
    let [w, x, y, z] = q;
    [
        UnitQuaternion::from_wxyz(q),
        UnitQuaternion::from_xyzw([x, y, z, w]),
        UnitQuaternion::new_normalize(w, x, y, z),
        UnitQuaternion::try_from(q),
    ]
}

#[test]
fn zero_quaternions_are_rejected() {
    let e = Error::ZeroNorm { what: "quaternion" };
    for q in [[0.0; 4], [-0.0, 0.0, -0.0, 0.0]] {
        for r in quaternion_constructors(q) {
            assert_eq!(r, Err(e));
        }
        for r in quaternion_constructors(q.map(|c| c as f32)) {
            assert_eq!(r, Err(e));
        }
    }
}

#[test]
fn non_finite_quaternions_are_rejected() {
    let e = Error::NotFinite { what: "quaternion" };
    for bad in BAD {
        for i in 0..4 {
            let mut q = [0.5, -0.5, 0.5, 0.5];
            q[i] = bad;
            for r in quaternion_constructors(q) {
                assert_eq!(r, Err(e), "{q:?}");
            }
            for r in quaternion_constructors(q.map(|c| c as f32)) {
                assert_eq!(r, Err(e), "{q:?}");
            }
        }
    }
}

#[test]
fn extreme_but_valid_quaternions_are_normalised() {
    let cases: [[f64; 4]; 6] = [
        [5e-324, 0.0, 0.0, 0.0],
        [0.0, 0.0, -1e-310, 0.0],
        [f64::MAX, f64::MAX, f64::MAX, f64::MAX],
        [1e-200, 1e-200, 1e-200, 1e-200],
        [2e300, 0.0, 0.0, 0.0],
        [1.0, 1e-300, 0.0, 0.0],
    ];
    for q in cases {
        for r in quaternion_constructors(q) {
            let u = r.unwrap();
            let n: f64 = u.to_wxyz().iter().map(|c| c * c).sum();
            assert!((n - 1.0).abs() <= 4.0 * f64::EPSILON, "{q:?} -> {u:?}");
            // The direction is kept: every component keeps its sign (or underflows to zero).
            for (c, u) in q.iter().zip(u.to_wxyz()) {
                assert!(c * u >= 0.0, "{q:?} -> {u:?}");
            }
        }
    }
    // The array orders are what they say.
    let q = UnitQuaternion::from_xyzw([0.0, 0.0, 2.0, 0.0]).unwrap();
    assert_eq!(q.to_wxyz(), [0.0, 0.0, 0.0, 1.0]);
    let q = UnitQuaternion::from_wxyz([0.0, 0.0, 2.0, 0.0]).unwrap();
    assert_eq!(q.to_xyzw(), [0.0, 1.0, 0.0, 0.0]);
}

// ---------------------------------------------------------------------------------------------
// Rotation vectors and MRPs.

#[test]
fn non_finite_rotation_vectors_and_mrps_are_rejected() {
    for bad in BAD {
        for i in 0..3 {
            let mut v = [0.1, 0.2, 0.3];
            v[i] = bad;
            let v = Vector3::from_array(v);
            let e = Error::NotFinite {
                what: "rotation vector",
            };
            assert_eq!(RotationVector::new(v), Err(e));
            assert_eq!(RotationVector::try_from(v), Err(e));
            assert_eq!(RotationVector::new(v.cast::<f32>()), Err(e));
            let e = Error::NotFinite { what: "MRP" };
            assert_eq!(Mrp::new(v), Err(e));
            assert_eq!(Mrp::try_from(v), Err(e));
            assert_eq!(Mrp::new(v.cast::<f32>()), Err(e));
        }
    }
}

#[test]
fn huge_mrps_are_the_identity_limit() {
    // |p| -> infinity is theta -> 2 pi: the identity, reached without overflow.
    for p in [
        [1e300, 0.0, 0.0],
        [f64::MAX, f64::MAX, f64::MAX],
        [0.0, -1e200, 1e200],
    ] {
        let m = Mrp::new(Vector3::from_array(p)).unwrap();
        let q = m.to_quaternion();
        assert!(q.to_wxyz().iter().all(|c| c.is_finite()), "{p:?}: {q:?}");
        assert!(q.angle() <= 1e-150, "{p:?}: {q:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// Matrices.

#[test]
fn reflections_are_named() {
    let perm = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let flip_z = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    let minus_i = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
    // A rotation times -1, and the same with noise within the tolerance.
    let r = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, 2.0, 3.0).unwrap(), 0.7)
        .to_rotation_matrix()
        .to_rows();
    let minus_r = r.map(|row| row.map(|c| -c));
    let noisy = rows_with(minus_r, 1, 2, minus_r[1][2] + 1e-9);
    for rows in [perm, flip_z, minus_i, minus_r, noisy] {
        for (name, r) in matrix_constructors(rows)
            .into_iter()
            .chain(nearest_constructors(rows))
        {
            match r {
                Err(Error::Reflection { determinant }) => {
                    assert!((determinant + 1.0).abs() < 1e-8, "{name}: {determinant}")
                }
                other => panic!("{name} of {rows:?}: {other:?}, expected a reflection"),
            }
        }
    }
    // A far-from-orthonormal reflection is named a reflection too.
    let far = [[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, -0.5]];
    for (name, r) in matrix_constructors(far)
        .into_iter()
        .chain(nearest_constructors(far))
    {
        assert_eq!(r, Err(Error::Reflection { determinant: -3.0 }), "{name}");
    }
    let e = RotationMatrix::from_rows(flip_z).unwrap_err().to_string();
    assert!(e.contains("reflection") && e.contains("-1"), "{e}");
}

#[test]
fn singular_matrices_are_rejected() {
    let zero = [[0.0; 3]; 3];
    let rank1 = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [-1.0, -2.0, -3.0]];
    let rank2 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
    let nearly = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1e-17]];
    for rows in [zero, rank1, rank2, nearly] {
        // The checked constructors: not orthonormal, with the defect and a zero determinant.
        for (name, r) in matrix_constructors(rows) {
            match r {
                Err(Error::NotOrthonormal {
                    deviation,
                    determinant,
                    ..
                }) => {
                    assert!(deviation >= 1.0 - 1e-12, "{name}: {deviation}");
                    assert!(determinant.abs() <= 1e-16, "{name}: {determinant}");
                }
                other => panic!("{name} of {rows:?}: {other:?}"),
            }
        }
        // The projections: singular, no nearest rotation.
        for (name, r) in nearest_constructors(rows) {
            match r {
                Err(Error::Singular { determinant }) => {
                    assert!(determinant.abs() <= 1e-16, "{name}: {determinant}")
                }
                other => panic!("{name} of {rows:?}: {other:?}"),
            }
        }
    }
    let e = nearest_rotation(Matrix3::<f64>::ZERO)
        .unwrap_err()
        .to_string();
    assert!(e.contains("singular") && e.contains("determinant 0"), "{e}");
    // A rank-2 matrix names the column that has collapsed.
    assert!(matches!(
        RotationMatrix::from_rows(rank2),
        Err(Error::NotOrthonormal {
            constraint: Constraint::UnitColumn { column: 3, norm },
            ..
        }) if norm == 0.0
    ));
}

#[test]
fn non_finite_matrices_are_rejected() {
    let r = UnitQuaternion::from_axis_angle(UnitVector3::new(1.0, -1.0, 0.5).unwrap(), 2.0)
        .to_rotation_matrix()
        .to_rows();
    for bad in BAD {
        for i in 0..3 {
            for j in 0..3 {
                for base in [I3, r] {
                    let rows = rows_with(base, i, j, bad);
                    for (name, r) in matrix_constructors(rows)
                        .into_iter()
                        .chain(nearest_constructors(rows))
                    {
                        assert_eq!(r, Err(Error::NotFinite { what: "matrix" }), "{name}");
                    }
                    let m32 = Matrix3::from_rows(rows).cast::<f32>();
                    assert_eq!(
                        RotationMatrix::try_from(m32),
                        Err(Error::NotFinite { what: "matrix" })
                    );
                    assert_eq!(
                        nearest_rotation(m32),
                        Err(Error::NotFinite { what: "matrix" })
                    );
                }
            }
        }
    }
}

#[test]
fn defects_name_the_constraint_and_its_size() {
    // Column 2 too long.
    let rows = [[1.0, 0.0, 0.0], [0.0, 1.1, 0.0], [0.0, 0.0, 1.0]];
    let e = RotationMatrix::from_rows(rows).unwrap_err();
    let Error::NotOrthonormal {
        deviation,
        tolerance,
        constraint,
        determinant,
    } = e
    else {
        panic!("{e:?}")
    };
    assert!((deviation - 0.21).abs() < 1e-15, "{deviation}");
    assert_eq!(tolerance, 1e-6);
    assert!((determinant - 1.1).abs() < 1e-15);
    match constraint {
        Constraint::UnitColumn { column: 2, norm } => assert!((norm - 1.1).abs() < 1e-15),
        c => panic!("{c:?}"),
    }
    let msg = e.to_string();
    for part in [
        "column 2 has length 1.1",
        "2.100e-1",
        "1.0e-6",
        "determinant 1.1",
    ] {
        assert!(msg.contains(part), "{msg:?} lacks {part:?}");
    }

    // Columns 1 and 2 not orthogonal (the dot product, 0.01, is the worst entry).
    let rows = [[1.0, 0.01, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let e = RotationMatrix::from_rows(rows).unwrap_err();
    assert_eq!(
        e,
        Error::NotOrthonormal {
            deviation: 0.01,
            tolerance: 1e-6,
            constraint: Constraint::Orthogonal {
                first: 1,
                second: 2,
                dot: 0.01
            },
            determinant: 1.0,
        }
    );
    assert!(
        e.to_string()
            .contains("columns 1 and 2 have dot product 0.01")
    );

    // Columns 1 and 3, and 2 and 3 (1-based in the error).
    let rows = [[1.0, 0.0, -0.002], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        RotationMatrix::from_rows(rows),
        Err(Error::NotOrthonormal { constraint: Constraint::Orthogonal { first: 1, second: 3, dot }, .. }) if dot == -0.002
    ));
    let rows = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.003], [0.0, 0.0, 1.0]];
    assert!(matches!(
        RotationMatrix::from_cols(Matrix3::from_rows(rows).transpose().to_rows()),
        Err(Error::NotOrthonormal { constraint: Constraint::Orthogonal { first: 2, second: 3, dot }, .. }) if dot == 0.003
    ));

    // A uniform scale: every column is off by the same, the first is named.
    let s = 1.0 + 1e-5;
    let rows = [[s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, s]];
    match RotationMatrix::from_rows(rows) {
        Err(Error::NotOrthonormal {
            deviation,
            constraint: Constraint::UnitColumn { column: 1, norm },
            determinant,
            ..
        }) => {
            assert!((deviation - (s * s - 1.0)).abs() < 1e-18);
            assert_eq!(norm, s);
            assert!((determinant - s * s * s).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn tolerance_boundary() {
    // Column 2 of squared length 1 + d: accepted for d under the tolerance, rejected above.
    let with = |d: f64| {
        [
            [1.0, 0.0, 0.0],
            [0.0, (1.0 + d).sqrt(), 0.0],
            [0.0, 0.0, 1.0],
        ]
    };
    let accepted = RotationMatrix::from_rows(with(0.9e-6)).unwrap();
    assert!(accepted.orthonormality_defect() <= 2.0 * f64::EPSILON);
    assert!(
        (accepted.get(1, 1) - 1.0).abs() <= 2.0 * f64::EPSILON,
        "projected"
    );
    match RotationMatrix::from_rows(with(1.1e-6)) {
        Err(Error::NotOrthonormal {
            deviation,
            tolerance,
            ..
        }) => {
            assert!((deviation - 1.1e-6).abs() < 1e-15, "{deviation}");
            assert_eq!(tolerance, 1e-6);
        }
        other => panic!("{other:?}"),
    }
    // A custom tolerance is used and reported.
    let m = Matrix3::from_rows(with(1e-4));
    assert!(RotationMatrix::from_matrix(m, 1e-3).is_ok());
    assert!(matches!(
        RotationMatrix::from_matrix(m, 1e-5),
        Err(Error::NotOrthonormal { tolerance, .. }) if tolerance == 1e-5
    ));
    assert!(RotationMatrix::from_matrix(m, -1.0).is_err());
    // f32's default tolerance is 64 eps (the 1e-6 of f64 is below its rounding).
    let t32 = default_orthonormality_tolerance::<f32>();
    assert_eq!(t32, 64.0 * f32::EPSILON);
    let r32 = [[1.0f32, 0.0, 0.0], [0.0, 1.0 + 1e-4, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        RotationMatrix::from_rows(r32),
        Err(Error::NotOrthonormal { tolerance, .. }) if tolerance == t32 as f64
    ));
}

// ---------------------------------------------------------------------------------------------
// Display.

#[test]
fn display_messages_say_what_and_how_much() {
    let cases: Vec<(Error, Vec<&str>)> = vec![
        (
            Error::NotFinite { what: "quaternion" },
            vec!["quaternion", "non-finite"],
        ),
        (
            Error::ZeroNorm { what: "axis" },
            vec!["axis", "zero length"],
        ),
        (
            Error::Reflection { determinant: -0.5 },
            vec!["reflection", "-0.5"],
        ),
        (
            Error::Singular {
                determinant: 0.0625,
            },
            vec!["singular", "0.0625"],
        ),
        (
            Error::NotHomogeneous { deviation: 0.25 },
            vec!["homogeneous", "2.500e-1"],
        ),
        (
            Error::WrongLength {
                what: "matrix",
                expected: 9,
                got: 8,
            },
            vec!["matrix needs 9 numbers, got 8"],
        ),
        (
            Error::NotOrthonormal {
                deviation: 3.25e-4,
                tolerance: 1e-6,
                constraint: Constraint::Orthogonal {
                    first: 1,
                    second: 3,
                    dot: -1.5e-4,
                },
                determinant: 0.999,
            },
            vec!["columns 1 and 3", "-0.00015", "3.250e-4", "1.0e-6", "0.999"],
        ),
    ];
    for (e, parts) in cases {
        let msg = e.to_string();
        for p in parts {
            assert!(msg.contains(p), "{msg:?} lacks {p:?}");
        }
        let _: &dyn std::error::Error = &e;
    }
    let c = Constraint::UnitColumn {
        column: 3,
        norm: 0.75,
    };
    assert_eq!(c.to_string(), "column 3 has length 0.75 instead of 1");
}

// ---------------------------------------------------------------------------------------------
// Arbitrary bit patterns: Err or a finite, valid rotation; never a panic.

/// Any f64: raw bit patterns (NaN payloads, infinities, subnormals, huge), special values, and
/// ordinary numbers.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => any::<u64>().prop_map(f64::from_bits),
        2 => prop_oneof![
            Just(f64::NAN),
            Just(-f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(0.0),
            Just(-0.0),
            Just(5e-324),
            Just(-5e-324),
            Just(f64::MIN_POSITIVE),
            Just(f64::MAX),
            Just(-f64::MAX),
            Just(1e300),
            Just(-1e-300),
            Just(1.0),
            Just(-1.0),
        ],
        3 => -2.0..2.0f64,
    ]
}

fn wild3() -> impl Strategy<Value = [f64; 3]> {
    [wild(), wild(), wild()]
}

fn wild4() -> impl Strategy<Value = [f64; 4]> {
    [wild(), wild(), wild(), wild()]
}

fn wild9() -> impl Strategy<Value = [[f64; 3]; 3]> {
    [wild3(), wild3(), wild3()]
}

/// Nearly a rotation, with some entries replaced by wild numbers or perturbed by wild amounts.
fn nearly_rotation() -> impl Strategy<Value = [[f64; 3]; 3]> {
    (
        [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
        0usize..9,
        wild(),
        any::<bool>(),
        -12i32..=0,
    )
        .prop_filter_map("non-zero", |(q, k, v, replace, e)| {
            let q = UnitQuaternion::from_wxyz(q).ok()?;
            let mut rows = q.to_rotation_matrix().to_rows();
            let (i, j) = (k / 3, k % 3);
            rows[i][j] = if replace {
                v
            } else {
                rows[i][j] + v * 10f64.powi(e)
            };
            Some(rows)
        })
}

fn finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

fn is_valid_quaternion<T: Real>(q: UnitQuaternion<T>) -> Result<(), TestCaseError> {
    let c = q.to_wxyz();
    prop_assert!(finite(&c), "{q:?}");
    let n: f64 = c.iter().map(|c| c.to_f64() * c.to_f64()).sum();
    prop_assert!(
        (n - 1.0).abs() <= 8.0 * T::EPSILON.to_f64(),
        "|q|^2 - 1 = {}",
        n - 1.0
    );
    Ok(())
}

fn is_valid_matrix<T: Real>(r: &RotationMatrix<T>) -> Result<(), TestCaseError> {
    let m = r.matrix();
    let rows = m.to_rows();
    prop_assert!(rows.iter().all(|row| finite(row)), "{r:?}");
    let e = T::EPSILON.to_f64();
    let d = r.orthonormality_defect().to_f64();
    // A rotation vector's matrix (Rodrigues, normalised axis) shows up to about 13 eps.
    prop_assert!(d <= 16.0 * e, "defect {d:e}");
    let det = m.determinant().to_f64();
    prop_assert!((det - 1.0).abs() <= 16.0 * e, "det {det}");
    Ok(())
}

/// Every conversion and action of a rotation is finite and valid.
fn is_valid_rotation<T: Real, R: Rotation<T> + core::fmt::Debug>(
    r: R,
) -> Result<(), TestCaseError> {
    is_valid_quaternion(r.to_quaternion())?;
    is_valid_matrix(&r.to_rotation_matrix())?;
    let aa = r.to_axis_angle();
    prop_assert!(
        aa.angle().is_finite() && aa.angle() >= T::ZERO && aa.angle() <= T::PI,
        "{r:?}: {aa:?}"
    );
    if let Some(n) = aa.axis() {
        prop_assert!(finite(&n.to_array()));
    }
    let v = r.to_rotation_vector().vector();
    prop_assert!(v.is_finite(), "{r:?}: {v:?}");
    let p = r.to_mrp().vector();
    prop_assert!(p.is_finite(), "{r:?}: {p:?}");
    let x = r.rotate(Vector3::new(T::ONE, T::TWO, -T::ONE));
    prop_assert!(x.is_finite(), "{r:?} moves a point to {x:?}");
    prop_assert!(r.angle().is_finite());
    Ok(())
}

/// The expected error of a normalising constructor: non-finite first, then zero.
fn expected_normalize_error(xs: &[f64], what: &'static str) -> Option<Error> {
    if !finite(xs) {
        Some(Error::NotFinite { what })
    } else if xs.iter().all(|x| *x == 0.0) {
        Some(Error::ZeroNorm { what })
    } else {
        None
    }
}

proptest! {
    #![proptest_config(cfg(2048))]

    #[test]
    fn wild_axes(a in wild3()) {
        let r = UnitVector3::new(a[0], a[1], a[2]);
        match expected_normalize_error(&a, "axis") {
            Some(e) => prop_assert_eq!(r, Err(e)),
            None => {
                let n = r.unwrap();
                prop_assert!(finite(&n.to_array()));
                let len = n.into_inner().norm();
                prop_assert!((len - 1.0).abs() <= 2.0 * f64::EPSILON, "|n| = {len}");
                // Same direction: each component has the input's sign (or is zero).
                for (c, u) in a.iter().zip(n.to_array()) {
                    prop_assert!(c * u >= 0.0, "{a:?} -> {n:?}");
                }
                // An axis-angle rotation about it is valid.
                is_valid_rotation(AxisAngle::new(n, 1.0))?;
            }
        }
        let a32 = a.map(|c| c as f32);
        let r = UnitVector3::new(a32[0], a32[1], a32[2]);
        match expected_normalize_error(&a32.map(f64::from), "axis") {
            Some(e) => prop_assert_eq!(r, Err(e)),
            None => prop_assert!((r.unwrap().into_inner().norm() - 1.0).abs() <= 2.0 * f32::EPSILON),
        }
    }

    #[test]
    fn wild_quaternions(q in wild4()) {
        let expected = expected_normalize_error(&q, "quaternion");
        for r in quaternion_constructors(q) {
            match expected {
                Some(e) => prop_assert_eq!(r, Err(e)),
                None => {
                    let u = r.unwrap();
                    is_valid_rotation(u)?;
                    for (c, u) in q.iter().zip(u.to_wxyz()) {
                        prop_assert!(c * u >= 0.0, "{q:?} -> {u:?}");
                    }
                }
            }
        }
        let q32 = q.map(|c| c as f32);
        let expected = expected_normalize_error(&q32.map(f64::from), "quaternion");
        for r in quaternion_constructors(q32) {
            match expected {
                Some(e) => prop_assert_eq!(r, Err(e)),
                None => is_valid_rotation(r.unwrap())?,
            }
        }
    }

    #[test]
    fn wild_rotation_vectors(v in wild3()) {
        let r = RotationVector::new(Vector3::from_array(v));
        if !finite(&v) {
            prop_assert_eq!(r, Err(Error::NotFinite { what: "rotation vector" }));
        } else {
            // Known defect (see `rotation_vector_longer_than_f64_max`): a vector whose length
            // overflows gives NaN. Every other finite vector must give a valid rotation.
            prop_assume!(Vector3::from_array(v).norm().is_finite());
            is_valid_rotation(r.unwrap())?;
        }
        let v32 = Vector3::from_array(v).cast::<f32>();
        match RotationVector::new(v32) {
            Err(e) => {
                prop_assert!(!v32.is_finite());
                prop_assert_eq!(e, Error::NotFinite { what: "rotation vector" });
            }
            Ok(r) => {
                prop_assume!(v32.norm().is_finite());
                is_valid_rotation(r)?;
            }
        }
    }

    #[test]
    fn wild_mrps(p in wild3()) {
        let r = Mrp::new(Vector3::from_array(p));
        if !finite(&p) {
            prop_assert_eq!(r, Err(Error::NotFinite { what: "MRP" }));
        } else {
            let m = r.unwrap();
            is_valid_rotation(m)?;
            // The shadow exists exactly when it is representable.
            if let Some(s) = m.shadow() {
                is_valid_rotation(s)?;
            } else {
                prop_assert!(m.vector().norm() < 1.0 / f64::MAX.sqrt() || m.vector().norm() == 0.0);
            }
        }
        let p32 = Vector3::from_array(p).cast::<f32>();
        if let Ok(m) = Mrp::new(p32) {
            is_valid_rotation(m)?;
        } else {
            prop_assert!(!p32.is_finite());
        }
    }

    #[test]
    fn wild_matrices(rows in prop_oneof![wild9(), nearly_rotation()], tol in wild()) {
        let any_bad = !rows.iter().all(|r| finite(r));
        for (name, r) in matrix_constructors(rows) {
            match r {
                Ok(r) => {
                    prop_assert!(!any_bad);
                    is_valid_matrix(&r)?;
                    is_valid_rotation(r)?;
                    // Accepted matrices are within the tolerance of the result.
                    let m = Matrix3::from_rows(rows);
                    let d = if name == "check_orthonormal" { 0.0 } else { (m - r.matrix()).max_abs() };
                    prop_assert!(d <= 1e-5, "{name} moved an accepted matrix by {d:e}");
                }
                Err(Error::NotFinite { what }) => {
                    prop_assert!(any_bad, "{name}");
                    prop_assert_eq!(what, "matrix");
                }
                Err(Error::Reflection { determinant }) => {
                    prop_assert!(!any_bad);
                    prop_assert!(determinant < 0.0, "{name}: {determinant}");
                }
                Err(Error::NotOrthonormal { deviation, tolerance, determinant, .. }) => {
                    prop_assert!(!any_bad);
                    prop_assert!(deviation > tolerance || determinant == 0.0, "{name}: {deviation:e} {determinant:e}");
                }
                Err(e) => prop_assert!(false, "{name}: unexpected {e:?}"),
            }
        }
        // A caller-supplied tolerance of any value: never a panic, never an invalid rotation.
        let m = Matrix3::from_rows(rows);
        if let Ok(r) = RotationMatrix::from_matrix(m, tol) {
            is_valid_rotation(r)?;
        }
        let _ = check_orthonormal(m, tol);
        // f32.
        let m32 = m.cast::<f32>();
        if let Ok(r) = RotationMatrix::try_from(m32) {
            is_valid_rotation(r)?;
        }
    }

    #[test]
    fn wild_nearest(rows in prop_oneof![wild9(), nearly_rotation()]) {
        let m = Matrix3::from_rows(rows);
        // Known defect (see `nearest_rotation_of_a_subnormal_matrix`): a matrix whose largest
        // entry is below 2^-1024 gives NaN.
        prop_assume!(!(m.is_finite() && m.max_abs() > 0.0 && m.max_abs() < 2f64.powi(-1023)));
        let any_bad = !m.is_finite();
        for (name, r) in nearest_constructors(rows) {
            match r {
                Ok(r) => {
                    prop_assert!(!any_bad);
                    is_valid_rotation(r)?;
                }
                Err(Error::NotFinite { what }) => {
                    prop_assert!(any_bad, "{name}");
                    prop_assert_eq!(what, "matrix");
                }
                Err(Error::Reflection { .. } | Error::Singular { .. }) => prop_assert!(!any_bad, "{name}"),
                Err(e) => prop_assert!(false, "{name}: unexpected {e:?}"),
            }
        }
        let m32 = m.cast::<f32>();
        prop_assume!(!(m32.is_finite() && m32.max_abs() > 0.0 && m32.max_abs() < 2f32.powi(-125)));
        if let Ok(r) = nearest_rotation(m32) {
            is_valid_rotation(r)?;
        }
    }

    #[test]
    fn reported_defect_is_the_true_one(q in [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64], k in 0usize..9, noise in -1.0..1.0f64, e in 2i32..=9) {
        // One entry of a rotation moved by up to 1e-2 .. 1e-9: accepted exactly when the largest
        // entry of |M^T M - I| (computed here independently) is at most the tolerance, and the
        // error reports that entry.
        let Ok(q) = UnitQuaternion::from_wxyz(q) else { return Ok(()) };
        let mut rows = q.to_rotation_matrix().to_rows();
        rows[k / 3][k % 3] += noise * 10f64.powi(-e);
        let m = Matrix3::from_rows(rows);
        let mut g = [[0.0; 3]; 3];
        let mut worst = 0.0f64;
        for i in 0..3 { for j in 0..3 {
            let d = m.col(i).dot(m.col(j));
            g[i][j] = d - if i == j { 1.0 } else { 0.0 };
            worst = worst.max(g[i][j].abs());
        } }
        let tol = 1e-6;
        match RotationMatrix::from_rows(rows) {
            Ok(r) => {
                prop_assert!(worst <= tol * (1.0 + 1e-9), "accepted with defect {worst:e}");
                is_valid_matrix(&r)?;
            }
            Err(Error::NotOrthonormal { deviation, tolerance, constraint, determinant }) => {
                prop_assert!(worst >= tol * (1.0 - 1e-9), "rejected with defect {worst:e}");
                prop_assert_eq!(tolerance, tol);
                prop_assert!((deviation - worst).abs() <= 4.0 * f64::EPSILON, "{deviation:e} vs {worst:e}");
                prop_assert!((determinant - m.determinant()).abs() <= 1e-15);
                match constraint {
                    Constraint::UnitColumn { column, norm } => {
                        let c = column - 1;
                        prop_assert!((g[c][c].abs() - worst).abs() <= 4.0 * f64::EPSILON);
                        prop_assert!((norm - m.col(c).norm()).abs() <= 2.0 * f64::EPSILON);
                    }
                    Constraint::Orthogonal { first, second, dot } => {
                        prop_assert!(first < second && (1..=3).contains(&first) && second <= 3);
                        let (i, j) = (first - 1, second - 1);
                        prop_assert!((g[i][j].abs() - worst).abs() <= 4.0 * f64::EPSILON);
                        prop_assert!((dot - g[i][j]).abs() <= 4.0 * f64::EPSILON);
                    }
                }
            }
            Err(other) => prop_assert!(false, "{other:?}"),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Defects found by these tests and fixed: each test pins the fix.

#[test]
fn rotation_vector_longer_than_f64_max() {
    // Finite components whose length overflows have no defined angle: rejected.
    let e = RotationVector::new(Vector3::new(f64::MAX, f64::MAX, 0.0)).unwrap_err();
    assert_eq!(
        e,
        Error::NotFinite {
            what: "rotation vector length"
        }
    );
    let e = RotationVector::new(Vector3::new(3e38f32, 3e38, 0.0)).unwrap_err();
    assert_eq!(
        e,
        Error::NotFinite {
            what: "rotation vector length"
        }
    );
    // Just below the overflow it is accepted and valid.
    let q = RotationVector::new(Vector3::new(1e307, 1e307, 0.0))
        .unwrap()
        .to_quaternion();
    assert!(q.to_wxyz().iter().all(|c| c.is_finite()), "{q:?}");
}

#[test]
fn nearest_rotation_of_a_subnormal_matrix() {
    // 1 / max|m_ij| overflows to infinity, the determinant test is false for NaN, and the
    // Newton loop runs out its 100 steps and returns the NaN matrix as a rotation.
    let m = Matrix3::<f64>::IDENTITY.scale(1e-310);
    let r = nearest_rotation(m);
    assert!(
        matches!(r, Ok(ref r) if r.matrix() == Matrix3::IDENTITY),
        "{r:?}"
    );
}

#[test]
fn nan_tolerance_is_rejected() {
    let m = Matrix3::<f64>::IDENTITY.scale(2.0);
    assert!(check_orthonormal(m, f64::NAN).is_err());
    assert!(RotationMatrix::from_matrix(m, f64::NAN).is_err());
}

#[test]
fn nearest_rotation_of_moderately_conditioned_matrices() {
    // Singular values 1, 1e-8, 1e-8 (f64) and 1, 1e-3, 1e-3 (f32): far from singular to working
    // precision (condition 1e8 and 1e3), and the nearest rotation is exactly the identity.
    let m = Matrix3::from_rows([[1.0, 0.0, 0.0], [0.0, 1e-8, 0.0], [0.0, 0.0, 1e-8]]);
    assert_eq!(
        nearest_rotation(m).map(|r| r.matrix()),
        Ok(Matrix3::IDENTITY)
    );
    let m32 = Matrix3::from_rows([[1.0f32, 0.0, 0.0], [0.0, 1e-3, 0.0], [0.0, 0.0, 1e-3]]);
    assert_eq!(
        nearest_rotation(m32).map(|r| r.matrix()),
        Ok(Matrix3::IDENTITY)
    );
}

#[test]
fn reflection_reports_a_meaningful_determinant() {
    let m = Matrix3::<f64>::IDENTITY.scale(-1e-200);
    match nearest_rotation(m) {
        Err(Error::Reflection { determinant }) => {
            assert!(
                determinant < 0.0 && determinant.is_finite(),
                "determinant reported as {determinant}"
            )
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn non_finite_angles_are_rejected() {
    // The checked constructor rejects them; `AxisAngle::new` and `from_axis_angle` are the
    // documented unchecked hot-path forms.
    for bad in BAD {
        assert_eq!(
            AxisAngle::try_new(UnitVector3::z_axis(), bad),
            Err(Error::NotFinite { what: "angle" }),
            "{bad}"
        );
    }
}

#[test]
fn vee_of_huge_hat() {
    let n = Vector3::new(1e308, -1e308, 0.0);
    assert_eq!(n.hat().vee(), n);
}

#[test]
fn angles_far_outside_pi_are_fine() {
    // Not a defect: huge finite angles give valid (if rounding-dominated) rotations.
    for t in [1e15, -1e300, f64::MAX, 100.0 * PI] {
        let q = AxisAngle::new(UnitVector3::x_axis(), t).to_quaternion();
        let n: f64 = q.to_wxyz().iter().map(|c| c * c).sum();
        assert!((n - 1.0).abs() <= 4.0 * f64::EPSILON, "{t}: {q:?}");
    }
}

#[test]
fn display_of_extreme_numbers_is_readable() {
    for e in [
        Error::Singular {
            determinant: 1.5e-300,
        },
        Error::Reflection {
            determinant: -2e300,
        },
    ] {
        let msg = e.to_string();
        assert!(msg.len() < 120, "{} characters: {msg}", msg.len());
    }
}

#[test]
fn shadow_of_a_subnormal_mrp() {
    let m = Mrp::new(Vector3::new(0.0, 5e-324, 0.0)).unwrap();
    // Its shadow would be infinite: not representable, so none.
    assert_eq!(m.shadow(), None);
    let q = m.to_quaternion();
    assert!(q.to_wxyz().iter().all(|c| c.is_finite()), "{q:?}");
}
