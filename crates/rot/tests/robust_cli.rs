//! End-to-end pins of `rot`'s input and output rules: invalid UTF-8 lines, non-finite results,
//! huge plot angles, messages that name the line and field, sizes that overflow, exit statuses.

mod common;
use common::{rot, rot_bytes, rot_in, stderr, stdout};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Every streaming command: an invalid UTF-8 line is reported alone, the next line is still
/// checked, and the line numbers after it stay true.
#[test]
fn invalid_utf8_line_is_consumed_alone_and_numbering_stays_true() {
    let cases: &[(&[&str], &[u8])] = &[
        (
            &["convert", "--from", "quat", "--to", "quat"],
            b"1 0 0 0\n\xff\nBAD\n1 0 0 0\nBAD2\n",
        ),
        (
            &["planar", "convert", "--from", "pose", "--to", "pose"],
            b"1 0 0\n\xff\nBAD\n1 0 0\nBAD2\n",
        ),
        (
            &["planar", "apply", "0", "0", "1"],
            b"1 0\n\xff\nBAD\n1 0\nBAD2\n",
        ),
        (
            &["planar", "compose", "--running"],
            b"1 0 0\n\xff\nBAD\n1 0 0\nBAD2\n",
        ),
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
        // The commands that read everything first, for comparison.
        (
            &["mean", "--from", "quat"],
            b"1 0 0 0\n\xff\nBAD\n1 0 0 0\nBAD2\n",
        ),
        (
            &["rigid", "mean"],
            b"1 0 0 0 0 0 0\n\xff\nBAD\n1 0 0 0 0 0 0\nBAD2\n",
        ),
    ];
    for (args, input) in cases {
        let o = rot_bytes(args, input);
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
        // Output stops before the first bad record: one record (or nothing for mean).
        assert!(stdout(&o).lines().count() <= 1, "{args:?}");
    }
    // Invalid UTF-8 as the last line, without a newline, and a CRLF file.
    let o = rot_bytes(
        &["convert", "--from", "quat", "--to", "quat"],
        b"1 0 0 0\r\n0 1 0 0\r\n\xc3",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "1 0 0 0\n0 1 0 0\n");
    assert!(
        stderr(&o).contains("line 3: not valid UTF-8"),
        "{}",
        stderr(&o)
    );
}

/// Keyframes 1e-310 apart, half a turn: the rate at t = 0 is about pi / 1e-310, beyond f64,
/// so no finite answer exists. `rot` used to print NaN as -2.696539702293474e308 and inf as
/// 1.797693134862316e308 with status 0.
#[test]
fn a_result_that_is_not_finite_is_an_error_not_a_number() {
    let o = rot(
        &[
            "interpolate",
            "--from",
            "quat",
            "--at",
            "0",
            "--rate",
            "body",
            "--acceleration",
        ],
        "0 1 0 0 0\n1e-310 0 1 0 0\n",
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{}{e}", stdout(&o));
    assert_eq!(stdout(&o), "", "{e}");
    if e.contains("output record") {
        assert!(e.contains("output record 1 (t = 0)"), "{e}");
        assert!(
            e.contains("rate") || e.contains("acceleration") || e.contains("quat"),
            "{e}"
        );
    }
}

/// A spline curve that is NaN somewhere is never drawn into SVG (keyframes at 0, 1, 900 gave
/// NaN at t = 0.5).
#[test]
fn plot_path_never_writes_nan() {
    let keys = "0 1 0 0 0\n1 .9 .1 0 0\n900 .8 .2 .1 0\n";
    for m in ["spline", "slerp"] {
        let o = rot(&["plot", "path", "--from", "quat", "--method", m], keys);
        let svg = stdout(&o);
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{m}");
        assert!(matches!(o.status.code(), Some(0 | 2)), "{m}");
        if o.status.success() {
            assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{m}");
        }
    }
    // Times at +-f64::MAX: the time span overflows; the samples along the path must not.
    let o = rot(
        &["plot", "path", "--from", "quat", "--method", "slerp"],
        "-1.7976931348623157e308 1 0 0 0\n1.7976931348623157e308 0 1 0 0\n",
    );
    let svg = stdout(&o);
    // Drawn, or (while the library's slerp overflows the span) refused with a true message.
    match o.status.code() {
        Some(0) => assert!(!svg.contains("NaN") && !svg.contains("inf")),
        Some(2) => {
            assert_eq!(svg, "");
            assert!(
                stderr(&o).contains("is not finite at t = "),
                "{}",
                stderr(&o)
            );
        }
        c => panic!("status {c:?}: {}", stderr(&o)),
    }
}

/// `rot plot euler` with huge angles: drawn as their remainder modulo a turn, quickly (1e17
/// panicked with "capacity overflow", 1e7..1e16 aborted, 1e6 took over 20 s).
#[test]
fn plot_euler_huge_angles_are_reduced_for_drawing() {
    for a in [
        "1e6",
        "1e7",
        "1e16",
        "1e17",
        "1e308",
        "-1.7976931348623157e308",
    ] {
        let t = Instant::now();
        let o = rot(
            &["plot", "euler", "--from", "euler:ZYZ", a, "0.4", "0.5"],
            "",
        );
        let dt = t.elapsed();
        assert!(o.status.success(), "{a}: {}", stderr(&o));
        let svg = stdout(&o);
        assert!(svg.len() < 1 << 20, "{a}: {} bytes", svg.len());
        assert!(!svg.contains("NaN") && !svg.contains(">inf"), "{a}");
        // A loaded CI box: generous, yet far below the 20 s of drawing every turn.
        assert!(dt < Duration::from_secs(5), "{a}: {dt:?}");
    }
    // Degrees: 1e308 degrees overflow nothing; 1e306 rad has no finite degree label.
    let o = rot(
        &[
            "plot",
            "euler",
            "--from",
            "euler:ZYZ",
            "--degrees",
            "1e308",
            "1e308",
            "-1e308",
        ],
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

fn write(dir: &std::path::Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

fn tempdir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rot-robust-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Unsorted or repeated times are named by their input line (comment lines counted) and
/// field, not by a 0-based "keyframe N" or "sample N".
#[test]
fn unsorted_times_name_the_line_and_field() {
    let samples = "# a comment\n0 1 0 0 0\n\n# another\n1 1 0 0 0\n1 1 0 0 0\n2 1 0 0 0\n3 1 0 0 0\n\
                   4 1 0 0 0\n5 1 0 0 0\n6 1 0 0 0\n7 1 0 0 0\n8 1 0 0 0\n9 1 0 0 0\n10 1 0 0 0\n";
    for args in [
        &["differentiate", "--from", "quat"][..],
        &["smooth", "--from", "quat"],
        &["plot", "path", "--from", "quat"],
    ] {
        let o = rot(args, samples);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(
            e.contains("line 6, field 1 (time): time 1 repeats the time 1 of line 5"),
            "{args:?}: {e}"
        );
        assert!(
            !e.contains("keyframe") && !e.contains("sample 2"),
            "{args:?}: {e}"
        );
        assert_eq!(stdout(&o), "", "{args:?}");
    }
    let rates = "# t wx wy wz\n0 0 0 1\n# c\n2 0 0 1\n1 0 0 1\n3 0 0 1\n";
    let o = rot(&["integrate"], rates);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("line 5, field 1 (time): time 1 comes before the time 2 of line 4"),
        "{e}"
    );
}

/// Counts: messages count what the user gave (vectors, weights, samples), not "numbers" or
/// "keyframes".
#[test]
fn count_messages_count_what_was_given() {
    let d = tempdir("counts");
    write(&d, "a.txt", "1 0 0\n");
    write(&d, "b.txt", "1 0 0\n0 1 0\n0 0 1\n");
    write(&d, "w.txt", "1\n2\n");
    let o = rot_in(&d, &["align", "--a", "a.txt", "--b", "b.txt"], "");
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("--b holds 3 vector(s) but --a holds 1"), "{e}");
    assert!(!e.contains("numbers"), "{e}");
    let o = rot_in(
        &d,
        &[
            "align",
            "--a",
            "b.txt",
            "--b",
            "b.txt",
            "--weights",
            "w.txt",
        ],
        "",
    );
    let e = stderr(&o);
    assert!(
        e.contains("--weights holds 2 weight(s) for 3 vector pair(s)"),
        "{e}"
    );
    let o = rot_in(
        &d,
        &["mean", "--from", "quat", "--weights", "w.txt"],
        "1 0 0 0\n",
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("2 weight(s) for 1 rotation(s)"), "{e}");
    write(&d, "neg.txt", "# weights\n1\n-2\n");
    let o = rot_in(
        &d,
        &["mean", "--from", "quat", "--weights", "neg.txt"],
        "1 0 0 0\n0 1 0 0\n",
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("line 3, field 1 (weight): weight -2 is negative"),
        "{e}"
    );
    let o = rot(
        &["smooth", "--from", "quat"],
        "0 1 0 0 0\n1 1 0 0 0\n2 1 0 0 0\n3 1 0 0 0\n",
    );
    let e = stderr(&o);
    assert!(e.contains("needs at least 11 samples, got 4"), "{e}");
    assert!(!e.contains("keyframes"), "{e}");
    let o = rot(
        &["differentiate", "--from", "quat", "--order", "2"],
        "0 1 0 0 0\n1 1 0 0 0\n",
    );
    let e = stderr(&o);
    assert!(e.contains("needs at least 3 samples, got 2"), "{e}");
    let o = rot(
        &["differentiate", "--from", "quat", "--order", "3"],
        "0 1 0 0 0\n",
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.contains("--order 3: the order is 2 or 4"), "{e}");
    let _ = std::fs::remove_dir_all(&d);
}

/// `--half-window` of 2^63 or more: 2 h + 1 wrapped and every output was sample 0, status 0.
#[test]
fn a_half_window_that_overflows_is_an_error() {
    let input: String = (0..20).map(|i| format!("{i} 1 0 0 0\n")).collect();
    for h in [
        "9223372036854775808",
        "18446744073709551615",
        "9223372036854775807",
    ] {
        let o = rot(&["smooth", "--from", "quat", "--half-window", h], &input);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{h}: {e}");
        assert_eq!(stdout(&o), "", "{h}");
        assert!(e.contains(&format!("--half-window {h}")), "{h}: {e}");
    }
    let o = rot(
        &[
            "smooth",
            "--from",
            "quat",
            "--half-window",
            "2",
            "--degree",
            "5",
        ],
        &input,
    );
    assert!(
        stderr(&o).contains("--degree 5 must be below the window size"),
        "{}",
        stderr(&o)
    );
}

/// A megabyte token is not echoed back whole.
#[test]
fn huge_tokens_are_cut_in_messages() {
    let tok = "x".repeat(1 << 20);
    let o = rot(
        &["convert", "--from", "quat", "--to", "quat"],
        &format!("{tok} 0 0 0\n"),
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.len() < 1000, "{} bytes of stderr", e.len());
    assert!(e.contains("(1048576 characters)"), "{e}");
}

/// The exit statuses of `rot --help` and the README: 0 success, 1 a file that cannot be read
/// or written, 2 bad input or usage.
#[test]
fn exit_statuses_are_documented_and_true() {
    let help = stdout(&rot(&["--help"], ""));
    for row in [
        "0  success",
        "1  a file cannot be read or written",
        "2  bad input or usage",
    ] {
        assert!(help.contains(row), "rot --help lacks '{row}':\n{help}");
    }
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
    for row in [
        "| 0 | success",
        "| 1 | a file cannot be read or written",
        "| 2 | bad input or usage",
    ] {
        assert!(readme.contains(row), "README lacks '{row}'");
    }
    let code = |args: &[&str], input: &str| rot(args, input).status.code();
    // 0
    assert_eq!(
        code(
            &[
                "convert", "--from", "quat", "--to", "quat", "1", "0", "0", "0"
            ],
            ""
        ),
        Some(0)
    );
    assert_eq!(code(&["--help"], ""), Some(0));
    assert_eq!(code(&["--version"], ""), Some(0));
    // 2: usage
    assert_eq!(
        code(&["convert", "--from", "nope", "--to", "quat"], ""),
        Some(2)
    );
    assert_eq!(code(&["no-such-command"], ""), Some(2));
    assert_eq!(code(&["sample", "--count", "-1"], ""), Some(2));
    // 2: bad input, and data the method rejects
    assert_eq!(
        code(&["convert", "--from", "quat", "--to", "quat"], "1 x 0 0\n"),
        Some(2)
    );
    assert_eq!(code(&["mean", "--from", "quat"], ""), Some(2));
    // 1: a file that cannot be read
    let missing = "/nonexistent-rot-dir/keys.txt";
    assert_eq!(
        code(
            &[
                "interpolate",
                "--from",
                "quat",
                "--at",
                "0",
                "--keyframes",
                missing
            ],
            ""
        ),
        Some(1)
    );
    assert_eq!(code(&["plot", "path", "--keyframes", missing], ""), Some(1));
    let o = rot(
        &["mean", "--from", "quat", "--weights", missing],
        "1 0 0 0\n",
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot open"), "{}", stderr(&o));
    // 1: a file that cannot be written
    let o = rot(
        &[
            "plot",
            "rotation",
            "1",
            "0",
            "0",
            "0",
            "-o",
            "/nonexistent-rot-dir/x.svg",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    if std::path::Path::new("/dev/full").exists() {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_rot"))
            .args(["sample", "--count", "1000"])
            .stdin(Stdio::null())
            .stdout(full)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    }
}

/// `rot rigid`: a result beyond the largest number is an error naming its line (never `inf`
/// printed), the records before it are printed, and the whole-input commands print nothing.
#[test]
fn rigid_results_that_overflow_are_errors_named_by_line() {
    let big = "1 0 0 0 1.7e308 0 0";
    let streaming: &[(&[&str], String)] = &[
        // The twist's linear part is V^-1 t: 1.57 |t| for a half turn.
        (
            &["rigid", "convert", "--from", "pose", "--to", "twist"],
            "1 0 0 0 1 2 3\n0 1 0 0 1.7e308 1.7e308 0\n".to_string(),
        ),
        (
            &["rigid", "apply", "1", "0", "0", "0", "1.7e308", "0", "0"],
            "1 0 0\n1.7e308 0 0\n".to_string(),
        ),
        (
            &["rigid", "compose", "--running", "--to", "pose,screw"],
            format!("{big}\n{big}\n"),
        ),
    ];
    for (args, input) in streaming {
        let o = rot(args, input);
        let (out, e) = (stdout(&o), stderr(&o));
        assert_eq!(o.status.code(), Some(2), "{args:?}: {out}{e}");
        assert_eq!(out.lines().count(), 1, "{args:?}: {out}");
        assert!(
            !out.contains("inf") && !out.contains("NaN"),
            "{args:?}: {out}"
        );
        assert!(e.contains("line 2: the result overflows"), "{args:?}: {e}");
    }
    let o = rot(
        &["rigid", "compose", "--to", "pose"],
        &format!("{big}\n{big}\n"),
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(stdout(&o), "");
    assert!(stderr(&o).contains("overflows"), "{}", stderr(&o));
    // A translation past the largest number from a dual quaternion: refused, not printed.
    let o = rot(
        &["rigid", "convert", "--from", "dual-quat", "--to", "twist"],
        "1 0 0 0 0 1e308 1e308 1e308\n",
    );
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    assert_eq!(stdout(&o), "");
    assert!(stderr(&o).contains("line 1"), "{}", stderr(&o));
    // A picture that cannot be drawn: status 2 and no SVG.
    let o = rot(
        &["plot", "rigid", "1", "0", "0", "0", "1e308", "0", "0"],
        "",
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "");
    assert!(stderr(&o).contains("too large to draw"), "{}", stderr(&o));
    // An axis whose nearest point has finite components but a length beyond the largest
    // number (fuzz run 19752, seed 7): its distance was printed as 'inf', and nothing drawn.
    let o = rot(
        &["plot", "rigid", "--from", "pose"],
        "-1e308 5.97e-201 1.5707963267948966 -0.3474233588495568 4.33 2.3 3.57\n",
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = stdout(&o);
    assert!(
        svg.contains("</svg>") && !svg.contains("inf"),
        "{}",
        stderr(&o)
    );
    assert!(svg.contains("more than 1.8e308"));
    // A huge turn is drawn (reduced), with no NaN or inf in the picture.
    let o = rot(
        &[
            "plot", "rigid", "--from", "twist", "0", "0", "1e300", "0", "0", "0",
        ],
        "",
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = stdout(&o);
    assert!(svg.contains("</svg>") && !svg.contains("NaN") && !svg.contains("inf"));
}

/// `rot rigid`'s exit statuses: 0, 2 for bad input and usage, 1 for a file that cannot be read.
#[test]
fn rigid_exit_statuses_are_true() {
    let code = |args: &[&str], input: &str| rot(args, input).status.code();
    let id = ["1", "0", "0", "0", "0", "0", "0"];
    let with = |pre: &[&'static str]| pre.iter().copied().chain(id).collect::<Vec<&str>>();
    assert_eq!(
        code(&with(&["rigid", "convert", "--to", "all"]), ""),
        Some(0)
    );
    assert_eq!(
        code(
            &with(&["rigid", "convert", "--degrees", "--to", "screw"]),
            ""
        ),
        Some(0)
    );
    assert_eq!(code(&with(&["plot", "rigid"]), ""), Some(0));
    assert_eq!(
        code(&["rigid", "convert", "--from", "nope", "--to", "pose"], ""),
        Some(2)
    );
    assert_eq!(
        code(&["rigid", "convert", "--to", "nope", "1"], ""),
        Some(2)
    );
    assert_eq!(code(&["rigid", "mean"], ""), Some(2));
    assert_eq!(code(&["rigid", "align"], "0 0 0 1 1 1\n"), Some(2));
    assert_eq!(
        code(&["rigid", "interpolate", "--at", "0"], "0 1 0 0 0 0 0 0\n"),
        Some(2)
    );
    // The matrix's last row must be 0 0 0 1, with or without --orthonormalize.
    let m = "1 0 0 0 0 1 0 0 0 0 1 0 0.5 0 0 1";
    for extra in [&[][..], &["--orthonormalize"][..]] {
        let mut args = vec!["rigid", "convert", "--from", "matrix", "--to", "pose"];
        args.extend(extra);
        let o = rot(&args, &format!("{m}\n"));
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains("line 1"), "{}", stderr(&o));
    }
    let missing = "/nonexistent-rot-dir/keys.txt";
    assert_eq!(
        code(
            &["rigid", "interpolate", "--at", "0", "--keyframes", missing],
            ""
        ),
        Some(1)
    );
    assert_eq!(
        code(&["rigid", "mean", "--weights", missing], "1 0 0 0 0 0 0\n"),
        Some(1)
    );
    assert_eq!(code(&["rigid", "align", "--pairs", missing], ""), Some(1));
    assert_eq!(
        code(
            &with(&["plot", "rigid", "-o", "/nonexistent-rot-dir/x.svg"]),
            ""
        ),
        Some(1)
    );
}
