//! CLI fuzz test: random command lines and inputs for every subcommand (random bytes, invalid
//! UTF-8, huge tokens, extreme values in every field and flag), asserting that `rot` never
//! panics, never hangs (a timeout per run), never prints a NaN or infinity (text, CSV, JSON or
//! SVG), exits with a documented status, and never loses or reorders a record: a streaming
//! command's output is exactly the records before the first bad one, in order.
//!
//! The default is 500 runs (about 2 s; fast enough for CI). More, or another seed:
//!
//! ```text
//! ROT_FUZZ_RUNS=20000 ROT_FUZZ_SEED=7 cargo test -p rot --test fuzz_cli -- --nocapture
//! ROT_FUZZ_VERBOSE=1 ROT_FUZZ_RUNS=50 cargo test -p rot --test fuzz_cli -- --nocapture
//! ```

mod common;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A run's time limit: far above any legitimate run (milliseconds), so only a hang reaches it
/// even on a loaded machine.
const TIMEOUT: Duration = Duration::from_secs(30);

/// Numbers chosen to break things: zeros, subnormals, the extremes, multiples of pi, integers
/// beyond 2^53, non-finite spellings, near-numbers and garbage.
const SPECIAL: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "2",
    "1e-310",
    "-5e-324",
    "4.9e-324",
    "2.2250738585072014e-308",
    "1e-300",
    "1e300",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "-1.7976931348623157e308",
    "3.141592653589793",
    "-3.141592653589793",
    "3.1415926535897936",
    "6.283185307179586",
    "1.5707963267948966",
    "1e6",
    "1e16",
    "1e17",
    "9007199254740993",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "infinity",
    "1e999",
    "-1e999",
    "abc",
    "0x10",
    "1_0",
    "+1",
    "--1",
    "1e",
    ".",
    "-",
    "１",
];

/// Integer flag values: small, boundary and beyond every integer type.
const COUNTS: &[&str] = &[
    "0",
    "1",
    "2",
    "3",
    "4",
    "5",
    "7",
    "-1",
    "50000001",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "9223372036854775808",
    "18446744073709551615",
    "18446744073709551616",
    "1e3",
    "x",
];

const REPRS: &[(&str, usize)] = &[
    ("quat", 4),
    ("quat-xyzw", 4),
    ("matrix", 9),
    ("axis-angle", 4),
    ("rotvec", 3),
    ("mrp", 3),
    ("euler:ZYZ", 3),
    ("euler:zyx", 3),
    ("euler:XYX", 3),
    ("euler:yzx", 3),
];

const TO: &[&str] = &[
    "quat",
    "quat-xyzw",
    "matrix",
    "axis-angle",
    "rotvec",
    "mrp",
    "euler:ZYZ",
    "euler:zyx",
    "euler:YXY",
    "all",
];

/// The `rot rigid` forms and their number counts.
const RIGID: &[(&str, usize)] = &[
    ("pose", 7),
    ("pose-xyzw", 7),
    ("matrix", 16),
    ("twist", 6),
    ("screw", 8),
    ("dual-quat", 8),
];

fn rigid_to(g: &mut Gen) -> String {
    (0..g.rng.random_range(1..4))
        .map(|_| {
            g.pick(&[
                "pose",
                "pose-xyzw",
                "matrix",
                "twist",
                "screw",
                "dual-quat",
                "all",
            ])
        })
        .collect::<Vec<_>>()
        .join(",")
}

const PLANAR: &[(&str, usize)] = &[
    ("pose", 3),
    ("pole", 3),
    ("translation", 2),
    ("matrix", 9),
    ("twist", 3),
];

struct Gen {
    rng: StdRng,
}

impl Gen {
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[self.rng.random_range(0..xs.len())]
    }

    fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    /// One number token.
    fn number(&mut self) -> String {
        match self.rng.random_range(0..10) {
            0..=3 => format!("{}", self.rng.random_range(-4.0..4.0f64)),
            4..=6 => self.pick(SPECIAL).to_string(),
            // Any bit pattern: subnormals, huge, NaN and inf as Rust prints them.
            7 => format!("{:e}", f64::from_bits(self.rng.random())),
            8 => format!("{}", self.rng.random_range(-1e6..1e6f64)),
            _ => {
                if self.chance(0.1) {
                    // A huge token.
                    // Below 128 KiB, the most one command-line argument may hold.
                    let n = self.rng.random_range(1000..100_000);
                    match self.rng.random_range(0..3) {
                        0 => "1".repeat(n),
                        1 => format!("0.{}1", "0".repeat(n)),
                        _ => "z".repeat(n),
                    }
                } else {
                    format!("{}", self.rng.random_range(-1.0..1.0f64))
                }
            }
        }
    }

    /// A rotation that is valid in `repr` (so that records get past the checks and into the
    /// computations), or random numbers.
    fn record(&mut self, repr: &str, n: usize) -> Vec<String> {
        let mut count = n;
        if self.chance(0.08) {
            count = [0, n.saturating_sub(1), n + 1][self.rng.random_range(0..3)];
        }
        if self.chance(0.75) && count == n {
            let q: [f64; 4] = std::array::from_fn(|_| self.rng.random_range(-1.0..1.0));
            let s = q.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-3);
            let [w, x, y, z] = q.map(|c| c / s);
            let v = match repr {
                "matrix" => vec![
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y - w * z),
                    2.0 * (x * z + w * y),
                    2.0 * (x * y + w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z - w * x),
                    2.0 * (x * z - w * y),
                    2.0 * (y * z + w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ],
                _ => vec![w, x, y, z][..n].to_vec(),
            };
            let mut v: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
            // One extreme field now and then.
            if self.chance(0.2) {
                let i = self.rng.random_range(0..v.len());
                v[i] = self.number();
            }
            return v;
        }
        (0..count).map(|_| self.number()).collect()
    }

    /// Lines of `fields()` records, mixed with comments, blanks, invalid UTF-8, random bytes.
    fn lines(&mut self, n: usize, mut fields: impl FnMut(&mut Gen) -> Vec<String>) -> Vec<u8> {
        let mut out = Vec::new();
        for _ in 0..n {
            match self.rng.random_range(0..60) {
                0 => out.extend_from_slice(b"# a comment 1 2 3"),
                1 => out.extend_from_slice(b"   "),
                2 => out.extend_from_slice(b"1 2 \xff\xfe 3"),
                3 => {
                    let k = self.rng.random_range(0..30);
                    out.extend(
                        (0..k)
                            .map(|_| self.rng.random::<u8>())
                            .filter(|&b| b != b'\n'),
                    );
                }
                _ => {
                    let toks = fields(self);
                    let sep = if self.chance(0.2) { ", " } else { " " };
                    out.extend_from_slice(toks.join(sep).as_bytes());
                }
            }
            out.extend_from_slice(if self.chance(0.05) { b"\r\n" } else { b"\n" });
        }
        if self.chance(0.1) {
            out.pop(); // no final newline
        }
        out
    }

    /// A displacement valid in the `rot rigid` form `form` (so that records reach the
    /// computations), or random numbers.
    fn rigid_record(&mut self, form: &str, n: usize) -> Vec<String> {
        let mut count = n;
        if self.chance(0.08) {
            count = [0, n.saturating_sub(1), n + 1][self.rng.random_range(0..3)];
        }
        if self.chance(0.75) && count == n {
            let mut v: Vec<String> = match form {
                "dual-quat" if self.chance(0.8) => {
                    // A unit dual quaternion: q and (0, t) q / 2.
                    let q: [f64; 4] = std::array::from_fn(|_| self.rng.random_range(-1.0..1.0));
                    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-3);
                    let [w, x, y, z] = q.map(|c| c / n);
                    let [a, b, c]: [f64; 3] =
                        std::array::from_fn(|_| self.rng.random_range(-5.0..5.0));
                    let d = [
                        -(a * x + b * y + c * z) / 2.0,
                        (a * w + b * z - c * y) / 2.0,
                        (b * w + c * x - a * z) / 2.0,
                        (c * w + a * y - b * x) / 2.0,
                    ];
                    let mut v: Vec<String> = [w, x, y, z]
                        .iter()
                        .chain(&d)
                        .map(|x| format!("{x}"))
                        .collect();
                    if self.chance(0.1) {
                        let i = self.rng.random_range(0..8);
                        v[i] = self.number();
                    }
                    v
                }
                "pose" | "pose-xyzw" | "dual-quat" => {
                    let mut q = self.record("quat", 4);
                    q.truncate(4);
                    while q.len() < 4 {
                        q.push("0".into());
                    }
                    let m = if form == "dual-quat" { 4 } else { 3 };
                    q.extend((0..m).map(|_| self.small_or_number()));
                    q
                }
                "matrix" => {
                    let r = self.record("matrix", 9);
                    let t: Vec<String> = (0..3).map(|_| self.small_or_number()).collect();
                    let mut v = Vec::new();
                    for (i, ti) in t.into_iter().enumerate() {
                        v.extend(r.iter().skip(3 * i).take(3).cloned());
                        v.push(ti);
                    }
                    v.extend(s(&["0", "0", "0", "1"]));
                    v
                }
                _ => (0..n).map(|_| self.small_or_number()).collect(),
            };
            v.truncate(n);
            while v.len() < n {
                v.push(self.number());
            }
            return v;
        }
        (0..count).map(|_| self.number()).collect()
    }

    fn small_or_number(&mut self) -> String {
        // Mostly ordinary: a record has up to 16 fields, and one hostile field stops it.
        if self.chance(0.97) {
            format!("{}", self.rng.random_range(-5.0..5.0f64))
        } else {
            self.number()
        }
    }

    fn rigid_timed(&mut self, form: &str, n: usize, lines: usize) -> Vec<u8> {
        let mut t = self.rng.random_range(-3.0..3.0f64);
        self.lines(lines, |g| {
            t += if g.chance(0.9) {
                g.rng.random_range(0.01..2.0)
            } else {
                g.number().parse::<f64>().unwrap_or(1.0)
            };
            let mut v = vec![if g.chance(0.93) {
                format!("{t}")
            } else {
                g.number()
            }];
            v.extend(g.rigid_record(form, n));
            v
        })
    }

    fn timed(&mut self, repr: &str, n: usize, lines: usize) -> Vec<u8> {
        let mut t = self.rng.random_range(-3.0..3.0f64);
        self.lines(lines, |g| {
            t += if g.chance(0.9) {
                g.rng.random_range(0.01..2.0)
            } else {
                g.number().parse::<f64>().unwrap_or(1.0)
            };
            let mut v = vec![if g.chance(0.93) {
                format!("{t}")
            } else {
                g.number()
            }];
            v.extend(g.record(repr, n));
            v
        })
    }
}

/// What a run's output must be.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Out {
    /// Text, CSV or JSON records; `rows` is how many when the run succeeds, if known.
    Records {
        rows: Option<usize>,
        streaming: bool,
    },
    /// An SVG picture.
    Svg,
    /// The tour (prose).
    Prose,
}

struct Case {
    args: Vec<String>,
    stdin: Vec<u8>,
    files: Vec<(&'static str, Vec<u8>)>,
    out: Out,
    /// For `convert --from quat --to quat` in text: the input quaternions, to check order.
    quats: bool,
    /// The picture goes to `out.svg`, not stdout.
    svg_file: bool,
}

fn s(xs: &[&str]) -> Vec<String> {
    xs.iter().map(|x| x.to_string()).collect()
}

/// The input lines that are records (not blank, not a `#` comment), by line number (1-based).
fn record_lines(input: &[u8]) -> Vec<usize> {
    let mut v = Vec::new();
    if input.is_empty() {
        return v;
    }
    for (i, line) in input.split(|&b| b == b'\n').enumerate() {
        if i > 0 && line.is_empty() && i == input.split(|&b| b == b'\n').count() - 1 {
            break; // after the final newline
        }
        match std::str::from_utf8(line) {
            Ok(l) => {
                let t = l.trim_start();
                if !(t.is_empty() || t.starts_with('#')) {
                    v.push(i + 1);
                }
            }
            Err(_) => v.push(i + 1),
        }
    }
    v
}

fn output_format(g: &mut Gen, args: &mut Vec<String>) {
    let f = g.pick(&["text", "text", "csv", "json"]);
    args.extend(s(&["--format", f]));
}

fn to_list(g: &mut Gen) -> String {
    let k = g.rng.random_range(1..4);
    (0..k).map(|_| g.pick(TO)).collect::<Vec<_>>().join(",")
}

fn case(g: &mut Gen) -> Case {
    let (repr, n) = REPRS[g.rng.random_range(0..REPRS.len())];
    let lines = g.rng.random_range(0..14);
    let mut files = Vec::new();
    let mut quats = false;
    let degrees = g.chance(0.3);
    let mut args;
    let mut stdin = Vec::new();
    let out;
    match g.rng.random_range(0..23) {
        0 | 1 => {
            let to = if g.chance(0.3) {
                "quat".to_string()
            } else {
                to_list(g)
            };
            args = s(&["convert", "--from", repr, "--to", &to]);
            if degrees {
                args.push("--degrees".into());
            }
            if g.chance(0.2) {
                args.push("--orthonormalize".into());
            }
            let fmt = g.pick(&["text", "text", "csv", "json"]);
            args.extend(s(&["--format", fmt]));
            quats = repr == "quat" && to == "quat" && fmt == "text" && !degrees;
            let rec = g.record(repr, n);
            // No numbers on the command line means stdin: only a non-empty record is one.
            if g.chance(0.2) && !rec.is_empty() {
                args.push("--".into());
                args.extend(rec);
                out = Out::Records {
                    rows: Some(1),
                    streaming: false,
                };
                quats = false;
            } else {
                stdin = g.lines(lines, |g| g.record(repr, n));
                out = Out::Records {
                    rows: None,
                    streaming: true,
                };
            }
        }
        2 => {
            args = s(&["interpolate", "--from", repr]);
            args.extend(s(&["--method", g.pick(&["spline", "slerp"])]));
            let k = g.rng.random_range(1..6);
            let at: Vec<String> = (0..k).map(|_| g.number()).collect();
            args.push(format!("--at={}", at.join(",")));
            if g.chance(0.5) {
                args.extend(s(&["--rate", g.pick(&["body", "space"])]));
            }
            if g.chance(0.4) {
                args.push("--acceleration".into());
            }
            let mut rows = k;
            if g.chance(0.3) {
                let t = g.lines(lines, |g| vec![g.number()]);
                rows += record_lines(&t).len();
                files.push(("t.txt", t));
                args.push("--at-file=t.txt".into());
            }
            args.extend(s(&["--to", &to_list(g)]));
            output_format(g, &mut args);
            let keys = g.timed(repr, n, lines);
            if g.chance(0.3) {
                files.push(("k.txt", keys));
                args.push("--keyframes=k.txt".into());
            } else {
                stdin = keys;
            }
            out = Out::Records {
                rows: Some(rows),
                streaming: false,
            };
        }
        3 => {
            let method = g.pick(&["random", "super-fibonacci", "hopf"]);
            args = s(&["sample", "--method", method]);
            // Small legitimate sizes, or sizes that must be refused.
            let (count, rows) = match g.rng.random_range(0..3) {
                0 => {
                    let c = g.rng.random_range(0..50usize);
                    (c.to_string(), Some(c))
                }
                _ => (g.pick(&COUNTS[7..]).to_string(), None),
            };
            let rows = if method == "hopf" {
                let l = g.pick(&["0", "1", "7", "64", "4294967296", "-1"]);
                args.extend(s(&["--level", l]));
                if g.chance(0.2) {
                    args.extend(s(&["--count", &count]));
                }
                (l == "0").then_some(72).or((l == "1").then_some(576))
            } else {
                args.extend(s(&["--count", &count]));
                rows
            };
            args.extend(s(&["--seed", &g.rng.random::<u64>().to_string()]));
            args.extend(s(&["--to", &to_list(g)]));
            output_format(g, &mut args);
            out = Out::Records {
                rows,
                streaming: false,
            };
        }
        4 => {
            args = s(&["mean", "--from", repr, "--method"]);
            args.push(g.pick(&["chordal", "geodesic", "median"]).into());
            if g.chance(0.2) {
                args.push("--orthonormalize".into());
            }
            stdin = g.lines(lines, |g| g.record(repr, n));
            if g.chance(0.5) {
                let w = g.lines(lines, |g| vec![g.number()]);
                files.push(("w.txt", w));
                args.extend(s(&["--weights", "w.txt"]));
            }
            output_format(g, &mut args);
            out = Out::Records {
                rows: Some(1),
                streaming: false,
            };
        }
        5 => {
            args = s(&["differentiate", "--from", repr, "--order"]);
            args.push(
                g.pick(&["2", "4", "4", "3", "0", "18446744073709551615"])
                    .into(),
            );
            args.extend(s(&["--frame", g.pick(&["body", "space"])]));
            output_format(g, &mut args);
            stdin = g.timed(repr, n, lines);
            out = Out::Records {
                rows: Some(record_lines(&stdin).len()),
                streaming: false,
            };
        }
        6 => {
            args = s(&["integrate", "--method", g.pick(&["magnus", "exact"])]);
            args.extend(s(&["--frame", g.pick(&["body", "space"])]));
            if g.chance(0.4) {
                args.extend(s(&["--from", repr]));
                args.push(format!("--initial={}", g.record(repr, n).join(" ")));
            }
            args.extend(s(&["--to", &to_list(g)]));
            output_format(g, &mut args);
            stdin = g.timed("rotvec", 3, lines);
            out = Out::Records {
                rows: Some(record_lines(&stdin).len()),
                streaming: false,
            };
        }
        7 => {
            args = s(&["smooth", "--from", repr]);
            args.extend(s(&[
                "--half-window",
                g.pick(&["0", "1", "2", "9223372036854775808", "18446744073709551615"]),
            ]));
            args.extend(s(&[
                "--degree",
                g.pick(&["0", "1", "2", "3", "18446744073709551615"]),
            ]));
            output_format(g, &mut args);
            stdin = g.timed(repr, n, lines.max(6));
            out = Out::Records {
                rows: Some(record_lines(&stdin).len()),
                streaming: false,
            };
        }
        8 => {
            let k = g.rng.random_range(1..6);
            let va = g.lines(k, |g| (0..3).map(|_| g.number()).collect());
            let vb = g.lines(k, |g| (0..3).map(|_| g.number()).collect());
            files.push(("a.txt", va));
            files.push(("b.txt", vb));
            args = s(&["align", "--a", "a.txt", "--b", "b.txt"]);
            if g.chance(0.5) {
                files.push(("w.txt", g.lines(k, |g| vec![g.number()])));
                args.extend(s(&["--weights", "w.txt"]));
            }
            if g.chance(0.5) {
                args.push("--sensitivity".into());
            }
            output_format(g, &mut args);
            out = Out::Records {
                rows: Some(1),
                streaming: false,
            };
        }
        9 | 10 => {
            let (form, m) = PLANAR[g.rng.random_range(0..PLANAR.len())];
            let to = (0..g.rng.random_range(1..3))
                .map(|_| g.pick(&["pose", "pole", "translation", "matrix", "twist", "all"]))
                .collect::<Vec<_>>()
                .join(",");
            let sub = g.pick(&["convert", "apply", "compose", "compose-running"]);
            args = s(&["planar", if sub == "apply" { "apply" } else { "convert" }]);
            if sub.starts_with("compose") {
                args[1] = "compose".into();
            }
            if degrees {
                args.push("--degrees".into());
            }
            output_format(g, &mut args);
            match sub {
                "convert" => {
                    args.extend(s(&["--from", form, "--to", &to]));
                    stdin = g.lines(lines, |g| (0..m).map(|_| g.number()).collect());
                    out = Out::Records {
                        rows: None,
                        streaming: true,
                    };
                }
                "apply" => {
                    args.extend(s(&["--from", form]));
                    if g.chance(0.3) {
                        args.push("--vectors".into());
                    }
                    if g.chance(0.3) {
                        args.push("--inverse".into());
                    }
                    args.push("--".into());
                    args.extend((0..m).map(|_| g.number()));
                    stdin = g.lines(lines, |g| (0..2).map(|_| g.number()).collect());
                    out = Out::Records {
                        rows: None,
                        streaming: true,
                    };
                }
                "compose" => {
                    args.extend(s(&["--from", form, "--to", &to]));
                    stdin = g.lines(lines, |g| (0..m).map(|_| g.number()).collect());
                    out = Out::Records {
                        rows: Some(1),
                        streaming: false,
                    };
                }
                _ => {
                    args.extend(s(&["--running", "--from", form, "--to", &to]));
                    stdin = g.lines(lines, |g| (0..m).map(|_| g.number()).collect());
                    out = Out::Records {
                        rows: None,
                        streaming: true,
                    };
                }
            }
        }
        11 => {
            args = s(&["plot", "rotation", "--from", repr]);
            view(g, &mut args);
            one_record(g, &mut args, &mut stdin, repr, n);
            out = Out::Svg;
        }
        12 => {
            args = s(&["plot", "euler"]);
            if g.chance(0.5) {
                args.extend(s(&["--from", repr]));
            }
            args.extend(s(&["--seq", g.pick(&["ZYZ", "zyx", "XZX", "yxz"])]));
            if g.chance(0.4) {
                args.push("--compare".into());
            }
            view(g, &mut args);
            let r = if args.contains(&"--from".to_string()) {
                (repr, n)
            } else {
                ("euler", 3)
            };
            one_record(g, &mut args, &mut stdin, r.0, r.1);
            out = Out::Svg;
        }
        13 => {
            args = s(&["plot", "path", "--from", repr]);
            let method = g.pick(&["spline", "slerp", "none"]);
            args.extend(s(&["--method", method]));
            args.extend(s(&[
                "--steps",
                g.pick(&[
                    "2",
                    "3",
                    "240",
                    "100000",
                    "100001",
                    "1",
                    "18446744073709551615",
                ]),
            ]));
            args.push(format!("--axes={}", g.pick(&["x", "x,y,z", "z,z"])));
            view(g, &mut args);
            if method == "none" && g.chance(0.4) {
                args.push("--untimed".into());
                stdin = g.lines(lines, |g| g.record(repr, n));
            } else if g.chance(0.3) {
                files.push(("k.txt", g.timed(repr, n, lines)));
                args.push("--keyframes=k.txt".into());
            } else {
                stdin = g.timed(repr, n, lines);
            }
            out = Out::Svg;
        }
        14 => {
            args = s(&["plot", "samples"]);
            if g.chance(0.3) {
                args.extend(s(&["--from", repr]));
                let recs = g.lines(lines, |g| g.record(repr, n));
                if g.chance(0.5) {
                    files.push(("s.txt", recs));
                    args.push("--file=s.txt".into());
                } else {
                    stdin = recs;
                }
            } else {
                let m = g.pick(&["random", "super-fibonacci", "hopf", "random,hopf"]);
                args.push(format!("--method={m}"));
                if m.contains("hopf") {
                    args.extend(s(&["--level", g.pick(&["0", "1", "4", "4294967296"])]));
                }
                if g.chance(0.7) {
                    let c = if g.chance(0.5) {
                        g.rng.random_range(0..300usize).to_string()
                    } else {
                        g.pick(&COUNTS[7..]).to_string()
                    };
                    args.extend(s(&["--count", &c]));
                }
                args.extend(s(&["--seed", &g.rng.random::<u64>().to_string()]));
            }
            args.extend(s(&["--show", g.pick(&["x", "y", "z", "rotvec"])]));
            view(g, &mut args);
            out = Out::Svg;
        }
        15 => {
            let (form, m) = PLANAR[g.rng.random_range(0..PLANAR.len())];
            args = s(&["plot", "planar", "--from", form]);
            if degrees {
                args.push("--degrees".into());
            }
            if g.chance(0.3) {
                files.push((
                    "shape.txt",
                    g.lines(lines, |g| (0..2).map(|_| g.number()).collect()),
                ));
                args.extend(s(&["--shape", "shape.txt"]));
            }
            args.push("--".into());
            args.extend((0..m).map(|_| g.number()));
            out = Out::Svg;
        }
        16 => {
            // rot compose (fixed or body order, --running or not) and convert's 3D extras:
            // --inverse, --to angle, Davenport angles.
            let sub = g.pick(&["compose", "compose-running", "convert-extra"]);
            let davenport = g.chance(0.3);
            let (from, n) = if davenport {
                (g.pick(&["davenport:intrinsic", "davenport:extrinsic"]), 3)
            } else {
                (repr, n)
            };
            let to = g.pick(&[
                "quat",
                "angle",
                "matrix,angle",
                "davenport:extrinsic",
                "all",
            ]);
            let cmd = if sub == "convert-extra" {
                "convert"
            } else {
                "compose"
            };
            args = s(&[cmd, "--from", from, "--to", to]);
            if davenport || to.starts_with("davenport") || g.chance(0.1) {
                let axes = g.pick(&["x,y,x", "z,y,z", "1,1,0,0,0,1,1,-1,0", "x,x,y", "0,0,0,y,z"]);
                args.push(format!("--axes={axes}"));
            }
            if degrees {
                args.push("--degrees".into());
            }
            if g.chance(0.3) {
                args.push("--inverse".into());
            }
            if cmd == "compose" {
                args.extend(s(&[
                    "--order",
                    g.pick(&["fixed", "body", "lecture", "local"]),
                ]));
            }
            output_format(g, &mut args);
            let streaming = sub != "compose";
            if sub == "compose-running" {
                args.push("--running".into());
            }
            // --inverse is convert's; compose rejects it (a usage error, exit 2, no output).
            if cmd == "compose" {
                args.retain(|a| a != "--inverse");
            }
            stdin = g.lines(lines, |g| g.record(from, n));
            out = Out::Records {
                rows: if streaming { None } else { Some(1) },
                streaming,
            };
        }
        17 => {
            // rot apply: one rotation on the command line, points on stdin.
            args = s(&["apply", "--from", repr]);
            if degrees {
                args.push("--degrees".into());
            }
            if g.chance(0.3) {
                args.push("--vectors".into());
            }
            if g.chance(0.3) {
                args.push("--inverse".into());
            }
            output_format(g, &mut args);
            args.push("--".into());
            args.extend(g.record(repr, n));
            stdin = g.lines(lines, |g| (0..3).map(|_| g.number()).collect());
            out = Out::Records {
                rows: None,
                streaming: true,
            };
        }
        19 | 20 => {
            // rot rigid convert / apply / compose (streaming, or one record).
            let (form, m) = RIGID[g.rng.random_range(0..RIGID.len())];
            let sub = g.pick(&["convert", "apply", "compose", "compose-running"]);
            args = s(&["rigid", &sub[..sub.find('-').unwrap_or(sub.len())]]);
            args.extend(s(&["--from", form]));
            if degrees {
                args.push("--degrees".into());
            }
            if g.chance(0.2) {
                args.push("--orthonormalize".into());
            }
            output_format(g, &mut args);
            match sub {
                "convert" => {
                    args.extend(s(&["--to", &rigid_to(g)]));
                    if g.chance(0.3) {
                        args.push("--inverse".into());
                    }
                    stdin = g.lines(lines, |g| g.rigid_record(form, m));
                    out = Out::Records {
                        rows: None,
                        streaming: true,
                    };
                }
                "apply" => {
                    if g.chance(0.3) {
                        args.push("--vectors".into());
                    }
                    if g.chance(0.3) {
                        args.push("--inverse".into());
                    }
                    args.push("--".into());
                    args.extend(g.rigid_record(form, m));
                    stdin = g.lines(lines, |g| (0..3).map(|_| g.number()).collect());
                    out = Out::Records {
                        rows: None,
                        streaming: true,
                    };
                }
                _ => {
                    args.extend(s(&["--to", &rigid_to(g)]));
                    if g.chance(0.5) {
                        args.extend(s(&["--order", g.pick(&["fixed", "body"])]));
                    }
                    let running = sub == "compose-running";
                    if running {
                        args.push("--running".into());
                    }
                    stdin = g.lines(lines, |g| g.rigid_record(form, m));
                    out = Out::Records {
                        rows: (!running).then_some(1),
                        streaming: running,
                    };
                }
            }
        }
        21 => {
            // rot rigid interpolate, mean, align: whole-input commands.
            let (form, m) = RIGID[g.rng.random_range(0..RIGID.len())];
            match g.rng.random_range(0..3) {
                0 => {
                    args = s(&["rigid", "interpolate", "--from", form]);
                    let k = g.rng.random_range(1..6);
                    let at: Vec<String> = (0..k)
                        .map(|_| {
                            if g.chance(0.7) {
                                format!("{}", g.rng.random_range(-3.0..9.0f64))
                            } else {
                                g.number()
                            }
                        })
                        .collect();
                    args.push(format!("--at={}", at.join(",")));
                    let mut rows = k;
                    if g.chance(0.3) {
                        let t = g.lines(lines, |g| vec![g.number()]);
                        rows += record_lines(&t).len();
                        files.push(("t.txt", t));
                        args.push("--at-file=t.txt".into());
                    }
                    match g.rng.random_range(0..3) {
                        0 => args.push("--decoupled".into()),
                        1 => args.push("--spline".into()),
                        _ => {}
                    }
                    if g.chance(0.4) {
                        args.extend(s(&["--velocity", g.pick(&["body", "space"])]));
                    }
                    args.extend(s(&["--to", &rigid_to(g)]));
                    let keys = g.rigid_timed(form, m, lines);
                    if g.chance(0.3) {
                        files.push(("k.txt", keys));
                        args.push("--keyframes=k.txt".into());
                    } else {
                        stdin = keys;
                    }
                    out = Out::Records {
                        rows: Some(rows),
                        streaming: false,
                    };
                }
                1 => {
                    args = s(&["rigid", "mean", "--from", form]);
                    if g.chance(0.4) {
                        args.push("--decoupled".into());
                    }
                    if g.chance(0.3) {
                        let w = g.lines(lines, |g| {
                            vec![if g.chance(0.8) {
                                format!("{}", g.rng.random_range(0.0..2.0f64))
                            } else {
                                g.number()
                            }]
                        });
                        files.push(("w.txt", w));
                        args.push("--weights=w.txt".into());
                    }
                    args.extend(s(&["--to", &rigid_to(g)]));
                    stdin = g.lines(lines, |g| g.rigid_record(form, m));
                    out = Out::Records {
                        rows: Some(1),
                        streaming: false,
                    };
                }
                _ => {
                    args = s(&["rigid", "align"]);
                    if g.chance(0.4) {
                        args.push("--scale".into());
                    }
                    args.extend(s(&["--to", &rigid_to(g)]));
                    let weighted = g.chance(0.3);
                    let pairs = g.lines(lines, |g| {
                        let k = if weighted { 7 } else { 6 };
                        (0..k)
                            .map(|i| {
                                if i == 6 && g.chance(0.8) {
                                    format!("{}", g.rng.random_range(0.0..2.0f64))
                                } else {
                                    g.small_or_number()
                                }
                            })
                            .collect()
                    });
                    if g.chance(0.3) {
                        files.push(("p.txt", pairs));
                        args.push("--pairs=p.txt".into());
                    } else {
                        stdin = pairs;
                    }
                    out = Out::Records {
                        rows: Some(1),
                        streaming: false,
                    };
                }
            }
            if degrees {
                args.push("--degrees".into());
            }
            output_format(g, &mut args);
        }
        22 => {
            let (form, m) = RIGID[g.rng.random_range(0..RIGID.len())];
            args = s(&["plot", "rigid", "--from", form]);
            if g.chance(0.2) {
                args.push("--orthonormalize".into());
            }
            view(g, &mut args);
            if g.chance(0.5) {
                args.push("--".into());
                args.extend(g.rigid_record(form, m));
            } else {
                let k = g.rng.random_range(0..3);
                stdin = g.lines(k, |g| g.rigid_record(form, m));
            }
            out = Out::Svg;
        }
        _ => {
            args = if g.chance(0.5) {
                Vec::new()
            } else {
                s(&["tour"])
            };
            out = Out::Prose;
        }
    }
    let mut svg_file = false;
    if out == Out::Svg {
        if degrees && !args.contains(&"--degrees".to_string()) {
            args.insert(2, "--degrees".into());
        }
        if g.chance(0.2) {
            args.insert(2, "--output=out.svg".into());
            svg_file = true;
        }
    }
    if degrees
        && matches!(
            args.first().map(String::as_str),
            Some("interpolate" | "mean" | "differentiate" | "smooth" | "integrate" | "sample")
        )
    {
        args.push("--degrees".into());
    }
    Case {
        args,
        stdin,
        files,
        out,
        quats,
        svg_file,
    }
}

fn view(g: &mut Gen, args: &mut Vec<String>) {
    if g.chance(0.5) {
        let v = match g.rng.random_range(0..4) {
            0 => g.pick(&["x", "-y", "iso", "z"]).to_string(),
            1 => "0,0,0".into(),
            _ => format!("{},{},{}", g.number(), g.number(), g.number()),
        };
        args.push(format!("--view={v}"));
    }
}

/// The one record of a picture: on the command line or on stdin.
fn one_record(g: &mut Gen, args: &mut Vec<String>, stdin: &mut Vec<u8>, repr: &str, n: usize) {
    if g.chance(0.5) {
        args.push("--".into());
        args.extend(g.record(repr, n));
    } else {
        let k = g.rng.random_range(0..3);
        *stdin = g.lines(k, |g| g.record(repr, n));
    }
}

/// Runs `rot` in `dir` with a time limit: (status, stdout, stderr), or None after a hang.
fn run(dir: &Path, args: &[String], stdin: &[u8]) -> Option<(Option<i32>, Vec<u8>, Vec<u8>)> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rot"))
        .current_dir(dir)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rot runs");
    let mut sin = child.stdin.take().unwrap();
    let input = stdin.to_vec();
    // Threads on every pipe: a child that writes a lot while we write its input cannot block.
    let w = std::thread::spawn(move || {
        let _ = sin.write_all(&input);
    });
    let mut so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let ro = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = so.read_to_end(&mut v);
        v
    });
    let re = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = se.read_to_end(&mut v);
        v
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let _ = w.join();
    Some((status.code(), ro.join().unwrap(), re.join().unwrap()))
}

/// Every number in a text, CSV or JSON output line, or an error if one is not finite.
fn line_numbers(line: &str) -> Result<Vec<f64>, String> {
    if line.starts_with('{') {
        let v: serde_json::Value =
            serde_json::from_str(line).map_err(|e| format!("bad JSON ({e}): {line}"))?;
        let mut out = Vec::new();
        let obj = v.as_object().ok_or("JSON line is not an object")?;
        for val in obj.values() {
            let xs: Vec<&serde_json::Value> = match val {
                serde_json::Value::Array(a) => a.iter().collect(),
                x => vec![x],
            };
            for x in xs {
                out.push(
                    x.as_f64()
                        .ok_or_else(|| format!("not a number in {line}"))?,
                );
            }
        }
        return Ok(out);
    }
    line.split([' ', ','])
        .map(|t| {
            let x: f64 = t
                .parse()
                .map_err(|_| format!("'{t}' is not a number: {line}"))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("non-finite '{t}' printed: {line}"))
            }
        })
        .collect()
}

/// Checks one run; an error describes what is wrong.
fn check(c: &Case, code: Option<i32>, out: &[u8], err: &[u8]) -> Result<(), String> {
    let err = String::from_utf8_lossy(err);
    if err.contains("panicked")
        || err.contains("RUST_BACKTRACE")
        || err.contains("memory allocation")
    {
        return Err(format!("panic or abort: {err}"));
    }
    // 0 or 2: the fuzzer's files all exist and its output goes to a pipe (never status 1).
    if !matches!(code, Some(0 | 2)) {
        return Err(format!("exit status {code:?}: {err}"));
    }
    let text = std::str::from_utf8(out).map_err(|_| "stdout is not UTF-8".to_string())?;
    if code == Some(2) && err.trim().is_empty() {
        return Err("status 2 without a message".into());
    }
    match c.out {
        Out::Prose => {
            if code != Some(0) {
                return Err(format!("the tour failed: {err}"));
            }
        }
        Out::Svg => {
            if err.contains("the picture would contain") {
                return Err(format!("a non-finite number reached the SVG writer: {err}"));
            }
            let bad = text
                .split(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '_'))
                .find(|w| *w == "NaN" || *w == "inf");
            if let Some(w) = bad {
                return Err(format!("'{w}' in the SVG"));
            }
            if code == Some(0) && !text.contains("</svg>") {
                return Err("status 0 without a picture".into());
            }
            if code == Some(2) && !text.is_empty() {
                return Err("status 2 with a picture".into());
            }
        }
        Out::Records { rows, streaming } => {
            let mut lines: Vec<&str> = text.lines().collect();
            // A CSV header (words, not numbers) comes first; only there is a word allowed.
            let csv = c
                .args
                .windows(2)
                .any(|w| w[0] == "--format" && w[1] == "csv");
            if csv
                && lines
                    .first()
                    .is_some_and(|l| l.starts_with(|ch: char| ch.is_ascii_alphabetic()))
            {
                lines.remove(0);
            }
            let mut parsed = Vec::new();
            for l in &lines {
                parsed.push(line_numbers(l)?);
            }
            let got = lines.len();
            if code == Some(0) {
                if let Some(r) = rows {
                    if got != r {
                        return Err(format!("{got} records printed, {r} expected"));
                    }
                }
            }
            if streaming {
                let recs = record_lines(&c.stdin);
                // Exactly the records before the first bad one (named first on stderr).
                let first_bad = err
                    .lines()
                    .next()
                    .and_then(|l| l.strip_prefix("rot: line "))
                    .and_then(|l| l.split([':', ',']).next())
                    .and_then(|n| n.parse::<usize>().ok());
                let want = match (code, first_bad) {
                    (Some(0), _) => recs.len(),
                    (_, Some(bad)) => recs.iter().filter(|&&l| l < bad).count(),
                    _ => 0,
                };
                if got != want {
                    return Err(format!(
                        "{got} records printed, {want} expected (records on lines {recs:?}; first bad {first_bad:?})"
                    ));
                }
                if c.quats {
                    check_quats(&c.stdin, &recs, &parsed)?;
                }
            }
        }
    }
    Ok(())
}

/// Output record i of `convert --from quat --to quat` is input record i, normalised (either
/// sign): nothing lost, nothing reordered.
fn check_quats(input: &[u8], recs: &[usize], printed: &[Vec<f64>]) -> Result<(), String> {
    let lines: Vec<&[u8]> = input.split(|&b| b == b'\n').collect();
    for (k, p) in printed.iter().enumerate() {
        let l = std::str::from_utf8(lines[recs[k] - 1]).unwrap();
        let q: Vec<f64> = l
            .split(|ch: char| ch == ',' || ch.is_ascii_whitespace())
            .filter(|t| !t.is_empty())
            .map(|t| t.parse().unwrap())
            .collect();
        let m = q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let sc: Vec<f64> = q.iter().map(|x| x / m).collect();
        let n = sc.iter().map(|x| x * x).sum::<f64>().sqrt();
        let d = |sign: f64| {
            (0..4)
                .map(|i| (sign * sc[i] / n - p[i]).abs())
                .fold(0.0, f64::max)
        };
        if d(1.0).min(d(-1.0)) > 1e-12 {
            return Err(format!(
                "output record {} is {p:?}, input line {} is {l}",
                k + 1,
                recs[k]
            ));
        }
    }
    Ok(())
}

#[test]
fn rot_survives_random_command_lines_and_inputs() {
    let runs: usize = std::env::var("ROT_FUZZ_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let seed: u64 = std::env::var("ROT_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    // ROT_FUZZ_VERBOSE=1: one line a run (status, command, first message).
    let verbose = std::env::var_os("ROT_FUZZ_VERBOSE").is_some();
    let mut g = Gen {
        rng: StdRng::seed_from_u64(seed),
    };
    let dir: PathBuf = std::env::temp_dir().join(format!("rot-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let start = Instant::now();
    let mut failures = Vec::new();
    let mut statuses = [0usize; 3];
    for i in 0..runs {
        let c = case(&mut g);
        for f in [
            "a.txt",
            "b.txt",
            "w.txt",
            "shape.txt",
            "t.txt",
            "k.txt",
            "s.txt",
            "out.svg",
        ] {
            let _ = std::fs::remove_file(dir.join(f));
        }
        for (name, bytes) in &c.files {
            std::fs::write(dir.join(name), bytes).unwrap();
        }
        let verdict = match run(&dir, &c.args, &c.stdin) {
            None => Err(format!("no exit within {TIMEOUT:?} (a hang)")),
            Some((code, mut out, err)) => {
                if c.svg_file {
                    if !out.is_empty() {
                        failures.push(format!("run {i}: --output given, yet stdout written"));
                    }
                    out = std::fs::read(dir.join("out.svg")).unwrap_or_default();
                }
                if let Some(k) = code.filter(|k| (0..3).contains(k)) {
                    statuses[k as usize] += 1;
                }
                if verbose {
                    let first = String::from_utf8_lossy(&err);
                    let first: String = first
                        .lines()
                        .next()
                        .unwrap_or("")
                        .chars()
                        .take(160)
                        .collect();
                    eprintln!(
                        "{code:?} {} | {first}",
                        c.args.join(" ").chars().take(160).collect::<String>()
                    );
                }
                check(&c, code, &out, &err)
            }
        };
        if let Err(why) = verdict {
            let input = String::from_utf8_lossy(&c.stdin);
            let shown: String = input.chars().take(600).collect();
            failures.push(format!(
                "run {i}: rot {:?}\nstdin: {shown:?}\n{why}",
                c.args
            ));
            if failures.len() >= 10 {
                break;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!(
        "fuzz_cli: {runs} runs (seed {seed}) in {:.1} s; exit 0: {}, 2: {}",
        start.elapsed().as_secs_f64(),
        statuses[0],
        statuses[2]
    );
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n\n")
    );
    // The generator must reach both outcomes, or it tests nothing.
    assert!(
        statuses[0] > runs / 10 && statuses[2] > runs / 10,
        "{statuses:?}"
    );
}
