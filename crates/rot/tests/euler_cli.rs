//! End-to-end tests of the Euler options of `rot convert`: the lock policy (`--lock`), the
//! lock-distance column (`--lock-distance`, `lock-distance:SEQ`), and one- and two-axis
//! sequences on input (as scipy's `from_euler`; output needs three axes).

mod common;
use common::{numbers, rot, rows, stderr, stdout};

#[test]
fn at_the_lock_the_first_angle_takes_the_sum_by_default() {
    // Rz(0.5) as ZYZ: scipy's as_euler gives (0.5, 0, 0).
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYZ",
            "--to",
            "euler:ZYZ",
            "0.3",
            "0",
            "0.2",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(numbers(stdout(&o).trim()), [0.5, 0.0, 0.0]);
    // --lock split: the old even split; --lock first the default.
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYZ",
            "--to",
            "euler:ZYZ",
            "--lock",
            "split",
            "0.3",
            "0",
            "0.2",
        ],
        "",
    );
    assert_eq!(numbers(stdout(&o).trim()), [0.25, 0.0, 0.25]);
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "euler:zyx",
            "--lock",
            "first",
        ],
        "1 0 0 1\n0 0 0 1\n",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let r = rows(&stdout(&o));
    assert_eq!(r.len(), 2);
    for row in r {
        assert_eq!(row[2], 0.0, "{row:?}");
    }
}

#[test]
fn lock_distance_column_follows_each_euler_output() {
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:ZYZ",
            "--to",
            "quat,euler:ZYZ,euler:zyx",
            "--lock-distance",
            "--format",
            "csv",
            "0.3",
            "0.001",
            "0.2",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "quat_w,quat_x,quat_y,quat_z,euler_ZYZ_angle1,euler_ZYZ_angle2,euler_ZYZ_angle3,\
         lock_distance_ZYZ_distance,euler_zyx_angle1,euler_zyx_angle2,euler_zyx_angle3,\
         lock_distance_zyx_distance"
    );
    let x = numbers(lines.next().unwrap());
    assert!((x[7] - 0.001).abs() < 1e-15, "{x:?}");
    // zyx middle angle b: distance pi/2 - |b|.
    assert!(
        (x[11] - (std::f64::consts::FRAC_PI_2 - x[9].abs())).abs() < 1e-12,
        "{x:?}"
    );
    // The explicit form, in degrees, in JSON.
    let o = rot(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "lock-distance:ZYZ",
            "--degrees",
            "--format",
            "json",
        ],
        "1 0 0 0\n",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).trim(), r#"{"lock-distance:ZYZ":[0]}"#);
}

#[test]
fn lock_options_need_an_euler_output_and_bad_uses_are_errors() {
    for args in [
        &[
            "convert", "--from", "quat", "--to", "quat", "--lock", "split", "1", "0", "0", "0",
        ][..],
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--lock-distance",
            "1",
            "0",
            "0",
            "0",
        ],
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "lock-distance",
            "1",
            "0",
            "0",
            "0",
        ],
        &[
            "convert",
            "--from",
            "lock-distance:ZYZ",
            "--to",
            "quat",
            "1",
        ],
        &[
            "convert", "--from", "quat", "--to", "euler:zx", "1", "0", "0", "0",
        ],
        &["convert", "--from", "euler:zz", "--to", "quat", "1", "2"],
    ] {
        let o = rot(args, "");
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stdout(&o));
        assert!(!stderr(&o).is_empty());
    }
    let o = rot(
        &[
            "convert", "--from", "quat", "--to", "euler:zx", "1", "0", "0", "0",
        ],
        "",
    );
    assert!(stderr(&o).contains("three-axis"), "{}", stderr(&o));
}

#[test]
fn one_and_two_axis_input_as_scipy() {
    // scipy: Rotation.from_euler("zx", [0.3, 0.5]).as_quat(scalar_first=True)
    let o = rot(
        &[
            "convert", "--from", "euler:zx", "--to", "quat", "0.3", "0.5",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let x = numbers(stdout(&o).trim());
    let scipy = [
        0.9580325796404553,
        0.2446258794777393,
        -0.036971585637570345,
        0.14479246283091116,
    ];
    for (a, b) in x.iter().zip(scipy) {
        assert!((a - b).abs() < 4e-16, "{x:?}");
    }
    // One axis, in degrees: exact.
    let o = rot(
        &[
            "convert",
            "--from",
            "euler:Y",
            "--to",
            "matrix",
            "--degrees",
            "90",
        ],
        "",
    );
    assert_eq!(
        numbers(stdout(&o).trim()),
        [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0]
    );
    // Records with the wrong count are named by line and field; nothing is dropped.
    let o = rot(
        &["convert", "--from", "euler:XY", "--to", "quat"],
        "0.1 0.2\n0.1 0.2 0.3\n",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o).lines().count(), 1);
    assert!(stderr(&o).contains("line 2"), "{}", stderr(&o));
}
