//! End-to-end tests of the 3D commands beside `rot convert`: `rot compose`, `rot apply`,
//! `convert --inverse`, `--to angle` and Davenport angles. Run the binary as a user would.

mod common;
use common::{numbers, rot, rows, stderr, stdout};

use rotkit::{DavenportAxes, EulerAngles, Frame, UnitQuaternion, UnitVector3, Vector3};

/// Largest difference between two number lists of the same length.
fn diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Quaternion distance up to sign.
fn qdiff(a: &[f64], q: UnitQuaternion) -> f64 {
    let b = q.to_wxyz();
    let neg: Vec<f64> = b.iter().map(|x| -x).collect();
    diff(a, &b).min(diff(a, &neg))
}

fn q(axis: [f64; 3], angle: f64) -> UnitQuaternion {
    let n = UnitVector3::new(axis[0], axis[1], axis[2]).unwrap();
    UnitQuaternion::from_axis_angle(n, angle)
}

const STEPS: &str = "1 0 0 0.5\n# a comment\n\n0 1 0 1.25\n0 0 1 -2\n1 1 1 3\n";

fn steps() -> Vec<UnitQuaternion> {
    vec![
        q([1.0, 0.0, 0.0], 0.5),
        q([0.0, 1.0, 0.0], 1.25),
        q([0.0, 0.0, 1.0], -2.0),
        q([1.0, 1.0, 1.0], 3.0),
    ]
}

#[test]
fn compose_in_the_lectures_order_and_in_the_body_frame() {
    let s = steps();
    // Fixed (the lecture's {R1; R2} = R2 R1) and body (R1 R2) order, with --running.
    let mut fixed = UnitQuaternion::identity();
    let mut body = UnitQuaternion::identity();
    let (mut want_fixed, mut want_body) = (Vec::new(), Vec::new());
    for &r in &s {
        fixed = r * fixed;
        body *= r;
        want_fixed.push(fixed);
        want_body.push(body);
    }
    for (order, want) in [("fixed", &want_fixed), ("body", &want_body)] {
        let o = rot(
            &[
                "compose",
                "--from",
                "axis-angle",
                "--to",
                "quat",
                "--order",
                order,
                "--running",
            ],
            STEPS,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 4, "one line per record");
        for (got, w) in r.iter().zip(want) {
            assert!(qdiff(got, *w) < 4e-16, "{order}: {got:?} vs {w:?}");
        }
        // Without --running: the last line only.
        let o = rot(
            &[
                "compose",
                "--from",
                "axis-angle",
                "--to",
                "quat",
                "--order",
                order,
            ],
            STEPS,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 1);
        assert!(qdiff(&r[0], want[3]) < 4e-16);
    }
    assert!(
        qdiff(&want_fixed[3].to_wxyz(), want_body[3]) > 0.1,
        "the orders differ"
    );
}

#[test]
fn compose_on_the_command_line_with_then() {
    // A quarter turn about x, then one about the fixed z: Rz Rx; about the body z: Rx Rz.
    let args = [
        "--from",
        "axis-angle",
        "--degrees",
        "1",
        "0",
        "0",
        "90",
        "then",
        "0",
        "0",
        "1",
        "90",
        "--to",
        "matrix",
    ];
    let o = rot(&[&["compose"], &args[..]].concat(), "");
    assert!(o.status.success(), "{}", stderr(&o));
    let m = numbers(stdout(&o).trim());
    assert!(
        diff(&m, &[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]) < 1e-15,
        "{m:?}"
    );
    let o = rot(&[&["compose", "--order", "body"], &args[..]].concat(), "");
    let m = numbers(stdout(&o).trim());
    assert!(
        diff(&m, &[0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0]) < 1e-15,
        "{m:?}"
    );
    // The identity for no input; the output representation defaults to the input's.
    let o = rot(&["compose", "--from", "rotvec"], "");
    assert!(o.status.success());
    assert_eq!(stdout(&o), "0 0 0\n");
    // A bad rotation on the command line is named by its place.
    let o = rot(
        &[
            "compose", "--from", "quat", "1", "0", "0", "0", "then", "0", "0", "0", "0",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).is_empty());
    assert!(stderr(&o).contains("rotation 2"), "{}", stderr(&o));
}

#[test]
fn compose_keeps_record_rules() {
    let input = "0 0 1 0.5\n0 0 1 0.5\n0 0 0 1\n0 0 1 0.5\nnan 0 1 2\n";
    // --running streams: the records before the first bad one, then exit 2; all reported.
    let o = rot(
        &[
            "compose",
            "--from",
            "axis-angle",
            "--to",
            "angle",
            "--running",
        ],
        input,
    );
    assert_eq!(o.status.code(), Some(2));
    let r = rows(&stdout(&o));
    assert_eq!(r.len(), 2);
    assert!(diff(&[r[0][0], r[1][0]], &[0.5, 1.0]) < 1e-15, "{r:?}");
    let e = stderr(&o);
    assert!(e.contains("line 3, field 1 (nx)"), "{e}");
    assert!(e.contains("line 5, field 1 (nx)"), "{e}");
    assert!(e.contains("2 bad record(s)"), "{e}");
    // Without --running nothing is printed when a record is bad.
    let o = rot(&["compose", "--from", "axis-angle"], input);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).is_empty());
    assert!(stderr(&o).contains("no composition printed"));
}

#[test]
fn long_running_compositions_stay_unit() {
    // 20000 small steps: the printed quaternions stay unit (renormalised every step).
    let input = "0.001 0.002 -0.0015\n".repeat(20_000);
    let o = rot(
        &[
            "compose", "--from", "rotvec", "--to", "quat", "--order", "body",
        ],
        &input,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let w = numbers(stdout(&o).trim());
    let n2: f64 = w.iter().map(|x| x * x).sum();
    assert!(
        (n2 - 1.0).abs() < 4.0 * f64::EPSILON,
        "|q|^2 - 1 = {}",
        n2 - 1.0
    );
}

#[test]
fn apply_rotates_points_and_vectors_and_inverts() {
    // The lecture's example sends y to z.
    let m = ["1", "0", "0", "0", "0", "-1", "0", "1", "0"];
    let pts = "0 1 0\n# c\n1, 2, 3\n";
    let o = rot(&[&["apply", "--from", "matrix"], &m[..]].concat(), pts);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0 0 1\n1 -3 2\n");
    let o = rot(
        &[&["apply", "--from", "matrix", "--inverse"], &m[..]].concat(),
        pts,
    );
    assert_eq!(stdout(&o), "0 0 -1\n1 3 -2\n");
    // Free vectors move alike; only the name changes.
    let o = rot(
        &[
            &["apply", "--from", "matrix", "--vectors", "--format", "json"],
            &m[..],
        ]
        .concat(),
        "0 1 0\n",
    );
    assert_eq!(stdout(&o), "{\"vector\":[0,0,1]}\n");
    let o = rot(
        &[&["apply", "--from", "matrix", "--format", "csv"], &m[..]].concat(),
        "0 1 0\n",
    );
    assert_eq!(
        stdout(&o),
        "point_x,point_y,point_z\n0 0 1\n".replace("0 0 1", "0,0,1")
    );
    // Through a quaternion: agrees with the library.
    let o = rot(
        &["apply", "--from", "axis-angle", "1", "2", "3", "0.7"],
        "0.3 -1 2\n",
    );
    let got = numbers(stdout(&o).trim());
    let want = q([1.0, 2.0, 3.0], 0.7).rotate(Vector3::new(0.3, -1.0, 2.0));
    assert!(diff(&got, &want.to_array()) < 1e-15);
    // Record rules: output stops before the bad point, which is named; exit 2.
    let o = rot(
        &[&["apply", "--from", "matrix"], &m[..]].concat(),
        "0 1 0\n1 2\n0 0 1\n1 x 2\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "0 0 1\n");
    let e = stderr(&o);
    assert!(e.contains("line 2: point needs 3 numbers"), "{e}");
    assert!(e.contains("line 4, field 2 (y)"), "{e}");
    // A bad rotation is an error before any point is read.
    let o = rot(&["apply", "--from", "quat", "0", "0", "0", "0"], "1 2 3\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("command line"), "{}", stderr(&o));
}

#[test]
fn convert_inverse_and_angle() {
    // The inverse of a matrix is its transpose, exactly.
    let o = rot(
        &[
            "convert",
            "--from",
            "matrix",
            "--to",
            "matrix",
            "--inverse",
            "0.36",
            "0.48",
            "-0.8",
            "-0.8",
            "0.6",
            "0",
            "0.48",
            "0.64",
            "0.6",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let m = numbers(stdout(&o).trim());
    let r = rotkit::RotationMatrix::from_rows([
        [0.36, 0.48, -0.8],
        [-0.8, 0.6, 0.0],
        [0.48, 0.64, 0.6],
    ])
    .unwrap()
    .inverse()
    .to_rows();
    assert_eq!(m, r.concat());
    // Quaternions conjugate; rotation vectors negate.
    let o = rot(
        &[
            "convert",
            "--from",
            "rotvec",
            "--to",
            "rotvec,angle",
            "--inverse",
        ],
        "0.1 -0.2 0.3\n",
    );
    let r = numbers(stdout(&o).trim());
    // Through the quaternion and back: within a few ulps of the negation.
    for (a, b) in r[..3].iter().zip([-0.1, 0.2, -0.3]) {
        assert!((a - b).abs() <= 4.0 * f64::EPSILON * 0.3, "{a} against {b}");
    }
    assert!((r[3] - 0.14f64.sqrt()).abs() < 1e-16);
    // --to angle: the magnitude in [0, pi], in degrees with --degrees; CSV and JSON names.
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--to",
            "angle",
            "--format",
            "csv",
        ],
        "1 0 0 7\n0 1 0 -1\n",
    );
    let s = stdout(&o);
    let mut lines = s.lines();
    assert_eq!(lines.next(), Some("angle"));
    let a: f64 = lines.next().unwrap().parse().unwrap();
    assert!((a - (7.0 - 2.0 * std::f64::consts::PI)).abs() < 1e-15);
    assert_eq!(lines.next(), Some("1"));
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--to",
            "angle",
            "--degrees",
            "--format",
            "json",
            "0",
            "0",
            "1",
            "-45",
        ],
        "",
    );
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        (j["angle_deg"].as_f64().unwrap() - 45.0).abs() < 1e-13,
        "{j}"
    );
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "angle",
            "--degrees",
            "--format",
            "csv",
        ],
        "1 0 0 0\n",
    );
    assert_eq!(stdout(&o), "angle_deg\n0\n");
    // `angle` is an output only.
    let o = rot(&["convert", "--from", "angle", "--to", "quat", "1"], "");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("output only"), "{}", stderr(&o));
}

#[test]
fn davenport_angles_from_the_command_line() {
    let (n1, n2, n3) = ([1.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, -1.0, 0.0]);
    let u = |a: [f64; 3]| UnitVector3::new(a[0], a[1], a[2]).unwrap();
    let angles = [0.3, 1.0, -0.2];
    for (name, frame) in [
        ("davenport:intrinsic", Frame::Intrinsic),
        ("davenport:extrinsic", Frame::Extrinsic),
    ] {
        let axes = DavenportAxes::new([u(n1), u(n2), u(n3)], frame).unwrap();
        let want = axes.to_quaternion(angles);
        let o = rot(
            &[
                "convert",
                "--from",
                name,
                "--axes",
                "1,1,0,0,0,1,1,-1,0",
                "--to",
                &format!("quat,{name}"),
            ],
            "0.3 1 -0.2\n",
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = numbers(stdout(&o).trim());
        assert!(qdiff(&r[..4], want) < 4e-16, "{name}: {r:?}");
        assert!(diff(&r[4..], &angles) < 1e-14, "{name}: back {r:?}");
    }
    // Coordinate axes are Euler angles; letters spell them.
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYZ",
            "--to",
            "davenport:intrinsic",
            "--axes",
            "z,y,z",
            "0.1",
            "0.2",
            "0.3",
        ],
        "",
    );
    let r = numbers(stdout(&o).trim());
    assert!(diff(&r, &[0.1, 0.2, 0.3]) < 1e-15, "{r:?}");
    let e = EulerAngles::new([0.1, 0.2, 0.3], "zyx".parse().unwrap()).to_quaternion();
    let o = rot(
        &[
            "compose",
            "--from",
            "davenport:extrinsic",
            "--axes",
            "z,y,x",
            "--to",
            "quat",
            "0.1",
            "0.2",
            "0.3",
        ],
        "",
    );
    assert!(qdiff(&numbers(stdout(&o).trim()), e) < 4e-16);
    // Negative axes on the command line.
    let o = rot(
        &[
            "convert",
            "--from",
            "davenport:intrinsic",
            "--axes",
            "-x,y,-x",
            "--to",
            "euler:XYX",
            "0.1",
            "0.2",
            "0.3",
        ],
        "",
    );
    let r = numbers(stdout(&o).trim());
    assert!(diff(&r, &[-0.1, 0.2, -0.3]) < 1e-15, "{r:?}");
    // Errors: missing axes, axes not orthogonal, a zero axis, too few numbers, unused axes,
    // no frame; all usage errors (exit 2, nothing printed).
    for (args, msg) in [
        (
            vec!["--from", "davenport:intrinsic", "--to", "quat"],
            "needs its axes",
        ),
        (
            vec!["--from", "quat", "--to", "davenport:extrinsic"],
            "needs its axes",
        ),
        (
            vec![
                "--from",
                "davenport:intrinsic",
                "--axes",
                "x,x,y",
                "--to",
                "quat",
            ],
            "orthogonal",
        ),
        (
            vec![
                "--from",
                "davenport:intrinsic",
                "--axes",
                "0,0,0,y,z",
                "--to",
                "quat",
            ],
            "axis 1",
        ),
        (
            vec![
                "--from",
                "davenport:intrinsic",
                "--axes",
                "x,y",
                "--to",
                "quat",
            ],
            "three axes",
        ),
        (
            vec!["--from", "quat", "--axes", "x,y,x", "--to", "quat"],
            "--axes is for Davenport",
        ),
        (vec!["--from", "davenport", "--to", "quat"], "needs a frame"),
    ] {
        let o = rot(
            &[&["convert"], &args[..], &["1", "0", "0", "0"]].concat(),
            "",
        );
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stdout(&o).is_empty());
        assert!(stderr(&o).contains(msg), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn commands_without_axes_refuse_davenport_names_truly() {
    // Not a NaN "the computation broke down": the name is refused for what it is.
    for args in [
        vec!["mean", "--from", "quat", "--to", "davenport:intrinsic"],
        vec!["mean", "--from", "davenport:extrinsic"],
    ] {
        let o = rot(&args, "1 0 0 0\n");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stdout(&o).is_empty());
        assert!(
            stderr(&o).contains("only rot convert, compose and apply"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn planar_compose_in_the_body_frame_is_odometry() {
    // Drive 1, turn a quarter, drive 2, then a small arc: from where the robot is.
    let steps = "1 0 0\n0 0 1.5707963267948966\n2 0 0\n0.1 0 0.3\n";
    let o = rot(&["planar", "compose", "--order", "body"], steps);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = numbers(stdout(&o).trim());
    assert!(
        diff(&r, &[1.0, 2.1, std::f64::consts::FRAC_PI_2 + 0.3]) < 1e-15,
        "{r:?}"
    );
    // The lecture's order puts each step in the fixed frame.
    let o = rot(&["planar", "compose"], steps);
    let r = numbers(stdout(&o).trim());
    assert!(
        diff(
            &r,
            &[1.7151527715898724, 1.546376902448285, 1.8707963267948966]
        ) < 1e-15
    );
}

#[test]
fn degrees_are_reduced_exactly() {
    // The example: a quarter turn about x prints exact 0 and 1 (it printed 2.2e-16).
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--degrees",
            "--to",
            "matrix,quat,axis-angle",
            "1",
            "0",
            "0",
            "90",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let h = 0.5f64.sqrt().to_string();
    assert_eq!(
        stdout(&o).trim(),
        format!("1 0 0 0 0 -1 0 1 0 {h} {h} 0 0 1 0 0 90")
    );
    for (angle, matrix) in [
        ("180", "1 0 0 0 -1 0 0 0 -1"),
        ("270", "1 0 0 0 0 1 0 -1 0"),
        ("-90", "1 0 0 0 0 1 0 -1 0"),
        ("450", "1 0 0 0 0 -1 0 1 0"),
        ("-720", "1 0 0 0 1 0 0 0 1"),
    ] {
        let o = rot(
            &[
                "convert",
                "--from",
                "axis-angle",
                "--degrees",
                "--to",
                "matrix",
                "1",
                "0",
                "0",
                angle,
            ],
            "",
        );
        assert_eq!(stdout(&o).trim(), matrix, "{angle}");
    }
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--degrees",
            "--to",
            "quat",
            "0",
            "1",
            "0",
            "180",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 0 1 0");
    // Euler angles, both ways; rotation vectors (length in degrees); Davenport angles.
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYX",
            "--degrees",
            "--to",
            "matrix,euler:ZYX",
            "90",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 -1 0 1 0 0 0 0 1 90 0 0");
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:zyz",
            "--degrees",
            "--to",
            "matrix",
            "90",
            "180",
            "-90",
        ],
        "",
    );
    let m = numbers(stdout(&o).trim());
    assert!(m.iter().all(|&e| e == 0.0 || e.abs() == 1.0), "{m:?}");
    let o = rot(
        &[
            "convert",
            "--from",
            "rotvec",
            "--degrees",
            "--to",
            "matrix,rotvec",
            "0",
            "0",
            "-90",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 1 0 -1 0 0 0 0 1 0 0 -90");
    let o = rot(
        &[
            "convert",
            "--from",
            "davenport:intrinsic",
            "--axes",
            "z,y,z",
            "--degrees",
            "--to",
            "matrix",
            "90",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 -1 0 1 0 0 0 0 1");
    // Apply and compose: quarter turns stay exact.
    let o = rot(
        &[
            "apply",
            "--from",
            "axis-angle",
            "--degrees",
            "0",
            "0",
            "1",
            "90",
        ],
        "1 0 0\n0 1 0\n",
    );
    assert_eq!(stdout(&o), "0 1 0\n-1 0 0\n");
    let o = rot(
        &[
            "compose",
            "--from",
            "axis-angle",
            "--degrees",
            "1",
            "0",
            "0",
            "90",
            "then",
            "0",
            "0",
            "1",
            "90",
            "--to",
            "matrix",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 0 1 1 0 0 0 1 0");
    // Planar poses, poles and twists.
    let o = rot(
        &[
            "planar",
            "convert",
            "--from",
            "pose",
            "--degrees",
            "--to",
            "matrix,pose",
            "1",
            "-1",
            "90",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 -1 1 1 0 -1 0 0 1 1 -1 90");
    let o = rot(
        &[
            "planar",
            "convert",
            "--from",
            "pole",
            "--degrees",
            "--to",
            "pose",
            "1",
            "0",
            "180",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "2 0 180");
    let o = rot(
        &[
            "planar",
            "convert",
            "--from",
            "twist",
            "--degrees",
            "--to",
            "matrix",
            "0",
            "0",
            "-90",
        ],
        "",
    );
    assert_eq!(stdout(&o).trim(), "0 1 0 -1 0 0 0 0 1");
}
