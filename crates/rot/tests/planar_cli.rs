//! End-to-end tests of `rot planar`: run the binary as a user would.

mod common;
use common::{numbers, rot, stderr, stdout};

use rotkit::{Displacement2, Pole, Twist2, Vector2};
use std::f64::consts::{FRAC_PI_2, PI};
use std::process::Output;

fn planar(args: &[&str], stdin: &str) -> Output {
    let mut a = vec!["planar"];
    a.extend_from_slice(args);
    rot(&a, stdin)
}

fn bits(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x.to_bits(), (y + 0.0).to_bits(), "{a:?} vs {b:?}");
    }
}

#[test]
fn lecture_forms_convert() {
    // A quarter turn about the origin, then (1, -1): a quarter turn about (1, 0).
    let o = planar(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "pole,pose",
            "--degrees",
            "1",
            "-1",
            "90",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1 0 90 1 -1 90\n");
    // ... and back from the pole form.
    let o = planar(
        &[
            "convert",
            "--from",
            "pole",
            "--to",
            "pose",
            "--degrees",
            "1",
            "0",
            "90",
        ],
        "",
    );
    let got = numbers(stdout(&o).trim());
    assert!((got[0] - 1.0).abs() < 1e-15 && (got[1] + 1.0).abs() < 1e-15 && got[2] == 90.0);
    // A translation is its own form; a pole of angle 0 is the identity.
    let o = planar(
        &[
            "convert",
            "--from",
            "translation",
            "--to",
            "translation,pose,matrix",
            "3",
            "4",
        ],
        "",
    );
    assert_eq!(stdout(&o), "3 4 3 4 0 1 0 3 0 1 4 0 0 1\n");
    let o = planar(
        &["convert", "--from", "pole", "--to", "pose", "5", "5", "0"],
        "",
    );
    assert_eq!(stdout(&o), "0 0 0\n");
}

#[test]
fn printed_numbers_are_the_library_results_bit_for_bit() {
    let d = Displacement2::from_pose(0.3, -1.7, 2.9).unwrap();
    let o = planar(
        &[
            "convert", "--from", "pose", "--to", "all,pole", "0.3", "-1.7", "2.9",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let got = numbers(stdout(&o).trim());
    let mut want: Vec<f64> = d.to_pose().to_vec();
    want.extend(d.to_homogeneous().into_iter().flatten());
    let xi = d.log();
    want.extend(xi.to_array());
    let Pole::Rotation { center, angle } = d.to_pole().unwrap() else {
        panic!()
    };
    want.extend([center.x, center.y, angle]);
    bits(&got, &want);
    // The twist form reads back through the exponential.
    let o = planar(
        &[
            "convert",
            "--from",
            "twist",
            "--to",
            "pose",
            &xi.vx.to_string(),
            &xi.vy.to_string(),
            &xi.omega.to_string(),
        ],
        "",
    );
    let e = Displacement2::exp(Twist2::new(xi.vx, xi.vy, xi.omega));
    bits(&numbers(stdout(&o).trim()), &e.to_pose());
}

#[test]
fn stdin_records_keep_order_and_skip_blank_and_comment_lines() {
    let input = "# poses\n1 0 0\n\n  \n0, 0, 3.141592653589793\n2 2 -1\n";
    let o = planar(&["convert", "--from", "pose", "--to", "pose"], input);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        format!("1 0 0\n0 0 {PI}\n2 2 -1\n"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn formats_csv_and_json() {
    let o = planar(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "pose,translation",
            "--format",
            "csv",
            "--degrees",
        ],
        "1 2 0\n",
    );
    assert_eq!(
        stdout(&o),
        "pose_dx,pose_dy,pose_theta_deg,translation_dx,translation_dy\n1,2,0,1,2\n"
    );
    let o = planar(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "pose,twist",
            "--format",
            "json",
        ],
        "1 2 0\n",
    );
    let line = stdout(&o);
    let v: serde_json::Value = serde_json::from_str(line.trim()).unwrap();
    let get = |k: &str| -> Vec<f64> {
        v[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    assert_eq!(get("pose"), [1.0, 2.0, 0.0]);
    assert_eq!(get("twist"), [1.0, 2.0, 0.0]);
}

#[test]
fn bad_records_name_line_and_field_and_output_is_a_clean_prefix() {
    let input = "1 0 0\n0 1 0\n1 abc 0\n0 0 1\n1 0\n1 0 nan\n";
    let o = planar(&["convert", "--from", "pose", "--to", "pose"], input);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "1 0 0\n0 1 0\n");
    let e = stderr(&o);
    assert!(
        e.contains("line 3, field 2 (dy): 'abc' is not a number"),
        "{e}"
    );
    assert!(
        e.contains("line 5: pose needs 3 numbers (dx dy theta), got 2"),
        "{e}"
    );
    assert!(
        e.contains("line 6, field 3 (theta): 'nan' is not finite"),
        "{e}"
    );
    assert!(e.contains("3 bad record"), "{e}");
}

#[test]
fn forms_that_do_not_exist_are_record_errors() {
    // A pure translation has no pole; a rotation is not a translation.
    let o = planar(
        &["convert", "--from", "pose", "--to", "pole"],
        "1 0 0.5\n1 0 0\n0 0 1\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o).lines().count(), 1);
    let e = stderr(&o);
    assert!(
        e.contains("line 2: a pure translation (by 1, 0) has no pole"),
        "{e}"
    );
    let o = planar(
        &[
            "convert",
            "--from",
            "pose",
            "--to",
            "translation",
            "--degrees",
            "1",
            "0",
            "30",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    // The angle to rounding (30 degrees has no exact radian double): 30 or a neighbour.
    let e = stderr(&o);
    let by = e
        .split("not a pure translation: it also rotates by ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse::<f64>().ok());
    assert!(by.is_some_and(|a| (a - 30.0).abs() < 1e-13), "{e}");
    // A pole beyond the largest number.
    let o = planar(
        &[
            "convert", "--from", "pose", "--to", "pole", "1e300", "0", "1e-20",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("beyond the largest finite number"),
        "{}",
        stderr(&o)
    );
    // Tiny angles are fine: the pole is far away but exact.
    let o = planar(
        &[
            "convert", "--from", "pose", "--to", "pole", "2", "0", "1e-12",
        ],
        "",
    );
    let got = numbers(stdout(&o).trim());
    assert!((got[1] - 2e12).abs() < 1e-3 && got[2] == 1e-12, "{got:?}");
}

#[test]
fn matrices_are_validated() {
    let rows = |m: &str| {
        let mut a = vec!["convert", "--from", "matrix", "--to", "pose"];
        a.extend(m.split(' '));
        planar(&a, "")
    };
    let o = rows("0 -1 1 1 0 2 0 0 1");
    assert_eq!(stdout(&o), format!("1 2 {}\n", FRAC_PI_2));
    let o = rows("1 0 0 0 1.1 0 0 0 1");
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("column 2 has length 1.1"), "{e}");
    assert!(e.contains("--orthonormalize"), "{e}");
    let o = rows("1 0 0 0 -1 0 0 0 1");
    assert!(stderr(&o).contains("reflection"), "{}", stderr(&o));
    let o = rows("1 0 0 0 1 0 0.5 0 1");
    assert!(stderr(&o).contains("not homogeneous"), "{}", stderr(&o));
    let o = planar(
        &[
            "convert",
            "--from",
            "matrix",
            "--to",
            "pose",
            "--orthonormalize",
            "2 0 5 0 0.5 6 0 0 1",
        ],
        "",
    );
    assert_eq!(stdout(&o), "5 6 0\n", "{}", stderr(&o));
}

#[test]
fn apply_displaces_points_and_not_vectors() {
    let o = planar(&["apply", "--degrees", "1", "2", "90"], "1 0\n0,1\n# c\n");
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<Vec<f64>> = stdout(&o).lines().map(numbers).collect();
    let d = Displacement2::from_pose(1.0, 2.0, 90f64.to_radians()).unwrap();
    bits(
        &lines[0],
        &d.transform_point(Vector2::new(1.0, 0.0)).to_array(),
    );
    bits(
        &lines[1],
        &d.transform_point(Vector2::new(0.0, 1.0)).to_array(),
    );
    let o = planar(
        &["apply", "--vectors", "--format", "json", "5", "5", "0"],
        "1 2\n",
    );
    assert_eq!(stdout(&o), "{\"vector\":[1,2]}\n");
    // The pole form: a half turn about (1, 0).
    let o = planar(
        &["apply", "--from", "pole", "--degrees", "1", "0", "180"],
        "0 0\n",
    );
    let p = numbers(stdout(&o).trim());
    assert!((p[0] - 2.0).abs() < 1e-15 && p[1].abs() < 1e-15, "{p:?}");
    // --inverse undoes it.
    let o = planar(
        &["apply", "--inverse", "--degrees", "1", "2", "90"],
        "1 3\n",
    );
    let p = numbers(stdout(&o).trim());
    assert!((p[0] - 1.0).abs() < 1e-15 && p[1].abs() < 1e-15, "{p:?}");
    let o = planar(&["apply", "--format", "csv", "0", "0", "0"], "1 2\n");
    assert_eq!(stdout(&o), "point_x,point_y\n1,2\n");
}

#[test]
fn apply_errors() {
    let o = planar(&["apply", "1", "2", "0"], "1 0\nx 0\n3 3\n1\n");
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "2 2\n");
    let e = stderr(&o);
    assert!(
        e.contains("line 2, field 1 (x): 'x' is not a number"),
        "{e}"
    );
    assert!(
        e.contains("line 4: point needs 2 numbers (x y), got 1"),
        "{e}"
    );
    let o = planar(&["apply", "1", "2"], "1 0\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("command line: pose needs 3 numbers"),
        "{}",
        stderr(&o)
    );
    let o = planar(&["apply", "1e308", "0", "0"], "1e308 0\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("overflows"), "{}", stderr(&o));
}

#[test]
fn compose_in_the_lectures_order() {
    // {turn; step}: first a quarter turn, then a step along x = a quarter turn about (1/2, 1/2).
    let o = planar(
        &[
            "compose",
            "--degrees",
            "--to",
            "pose,pole",
            "0",
            "0",
            "90",
            "then",
            "1",
            "0",
            "0",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1 0 90 0.5 0.5 90\n");
    // The other order is different: step, then turn.
    let o = planar(
        &[
            "compose",
            "--degrees",
            "1",
            "0",
            "0",
            "then",
            "0",
            "0",
            "90",
        ],
        "",
    );
    let p = numbers(stdout(&o).trim());
    assert!(
        p[0].abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15 && p[2] == 90.0,
        "{p:?}"
    );
    // From stdin, with the running composition (odometry): forward, turn left, forward.
    let o = planar(
        &["compose", "--running", "--from", "twist", "--degrees"],
        "1 0 0\n0 0 90\n1 0 0\n",
    );
    let lines: Vec<Vec<f64>> = stdout(&o).lines().map(numbers).collect();
    assert_eq!(lines.len(), 3);
    assert!((lines[2][0] - 1.0).abs() < 1e-15 && (lines[2][1] - 1.0).abs() < 1e-15);
    // The library agrees bit for bit.
    let a = Displacement2::from_pose(0.25, -2.0, 0.5).unwrap();
    let b = Displacement2::from_pose(3.0, 1.0, -2.5).unwrap();
    let o = planar(&["compose"], "0.25 -2 0.5\n3 1 -2.5\n");
    bits(&numbers(stdout(&o).trim()), &a.then(b).to_pose());
    // No displacements: the identity.
    let o = planar(&["compose"], "# nothing\n");
    assert_eq!(stdout(&o), "0 0 0\n");
}

#[test]
fn compose_errors() {
    let o = planar(&["compose"], "1 0 0\n1 x 0\n2 0 0\n");
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "");
    let e = stderr(&o);
    assert!(e.contains("line 2, field 2 (dy)"), "{e}");
    assert!(e.contains("no composition printed"), "{e}");
    let o = planar(&["compose", "--running"], "1 0 0\n1 x 0\n2 0 0\n");
    assert_eq!(stdout(&o), "1 0 0\n");
    let o = planar(&["compose", "1", "0", "0", "then", "1", "0"], "");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("displacement 2: pose needs 3 numbers"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_names_the_forms() {
    let o = planar(&["convert", "--help"], "");
    let s = stdout(&o);
    assert!(
        s.contains("pose") && s.contains("pole") && s.contains("twist"),
        "{s}"
    );
    let o = planar(&["--help"], "");
    assert!(stdout(&o).contains("obvious idea 1"), "{}", stdout(&o));
    let o = planar(&["convert", "--from", "polar", "--to", "pose"], "");
    assert!(
        stderr(&o).contains("unknown planar form 'polar'"),
        "{}",
        stderr(&o)
    );
}
