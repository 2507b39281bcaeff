//! `rot smooth`: a noisy sequence of timed rotations, smoothed on the tangent space.

use super::common::{OutputArgs, RateFrame, Writer, read_timed, report, too_few};
use crate::records::fail;
use crate::repr::{ReadOptions, Repr};
use clap::Args;
use rotkit::{Vector3, VelocityFrame};

use std::io::{self, Write};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = "\
Input: one sample per line on stdin, the time and the rotation in the --from representation;
times strictly increasing. Output: the smoothed sequence, one line per sample (time and
rotation). The filter is a local polynomial fit on the tangent space (Savitzky-Golay on the
rotation group): a wider --half-window removes more noise, a higher --degree follows faster
motion.")]
pub struct SmoothArgs {
    /// Representation of the input rotations.
    #[arg(long, value_name = "REPR")]
    from: Repr,
    /// Samples on each side of the one being smoothed (the strength).
    #[arg(long, default_value_t = 5)]
    half_window: usize,
    /// Degree of the local polynomial (below 2 half-window + 1).
    #[arg(long, default_value_t = 2)]
    degree: usize,
    /// Also print the angular rate of the local fit, in this frame (needs --degree 1 or more).
    #[arg(long, value_enum)]
    rate: Option<RateFrame>,
    /// Also print the angular acceleration of the fit, in the --rate frame (body by default).
    #[arg(long)]
    acceleration: bool,
    #[command(flatten)]
    output: OutputArgs,
}

/// `rot smooth`.
pub fn smooth(a: SmoothArgs) -> io::Result<ExitCode> {
    let opts = ReadOptions {
        degrees: a.output.degrees,
        orthonormalize: false,
    };
    let (_, times, qs) = match read_timed(None, a.from, opts)? {
        Ok(x) => x,
        Err(bad) => return Ok(report(&bad, "samples")),
    };
    // The window is 2 half-window + 1 samples: a half-window that large cannot fit any input
    // (and 2 h + 1 would wrap).
    let Some(width) = a.half_window.checked_mul(2).and_then(|w| w.checked_add(1)) else {
        return Ok(fail(format!(
            "--half-window {} is too large: the window of 2 half-window + 1 samples overflows \
             (the input has {} sample(s))",
            a.half_window,
            times.len()
        )));
    };
    if a.degree >= width {
        return Ok(fail(format!(
            "--degree {} must be below the window size 2 half-window + 1 = {width}",
            a.degree
        )));
    }
    let why = format!("--half-window {} (a window of {width})", a.half_window);
    if let Some(code) = too_few(times.len(), width, &why) {
        return Ok(code);
    }
    let rates = a.rate.is_some() || a.acceleration;
    if rates && a.degree == 0 {
        return Ok(fail(
            "--rate and --acceleration need --degree 1 or more (a constant fit has no rate)",
        ));
    }
    let frame = match a.rate {
        Some(RateFrame::Space) => VelocityFrame::Space,
        _ => VelocityFrame::Body,
    };
    let s = if rates {
        rotkit::uses::smooth::smooth_with_rates(&times, &qs, a.half_window, a.degree, frame)
    } else {
        rotkit::uses::smooth::smooth(&times, &qs, a.half_window, a.degree).map(|s| {
            s.into_iter()
                .map(|rotation| rotkit::uses::smooth::Smoothed {
                    rotation,
                    angular_velocity: Vector3::ZERO,
                    angular_acceleration: Vector3::ZERO,
                })
                .collect()
        })
    };
    let s = match s {
        Ok(s) => s,
        Err(e) => return Ok(fail(e)),
    };
    let (mut w, scale) = match Writer::timed(&a.output, a.rate.is_some(), a.acceleration) {
        Ok(w) => w,
        Err(e) => return Ok(fail(e)),
    };
    for (t, si) in times.iter().zip(s) {
        let mut extra = Vec::new();
        if a.rate.is_some() {
            extra.extend((si.angular_velocity * scale).to_array());
        }
        if a.acceleration {
            extra.extend((si.angular_acceleration * scale).to_array());
        }
        w.row(&[*t], si.rotation, &extra)?;
    }
    w.out.flush()?;
    Ok(ExitCode::SUCCESS)
}
