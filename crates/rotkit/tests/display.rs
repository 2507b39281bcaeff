//! Printing: `Display` of every value type (exact strings, precision and width honoured, f64
//! and f32), the row-wise `Debug` of matrices, the readable `Debug` of `Error`, and the
//! measured-matrix constructors the `NotOrthonormal` message names.

use rotkit::uses::align::Alignment;
use rotkit::{
    AngularVelocity, Axis, AxisAngle, Constraint, DavenportAxes, Displacement2, Error, EulerAngles,
    EulerConvention, Frame, GimbalLock, Matrix3, Mrp, Pole, Rotation2, RotationMatrix,
    RotationVector, Sequence, Twist2, UnitQuaternion, UnitVector3, Vector2, Vector3, VelocityFrame,
};

const LECTURE: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];

#[test]
fn vectors() {
    let v = Vector3::new(1.0, -0.5, 0.25);
    assert_eq!(v.to_string(), "(1, -0.5, 0.25)");
    assert_eq!(format!("{v:.3}"), "(1.000, -0.500, 0.250)");
    assert_eq!(format!("{v:7.2}"), "(   1.00,   -0.50,    0.25)");
    assert_eq!(format!("{v:+.1}"), "(+1.0, -0.5, +0.2)");
    assert_eq!(
        Vector3::new(0.1f32, 0.2, 0.3).to_string(),
        "(0.1, 0.2, 0.3)"
    );
    assert_eq!(UnitVector3::<f64>::y_axis().to_string(), "(0, 1, 0)");
    assert_eq!(
        format!("{:.1}", UnitVector3::<f32>::x_axis()),
        "(1.0, 0.0, 0.0)"
    );
    assert_eq!(format!("{:.2}", Vector2::new(3.0, -4.0)), "(3.00, -4.00)");
    assert_eq!(Vector2::new(0.5f32, 2.0).to_string(), "(0.5, 2)");
}

#[test]
fn matrices_print_rows() {
    let m = Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    assert_eq!(m.to_string(), "[[1, 2, 3], [4, 5, 6], [7, 8, 9]]");
    assert_eq!(
        format!("{m:#4.1}"),
        "[[ 1.0,  2.0,  3.0],\n [ 4.0,  5.0,  6.0],\n [ 7.0,  8.0,  9.0]]"
    );
    let r = RotationMatrix::from_rows(LECTURE).unwrap();
    assert_eq!(r.to_string(), "[[1, 0, 0], [0, 0, -1], [0, 1, 0]]");
    assert_eq!(
        format!("{r:.1}"),
        "[[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]"
    );
    let r32 = RotationMatrix::<f32>::from_rows(LECTURE.map(|row| row.map(|x| x as f32))).unwrap();
    assert_eq!(r32.to_string(), r.to_string());
}

#[test]
fn matrix_debug_prints_rows_not_columns() {
    let m = Matrix3::from_rows([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    assert_eq!(
        format!("{m:?}"),
        "Matrix3 { rows: [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]] }"
    );
    let r = RotationMatrix::from_rows(LECTURE).unwrap();
    assert_eq!(
        format!("{r:?}"),
        "RotationMatrix { rows: [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]] }"
    );
    // The first row is printed first: the entry (1, 2) is -0.5, that is, not the transpose.
    let z =
        RotationMatrix::from_rows_unchecked([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    assert_eq!(
        format!("{z:.1?}"),
        "RotationMatrix { rows: [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]] }"
    );
    assert!(format!("{z:#?}").starts_with("RotationMatrix {\n    rows: [\n"));
    let m32 = Matrix3::<f32>::IDENTITY;
    assert_eq!(
        format!("{m32:?}"),
        "Matrix3 { rows: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] }"
    );
}

#[test]
fn quaternions_print_w_first() {
    let q = UnitQuaternion::from_wxyz([0.5, -0.5, 0.5, 0.5]).unwrap();
    assert_eq!(q.to_string(), "wxyz(0.5, -0.5, 0.5, 0.5)");
    let r = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::FRAC_PI_2);
    assert_eq!(format!("{r:.3}"), "wxyz(0.707, 0.000, 0.000, 0.707)");
    let r32 = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f32::consts::FRAC_PI_2);
    assert_eq!(format!("{r32:.3}"), "wxyz(0.707, 0.000, 0.000, 0.707)");
    assert_eq!(
        UnitQuaternion::<f32>::IDENTITY.to_string(),
        "wxyz(1, 0, 0, 0)"
    );
}

#[test]
fn three_vector_representations() {
    let aa = AxisAngle::new(UnitVector3::x_axis(), 0.5);
    assert_eq!(aa.to_string(), "rot((1, 0, 0), 0.5)");
    assert_eq!(format!("{aa:.2}"), "rot((1.00, 0.00, 0.00), 0.50)");
    // No axis at angle 0: said so, never a NaN or an invented axis.
    let id = AxisAngle::from_quaternion(UnitQuaternion::<f64>::IDENTITY);
    assert_eq!(id.axis(), None);
    assert_eq!(id.to_string(), "rot(no axis, 0)");
    assert_eq!(
        format!("{:.1}", AxisAngle::<f32>::identity()),
        "rot(no axis, 0.0)"
    );

    let v = RotationVector::new(Vector3::new(0.0, 0.0, 0.5)).unwrap();
    assert_eq!(v.to_string(), "rotvec(0, 0, 0.5)");
    assert_eq!(format!("{v:.2}"), "rotvec(0.00, 0.00, 0.50)");
    let p = Mrp::new(Vector3::new(0.125f32, 0.0, -0.25)).unwrap();
    assert_eq!(p.to_string(), "mrp(0.125, 0, -0.25)");
    assert_eq!(format!("{p:.1}"), "mrp(0.1, 0.0, -0.2)");
    let w = AngularVelocity::new(Vector3::new(1.0, 2.0, 3.0));
    assert_eq!(format!("{w:.1}"), "omega(1.0, 2.0, 3.0)");
}

#[test]
fn euler_angles_and_conventions() {
    let zyz: EulerConvention = "ZYZ".parse().unwrap();
    let e = EulerAngles::new([0.1, 0.2, 0.3], zyz);
    assert_eq!(e.to_string(), "ZYZ(0.1, 0.2, 0.3)");
    assert_eq!(format!("{e:.3}"), "ZYZ(0.100, 0.200, 0.300)");
    // Width and precision are the angles', not the convention's.
    assert_eq!(format!("{e:6.2}"), "ZYZ(  0.10,   0.20,   0.30)");
    let x = EulerAngles::new([1.0f32, -0.5, 0.25], "xyz".parse().unwrap());
    assert_eq!(x.to_string(), "xyz(1, -0.5, 0.25)");
    assert_eq!(zyz.to_string(), "ZYZ");
    assert_eq!(
        EulerConvention::new(Sequence::ZYZ, Frame::Extrinsic).to_string(),
        "zyz"
    );
    assert_eq!(Sequence::XZY.to_string(), "XZY");
    assert_eq!(format!("{:>5}", Sequence::XZY), "  XZY");
    assert_eq!(Axis::Z.to_string(), "Z");
    assert_eq!(Frame::Intrinsic.to_string(), "intrinsic");
    assert_eq!(format!("{:<10}|", Frame::Extrinsic), "extrinsic |");
    // A precision is not a maximum length for a name.
    assert_eq!(format!("{:.3}", Frame::Extrinsic), "extrinsic");
    assert_eq!(GimbalLock::Difference.to_string(), "difference");
    assert_eq!(VelocityFrame::Space.to_string(), "space");

    let axes: [UnitVector3; 3] = [
        UnitVector3::z_axis(),
        UnitVector3::x_axis(),
        UnitVector3::z_axis(),
    ];
    let d = DavenportAxes::new(axes, Frame::Intrinsic).unwrap();
    assert_eq!(
        d.to_string(),
        "intrinsic axes (0, 0, 1), (1, 0, 0), (0, 0, 1)"
    );
    assert_eq!(
        format!("{d:.1}"),
        "intrinsic axes (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)"
    );
}

#[test]
fn planar_types() {
    assert_eq!(Rotation2::from_angle(0.5).to_string(), "rot(0.5)");
    assert_eq!(
        format!("{:.3}", Rotation2::from_angle(1.0f32)),
        "rot(1.000)"
    );
    // (dx, dy, theta), not cos and sin.
    let d = Displacement2::from_pose(1.0, 2.0, 0.5).unwrap();
    assert_eq!(d.to_string(), "pose(1, 2, 0.5)");
    assert_eq!(format!("{d:.2}"), "pose(1.00, 2.00, 0.50)");
    let d32 = Displacement2::from_pose(1.0f32, -2.0, 0.25).unwrap();
    assert_eq!(d32.to_string(), "pose(1, -2, 0.25)");
    assert_eq!(
        format!("{:.1}", Twist2::new(1.0, 0.0, -0.5)),
        "twist(1.0, 0.0, -0.5)"
    );
    let p = Pole::Rotation {
        center: Vector2::new(1.0, 2.0),
        angle: 0.5,
    };
    assert_eq!(p.to_string(), "pole((1, 2), 0.5)");
    assert_eq!(format!("{p:.1}"), "pole((1.0, 2.0), 0.5)");
    let t = Displacement2::from_translation(Vector2::new(3.0f32, 0.5))
        .to_pole()
        .unwrap();
    assert_eq!(t.to_string(), "translation(3, 0.5)");
}

#[test]
fn alignment() {
    let fit = Alignment {
        rotation: UnitQuaternion::<f64>::IDENTITY,
        rssd: 0.125,
        sensitivity: None,
    };
    assert_eq!(fit.to_string(), "wxyz(1, 0, 0, 0), rssd 0.125");
    assert_eq!(
        format!("{fit:.2}"),
        "wxyz(1.00, 0.00, 0.00, 0.00), rssd 0.12"
    );
}

// A rotation by 0.3 about z printed to 4 decimals: the user's measured matrix.
const PRINTED: [[f64; 3]; 3] = [
    [0.9553, -0.2955, 0.0],
    [0.2955, 0.9553, 0.0],
    [0.0, 0.0, 1.0],
];

#[test]
fn error_debug_reads_as_display() {
    let err = RotationMatrix::from_rows(PRINTED).unwrap_err();
    assert_eq!(format!("{err:?}"), err.to_string());
    // What `fn main() -> Result<(), rotkit::Error>` prints after "Error: ".
    let shown = format!("{:?}", Err::<(), _>(err));
    assert!(
        shown.starts_with("Err(matrix is not a rotation: "),
        "{shown}"
    );
    assert!(!shown.contains("deviation:"), "{shown}");
    let zero = UnitVector3::new(0.0, 0.0, 0.0).unwrap_err();
    assert_eq!(
        format!("{zero:?}"),
        "axis has zero length; it has no direction"
    );
    assert_eq!(
        format!("{:?}", Error::ZeroTotalWeight),
        Error::ZeroTotalWeight.to_string()
    );
}

#[test]
fn measured_matrix_message_says_what_to_do() {
    let err = RotationMatrix::from_rows(PRINTED).unwrap_err();
    let Error::NotOrthonormal {
        deviation,
        tolerance,
        constraint,
        ..
    } = err
    else {
        panic!("{err}");
    };
    assert!(deviation > 5e-5 && deviation < 1e-4, "{deviation}");
    assert_eq!(tolerance, 1e-6);
    assert!(matches!(constraint, Constraint::UnitColumn { .. }));
    let msg = err.to_string();
    assert!(
        msg.starts_with("matrix is not a rotation: column")
            && msg.contains("from_rows_with_tolerance")
            && msg.contains("from_rows_nearest"),
        "{msg}"
    );
    // Both constructors it names take the matrix to (nearly) the rotation it was printed from.
    let exact = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), 0.3).to_rotation_matrix();
    for r in [
        RotationMatrix::from_rows_with_tolerance(PRINTED, 1e-3).unwrap(),
        RotationMatrix::from_rows_nearest(PRINTED).unwrap(),
    ] {
        assert!(r.orthonormality_defect() < 1e-15);
        let d = r.inverse() * exact;
        assert!(d.angle() < 1e-4, "{}", d.angle());
    }
    // The tolerance given is the one checked and reported.
    assert!(matches!(
        RotationMatrix::from_rows_with_tolerance(PRINTED, 1e-5),
        Err(Error::NotOrthonormal { tolerance, .. }) if tolerance == 1e-5
    ));
    // The nearest rotation still refuses what has none.
    let flip = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    assert_eq!(
        RotationMatrix::from_rows_nearest(flip),
        Err(Error::Reflection { determinant: -1.0 })
    );
    assert!(matches!(
        RotationMatrix::from_rows_nearest([[f64::NAN; 3]; 3]),
        Err(Error::NotFinite { .. })
    ));
    assert!(RotationMatrix::from_rows_with_tolerance(PRINTED, f64::NAN).is_err());
    // f32 alike.
    let p32 = PRINTED.map(|row| row.map(|x| x as f32));
    assert!(RotationMatrix::<f32>::from_rows(p32).is_err());
    assert!(RotationMatrix::from_rows_with_tolerance(p32, 1e-3).is_ok());
    let r32 = RotationMatrix::from_rows_nearest(p32).unwrap();
    assert!(r32.orthonormality_defect() < 1e-6);
}
