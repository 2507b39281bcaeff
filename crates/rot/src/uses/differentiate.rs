//! `rot differentiate`: the angular velocity of timed rotations (finite differences).

use super::common::{RateFrame, read_timed, report, too_few, velocity_frame};
use crate::output::{self, Format, Group};
use crate::records::fail;
use crate::repr::{ReadOptions, Repr};
use clap::Args;

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and then the rotation in the --from
representation; times strictly increasing. Output: one line per sample, the time and the
angular velocity (x y z; degrees per unit time with --degrees).")]
pub struct DifferentiateArgs {
    /// Representation of the rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Order of the finite differences: 2 (3 samples) or 4 (5 samples).
    #[arg(long, default_value_t = 4)]
    order: usize,
    /// Frame of the printed angular velocity.
    #[arg(long, value_enum, default_value_t = RateFrame::Body)]
    frame: RateFrame,
    /// Angles in degrees (input rotations and output rates).
    #[arg(long)]
    degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

fn write_rows(
    format: Format,
    groups: &[Group],
    rows: impl Iterator<Item = Vec<f64>>,
) -> io::Result<()> {
    let mut out = BufWriter::new(io::stdout().lock());
    if format == Format::Csv {
        writeln!(out, "{}", output::csv_header(groups))?;
    }
    let mut ryu = ryu::Buffer::new();
    for (k, r) in rows.enumerate() {
        if let Err(mut e) = output::check_finite(groups, &r) {
            e.context = format!(
                "output record {} (t = {})",
                k + 1,
                crate::records::num_text(r[0])
            );
            out.flush()?;
            return Err(e.into());
        }
        output::write_record(&mut out, format, groups, &r, &mut ryu)?;
    }
    out.flush()
}

/// `rot differentiate`.
pub fn differentiate(a: DifferentiateArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let (_, times, qs) = match read_timed(None, a.from, opts)? {
        Ok(x) => x,
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    let width = match a.order {
        2 => 3,
        4 => 5,
        k => return Ok(fail(format!("--order {k}: the order is 2 or 4"))),
    };
    let why = format!("--order {} (a stencil of {width} samples)", a.order);
    if let Some(code) = too_few(times.len(), width, &why) {
        return Ok(code);
    }
    let w = match rotkit::uses::motion::angular_velocity_from_samples(
        &times,
        &qs,
        a.order,
        velocity_frame(a.frame),
    ) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    let scale = if a.degrees { 1f64.to_degrees() } else { 1.0 };
    let groups = [
        Group::new("t", &["t"]),
        Group::new("rate", &["x", "y", "z"]),
    ];
    write_rows(
        a.format,
        &groups,
        times.iter().zip(&w).map(|(t, w)| {
            let mut r = vec![*t];
            r.extend((*w * scale).to_array());
            r
        }),
    )?;
    Ok(ExitCode::SUCCESS)
}
