//! End-to-end tests: run the `rot` binary as a user would.

mod common;
use common::{numbers, rot, stderr, stdout};

#[test]
fn no_arguments_prints_the_tour() {
    let o = rot(&[], "");
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(
        s.contains("^B_A R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]"),
        "{s}"
    );
    assert!(s.contains("R (0, 1, 0) = (0 0 1)"), "{s}");
    for name in ["quat", "quat-xyzw", "matrix", "axis-angle", "rotvec", "mrp"] {
        assert!(
            s.lines().any(|l| l.trim_start().starts_with(name)),
            "{name} missing from tour"
        );
    }
    assert!(s.contains("Rodrigues"));
    assert!(s.contains("--help"));
}

#[test]
fn lecture_example_converts_exactly() {
    let o = rot(
        &[
            "convert",
            "--from",
            "matrix",
            "--to",
            "axis-angle",
            "1",
            "0",
            "0",
            "0",
            "0",
            "-1",
            "0",
            "1",
            "0",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1 0 0 1.5707963267948966\n");
    let o = rot(
        &[
            "convert",
            "--from",
            "matrix",
            "--to",
            "axis-angle",
            "--degrees",
            "1,0,0,0,0,-1,0,1,0",
        ],
        "",
    );
    assert_eq!(stdout(&o), "1 0 0 90\n");
}

#[test]
fn printed_numbers_round_trip_to_the_same_f64() {
    // The library's own result, compared bit for bit with what the CLI printed.
    let q = rotkit::UnitQuaternion::from_wxyz([0.3, -0.1, 0.7, 0.2])
        .unwrap()
        .canonical();
    let m = q.to_rotation_matrix().to_rows();
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat,matrix",
            "0.3",
            "-0.1",
            "0.7",
            "0.2",
        ],
        "",
    );
    let got = numbers(stdout(&o).trim());
    let want: Vec<f64> = q
        .to_wxyz()
        .into_iter()
        .chain(m.into_iter().flatten())
        .collect();
    assert_eq!(got.len(), 13);
    for (g, w) in got.iter().zip(&want) {
        assert_eq!(g.to_bits(), w.to_bits(), "{g} vs {w}");
    }
}

#[test]
fn quaternion_orders_are_explicit() {
    let o = rot(
        &[
            "convert",
            "--from",
            "quat-xyzw",
            "--to",
            "quat,quat-xyzw",
            "0",
            "0",
            "1",
            "0",
        ],
        "",
    );
    assert_eq!(stdout(&o), "0 0 0 1 0 0 1 0\n");
    // Canonical sign on output: w > 0.
    let o = rot(
        &[
            "convert", "--from", "quat", "--to", "quat", "-1", "0", "0", "0",
        ],
        "",
    );
    assert_eq!(stdout(&o), "1 0 0 0\n");
}

#[test]
fn stdin_records_keep_order_and_skip_blank_and_comment_lines() {
    let input = "# header comment\n1 0 0 0\n\n   \n0, 0, 0, 1\n0 1 0 0\n";
    let o = rot(&["convert", "--from", "quat", "--to", "rotvec"], input);
    assert!(o.status.success());
    let pi = std::f64::consts::PI.to_string();
    assert_eq!(stdout(&o), format!("0 0 0\n0 0 {pi}\n{pi} 0 0\n"));
}

#[test]
fn bad_record_names_line_and_field_and_output_is_a_clean_prefix() {
    let input = "1 0 0 0\n0 1 0 0\n1 abc 0 0\n0 0 1 0\n1 0 0\n0 0 0 0\n";
    let o = rot(&["convert", "--from", "quat", "--to", "quat"], input);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "1 0 0 0\n0 1 0 0\n");
    let e = stderr(&o);
    assert!(
        e.contains("line 3, field 2 (x): 'abc' is not a number"),
        "{e}"
    );
    assert!(e.contains("line 5: quat needs 4 numbers"), "{e}");
    assert!(e.contains("line 6: quaternion has zero length"), "{e}");
    assert!(e.contains("3 bad record"), "{e}");
}

#[test]
fn non_finite_and_wrong_counts_are_errors() {
    for (args, needle) in [
        (
            vec!["--from", "rotvec", "--to", "quat", "1", "nan", "0"],
            "field 2 (y): 'nan' is not finite",
        ),
        (
            vec!["--from", "rotvec", "--to", "quat", "inf", "0", "0"],
            "field 1 (x): 'inf' is not finite",
        ),
        (
            vec!["--from", "mrp", "--to", "quat", "1", "2"],
            "mrp needs 3 numbers",
        ),
        (
            vec!["--from", "mrp", "--to", "quat", "1", "2", "3", "4"],
            "mrp needs 3 numbers",
        ),
        (
            vec!["--from", "axis-angle", "--to", "quat", "0", "0", "0", "1"],
            "field 1 (nx): axis has zero length",
        ),
    ] {
        let mut a = vec!["convert"];
        a.extend(args);
        let o = rot(&a, "");
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
        assert_eq!(stdout(&o), "");
    }
}

#[test]
fn matrices_are_checked_and_orthonormalize_is_explicit() {
    let o = rot(
        &[
            "convert", "--from", "matrix", "--to", "quat", "1", "0", "0", "0", "1", "0", "0", "0",
            "-1",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("reflection"), "{}", stderr(&o));

    let skew = ["1", "0.001", "0", "0", "1", "0", "0", "0", "1"];
    let mut a = vec!["convert", "--from", "matrix", "--to", "matrix"];
    a.extend(skew);
    let o = rot(&a, "");
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("columns 1 and 2 have dot product 0.001") && e.contains("--orthonormalize"),
        "{e}"
    );

    a.push("--orthonormalize");
    let o = rot(&a, "");
    assert!(o.status.success());
    let m = numbers(stdout(&o).trim());
    let r =
        rotkit::Matrix3::from_rows([[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]);
    assert!(
        rotkit::RotationMatrix::from_matrix(r, 1e-15).is_ok(),
        "output is a rotation to 1e-15"
    );

    // Within 1e-6 it is accepted and replaced by its nearest rotation.
    let o = rot(
        &[
            "convert", "--from", "matrix", "--to", "matrix", "1", "1e-7", "0", "0", "1", "0", "0",
            "0", "1",
        ],
        "",
    );
    assert!(o.status.success());
    let m = numbers(stdout(&o).trim());
    assert!(
        (m[1] - 5e-8).abs() < 1e-15 && (m[3] + 5e-8).abs() < 1e-15,
        "{m:?}"
    );
}

#[test]
fn csv_has_a_header_and_json_parses() {
    let o = rot(
        &[
            "convert",
            "--from",
            "rotvec",
            "--to",
            "quat,axis-angle",
            "--format",
            "csv",
            "--degrees",
        ],
        "0 0 90\n",
    );
    let s = stdout(&o);
    let mut lines = s.lines();
    assert_eq!(
        lines.next().unwrap(),
        "quat_w,quat_x,quat_y,quat_z,axis_angle_nx,axis_angle_ny,axis_angle_nz,axis_angle_angle_deg"
    );
    let row = numbers(lines.next().unwrap());
    assert_eq!(row.len(), 8);
    assert!((row[7] - 90.0).abs() < 1e-13);

    let o = rot(
        &[
            "convert", "--from", "quat", "--to", "all", "--format", "json",
        ],
        "1 2 3 4\n4 3 2 1\n",
    );
    let s = stdout(&o);
    assert_eq!(s.lines().count(), 2);
    for line in s.lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        for (k, n) in [
            ("quat", 4),
            ("quat-xyzw", 4),
            ("matrix", 9),
            ("axis-angle", 4),
            ("rotvec", 3),
            ("mrp", 3),
        ] {
            assert_eq!(v[k].as_array().unwrap().len(), n, "{k}");
        }
    }
}

#[test]
fn negative_numbers_and_identity_axis_angle() {
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--to",
            "axis-angle",
            "0",
            "-1",
            "0",
            "-0.5",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0 1 0 0.5\n");
    // The identity prints as 0 0 0 0 and reads back.
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "axis-angle",
            "1",
            "0",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(stdout(&o), "0 0 0 0\n");
    let o = rot(
        &[
            "convert",
            "--from",
            "axis-angle",
            "--to",
            "quat",
            "0",
            "0",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(stdout(&o), "1 0 0 0\n");
}

#[test]
fn unknown_representation_is_a_usage_error() {
    let o = rot(
        &["convert", "--from", "eular", "--to", "quat", "1", "2", "3"],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unknown representation 'eular'"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn many_records_stay_in_order() {
    let mut input = String::new();
    for i in 0..5000 {
        let t = i as f64 * 1e-3;
        input.push_str(&format!("0 0 {t}\n"));
    }
    let o = rot(&["convert", "--from", "rotvec", "--to", "rotvec"], &input);
    assert!(o.status.success());
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 5000);
    for (i, line) in out.lines().enumerate() {
        let z = numbers(line)[2];
        let t = i as f64 * 1e-3;
        let wrapped = if t > std::f64::consts::PI {
            t - 2.0 * std::f64::consts::PI
        } else {
            t
        };
        assert!((z - wrapped).abs() < 1e-14, "line {i}: {z} vs {wrapped}");
    }
}

#[test]
fn euler_sequences_convert_both_ways() {
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYZ",
            "--degrees",
            "--to",
            "euler:ZYZ,quat",
            "30",
            "45",
            "60",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v = numbers(stdout(&o).trim());
    for (got, want) in v[..3].iter().zip([30.0, 45.0, 60.0]) {
        assert!((got - want).abs() < 1e-13, "{got} vs {want}");
    }
    // --degrees: the angles reduced exactly (rotkit::degrees), not through to_radians.
    let q: [f64; 4] =
        rotkit::UnitQuaternion::from_euler_degrees([30.0, 45.0, 60.0], "ZYZ".parse().unwrap())
            .canonical()
            .to_wxyz();
    for (got, want) in v[3..].iter().zip(q) {
        assert_eq!(got.to_bits(), want.to_bits());
    }
    // Intrinsic ZYX (a, b, c) is extrinsic xyz (c, b, a).
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYX",
            "--to",
            "euler:xyz",
            "0.1",
            "0.2",
            "0.3",
        ],
        "",
    );
    let v = numbers(stdout(&o).trim());
    assert!(
        (v[0] - 0.3).abs() < 1e-15 && (v[1] - 0.2).abs() < 1e-15 && (v[2] - 0.1).abs() < 1e-15,
        "{v:?}"
    );
    // CSV header names the sequence, JSON keys it.
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "euler:zyx",
            "--format",
            "csv",
            "--degrees",
            "1",
            "0",
            "0",
            "0",
        ],
        "",
    );
    assert_eq!(
        stdout(&o),
        "euler_zyx_angle1_deg,euler_zyx_angle2_deg,euler_zyx_angle3_deg\n0,0,0\n"
    );
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "euler:ZYZ",
            "--format",
            "json",
            "0",
            "0",
            "0",
            "1",
        ],
        "",
    );
    let j: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(j["euler:ZYZ"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_euler_sequences_are_usage_errors() {
    for (seq, needle) in [
        ("euler", "needs a sequence"),
        ("euler:ZZY", "consecutive axes"),
        ("euler:ZyZ", "upper case"),
    ] {
        let o = rot(
            &["convert", "--from", "quat", "--to", seq, "1", "0", "0", "0"],
            "",
        );
        assert_eq!(o.status.code(), Some(2));
        assert!(stderr(&o).contains(needle), "{seq}: {}", stderr(&o));
    }
    let o = rot(
        &["convert", "--from", "euler:XYZ", "--to", "quat", "1", "2"],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("euler:XYZ needs 3 numbers"),
        "{}",
        stderr(&o)
    );
}
