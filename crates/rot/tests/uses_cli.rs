//! End-to-end tests of `rot interpolate`, `rot sample` and `rot mean`.

mod common;
use common::{rot, rows, stderr, stdout};

const KEYS: &str =
    "# t w x y z\n0 1 0 0 0\n1 0.7071067811865476 0 0 0.7071067811865476\n3 0 0 0 1\n";

#[test]
fn interpolate_slerp_and_spline_pass_through_keyframes_with_rates() {
    for method in ["slerp", "spline"] {
        let o = rot(
            &[
                "interpolate",
                "--from",
                "quat",
                "--method",
                method,
                "--at",
                "0,1,3",
                "--to",
                "rotvec",
            ],
            KEYS,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 3);
        assert_eq!(r[0], vec![0.0, 0.0, 0.0, 0.0]);
        assert!(
            (r[1][3] - std::f64::consts::FRAC_PI_2).abs() < 1e-14,
            "{method}: {:?}",
            r[1]
        );
        assert!(
            (r[2][3].abs() - std::f64::consts::PI).abs() < 1e-14,
            "{method}: {:?}",
            r[2]
        );
    }
    // A rotation about one axis at a constant rate: slerp and spline agree, rate pi/2 per unit.
    let keys = "0 0 0 0\n1 0 0 0.5\n2 0 0 1\n3 0 0 1.5\n";
    let o = rot(
        &[
            "interpolate",
            "--from",
            "rotvec",
            "--at",
            "0.25,2.5",
            "--rate",
            "space",
            "--acceleration",
        ],
        keys,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for r in rows(&stdout(&o)) {
        assert_eq!(r.len(), 1 + 4 + 3 + 3);
        assert!((r[7] - 0.5).abs() < 1e-13, "rate {:?}", r);
        assert!(
            r[8..].iter().all(|a| a.abs() < 1e-12),
            "acceleration {:?}",
            r
        );
    }
}

#[test]
fn interpolate_formats_and_degrees() {
    let o = rot(
        &[
            "interpolate",
            "--from",
            "quat",
            "--at",
            "0.5",
            "--format",
            "csv",
            "--rate",
            "body",
            "--to",
            "axis-angle",
            "--degrees",
        ],
        KEYS,
    );
    let s = stdout(&o);
    let mut l = s.lines();
    assert_eq!(
        l.next().unwrap(),
        "t,axis_angle_nx,axis_angle_ny,axis_angle_nz,axis_angle_angle_deg,rate_x,rate_y,rate_z"
    );
    let r = rows(l.next().unwrap());
    assert!(r[0][4] > 0.0 && r[0][4] < 90.0);
    let o = rot(
        &[
            "interpolate",
            "--from",
            "quat",
            "--at",
            "0.5",
            "--format",
            "json",
            "--rate",
            "space",
        ],
        KEYS,
    );
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["t"], 0.5);
    assert_eq!(v["quat"].as_array().unwrap().len(), 4);
    assert_eq!(v["rate"].as_array().unwrap().len(), 3);
}

#[test]
fn interpolate_errors_name_the_line_and_field() {
    let o = rot(
        &["interpolate", "--from", "quat", "--at", "0.5"],
        "0 1 0 0 0\n1 1 0 zz 0\nx 1 0 0 0\n",
    );
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("line 2, field 4 (y): 'zz' is not a number"),
        "{e}"
    );
    assert!(
        e.contains("line 3, field 1 (time): 'x' is not a number"),
        "{e}"
    );
    assert_eq!(stdout(&o), "");
    let o = rot(
        &["interpolate", "--from", "quat", "--at", "0.5"],
        "1 1 0 0 0\n0 1 0 0 0\n",
    );
    assert!(stderr(&o).contains("strictly increasing"), "{}", stderr(&o));
    let o = rot(&["interpolate", "--from", "quat"], KEYS);
    assert!(stderr(&o).contains("no query times"), "{}", stderr(&o));
    let o = rot(
        &["interpolate", "--from", "quat", "--at", "0.5"],
        "0 1 0 0 0\n",
    );
    assert!(
        stderr(&o).contains("at least 2 keyframes"),
        "{}",
        stderr(&o)
    );
    let o = rot(
        &[
            "interpolate",
            "--from",
            "quat",
            "--method",
            "slerp",
            "--acceleration",
            "--at",
            "1",
        ],
        KEYS,
    );
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sample_methods() {
    let o = rot(
        &["sample", "--count", "100", "--method", "super-fibonacci"],
        "",
    );
    assert!(o.status.success());
    let r = rows(&stdout(&o));
    assert_eq!(r.len(), 100);
    for q in &r {
        let n: f64 = q.iter().map(|x| x * x).sum();
        assert!((n - 1.0).abs() < 1e-15 && q[0] >= 0.0);
    }
    let o = rot(
        &[
            "sample", "--method", "hopf", "--level", "1", "--to", "matrix",
        ],
        "",
    );
    assert_eq!(rows(&stdout(&o)).len(), 576);
    // Random: reproducible by seed, different across seeds.
    let a = stdout(&rot(
        &[
            "sample", "--count", "5", "--method", "random", "--seed", "42",
        ],
        "",
    ));
    let b = stdout(&rot(
        &[
            "sample", "--count", "5", "--method", "random", "--seed", "42",
        ],
        "",
    ));
    let c = stdout(&rot(
        &[
            "sample", "--count", "5", "--method", "random", "--seed", "43",
        ],
        "",
    ));
    assert_eq!(a, b);
    assert_ne!(a, c);
    for (args, needle) in [
        (vec!["sample", "--method", "hopf"], "needs --level"),
        (
            vec!["sample", "--method", "hopf", "--level", "9"],
            "too large",
        ),
        (vec!["sample", "--method", "random"], "--count"),
        (
            vec!["sample", "--count", "3", "--level", "1"],
            "only for --method hopf",
        ),
        (
            vec!["sample", "--count", "3", "--to", "quaternion"],
            "unknown representation",
        ),
    ] {
        let o = rot(&args, "");
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn mean_methods_weights_and_errors() {
    let input = "0 0 0.1\n0 0 0.3\n0 0 0.2\n";
    for method in ["chordal", "geodesic", "median"] {
        let o = rot(
            &[
                "mean", "--from", "rotvec", "--method", method, "--to", "rotvec",
            ],
            input,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert!((r[0][2] - 0.2).abs() < 1e-12, "{method}: {:?}", r);
    }
    let dir = std::env::temp_dir().join(format!("rot-mean-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wfile = dir.join("w.txt");
    std::fs::write(&wfile, "1\n0\n3\n").unwrap();
    let o = rot(
        &[
            "mean",
            "--from",
            "rotvec",
            "--method",
            "geodesic",
            "--weights",
            wfile.to_str().unwrap(),
            "--to",
            "rotvec",
        ],
        input,
    );
    let r = rows(&stdout(&o));
    assert!((r[0][2] - 0.175).abs() < 1e-12, "{r:?}");
    std::fs::write(&wfile, "1\n-2\n3\n").unwrap();
    let o = rot(
        &[
            "mean",
            "--from",
            "rotvec",
            "--weights",
            wfile.to_str().unwrap(),
        ],
        input,
    );
    assert!(
        stderr(&o).contains("line 2, field 1 (weight): weight -2 is negative"),
        "{}",
        stderr(&o)
    );
    std::fs::write(&wfile, "1\n2\n").unwrap();
    let o = rot(
        &[
            "mean",
            "--from",
            "rotvec",
            "--weights",
            wfile.to_str().unwrap(),
        ],
        input,
    );
    assert!(
        stderr(&o).contains("2 weight(s) for 3 rotation(s)"),
        "{}",
        stderr(&o)
    );
    let o = rot(&["mean", "--from", "quat"], "1 0 0 0\n0 1 0 0\n");
    assert!(stderr(&o).contains("not unique"), "{}", stderr(&o));
    let o = rot(&["mean", "--from", "quat"], "");
    assert!(stderr(&o).contains("no rotations"), "{}", stderr(&o));
    let o = rot(&["mean", "--from", "quat"], "1 0 0 0\n1 0 0\n");
    assert!(
        stderr(&o).contains("line 2: quat needs 4 numbers"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn differentiate_integrate_round_trip() {
    // A constant rate of 0.5 rad per unit time about z, sampled as rotation vectors.
    let mut input = String::new();
    for i in 0..=20 {
        let t = i as f64 * 0.1;
        input.push_str(&format!("{t} 0 0 {}\n", 0.5 * t));
    }
    for order in ["2", "4"] {
        let o = rot(
            &[
                "differentiate",
                "--from",
                "rotvec",
                "--order",
                order,
                "--frame",
                "space",
            ],
            &input,
        );
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 21);
        assert!(
            r.iter()
                .all(|w| w[1].abs() < 1e-12 && w[2].abs() < 1e-12 && (w[3] - 0.5).abs() < 1e-12),
            "{r:?}"
        );
    }
    let o = rot(
        &[
            "differentiate",
            "--from",
            "rotvec",
            "--degrees",
            "--format",
            "csv",
        ],
        "0 0 0 0\n1 0 0 10\n2 0 0 20\n3 0 0 30\n4 0 0 40\n",
    );
    let s = stdout(&o);
    assert!(s.starts_with("t,rate_x,rate_y,rate_z\n"), "{s}");
    assert!((rows(s.lines().nth(1).unwrap())[0][3] - 10.0).abs() < 1e-9);

    let rates: String = (0..=20)
        .map(|i| format!("{} 0 0 0.5\n", i as f64 * 0.1))
        .collect();
    for method in ["magnus", "exact"] {
        let o = rot(&["integrate", "--method", method, "--to", "rotvec"], &rates);
        assert!(o.status.success(), "{}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 21);
        assert!((r[20][3] - 1.0).abs() < 1e-14, "{method}: {:?}", r[20]);
    }
    // A starting rotation, in any representation.
    let o = rot(
        &[
            "integrate",
            "--from",
            "axis-angle",
            "--initial",
            "1,0,0,-0.5",
            "--frame",
            "space",
            "--to",
            "axis-angle",
        ],
        "0 0 0 0\n1 0 0 0\n2 0 0 0\n3 0 0 0\n",
    );
    let r = rows(&stdout(&o));
    assert!(
        (r[3][1] + 1.0).abs() < 1e-15 && (r[3][4] - 0.5).abs() < 1e-15,
        "{r:?}"
    );
}

#[test]
fn integrate_and_differentiate_errors() {
    let o = rot(&["integrate"], "0 0 0 1\n1 0 0\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("line 2: a sample is the time and 3 rate components, got 3"),
        "{}",
        stderr(&o)
    );
    let o = rot(&["integrate"], "0 0 0 1\n0 0 0 1\n1 0 0 1\n2 0 0 1\n");
    assert!(
        stderr(&o).contains("line 2, field 1 (time): time 0 repeats the time 0 of line 1"),
        "{}",
        stderr(&o)
    );
    let o = rot(&["integrate", "--initial", "0,0,0,0"], "0 0 0 1\n");
    assert!(stderr(&o).contains("--initial"), "{}", stderr(&o));
    let o = rot(
        &["differentiate", "--from", "quat"],
        "0 1 0 0 0\n1 1 0 0 0\n",
    );
    assert_eq!(o.status.code(), Some(2));
    let o = rot(
        &["differentiate", "--from", "quat", "--order", "3"],
        "0 1 0 0 0\n1 1 0 0 0\n2 1 0 0 0\n",
    );
    assert!(stderr(&o).contains("order"), "{}", stderr(&o));
}

#[test]
fn smooth_and_align() {
    // Smoothing leaves uniform rotation unchanged.
    let input: String = (0..30)
        .map(|i| format!("{} 0 0 {}\n", i as f64 * 0.1, 0.02 * i as f64))
        .collect();
    let o = rot(
        &[
            "smooth",
            "--from",
            "rotvec",
            "--half-window",
            "3",
            "--degree",
            "1",
            "--to",
            "rotvec",
        ],
        &input,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for (i, r) in rows(&stdout(&o)).iter().enumerate() {
        assert!((r[3] - 0.02 * i as f64).abs() < 1e-14, "{r:?}");
    }
    let o = rot(
        &["smooth", "--from", "rotvec", "--half-window", "20"],
        &input,
    );
    assert!(stderr(&o).contains("at least"), "{}", stderr(&o));

    let dir = std::env::temp_dir().join(format!("rot-align-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.txt"), dir.join("b.txt"));
    // B rotated a quarter turn about z gives A.
    std::fs::write(&b, "1 0 0\n0 1 0\n0 0 1\n").unwrap();
    std::fs::write(&a, "0 1 0\n-1 0 0\n0 0 1\n").unwrap();
    let o = rot(
        &[
            "align",
            "--a",
            a.to_str().unwrap(),
            "--b",
            b.to_str().unwrap(),
            "--to",
            "axis-angle",
            "--sensitivity",
            "--degrees",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let r = rows(&stdout(&o));
    assert_eq!(r[0].len(), 4 + 1 + 9);
    assert!(
        (r[0][2] - 1.0).abs() < 1e-15 && (r[0][3] - 90.0).abs() < 1e-12 && r[0][4] < 1e-15,
        "{r:?}"
    );
    std::fs::write(&a, "0 1 0\n-1 0 x\n").unwrap();
    let o = rot(
        &[
            "align",
            "--a",
            a.to_str().unwrap(),
            "--b",
            b.to_str().unwrap(),
        ],
        "",
    );
    assert!(
        stderr(&o).contains("line 2, field 3 (z): 'x' is not a number"),
        "{}",
        stderr(&o)
    );
    let o = rot(
        &[
            "align",
            "--a",
            "/nonexistent/file",
            "--b",
            b.to_str().unwrap(),
        ],
        "",
    );
    assert_ne!(o.status.code(), Some(0));
    assert!(stderr(&o).contains("cannot open"), "{}", stderr(&o));
    // Heavy and infinite weights give the exact fit (was 90 degrees off at 1e12): the
    // cyclic permutation x -> y -> z -> x, a third of a turn about (1, 1, 1).
    std::fs::write(&a, "0 1 0\n0 1 1\n").unwrap();
    std::fs::write(&b, "1 0 0\n1 1 0\n").unwrap();
    let wf = dir.join("w.txt");
    let align_weighted = |weights: &str, extra: &[&str]| {
        std::fs::write(&wf, weights).unwrap();
        let mut args = vec![
            "align",
            "--a",
            a.to_str().unwrap(),
            "--b",
            b.to_str().unwrap(),
            "--weights",
            wf.to_str().unwrap(),
        ];
        args.extend(extra);
        rot(&args, "")
    };
    for weights in ["1e12\n1\n", "1\n1e15\n", "inf\n1\n", "1\ninf\n"] {
        let o = align_weighted(weights, &["--to", "quat"]);
        assert!(o.status.success(), "{weights:?}: {}", stderr(&o));
        let r = rows(&stdout(&o));
        for k in 0..4 {
            assert!((r[0][k] - 0.5).abs() < 1e-15, "{weights:?}: {r:?}");
        }
        assert!(r[0][4] < 1e-15, "{weights:?}: rssd {r:?}");
    }
    for (weights, message) in [
        (
            "inf\ninf\n",
            "number of infinite weights 2 is too large (at most 1)",
        ),
        ("nan\n1\n", "not finite"),
        ("-inf\n1\n", "not finite"),
    ] {
        let o = align_weighted(weights, &[]);
        assert_eq!(o.status.code(), Some(2), "{weights:?}");
        assert!(stderr(&o).contains(message), "{weights:?}: {}", stderr(&o));
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn interpolate_spline_uneven_times_and_scipy_ends() {
    // Issue 10: keyframes at 0, 1, 900 gave NaN at t = 0.5 with the default method.
    let keys = "0 1 0 0 0\n1 .9 .1 0 0\n900 .8 .2 .1 0\n";
    let at = [
        "--at",
        "0,0.5,1,450,900",
        "--rate",
        "body",
        "--acceleration",
    ];
    let mut outs = Vec::new();
    for ends in [None, Some("natural"), Some("scipy")] {
        let mut args = vec!["interpolate", "--from", "quat"];
        args.extend(at);
        if let Some(e) = ends {
            args.extend(["--ends", e]);
        }
        let o = rot(&args, keys);
        assert!(o.status.success(), "{ends:?}: {}", stderr(&o));
        let r = rows(&stdout(&o));
        assert_eq!(r.len(), 5);
        // (rot once printed NaN as -2.7e308, so also: a unit quaternion and sane rates.)
        assert!(r.iter().flatten().all(|x| x.is_finite()), "{ends:?}: {r:?}");
        assert!(
            r.iter().all(|row| row[1..5].iter().all(|x| x.abs() <= 1.0)),
            "{r:?}"
        );
        assert!(
            r.iter().all(|row| row[5..].iter().all(|x| x.abs() < 1e3)),
            "{r:?}"
        );
        outs.push(r);
    }
    // Natural is the default; natural ends have zero acceleration at the first keyframe.
    assert_eq!(outs[0], outs[1]);
    assert!(
        outs[1][0][8..11].iter().all(|a| a.abs() < 1e-15),
        "{:?}",
        outs[1][0]
    );
    // scipy's ends: the first rate is slerp's over the first segment, 2 atan(1/9) about x.
    let r = &outs[2][0];
    assert!((r[5] - 2.0 * (1.0f64 / 9.0).atan()).abs() < 1e-15, "{r:?}");
    assert!(r[6].abs() < 1e-15 && r[7].abs() < 1e-15, "{r:?}");
    // --ends is a spline option.
    let o = rot(
        &[
            "interpolate",
            "--from",
            "quat",
            "--method",
            "slerp",
            "--at",
            "0.5",
            "--ends",
            "scipy",
        ],
        keys,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--ends needs --method spline"),
        "{}",
        stderr(&o)
    );
    let o = rot(&["interpolate", "--help"], "");
    assert!(stdout(&o).contains("--ends"), "{}", stdout(&o));
}

/// `rot smooth --rate --acceleration` prints the local fit's rates: for a turn about z by
/// 0.25 t^2 the rate is 0.5 t and the acceleration 0.5, which a degree-2 fit follows exactly.
#[test]
fn smooth_prints_the_fits_rates() {
    let input: String = (0..30)
        .map(|i| {
            let t = i as f64 * 0.1;
            format!("{t} 0 0 {}\n", 0.25 * t * t)
        })
        .collect();
    let args = [
        "smooth",
        "--from",
        "rotvec",
        "--to",
        "rotvec",
        "--half-window",
        "3",
        "--degree",
        "2",
        "--rate",
        "space",
        "--acceleration",
    ];
    let o = rot(&args, &input);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = rows(&stdout(&o));
    assert_eq!(rows.len(), 30);
    for r in &rows {
        // t, rotvec (3), rate (3), acceleration (3).
        let t = r[0];
        assert!((r[6] - 0.5 * t).abs() < 1e-9, "{r:?}");
        assert!((r[9] - 0.5).abs() < 1e-6, "{r:?}");
        assert!(r[4].abs() < 1e-12 && r[5].abs() < 1e-12 && r[7].abs() < 1e-12);
    }
    // A constant fit has no rate: a clear error, exit 2.
    let mut bad = args.to_vec();
    bad[8] = "0";
    let o = rot(&bad, &input);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--degree 1 or more"), "{}", stderr(&o));
}
