//! End-to-end tests of `rot rigid`: every form both ways (bit for bit the library's answer),
//! canonical output, degrees, formats, bad records by line and field, apply, compose and
//! interpolate.

mod common;
use common::{numbers, rot, rows, stderr, stdout};

use rotkit::rigid::interpolate::{RigidSlerp, sclerp};
use rotkit::{Displacement3, Screw, Twist3, UnitQuaternion, Vector3};
use std::process::Output;

fn rigid(args: &[&str], stdin: &str) -> Output {
    let mut a = vec!["rigid"];
    a.extend_from_slice(args);
    rot(&a, stdin)
}

/// Runs and expects success; the output's number rows.
fn ok(args: &[&str], stdin: &str) -> Vec<Vec<f64>> {
    let o = rigid(args, stdin);
    assert!(
        o.status.success(),
        "rot rigid {args:?} failed: {}",
        stderr(&o)
    );
    rows(&stdout(&o))
}

/// Runs and expects exit status 2 with `message` on stderr; returns stdout.
fn bad(args: &[&str], stdin: &str, message: &str) -> String {
    let o = rigid(args, stdin);
    assert_eq!(
        o.status.code(),
        Some(2),
        "rot rigid {args:?}: {}",
        stderr(&o)
    );
    let e = stderr(&o);
    assert!(
        e.contains(message),
        "rot rigid {args:?}: expected {message:?} in {e}"
    );
    stdout(&o)
}

fn text(x: &[f64]) -> String {
    x.iter()
        .map(|v| format!("{v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn bits(a: &[f64], b: &[f64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (x, y) in a.iter().zip(b) {
        assert_eq!(
            (x + 0.0).to_bits(),
            (y + 0.0).to_bits(),
            "{what}: {a:?} vs {b:?}"
        );
    }
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Hard cases: generic, angle near 0, near pi, exactly pi, pure translation, identity, nearly
/// pure translation with a large translation, large and tiny translations.
fn cases() -> Vec<Displacement3> {
    let tw = |a: [f64; 6]| Displacement3::exp(Twist3::from_array(a));
    let q = |w: f64, x: f64, y: f64, z: f64, t: [f64; 3]| {
        Displacement3::from_pose_wxyz([w, x, y, z, t[0], t[1], t[2]]).unwrap()
    };
    vec![
        tw([0.3, -0.2, 0.9, 1.0, 2.0, -3.0]),
        tw([1e-9, 2e-9, -1e-9, 0.5, -0.25, 4.0]),
        tw([0.0, 0.0, std::f64::consts::PI - 1e-9, 1.0, 1.0, 1.0]),
        q(0.0, 0.6, 0.0, 0.8, [1.0, -2.0, 0.5]),
        Displacement3::from_translation(Vector3::new(3.0, 0.0, -4.0)),
        Displacement3::IDENTITY,
        tw([1e-7, 0.0, 0.0, 0.0, 1e3, 0.0]),
        q(-0.5, 0.5, -0.5, 0.5, [1e150, -2e150, 3e149]),
        q(0.9, 0.1, 0.2, 0.3, [1e-150, 2e-150, -3e-150]),
    ]
}

fn pose_args(d: Displacement3) -> Vec<String> {
    d.to_pose_wxyz().iter().map(|v| format!("{v}")).collect()
}

/// The library's numbers of a form, as the CLI should print them.
fn library(d: Displacement3, form: &str) -> Vec<f64> {
    match form {
        "pose" => d.to_pose_wxyz().to_vec(),
        "pose-xyzw" => d.to_pose_xyzw().to_vec(),
        "matrix" => d.to_homogeneous().into_iter().flatten().collect(),
        "twist" => d.log().to_array().to_vec(),
        "dual-quat" => d.to_dual_quaternion().to_vec(),
        "screw" => match d.to_screw().unwrap() {
            Screw::Rotation {
                axis,
                point,
                angle,
                translation,
            } => {
                let mut v = axis.to_array().to_vec();
                v.extend(point.to_array());
                v.extend([angle, translation]);
                v
            }
            Screw::Translation(t) if t == Vector3::ZERO => vec![0.0; 8],
            Screw::Translation(t) => {
                let n = t / t.norm();
                let mut v = n.to_array().to_vec();
                v.extend([0.0, 0.0, 0.0, 0.0, n.dot(t)]);
                v
            }
        },
        _ => unreachable!(),
    }
}

const FORMS: [&str; 6] = ["pose", "pose-xyzw", "matrix", "twist", "screw", "dual-quat"];

// ---- convert -----------------------------------------------------------------------------

#[test]
fn every_form_is_the_librarys_bit_for_bit_and_reads_back() {
    for d in cases() {
        let args = pose_args(d);
        let mut a = vec![
            "convert",
            "--from",
            "pose",
            "--to",
            "pose,pose-xyzw,matrix,twist,screw,dual-quat",
        ];
        a.extend(args.iter().map(String::as_str));
        let out = ok(&a, "");
        let mut want = Vec::new();
        for f in FORMS {
            want.extend(library(d, f));
        }
        bits(&out[0], &want, &format!("{d:?}"));
        // Each form read back gives the displacement again.
        for f in FORMS {
            let nums = text(&library(d, f));
            let back = ok(&["convert", "--from", f, "--to", "pose,matrix"], &nums);
            let scale = d.translation().max_abs().max(1.0);
            let want: Vec<f64> = d
                .to_pose_wxyz()
                .into_iter()
                .chain(d.to_homogeneous().into_iter().flatten())
                .collect();
            let err = back[0]
                .iter()
                .zip(&want)
                .enumerate()
                .map(|(i, (x, y))| {
                    let s = if (4..7).contains(&i) || [10, 14, 18].contains(&i) {
                        scale
                    } else {
                        1.0
                    };
                    (x - y).abs() / s
                })
                .fold(0.0, f64::max);
            assert!(err < 1e-14, "{f} of {d:?} reads back {err} off");
        }
    }
}

#[test]
fn output_is_canonical() {
    // w < 0 in, w > 0 out; a rotation by more than pi prints its canonical angle.
    let out = ok(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "pose,dual-quat,twist,screw",
        ],
        "-0.5 -0.5 -0.5 -0.5 1 2 3\n",
    );
    let r = &out[0];
    assert_eq!(&r[..4], &[0.5, 0.5, 0.5, 0.5]);
    assert_eq!(&r[7..11], &[0.5, 0.5, 0.5, 0.5]);
    let w = Vector3::new(r[15], r[16], r[17]);
    assert!(w.norm() <= std::f64::consts::PI);
    let angle = r[27];
    assert!(angle > 0.0 && angle <= std::f64::consts::PI);
    // Twist with |w| = 3 pi / 2 comes back with |w| = pi / 2.
    let out = ok(
        &["convert", "--from", "twist", "--to", "twist"],
        "0 0 4.71238898038469 0 0 0",
    );
    assert!(
        (out[0][2] + std::f64::consts::FRAC_PI_2).abs() < 1e-15,
        "{out:?}"
    );
    // No -0 is printed.
    let o = rigid(
        &["convert", "--from", "pose", "--to", "pose,matrix"],
        "-1 -0 0 -0 -0 0 -0\n",
    );
    assert!(!stdout(&o).contains("-0"), "{}", stdout(&o));
}

#[test]
fn pure_translations_and_the_identity_have_their_screw_layout() {
    let out = ok(
        &["convert", "--from", "pose", "--to", "screw"],
        "1 0 0 0 3 0 4\n1 0 0 0 0 0 0\n",
    );
    assert_eq!(out[0], [0.6, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 5.0]);
    assert_eq!(out[1], [0.0; 8]);
    // And back: angle 0 along the axis; the all-zero screw is the identity.
    let out = ok(
        &["convert", "--from", "screw", "--to", "pose"],
        "0.6 0 0.8 0 0 0 0 5\n0 0 0 0 0 0 0 0\n",
    );
    assert!(max_diff(&out[0], &[1.0, 0.0, 0.0, 0.0, 3.0, 0.0, 4.0]) < 1e-15);
    assert_eq!(out[1], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    // A tiny translation keeps its direction and length.
    let out = ok(
        &["convert", "--from", "pose", "--to", "screw"],
        "1 0 0 0 3e-320 0 4e-320\n",
    );
    assert_eq!(&out[0][..3], &[0.6, 0.0, 0.8]);
    assert!((out[0][7] - 5e-320).abs() <= 5e-324, "{:?}", out[0]);
}

#[test]
fn a_screw_is_a_rotation_about_its_axis_with_a_slide_along_it() {
    // Half turn about the line x = 0, y = 1 (along z), sliding 1 along it.
    let out = ok(
        &["convert", "--from", "screw", "--to", "pose,screw"],
        "0 0 2 0 1 5 3.141592653589793 1",
    );
    let d = Displacement3::from_pose_wxyz(out[0][..7].try_into().unwrap()).unwrap();
    // The axis point nearest the origin is (0, 1, 0) whatever point was given on the axis.
    assert!(
        max_diff(
            &out[0][7..],
            &[0.0, 0.0, 1.0, 0.0, 1.0, 0.0, std::f64::consts::PI, 1.0]
        ) < 1e-15
    );
    let p = d.transform_point(Vector3::new(0.0, 1.0, 7.0));
    assert!((p - Vector3::new(0.0, 1.0, 8.0)).norm() < 1e-15, "{p:?}");
}

#[test]
fn degrees_convert_the_twists_angular_part_and_the_screws_angle_only() {
    // A quarter turn in degrees is exact.
    let out = ok(
        &[
            "convert",
            "--from",
            "screw",
            "--degrees",
            "--to",
            "pose,twist,screw",
        ],
        "0 0 1 1 0 0 90 0.5",
    );
    let h = 0.5f64.sqrt();
    assert_eq!(&out[0][..7], &[h, 0.0, 0.0, h, 1.0, -1.0, 0.5]);
    // twist: wx wy wz in degrees (its length the angle), v as without --degrees.
    assert_eq!(&out[0][7..10], &[0.0, 0.0, 90.0]);
    let plain = ok(
        &["convert", "--from", "screw", "--to", "twist"],
        "0 0 1 1 0 0 1.5707963267948966 0.5",
    );
    assert!(max_diff(&out[0][10..13], &plain[0][3..]) < 1e-15);
    // screw: only the angle.
    assert!(max_diff(&out[0][13..], &[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 90.0, 0.5]) < 1e-15);
    // Twist in degrees in: the rotation exact, the translation from v.
    let out = ok(
        &[
            "convert",
            "--from",
            "twist",
            "--degrees",
            "--to",
            "pose,twist",
        ],
        "0 0 180 0 0 3",
    );
    assert_eq!(&out[0][..4], &[0.0, 0.0, 0.0, 1.0]);
    assert_eq!(&out[0][4..7], &[0.0, 0.0, 3.0]);
    assert_eq!(&out[0][7..], &[0.0, 0.0, 180.0, 0.0, 0.0, 3.0]);
    // Pose, matrix and dual quaternion have no angles: --degrees changes nothing.
    for f in ["pose", "matrix", "dual-quat"] {
        let a = ok(
            &[
                "convert", "--from", "pose", "--to", f, "0.9", "0.1", "0.2", "0.3", "1", "2", "3",
            ],
            "",
        );
        let b = ok(
            &[
                "convert",
                "--from",
                "pose",
                "--degrees",
                "--to",
                f,
                "0.9",
                "0.1",
                "0.2",
                "0.3",
                "1",
                "2",
                "3",
            ],
            "",
        );
        assert_eq!(a, b, "{f}");
    }
    // CSV names the degree columns.
    let o = rigid(
        &[
            "convert",
            "--from",
            "pose",
            "--degrees",
            "--to",
            "twist,screw",
            "--format",
            "csv",
            "1",
            "0",
            "0",
            "0",
            "1",
            "0",
            "0",
        ],
        "",
    );
    let head = stdout(&o).lines().next().unwrap().to_string();
    assert_eq!(
        head,
        "twist_wx_deg,twist_wy_deg,twist_wz_deg,twist_vx,twist_vy,twist_vz,screw_ux,screw_uy,\
         screw_uz,screw_px,screw_py,screw_pz,screw_angle_deg,screw_d"
    );
}

#[test]
fn formats_csv_and_json() {
    let input = "1 0 0 0 1 2 3\n0 1 0 0 0 0 0\n";
    let o = rigid(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "pose-xyzw,dual-quat",
            "--format",
            "csv",
        ],
        input,
    );
    assert!(o.status.success());
    let s = stdout(&o);
    let lines: Vec<&str> = s.lines().collect();
    assert_eq!(
        lines[0],
        "pose_xyzw_x,pose_xyzw_y,pose_xyzw_z,pose_xyzw_w,pose_xyzw_tx,pose_xyzw_ty,pose_xyzw_tz,\
         dual_quat_rw,dual_quat_rx,dual_quat_ry,dual_quat_rz,dual_quat_dw,dual_quat_dx,\
         dual_quat_dy,dual_quat_dz"
    );
    assert_eq!(lines[1], "0,0,0,1,1,2,3,1,0,0,0,0,0.5,1,1.5");
    assert_eq!(lines.len(), 3);
    let o = rigid(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "matrix,screw",
            "--format",
            "json",
        ],
        input,
    );
    let s = stdout(&o);
    let v: serde_json::Value = serde_json::from_str(s.lines().next().unwrap()).unwrap();
    assert_eq!(v["matrix"].as_array().unwrap().len(), 16);
    assert!((v["screw"][7].as_f64().unwrap() - 14f64.sqrt()).abs() < 1e-15);
    let v: serde_json::Value = serde_json::from_str(s.lines().nth(1).unwrap()).unwrap();
    assert_eq!(v["screw"][6], std::f64::consts::PI);
}

#[test]
fn bad_records_name_line_and_field_and_output_is_a_clean_prefix() {
    let input = "1 0 0 0 1 2 3\n# comment\n\n0 1 0 0 0 0 0\n1 0 0 0 x 2 3\n1 0 0 0 1 2\n1 0 0 0 1 2 inf\n0 0 0 0 1 2 3\n1 0 0 0 1 2 3\n";
    let out = bad(
        &["convert", "--from", "pose", "--to", "pose"],
        input,
        "line 5, field 5 (tx): 'x' is not a number",
    );
    assert_eq!(out, "1 0 0 0 1 2 3\n0 1 0 0 0 0 0\n");
    let e = stderr(&rigid(
        &["convert", "--from", "pose", "--to", "pose"],
        input,
    ));
    assert!(
        e.contains("line 6: pose needs 7 numbers (w x y z tx ty tz), got 6"),
        "{e}"
    );
    assert!(
        e.contains("line 7, field 7 (tz): 'inf' is not finite"),
        "{e}"
    );
    assert!(e.contains("line 8: "), "{e}");
    assert!(e.contains("4 bad record"), "{e}");
    // Too many numbers, on the command line.
    bad(
        &[
            "convert", "--from", "twist", "--to", "pose", "1", "2", "3", "4", "5", "6", "7",
        ],
        "",
        "command line: twist needs 6 numbers, got more",
    );
    // A zero screw axis with an angle.
    bad(
        &["convert", "--from", "screw", "--to", "pose"],
        "0 0 0 0 0 0 1 0\n",
        "line 1: the screw axis ux uy uz is zero",
    );
}

#[test]
fn matrices_and_dual_quaternions_are_validated_and_say_by_how_much() {
    let good = "0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 1";
    assert_eq!(
        ok(&["convert", "--from", "matrix", "--to", "pose"], good)[0][4..],
        [1.0, 2.0, 3.0]
    );
    // The last row: the worst entry is named.
    bad(
        &["convert", "--from", "matrix", "--to", "pose"],
        "0 -1 0 1 1 0 0 2 0 0 1 3 0 0.25 0 1\n",
        "line 1, field 14 (m42): ",
    );
    let e = stderr(&rigid(
        &["convert", "--from", "matrix", "--to", "pose"],
        "0 -1 0 1 1 0 0 2 0 0 1 3 0 0.25 0 1\n",
    ));
    assert!(e.contains("by 2.500e-1"), "{e}");
    bad(
        &["convert", "--from", "matrix", "--to", "pose"],
        "0 -1 0 1 1 0 0 2 0 0 1 3 0 0 0 2\n",
        "field 16 (m44)",
    );
    // A block off orthonormal: refused with the deviation, accepted with --orthonormalize.
    let skew = "1 0.001 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
    bad(
        &["convert", "--from", "matrix", "--to", "pose", skew],
        "",
        "--orthonormalize",
    );
    let e = stderr(&rigid(
        &["convert", "--from", "matrix", "--to", "pose", skew],
        "",
    ));
    assert!(e.contains("0.001"), "{e}");
    ok(
        &[
            "convert",
            "--from",
            "matrix",
            "--orthonormalize",
            "--to",
            "pose",
            skew,
        ],
        "",
    );
    // A reflection.
    bad(
        &["convert", "--from", "matrix", "--to", "pose"],
        "-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n",
        "determinant",
    );
    // Dual quaternion: real part not unit, or not orthogonal to the dual part.
    bad(
        &["convert", "--from", "dual-quat", "--to", "pose"],
        "2 0 0 0 0 0 0 0\n",
        "norm of the dual quaternion's real part",
    );
    bad(
        &["convert", "--from", "dual-quat", "--to", "pose"],
        "1 0 0 0 1 0 0 0\n",
        "q_r . q_d",
    );
}

#[test]
fn results_that_overflow_are_errors_never_nan() {
    // A tiny angle with a huge translation across the axis: the axis point overflows.
    let o = rigid(
        &["convert", "--from", "pose", "--to", "pose,screw"],
        "1 1e-300 0 0 0 1e300 0\n1 0 0 0 1 2 3\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "");
    assert!(stderr(&o).contains("line 1"), "{}", stderr(&o));
    // Displacing a point beyond the largest number.
    let o = rigid(
        &[
            "apply", "--from", "pose", "1", "0", "0", "0", "1.7e308", "0", "0",
        ],
        "1.7e308 0 0\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(!stdout(&o).contains("inf") && !stdout(&o).contains("NaN"));
}

#[test]
fn inverse() {
    let d = cases()[0];
    let mut a = vec!["convert", "--from", "pose", "--to", "pose", "--inverse"];
    let args = pose_args(d);
    a.extend(args.iter().map(String::as_str));
    bits(&ok(&a, "")[0], &d.inverse().to_pose_wxyz(), "inverse");
}

// ---- apply -------------------------------------------------------------------------------

#[test]
fn apply_displaces_points_and_rotates_vectors() {
    let d = cases()[0];
    let args = pose_args(d);
    let mut a = vec!["apply", "--from", "pose"];
    a.extend(args.iter().map(String::as_str));
    let pts = "1 0 0\n0,2,0\n\n# c\n-1 2 3.5\n";
    let p = [
        Vector3::X,
        Vector3::new(0.0, 2.0, 0.0),
        Vector3::new(-1.0, 2.0, 3.5),
    ];
    // The rotation acts as its matrix (exact where the matrix is), within 2 eps of the
    // quaternion action.
    let m: rotkit::RotationMatrix = d.rotation_as();
    let t = d.translation();
    let out = ok(&a, pts);
    for (o, p) in out.iter().zip(p) {
        bits(o, &(m * p + t).to_array(), "point");
        assert!(max_diff(o, &d.transform_point(p).to_array()) <= 4.0 * f64::EPSILON * 8.0);
    }
    let mut v = a.clone();
    v.push("--vectors");
    for (o, p) in ok(&v, pts).iter().zip(p) {
        bits(o, &(m * p).to_array(), "vector");
    }
    let mut i = a.clone();
    i.push("--inverse");
    for (o, p) in ok(&i, pts).iter().zip(p) {
        bits(o, &(m.inverse() * (p - t)).to_array(), "inverse point");
        assert!(max_diff(o, &d.inverse_transform_point(p).to_array()) <= 4.0 * f64::EPSILON * 8.0);
    }
    // JSON keys name what was moved.
    let mut j = v.clone();
    j.extend(["--format", "json"]);
    assert!(stdout(&rigid(&j, "1 0 0\n")).starts_with("{\"vector\":["));
    // The lecture's kind of example: a quarter turn about z at (1, 0, 0), by the screw form.
    let out = ok(
        &[
            "apply",
            "--from",
            "screw",
            "--degrees",
            "0",
            "0",
            "1",
            "1",
            "0",
            "0",
            "90",
            "0",
        ],
        "2 0 0\n",
    );
    assert!(max_diff(&out[0], &[1.0, 1.0, 0.0]) < 1e-15, "{out:?}");
}

#[test]
fn apply_is_exact_for_quarter_turns() {
    // A quarter turn about z, given as a matrix or as a screw in degrees: exact images, as
    // `rot apply` gives for rotations.
    let m = [
        "apply", "--from", "matrix", "0", "-1", "0", "1", "1", "0", "0", "2", "0", "0", "1", "3",
        "0", "0", "0", "1",
    ];
    assert_eq!(ok(&m, "1 0 0\n0 1 0\n"), [[1.0, 3.0, 3.0], [0.0, 2.0, 3.0]]);
    let mut inv = m.to_vec();
    inv.push("--inverse");
    assert_eq!(ok(&inv, "1 3 3\n"), [[1.0, 0.0, 0.0]]);
    let s = [
        "apply",
        "--from",
        "screw",
        "--degrees",
        "0",
        "0",
        "1",
        "0",
        "0",
        "0",
        "90",
        "0",
    ];
    assert_eq!(ok(&s, "1 0 0\n"), [[0.0, 1.0, 0.0]]);
}

#[test]
fn apply_errors() {
    let out = bad(
        &["apply", "--from", "pose", "1", "0", "0", "0", "1", "2", "3"],
        "1 2 3\n1 2\n4 5 6\n",
        "line 2: point needs 3 numbers (x y z), got 2",
    );
    assert_eq!(out, "2 4 6\n");
    bad(
        &["apply", "--from", "pose", "1", "0", "0", "0", "1", "2", "3"],
        "1 2 y\n",
        "line 1, field 3 (z)",
    );
    bad(
        &["apply", "--from", "pose", "0", "0", "0", "0", "1", "2", "3"],
        "1 2 3\n",
        "command line",
    );
}

// ---- compose -----------------------------------------------------------------------------

#[test]
fn compose_in_the_lectures_order_and_the_body_frames() {
    let cs = cases();
    let (a, b, c) = (cs[0], cs[3], cs[8]);
    let input: String = [a, b, c]
        .iter()
        .map(|d| text(&d.to_pose_wxyz()) + "\n")
        .collect();
    // Fixed: {A; B; C} = C B A.
    let out = ok(&["compose", "--from", "pose", "--to", "pose"], &input);
    bits(&out[0], &a.then(b).then(c).to_pose_wxyz(), "fixed");
    assert!(max_diff(&out[0], &(c * b * a).to_pose_wxyz()) < 1e-14);
    // Body: A B C.
    let out = ok(&["compose", "--order", "body", "--to", "pose"], &input);
    bits(
        &out[0],
        &a.then_local(b).then_local(c).to_pose_wxyz(),
        "body",
    );
    assert!(max_diff(&out[0], &(a * b * c).to_pose_wxyz()) < 1e-14);
    // Running: one line per record.
    let out = ok(&["compose", "--running", "--to", "pose"], &input);
    assert_eq!(out.len(), 3);
    bits(&out[0], &a.to_pose_wxyz(), "running 1");
    bits(&out[1], &a.then(b).to_pose_wxyz(), "running 2");
    // No input: the identity.
    assert_eq!(
        ok(&["compose", "--to", "pose"], "")[0],
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    );
    // On the command line, separated by `then`: a quarter turn about z, then up by 2.
    let out = ok(
        &[
            "compose",
            "--from",
            "twist",
            "--degrees",
            "0",
            "0",
            "90",
            "1",
            "0",
            "0",
            "then",
            "0",
            "0",
            "0",
            "0",
            "0",
            "2",
            "--to",
            "screw",
        ],
        "",
    );
    assert!(max_diff(&out[0][..3], &[0.0, 0.0, 1.0]) < 1e-15);
    assert!(
        (out[0][6] - 90.0).abs() < 1e-12 && (out[0][7] - 2.0).abs() < 1e-15,
        "{out:?}"
    );
}

#[test]
fn compose_errors() {
    let out = bad(
        &["compose", "--to", "pose"],
        "1 0 0 0 1 2 3\n1 0 0 0 1 2\n",
        "line 2: pose needs 7 numbers",
    );
    assert_eq!(out, "", "no composition is printed");
    let out = bad(
        &["compose", "--running", "--to", "pose"],
        "1 0 0 0 1 2 3\n1 0 0 0 1 2\n",
        "line 2",
    );
    assert_eq!(out, "1 0 0 0 1 2 3\n");
    bad(
        &[
            "compose", "1", "0", "0", "0", "1", "2", "3", "then", "1", "0",
        ],
        "",
        "command line: displacement 2: pose needs 7 numbers",
    );
}

// ---- interpolate -------------------------------------------------------------------------

fn keyframes(ds: &[(f64, Displacement3)]) -> String {
    ds.iter()
        .map(|(t, d)| format!("{t} {}\n", text(&d.to_pose_wxyz())))
        .collect()
}

#[test]
fn screw_interpolation_is_a_constant_twist_and_hits_the_keyframes() {
    let cs = cases();
    let (a, b, c) = (cs[0], cs[3], cs[1]);
    let keys = keyframes(&[(0.0, a), (2.0, b), (3.0, c)]);
    let out = ok(
        &["interpolate", "--at", "0,0.5,2,2.25,3,4,-1", "--to", "pose"],
        &keys,
    );
    assert_eq!(out.len(), 7);
    assert_eq!(out[0][0], 0.0);
    bits(&out[0][1..], &a.to_pose_wxyz(), "at the first keyframe");
    bits(&out[2][1..], &b.to_pose_wxyz(), "at the second keyframe");
    bits(&out[4][1..], &c.to_pose_wxyz(), "at the last keyframe");
    // Bit for bit the library's curve (rotkit::rigid::interpolate::RigidSlerp, screw path).
    let curve = RigidSlerp::new(&[0.0, 2.0, 3.0], &[a, b, c]).unwrap();
    for (k, t) in [0.0, 0.5, 2.0, 2.25, 3.0, 4.0, -1.0]
        .into_iter()
        .enumerate()
    {
        bits(
            &out[k][1..],
            &curve.displacement(t).unwrap().to_pose_wxyz(),
            &format!("t = {t}"),
        );
    }
    bits(&out[1][1..], &sclerp(a, b, 0.25).to_pose_wxyz(), "sclerp");
    // And it is the screw path A (A^-1 B)^s, inside and beyond the ends.
    let rel = a.inverse() * b;
    let near = |row: &[f64], d: Displacement3, what: &str| {
        let e = (Displacement3::from_pose_wxyz(row.try_into().unwrap())
            .unwrap()
            .inverse()
            * d)
            .log()
            .max_abs();
        assert!(e < 1e-14, "{what}: {e}");
    };
    near(&out[1][1..], a * rel.powf(0.25), "ScLERP A (A^-1 B)^s");
    near(
        &out[3][1..],
        b * (b.inverse() * c).powf(0.25),
        "second segment",
    );
    near(
        &out[5][1..],
        b * (b.inverse() * c).powf(2.0),
        "after the last",
    );
    near(&out[6][1..], a * rel.powf(-0.5), "before the first");
    // Constant twist: the halfway point of the halfway point is the quarter point.
    let half = a * rel.powf(0.5);
    let q = half.inverse() * (a * rel.powf(0.75));
    let p = a.inverse() * (a * rel.powf(0.25));
    assert!((q.log() - p.log()).max_abs() < 1e-14);
}

#[test]
fn screw_motion_moves_points_on_a_helix_and_decoupled_on_a_line() {
    // A half turn about z with a slide of 2 along it: the origin's path.
    let a = Displacement3::IDENTITY;
    let b = Displacement3::from_pose_wxyz([0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 2.0]).unwrap();
    let keys = keyframes(&[(0.0, a), (1.0, b)]);
    let ts = "0.1,0.3,0.5,0.7,0.9";
    let screw = ok(&["interpolate", "--at", ts, "--to", "pose"], &keys);
    // The screw axis is the line x = 1, y = 0: the origin stays 1 from it and rises linearly.
    for (k, r) in screw.iter().enumerate() {
        let s = [0.1, 0.3, 0.5, 0.7, 0.9][k];
        let p = Vector3::new(r[5], r[6], r[7]);
        assert!(((p.x - 1.0).hypot(p.y) - 1.0).abs() < 1e-15, "{p:?}");
        assert!((p.z - 2.0 * s).abs() < 1e-15, "{p:?}");
        let angle = 2.0 * r[4].atan2(r[1]);
        assert!((angle - std::f64::consts::PI * s).abs() < 1e-15);
    }
    let dec = ok(
        &["interpolate", "--decoupled", "--at", ts, "--to", "pose"],
        &keys,
    );
    for (k, r) in dec.iter().enumerate() {
        let s = [0.1, 0.3, 0.5, 0.7, 0.9][k];
        assert!(max_diff(&r[5..], &[2.0 * s, 0.0, 2.0 * s]) < 1e-15, "{r:?}");
        let q = UnitQuaternion::IDENTITY.slerp(b.rotation(), s).canonical();
        bits(&r[1..5], &q.to_wxyz(), "decoupled rotation is slerp");
    }
    // At the keyframes both are exact.
    let out = ok(
        &["interpolate", "--decoupled", "--at", "0,1", "--to", "pose"],
        &keys,
    );
    assert_eq!(out[1][1..], b.to_pose_wxyz());
}

#[test]
fn interpolate_reads_other_forms_and_writes_formats() {
    // Keyframes as screws in degrees; CSV with the time first.
    let keys = "0 0 0 1 0 0 0 0 0\n1 0 0 1 1 0 0 90 1\n";
    let o = rigid(
        &[
            "interpolate",
            "--from",
            "screw",
            "--degrees",
            "--at",
            "0.5",
            "--to",
            "screw",
            "--format",
            "csv",
        ],
        keys,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    let mut lines = s.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,screw_ux,screw_uy,screw_uz,screw_px,screw_py,screw_pz,screw_angle_deg,screw_d"
    );
    let r = numbers(lines.next().unwrap());
    assert!(
        max_diff(&r, &[0.5, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 45.0, 0.5]) < 1e-13,
        "{r:?}"
    );
    let o = rigid(
        &["interpolate", "--at", "0.5", "--format", "json"],
        "0 1 0 0 0 0 0 0\n1 1 0 0 0 2 0 0\n",
    );
    assert_eq!(stdout(&o), "{\"t\":0.5,\"pose\":[1,0,0,0,1,0,0]}\n");
}

#[test]
fn interpolate_errors() {
    // Field numbers count the time as field 1.
    bad(
        &["interpolate", "--at", "0.5"],
        "0 1 0 0 0 0 0 0\n1 1 0 0 0 x 0 0\n",
        "line 2, field 6 (tx)",
    );
    bad(
        &["interpolate", "--at", "0.5"],
        "0 1 0 0 0 0 0 0\n",
        "at least 2",
    );
    bad(
        &["interpolate", "--at", "0.5"],
        "0 1 0 0 0 0 0 0\nzz 1 0 0 0 0 0 0\n",
        "line 2, field 1 (time)",
    );
    bad(
        &["interpolate", "--at", "0.5"],
        "1 1 0 0 0 0 0 0\n# c\n1 1 0 0 0 0 0 0\n",
        "line 3, field 1 (time): time 1 repeats",
    );
    bad(
        &["interpolate"],
        "0 1 0 0 0 0 0 0\n1 1 0 0 0 0 0 0\n",
        "no query times",
    );
    // A query far beyond the keyframes overflows: an error, never a NaN.
    let o = rigid(
        &["interpolate", "--at", "0.5,1e308"],
        "0 1 0 0 0 0 0 0\n1 1 0 0 0 1e10 0 0\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "0.5 1 0 0 0 5000000000 0 0\n");
    assert!(stderr(&o).contains("query 2"), "{}", stderr(&o));
}

// ---- help --------------------------------------------------------------------------------

#[test]
fn help_states_the_layouts_and_shows_examples() {
    // `rot rigid` alone shows the forms and examples that need no input file.
    let o = rigid(&[], "");
    let all = stdout(&o) + &stderr(&o);
    for s in [
        "w x y z tx ty tz",
        "x y z w tx ty tz",
        "16 numbers\n",
        "row-major; its last row 0 0 0 1",
        "wx wy wz vx vy vz",
        "ux uy uz px py pz angle d",
        "rw rx ry rz dw dx dy dz",
        "rot rigid convert --from pose --to matrix,screw",
    ] {
        assert!(all.contains(s), "`rot rigid` does not show {s:?}:\n{all}");
    }
    // The first example works as printed.
    let example = all
        .lines()
        .find(|l| l.trim_start().starts_with("rot rigid convert --from screw"))
        .unwrap();
    let words: Vec<&str> = example.split_whitespace().skip(1).collect();
    let o = rot(&words, "");
    assert!(o.status.success(), "{example}: {}", stderr(&o));
    let h = stdout(&rigid(&["convert", "--help"], ""));
    assert!(h.contains("last row must be 0 0 0 1"), "{h}");
    assert!(h.contains("the twist's wx wy wz"), "{h}");
}

// ---- streams and random inputs -----------------------------------------------------------

#[test]
fn invalid_utf8_line_is_consumed_alone_and_numbering_stays_true() {
    let cases: &[(&[&str], &[u8])] = &[
        (
            &["rigid", "convert", "--to", "pose"],
            b"1 0 0 0 0 0 0\n\xff\nBAD\n1 0 0 0 0 0 0\nBAD2\n",
        ),
        (
            &["rigid", "apply", "1", "0", "0", "0", "0", "0", "0"],
            b"1 0 0\n\xff\nBAD\n1 0 0\nBAD2\n",
        ),
        (
            &["rigid", "compose", "--running"],
            b"1 0 0 0 0 0 0\n\xff\nBAD\n1 0 0 0 0 0 0\nBAD2\n",
        ),
    ];
    for (args, input) in cases {
        let o = common::rot_bytes(args, input);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains("line 2: not valid UTF-8"), "{args:?}: {e}");
        assert!(
            e.contains("line 3, field 1") && e.contains("'BAD'"),
            "{args:?}: {e}"
        );
        assert!(
            e.contains("line 5, field 1") && e.contains("'BAD2'"),
            "{args:?}: {e}"
        );
        assert!(!e.contains("line 4"), "{args:?}: {e}");
        assert_eq!(stdout(&o).lines().count(), 1, "{args:?}");
    }
}

/// A small deterministic generator (xorshift), so that failures reproduce.
struct Gen(u64);
impl Gen {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
}

/// Random displacements: angles from 1e-12 to pi (and pi exactly), translations from 1e-100
/// to 1e100.
fn random_cases(n: usize) -> Vec<Displacement3> {
    let mut g = Gen(0x9e37_79b9_7f4a_7c15);
    (0..n)
        .map(|k| {
            let axis = Vector3::new(g.sym(), g.sym(), g.sym());
            let axis = axis / axis.norm();
            let angle = match k % 4 {
                0 => std::f64::consts::PI * g.next(),
                1 => 10f64.powf(-12.0 * g.next()),
                2 => std::f64::consts::PI - 10f64.powf(-12.0 * g.next()),
                _ => std::f64::consts::PI,
            };
            let s = 10f64.powf(200.0 * g.next() - 100.0);
            let t = Vector3::new(g.sym(), g.sym(), g.sym()) * s;
            let q = UnitQuaternion::from_axis_angle(
                rotkit::UnitVector3::from_vector(axis).unwrap(),
                angle,
            );
            Displacement3::from_parts(q, t).unwrap()
        })
        .collect()
}

#[test]
fn random_displacements_round_trip_through_every_form() {
    let ds = random_cases(200);
    let input: String = ds.iter().map(|d| text(&d.to_pose_wxyz()) + "\n").collect();
    for f in FORMS {
        let there = rigid(&["convert", "--from", "pose", "--to", f], &input);
        assert!(there.status.success(), "{f}: {}", stderr(&there));
        let back = ok(&["convert", "--from", f, "--to", "pose"], &stdout(&there));
        assert_eq!(back.len(), ds.len(), "{f}: nothing dropped");
        for (d, b) in ds.iter().zip(&back) {
            let want = d.to_pose_wxyz();
            let scale = d.translation().max_abs();
            // Up to sign: at a half turn q and -q are both canonical (w within rounding of 0).
            let neg: Vec<f64> = want[..4].iter().map(|x| -x).collect();
            let rot = max_diff(&b[..4], &want[..4]).min(max_diff(&b[..4], &neg));
            let tra = max_diff(&b[4..], &want[4..]) / scale;
            assert!(
                rot < 4e-16 && tra < 2e-15,
                "{f} of {want:?}: back as {b:?} ({rot}, {tra})"
            );
        }
    }
}

#[test]
fn random_records_never_print_a_non_finite_number() {
    let mut g = Gen(12345);
    let pick = |g: &mut Gen| -> String {
        let r = g.next();
        let v = if r < 0.1 {
            0.0
        } else if r < 0.2 {
            1.7e308 * g.sym()
        } else if r < 0.3 {
            5e-324 * (g.next() * 8.0).floor()
        } else {
            g.sym() * 10f64.powf(g.sym() * 20.0)
        };
        format!("{v}")
    };
    for f in FORMS {
        let len = match f {
            "pose" | "pose-xyzw" => 7,
            "matrix" => 16,
            "twist" => 6,
            _ => 8,
        };
        for _ in 0..40 {
            let rec: Vec<String> = (0..len).map(|_| pick(&mut g)).collect();
            let o = rigid(
                &[
                    "convert",
                    "--from",
                    f,
                    "--to",
                    "all,pose-xyzw",
                    "--format",
                    "json",
                ],
                &rec.join(" "),
            );
            let out = stdout(&o);
            assert!(
                !out.contains("NaN") && !out.contains("inf"),
                "{f} {rec:?}: {out}"
            );
            match o.status.code() {
                Some(0) => {
                    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
                    assert!(v.is_object());
                }
                Some(2) => assert!(
                    out.is_empty() && stderr(&o).contains("line 1"),
                    "{f} {rec:?}: {}",
                    stderr(&o)
                ),
                c => panic!("{f} {rec:?}: status {c:?}: {}", stderr(&o)),
            }
        }
    }
}

#[test]
fn interpolation_velocities_are_the_derivative_in_the_body_and_space_frames() {
    let cs = cases();
    let keys = keyframes(&[(0.0, cs[0]), (2.0, cs[3]), (2.5, cs[1])]);
    let pose = |r: &[f64]| Displacement3::from_pose_wxyz(r[1..8].try_into().unwrap()).unwrap();
    let h = 1e-5;
    for decoupled in [false, true] {
        for frame in ["body", "space"] {
            // Central differences about t = 0.3 and 2.1 (error O(h^2)).
            let at = "0.29999,0.3,0.30001,2.09999,2.1,2.10001";
            let mut args = vec!["interpolate", "--at", at, "--velocity", frame];
            if decoupled {
                args.push("--decoupled");
            }
            let out = ok(&args, &keys);
            for k in [1, 4] {
                let (dm, d0, dp) = (pose(&out[k - 1]), pose(&out[k]), pose(&out[k + 1]));
                let fd = if frame == "body" {
                    (d0.inverse() * dp).log() - (d0.inverse() * dm).log()
                } else {
                    (dp * d0.inverse()).log() - (dm * d0.inverse()).log()
                } * (0.5 / h);
                let xi = Twist3::from_array(out[k][8..].try_into().unwrap());
                assert!(
                    (fd - xi).max_abs() < 1e-6,
                    "{frame} decoupled={decoupled} at row {k}: {xi:?} vs differences {fd:?}"
                );
            }
            if !decoupled && frame == "body" {
                // Constant on a segment: log(A^-1 B) / (tb - ta).
                let want = ((cs[0].inverse() * cs[3]).log() * 0.5).to_array();
                bits(&out[0][8..], &want, "body velocity of the first segment");
            }
        }
    }
    // Degrees scale the angular part only; CSV names the columns.
    let o = rigid(
        &[
            "interpolate",
            "--at",
            "0.5",
            "--velocity",
            "body",
            "--degrees",
            "--format",
            "csv",
        ],
        "0 1 0 0 0 0 0 0\n1 0 0 0 1 0 0 3\n",
    );
    let s = stdout(&o);
    let mut l = s.lines();
    assert!(l.next().unwrap().ends_with("body_velocity_wx_deg,body_velocity_wy_deg,body_velocity_wz_deg,body_velocity_vx,body_velocity_vy,body_velocity_vz"));
    let r = numbers(l.next().unwrap());
    assert_eq!(&r[8..11], &[0.0, 0.0, 180.0]);
}

#[test]
fn spline_interpolation_is_the_librarys_c2_curve() {
    let cs = cases();
    let (ts, ds) = ([0.0, 1.0, 2.5, 3.0], [cs[0], cs[3], cs[1], cs[8]]);
    let keys = keyframes(&ts.iter().copied().zip(ds).collect::<Vec<_>>());
    let at = [-0.5, 0.0, 0.4, 1.0, 1.7, 2.5, 2.9, 3.0, 3.5];
    let list: Vec<String> = at.iter().map(|t| t.to_string()).collect();
    // `--at=` because the list starts with a minus sign.
    let list = format!("--at={}", list.join(","));
    let spline = rotkit::rigid::interpolate::RigidSpline::new(&ts, &ds).unwrap();
    for frame in ["body", "space"] {
        let out = ok(
            &["interpolate", "--spline", &list, "--velocity", frame],
            &keys,
        );
        let f = if frame == "body" {
            rotkit::VelocityFrame::Body
        } else {
            rotkit::VelocityFrame::Space
        };
        for (k, &t) in at.iter().enumerate() {
            bits(
                &out[k][1..8],
                &spline.displacement(t).unwrap().to_pose_wxyz(),
                &format!("t = {t}"),
            );
            bits(
                &out[k][8..],
                &spline.twist(t, f).unwrap().to_array(),
                &format!("{frame} twist at {t}"),
            );
        }
        // Keyframes exactly at their times.
        bits(&out[3][1..8], &ds[1].to_pose_wxyz(), "keyframe 2");
    }
    // The velocity is continuous across a keyframe (C2), unlike the piecewise screw path's.
    let around = "0.9999999,1.0000001";
    let s = ok(
        &[
            "interpolate",
            "--spline",
            "--at",
            around,
            "--velocity",
            "body",
        ],
        &keys,
    );
    assert!(max_diff(&s[0][8..], &s[1][8..]) < 1e-5, "{s:?}");
    let p = ok(
        &["interpolate", "--at", around, "--velocity", "body"],
        &keys,
    );
    assert!(max_diff(&p[0][8..], &p[1][8..]) > 0.1, "{p:?}");
    // --spline is its own path: not with --decoupled.
    let o = rigid(
        &["interpolate", "--spline", "--decoupled", "--at", "1"],
        &keys,
    );
    assert_eq!(o.status.code(), Some(2));
}

// ---- mean --------------------------------------------------------------------------------

#[test]
fn mean_is_the_librarys_bi_invariant_or_decoupled_mean() {
    use rotkit::rigid::mean::{bi_invariant_mean, decoupled_mean};
    let cs = cases();
    let ds = [cs[0], cs[1], cs[8], cs[6]];
    let input = "# poses\n".to_string()
        + &ds
            .iter()
            .map(|d| text(&d.to_pose_wxyz()) + "\n")
            .collect::<String>();
    let out = ok(&["mean", "--to", "pose,twist"], &input);
    assert_eq!(out.len(), 1);
    let m = bi_invariant_mean(&ds, None).unwrap();
    let mut want = m.to_pose_wxyz().to_vec();
    want.extend(m.log().to_array());
    bits(&out[0], &want, "bi-invariant mean");
    // Bi-invariant: moving every displacement by g on the left and h on the right moves the
    // mean alike.
    let (g, h) = (cs[3], cs[2]);
    let moved: String = ds
        .iter()
        .map(|d| text(&(g * *d * h).to_pose_wxyz()) + "\n")
        .collect();
    let mm = ok(&["mean"], &moved);
    let e = (Displacement3::from_pose_wxyz(mm[0][..].try_into().unwrap())
        .unwrap()
        .inverse()
        * (g * m * h))
        .log()
        .max_abs();
    assert!(e < 1e-13, "{e}");
    // Weighted, from a file; decoupled.
    let dir = std::env::temp_dir().join(format!("rot-rigid-mean-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wf = dir.join("w.txt");
    std::fs::write(&wf, "1\n# c\n2\n0.5\n0\n").unwrap();
    let wfs = wf.to_str().unwrap();
    let w = [1.0, 2.0, 0.5, 0.0];
    let out = ok(&["mean", "--weights", wfs], &input);
    bits(
        &out[0],
        &bi_invariant_mean(&ds, Some(&w)).unwrap().to_pose_wxyz(),
        "weighted",
    );
    let o = rigid(
        &["mean", "--decoupled", "--weights", wfs, "--format", "json"],
        &input,
    );
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    let got: Vec<f64> = v["pose"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // Within rounding of the library's: the records are read back from their printed poses,
    // whose quaternions `from_pose_wxyz` normalises again (not idempotent to the last bit).
    let want = decoupled_mean(&ds, Some(&w)).unwrap().to_pose_wxyz();
    assert!(
        max_diff(&got, &want) <= 4.0 * f64::EPSILON * 2.0,
        "decoupled: {got:?} vs {want:?}"
    );
    // Screws in degrees in, screw in degrees out: the mean of two quarter-turn screws about z
    // through (1, 0, 0) with slides 0 and 2 is ... the same screw with slide 1.
    let out = ok(
        &["mean", "--from", "screw", "--degrees", "--to", "screw"],
        "0 0 1 1 0 0 90 0\n0 0 1 1 0 0 90 2\n",
    );
    assert!(
        max_diff(&out[0], &[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 90.0, 1.0]) < 1e-13,
        "{out:?}"
    );
    // Errors.
    std::fs::write(&wf, "1\n-2\n").unwrap();
    bad(
        &["mean", "--weights", wfs],
        &input,
        "line 2, field 1 (weight): weight -2 is negative",
    );
    std::fs::write(&wf, "1\n2\n").unwrap();
    bad(
        &["mean", "--weights", wfs],
        &input,
        "2 weight(s) for 4 displacement(s)",
    );
    let out = bad(
        &["mean"],
        "1 0 0 0 0 0 0\n1 0 0 0 0 x 0\n1 0 0\n",
        "line 2, field 6 (ty)",
    );
    assert_eq!(out, "");
    bad(
        &["mean"],
        "1 0 0 0 0 0 0\n1 0 0 0 0 x 0\n1 0 0\n",
        "line 3: pose needs 7 numbers",
    );
    bad(&["mean"], "", "no displacements");
    bad(&["mean"], "1 0 0 0 0 0 0\n0 0 0 1 2 0 0\n", "not unique");
    let _ = std::fs::remove_dir_all(&dir);
}

// ---- align -------------------------------------------------------------------------------

#[test]
fn align_recovers_a_rigid_displacement_and_a_similarity() {
    use rotkit::uses::register::{register_rigid, register_similarity};
    let d = cases()[0];
    let from = [
        Vector3::ZERO,
        Vector3::X,
        Vector3::new(0.0, 2.0, 0.0),
        Vector3::new(0.5, -1.0, 3.0),
        Vector3::new(-2.0, 1.0, 1.0),
    ];
    let to: Vec<Vector3> = from.iter().map(|p| d.transform_point(*p)).collect();
    let pairs: String = from
        .iter()
        .zip(&to)
        .map(|(f, t)| format!("{} {}\n", text(&f.to_array()), text(&t.to_array())))
        .collect();
    let out = ok(
        &["align", "--to", "pose"],
        &("# pairs\n".to_string() + &pairs),
    );
    let fit = register_rigid(&from, &to, None).unwrap();
    let mut want = fit.displacement.to_pose_wxyz().to_vec();
    want.push(fit.rssd);
    bits(&out[0], &want, "rigid fit");
    assert!(max_diff(&out[0][..7], &d.to_pose_wxyz()) < 1e-14, "{out:?}");
    assert!(out[0][7] < 1e-14);
    // A similarity: scale 3; the scale is printed before the rssd.
    let to3: Vec<Vector3> = from
        .iter()
        .map(|p| d.rotation() * (*p * 3.0) + d.translation())
        .collect();
    let pairs3: String = from
        .iter()
        .zip(&to3)
        .map(|(f, t)| format!("{} {}\n", text(&f.to_array()), text(&t.to_array())))
        .collect();
    let o = rigid(
        &["align", "--scale", "--to", "pose", "--format", "csv"],
        &pairs3,
    );
    let s = stdout(&o);
    let mut lines = s.lines();
    assert_eq!(
        lines.next().unwrap(),
        "pose_w,pose_x,pose_y,pose_z,pose_tx,pose_ty,pose_tz,scale,rssd"
    );
    let r = numbers(lines.next().unwrap());
    let fit = register_similarity(&from, &to3, None).unwrap();
    assert_eq!(r[7], fit.scale);
    assert!((r[7] - 3.0).abs() < 1e-14 && r[8] < 1e-13, "{r:?}");
    // Weights as a 7th column; a zero weight drops the pair (an outlier).
    let mut weighted: String = from
        .iter()
        .zip(&to)
        .map(|(f, t)| format!("{} {} 1\n", text(&f.to_array()), text(&t.to_array())))
        .collect();
    weighted.push_str("9 9 9 -50 40 30 0\n");
    let out = ok(&["align", "--to", "pose"], &weighted);
    assert!(max_diff(&out[0][..7], &d.to_pose_wxyz()) < 1e-14, "{out:?}");
    // From a file, with the output in the other forms and degrees.
    let dir = std::env::temp_dir().join(format!("rot-rigid-align-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("pairs.txt");
    std::fs::write(&f, &pairs).unwrap();
    let out = ok(
        &[
            "align",
            "--pairs",
            f.to_str().unwrap(),
            "--to",
            "screw",
            "--degrees",
        ],
        "",
    );
    let Screw::Rotation { angle, .. } = d.to_screw().unwrap() else {
        unreachable!()
    };
    assert!((out[0][6] - angle.to_degrees()).abs() < 1e-12, "{out:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn align_errors() {
    let out = bad(
        &["align"],
        "0 0 0 1 1 1\n1 0 0 2 1 1\n0 1 x 1 2 1\n1 1\n",
        "line 3, field 3 (fz)",
    );
    assert_eq!(out, "");
    bad(
        &["align"],
        "0 0 0 1 1 1\n1 0 0 2 1 1\n0 1 x 1 2 1\n1 1\n",
        "line 4: a point pair is 6 numbers",
    );
    bad(
        &["align"],
        "0 0 0 1 1 1 1\n1 0 0 2 1 1\n0 1 0 1 2 1 1\n",
        "line 2: has no weight but line 1 has one",
    );
    bad(
        &["align"],
        "0 0 0 1 1 1 -1\n1 0 0 2 1 1 1\n0 1 0 1 2 1 1\n",
        "line 1, field 7 (w): weight -1 is negative",
    );
    bad(&["align"], "0 0 0 1 1 1\n1 0 0 2 1 1\n", "point pairs: ");
    // Points on a line: a note, and the smallest rotation.
    let o = rigid(&["align"], "0 0 0 0 0 0\n1 0 0 0 1 0\n2 0 0 0 2 0\n");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("not determined"), "{}", stderr(&o));
}
