//! `rot compose`: a sequence of rotations composed in the lecture's order (each next rotation
//! about the fixed axes) or in the body-frame order (each about the moving axes: odometry, gyro
//! increments). Same input, output, degree, format and error rules as `rot convert`.

use crate::output::{self, Format, Group};
use crate::records::{self, RecordError, parse_record, tokens};
use crate::repr::{AxesArg, ReadOptions, Repr, Rot};
use crate::{ToRepr, expand, parse_from, parse_to};
use clap::{Args, ValueEnum};
use rotkit::{RotationMatrix, UnitQuaternion};
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// Which frame each next rotation is expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Order {
    /// The lecture's {R1; R2} = R2 R1: each next rotation about the fixed (space) axes.
    #[value(alias = "lecture", alias = "space")]
    Fixed,
    /// R1 R2: each next rotation about the moving (body) axes, as odometry and gyro increments.
    #[value(alias = "local")]
    Body,
}

/// `rot compose`.
#[derive(Args)]
#[command(after_long_help = COMPOSE_HELP)]
pub struct ComposeArgs {
    /// Input representation, as for `rot convert --from` (quat, quat-xyzw, matrix, axis-angle,
    /// rotvec, mrp, euler:SEQ, davenport:intrinsic, davenport:extrinsic).
    #[arg(long, value_name = "REPR", value_parser = parse_from)]
    from: Repr,
    /// Output representations, comma-separated, as for `rot convert --to` (default: the --from
    /// representation).
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// The frame each next rotation is in: fixed (the lecture's {R1; R2} = R2 R1) or body
    /// (R1 R2: odometry, gyro increments).
    #[arg(long, value_enum, default_value_t = Order::Fixed)]
    order: Order,
    /// Print every partial composition, one line per input record, instead of the final one
    /// only.
    #[arg(long)]
    running: bool,
    /// Angles in degrees, in and out (as for `rot convert`).
    #[arg(long)]
    degrees: bool,
    /// Accept any matrix with positive determinant and use its nearest rotation.
    #[arg(long)]
    orthonormalize: bool,
    #[command(flatten)]
    axes: AxesArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Rotations separated by the word `then`; without them, read from stdin, one per line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const COMPOSE_HELP: &str = "\
Composes the rotations in the order given. With --order fixed (the default), the lecture's
{R1; R2; ...; Rn}: first R1, then R2 about the fixed axes, and so on, which is the matrix
product Rn ... R2 R1. With --order body, each next rotation is about the axes the previous ones
moved (the body frame), the product R1 R2 ... Rn: integrating gyro increments or chaining the
joints of an arm. Without --running one record is printed, the whole composition (the identity
for no input); with --running line i is the composition of records 1 to i.

Input: on the command line, the rotations separated by the word `then`; otherwise stdin, one per
line (blank and '#' lines skipped). Errors as for `rot convert`: a bad record is reported with
its line and field and the exit status is 2; with --running output stops before it, without
--running nothing is printed if any record is bad. Every bad record is reported.

Examples:
  rot compose --from axis-angle --degrees 1 0 0 90 then 0 0 1 90 --to matrix
  rot compose --from rotvec --order body --running --to quat < gyro-increments.txt
  rot compose --from euler:ZYX --degrees --to angle < steps.txt";

/// Writes rotations under the requested representations, with reusable buffers.
struct Writer {
    to: Vec<Repr>,
    groups: Vec<Group>,
    format: Format,
    degrees: bool,
    values: Vec<f64>,
    ryu: ryu::Buffer,
}

impl Writer {
    fn new(to: Vec<Repr>, format: Format, degrees: bool) -> Self {
        let groups = to.iter().map(|&r| Group::of_repr(r, degrees)).collect();
        Self {
            to,
            groups,
            format,
            degrees,
            values: Vec::new(),
            ryu: ryu::Buffer::new(),
        }
    }

    /// The numbers of one record, or the message of why it cannot be written.
    fn prepare(&mut self, total: &Total) -> Result<(), String> {
        let rot = match total.exact {
            Some(m) => Rot::Both(total.q, m),
            None => Rot::Quat(total.q),
        };
        self.values.clear();
        for &r in &self.to {
            rot.write_numbers(r, self.degrees, &mut self.values);
        }
        output::check_finite(&self.groups, &self.values).map_err(|e| e.to_string())
    }

    fn write(&mut self, out: &mut impl Write) -> io::Result<()> {
        output::write_record(out, self.format, &self.groups, &self.values, &mut self.ryu)
    }
}

/// The running composition: the quaternion product, and the matrix product while every factor
/// is a signed permutation matrix (quarter turns about coordinate axes, as `--degrees` gives
/// them exactly): such products are exact, so `90 deg about x, then 90 about z` prints a matrix
/// of exact 0 and 1.
struct Total {
    q: UnitQuaternion,
    exact: Option<RotationMatrix>,
}

fn signed_permutation(m: &RotationMatrix) -> bool {
    m.to_rows()
        .iter()
        .flatten()
        .all(|&e| e == 0.0 || e == 1.0 || e == -1.0)
}

impl Total {
    /// `self` followed by `r` in `order`. The quaternion is renormalised so that a long
    /// --running stream does not drift off the unit sphere (each product adds about one
    /// rounding to the norm).
    fn then(&mut self, r: &Rot, order: Order) {
        let q = r.quaternion();
        let product = match order {
            Order::Fixed => q * self.q,
            Order::Body => self.q * q,
        };
        self.q = UnitQuaternion::from_wxyz(product.to_wxyz()).unwrap_or(product);
        self.exact = match (self.exact, r) {
            (Some(t), Rot::Both(_, m) | Rot::Matrix(m)) if signed_permutation(m) => {
                Some(match order {
                    Order::Fixed => *m * t,
                    Order::Body => t * *m,
                })
            }
            _ => None,
        };
    }
}

/// Runs `rot compose`.
pub fn run(a: ComposeArgs) -> io::Result<ExitCode> {
    let mut reprs = if a.to.is_empty() {
        vec![a.from]
    } else {
        expand(&a.to)
    };
    reprs.push(a.from);
    if let Err(e) = a.axes.fill(&mut reprs) {
        return Ok(records::fail(e));
    }
    let from = reprs.pop().unwrap_or(a.from);
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: a.orthonormalize,
    };
    let mut w = Writer::new(reprs, a.format, a.degrees);
    let mut out = BufWriter::with_capacity(1 << 16, io::stdout().lock());
    if a.format == Format::Csv {
        writeln!(out, "{}", output::csv_header(&w.groups))?;
    }
    let mut buf = Vec::new();
    let mut total = Total {
        q: UnitQuaternion::identity(),
        exact: Some(RotationMatrix::identity()),
    };
    let (order, running) = (a.order, a.running);
    // Composes one more record; writes the partial composition with --running.
    let mut one = |line: usize,
                   toks: &mut dyn Iterator<Item = &str>,
                   writing: bool,
                   out: &mut BufWriter<io::StdoutLock<'static>>|
     -> io::Result<Result<(), RecordError>> {
        let r = match parse_record(from, line, toks, opts, &mut buf) {
            Ok(r) => r,
            Err(e) => return Ok(Err(e)),
        };
        total.then(&r, order);
        if running {
            if let Err(message) = w.prepare(&total) {
                return Ok(Err(RecordError {
                    line,
                    field: None,
                    message,
                }));
            }
            if writing {
                w.write(out)?;
            }
        }
        Ok(Ok(()))
    };
    let mut bad = 0usize;
    if !a.numbers.is_empty() {
        for (k, chunk) in a.numbers.split(|s| s == "then").enumerate() {
            let joined = chunk.join(" ");
            let mut toks = tokens(&joined).into_iter().flatten();
            if let Err(mut e) = one(0, &mut toks, bad == 0, &mut out)? {
                e.message = format!("rotation {}: {}", k + 1, e.message);
                records::report_one(&mut bad, &e);
            }
        }
    } else {
        bad = records::each_stdin_record(|line, toks, writing| one(line, toks, writing, &mut out))?;
    }
    if bad == 0 && !running {
        match w.prepare(&total) {
            Ok(()) => w.write(&mut out)?,
            Err(message) => {
                out.flush()?;
                return Ok(records::fail(format!("the composition: {message}")));
            }
        }
    }
    out.flush()?;
    let stopped = if running {
        "output stops before the first bad record"
    } else {
        "no composition printed"
    };
    Ok(records::finish(bad, stopped))
}
