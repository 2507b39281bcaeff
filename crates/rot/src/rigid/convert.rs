//! `rot rigid convert`: displacements from one form to others.

use super::{
    CHECKS_HELP, FORMS, InputArgs, ToRepr, Writer, expand, parse_displacement, parse_to,
    record_message, single, stdout,
};
use crate::output::Format;
use crate::records::{RecordError, tokens};
use clap::Args;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = help())]
pub(super) struct ConvertArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Output forms, comma-separated, printed in this order; `all` for
    /// pose,matrix,twist,screw,dual-quat.
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', required = true, value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Print the inverse displacement (^A_B D for the input ^B_A D: coordinates from B to A).
    #[arg(long)]
    inverse: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// One displacement's numbers; without them, displacements are read from stdin, one per
    /// line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

fn help() -> String {
    format!(
        "\
Input: numbers on the command line are one displacement. Without them, stdin holds one per line,
numbers separated by spaces and/or commas; blank lines and lines starting with '#' are skipped.

{FORMS}

{CHECKS_HELP}

Output: one line per input record, in input order, canonical (as above). The
screw is accurate however small the angle (its axis is then far away); a screw whose axis point
would overflow is an error for that record. Every number parses back to the same f64.

Errors: a bad record is reported on stderr with its line and field, and the exit status is 2.
Output stops at the first bad record, so that line i of the output is always record i of the
input; the rest of the input is still checked and every bad record is reported (the first 20 in
full).

Examples:
  rot rigid convert --from pose --to matrix,screw 0.7071067811865476 0 0 0.7071067811865476 1 2 3
  rot rigid convert --from screw --degrees --to pose,twist 0 0 1 1 0 0 90 0.5
  rot rigid convert --from matrix --to pose,dual-quat --format json < matrices.txt
  rot rigid convert --from pose --to pose --inverse < poses.txt"
    )
}

pub(super) fn run(a: ConvertArgs) -> io::Result<ExitCode> {
    let mut w = Writer::new(expand(&a.to), a.format, a.input.degrees);
    let mut out = stdout();
    w.header(&mut out)?;
    let mut buf = Vec::new();
    let (input, inverse) = (a.input, a.inverse);
    let mut one = |line: usize,
                   toks: &mut dyn Iterator<Item = &str>,
                   writing: bool,
                   out: &mut BufWriter<io::StdoutLock<'static>>|
     -> io::Result<Result<(), RecordError>> {
        let d = match parse_displacement(input, line, toks, &mut buf) {
            Ok(d) if inverse => d.inverse(),
            Ok(d) => d,
            Err(e) => return Ok(Err(e)),
        };
        if let Err(message) = w.prepare(&d) {
            return Ok(Err(record_message(line, message)));
        }
        if writing {
            w.write(out)?;
        }
        Ok(Ok(()))
    };
    if !a.numbers.is_empty() {
        let joined = a.numbers.join(" ");
        let mut toks = tokens(&joined).into_iter().flatten();
        let r = one(0, &mut toks, true, &mut out)?;
        out.flush()?;
        return Ok(single(r));
    }
    let bad = crate::records::each_stdin_record(|line, toks, writing| {
        one(line, toks, writing, &mut out)
    })?;
    out.flush()?;
    Ok(crate::records::finish(
        bad,
        "output stops before the first bad record",
    ))
}
