//! `rot rigid compose`: a sequence of displacements composed in the lecture's order (each next
//! one in the fixed frame) or in the body frame's (each from where the previous ones led).

use super::{
    InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to, record_message, stdout,
};
use crate::compose::Order;
use crate::output::Format;
use crate::records::{RecordError, tokens};
use clap::Args;
use rotkit::Displacement3;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = COMPOSE_HELP)]
pub(super) struct ComposeArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Output forms, comma-separated; `all` for pose,matrix,twist,screw,dual-quat.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', default_value = "pose", value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Print every partial composition {D1; ...; Di}, one line per input record, instead of the
    /// final one only.
    #[arg(long)]
    running: bool,
    /// The frame each next displacement is in: fixed (the lecture's {D1; D2} = D2 D1) or body
    /// (D1 D2: each from where the previous ones led, as the joints of an arm or odometry).
    #[arg(long, value_enum, default_value_t = Order::Fixed)]
    order: Order,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Displacements separated by the word `then`; without them, read from stdin, one per line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const COMPOSE_HELP: &str = "\
Composes the displacements in the order given, the lecture's {D1; D2; ...; Dn}: first D1, then
D2, and so on, which is the matrix product Dn ... D2 D1: each next displacement in the fixed
frame. With --order body each next displacement is in the frame the previous ones moved, the
product D1 D2 ... Dn: the joints of a robot arm from the base to the wrist (each joint's pose in
its parent's frame), or odometry. Without --running one record is printed, the whole
composition (the identity for no input); with --running line i is the composition of records 1
to i.

Input: on the command line, the displacements separated by the word `then`; otherwise stdin, one
per line. Errors as for `rot rigid convert` (without --running nothing is printed if any record
is bad).

Examples:
  rot rigid compose --from twist --degrees 0 0 90 1 0 0 then 0 0 0 0 0 2 --to pose,screw
  rot rigid compose --order body --running --to matrix < joints.txt
  rot rigid compose --from matrix --to pose,twist < chain.txt";

pub(super) fn run(a: ComposeArgs) -> io::Result<ExitCode> {
    let mut w = Writer::new(expand(&a.to), a.format, a.input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let mut buf = Vec::new();
    let mut total = Displacement3::identity();
    let (input, running, order) = (a.input, a.running, a.order);
    // Composes one more record, {total; d}; writes it with --running.
    let mut one = |line: usize,
                   toks: &mut dyn Iterator<Item = &str>,
                   writing: bool,
                   out: &mut BufWriter<io::StdoutLock<'static>>|
     -> io::Result<Result<(), RecordError>> {
        let d = match parse_displacement(input, line, toks, &mut buf) {
            Ok(d) => d,
            Err(e) => return Ok(Err(e)),
        };
        total = match order {
            Order::Fixed => total.then(d),
            Order::Body => total.then_local(d),
        };
        if running {
            if let Err(message) = w.prepare(&total) {
                return Ok(Err(record_message(line, message)));
            }
            if writing {
                w.write(out)?;
            }
        }
        Ok(Ok(()))
    };
    let mut bad = 0usize;
    if !a.numbers.is_empty() {
        // Displacements on the command line, separated by `then`.
        for (k, chunk) in a.numbers.split(|s| s == "then").enumerate() {
            let joined = chunk.join(" ");
            let mut toks = tokens(&joined).into_iter().flatten();
            if let Err(mut e) = one(0, &mut toks, bad == 0, &mut out)? {
                e.message = format!("displacement {}: {}", k + 1, e.message);
                crate::records::report_one(&mut bad, &e);
            }
        }
    } else {
        bad = crate::records::each_stdin_record(|line, toks, writing| {
            one(line, toks, writing, &mut out)
        })?;
    }
    if bad == 0 && !running {
        match w.prepare(&total) {
            Ok(()) => w.write(&mut out)?,
            Err(message) => {
                out.flush()?;
                eprintln!("rot: the composition: {message}");
                return Ok(ExitCode::from(2));
            }
        }
    }
    out.flush()?;
    let stopped = if running {
        "output stops before the first bad record"
    } else {
        "no composition printed"
    };
    Ok(crate::records::finish(bad, stopped))
}
