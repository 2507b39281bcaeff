//! `rot integrate`: the rotations reached by integrating timed angular velocities.

use super::common::{OutputArgs, RateFrame, Writer, report, too_few, velocity_frame};
use crate::output::Group;
use crate::records::{
    RecordError, check_increasing, fail, number, parse_record, read_records, tokens,
};
use crate::repr::{ReadOptions, Repr};
use clap::{Args, ValueEnum};
use rotkit::{UnitQuaternion, Vector3};

use std::io::{self, Write};
use std::process::ExitCode;

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegrateMethod {
    /// Fourth-order Magnus with rates interpolated at Gauss points (needs 4 or more samples).
    Magnus,
    /// Exact exponential per step, the rate held at its value at the start of the step.
    Exact,
}

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and the angular velocity (x y z; degrees per unit
time with --degrees); times strictly increasing. Output: one line per sample, the time and the
rotation reached, starting from --initial (the identity by default) at the first time.")]
pub struct IntegrateArgs {
    /// Representation of --initial.
    #[arg(long, value_name = "REPR", default_value = "quat")]
    from: Repr,
    /// The rotation at the first time, in the --from representation (comma- or space-separated).
    #[arg(long, value_name = "NUMBERS", allow_hyphen_values = true)]
    initial: Option<String>,
    /// Frame of the angular velocities.
    #[arg(long, value_enum, default_value_t = RateFrame::Body)]
    frame: RateFrame,
    /// Integration method.
    #[arg(long, value_enum, default_value_t = IntegrateMethod::Magnus)]
    method: IntegrateMethod,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot integrate`.
pub fn integrate(a: IntegrateArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: false,
    };
    let q0 = match &a.initial {
        None => UnitQuaternion::identity(),
        Some(s) => {
            let mut buf = Vec::new();
            match parse_record(a.from, 0, tokens(s).into_iter().flatten(), opts, &mut buf) {
                Ok(r) => r.quaternion(),
                Err(e) => return Ok(fail(format!("--initial: {e}"))),
            }
        }
    };
    let scale = if a.output.degrees {
        1f64.to_radians()
    } else {
        1.0
    };
    let rows = read_records(None, |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        if toks.len() != 4 {
            return Err(RecordError {
                line,
                field: None,
                message: format!(
                    "a sample is the time and 3 rate components, got {} numbers",
                    toks.len()
                ),
            });
        }
        let names = ["x", "y", "z"];
        let mut w = [0.0; 3];
        for k in 0..3 {
            w[k] = number(line, k + 2, names[k], toks.get(k + 1).copied())? * scale;
        }
        Ok((t, Vector3::from_array(w)))
    })?;
    let (lines, (times, rates)): (Vec<usize>, (Vec<f64>, Vec<Vector3>)) = match rows {
        Ok(r) => r.into_iter().unzip(),
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    if let Err(e) = check_increasing(&lines, &times) {
        return Ok(report(&[e], "samples"));
    }
    if a.method == IntegrateMethod::Magnus {
        let why = "--method magnus (rates interpolated through 4 samples)";
        if let Some(code) = too_few(times.len(), 4, why) {
            return Ok(code);
        }
    }
    let frame = velocity_frame(a.frame);
    let qs = match a.method {
        IntegrateMethod::Magnus => {
            match rotkit::uses::motion::integrate_magnus(q0, &times, &rates, frame) {
                Ok(q) => q,
                Err(e) => return Ok(fail(e)),
            }
        }
        IntegrateMethod::Exact => {
            let mut q = q0;
            let mut out = Vec::with_capacity(times.len());
            for k in 0..times.len() {
                if k > 0 {
                    q = rotkit::uses::motion::integrate_constant(
                        q,
                        rates[k - 1],
                        times[k] - times[k - 1],
                        frame,
                    );
                }
                out.push(q);
            }
            out
        }
    };
    let mut w = match Writer::new(&a.output, vec![Group::new("t", &["t"])], Vec::new()) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for (t, q) in times.iter().zip(qs) {
        w.row(&[*t], q, &[])?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
