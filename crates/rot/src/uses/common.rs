//! What the uses' commands share: reading records, the output options and the row writer,
//! the rate frame, timed samples.

use crate::output::{self, Format, Group};
use crate::records::{RecordError, check_increasing, fail, number, parse_record, read_records};
use crate::repr::{ReadOptions, Repr, Rot};
use clap::{Args, ValueEnum};
use rotkit::{UnitQuaternion, VelocityFrame};

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Every record's value, without line numbers (see [`read_records`]).
pub(super) fn read_all<R>(
    path: Option<&PathBuf>,
    parse: impl FnMut(usize, Vec<&str>) -> Result<R, RecordError>,
) -> io::Result<Result<Vec<R>, Vec<RecordError>>> {
    Ok(read_records(path, parse)?.map(|v| v.into_iter().map(|(_, r)| r).collect()))
}

pub(super) fn report(bad: &[RecordError], what: &str) -> ExitCode {
    crate::records::report(bad, what, "nothing was written")
}

/// Representations to print: a list, or `all`.
fn expand(to: &[String]) -> Result<Vec<Repr>, String> {
    let mut out = Vec::new();
    for t in to {
        if t == "all" {
            out.extend(crate::repr::ALL);
        } else {
            out.push(t.parse()?);
        }
    }
    Ok(out)
}

/// The shared output options.
#[derive(Args)]
pub struct OutputArgs {
    /// Output representations, comma-separated, in this order; `all` for every one.
    #[arg(
        long,
        value_name = "REPR[,REPR...]",
        value_delimiter = ',',
        default_value = "quat"
    )]
    to: Vec<String>,
    /// Angles in degrees (axis-angle angles, rotation-vector lengths, Euler angles, rates), in and out.
    #[arg(long)]
    pub(super) degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

/// Writes rows of `(extra values, rotation, trailing values)` under the requested reprs.
pub(super) struct Writer {
    reprs: Vec<Repr>,
    groups: Vec<Group>,
    format: Format,
    degrees: bool,
    pub(super) out: BufWriter<io::StdoutLock<'static>>,
    values: Vec<f64>,
    ryu: ryu::Buffer,
    /// Records written so far (for the message of one that cannot be).
    written: usize,
}

impl Writer {
    /// A writer for timed rows (`t`, the rotation, then optional `rate` and `acceleration`
    /// columns), and the factor that puts rates in the output's angle unit.
    pub(super) fn timed(
        o: &OutputArgs,
        rate: bool,
        acceleration: bool,
    ) -> Result<(Self, f64), String> {
        let mut trail = Vec::new();
        if rate {
            trail.push(Group::new("rate", &["x", "y", "z"]));
        }
        if acceleration {
            trail.push(Group::new("acceleration", &["x", "y", "z"]));
        }
        let w = Self::new(o, vec![Group::new("t", &["t"])], trail)?;
        let scale = if o.degrees { 1f64.to_degrees() } else { 1.0 };
        Ok((w, scale))
    }

    pub(super) fn new(o: &OutputArgs, lead: Vec<Group>, trail: Vec<Group>) -> Result<Self, String> {
        let reprs = expand(&o.to)?;
        let mut groups = lead;
        groups.extend(reprs.iter().map(|&r| Group::of_repr(r, o.degrees)));
        groups.extend(trail);
        let mut out = BufWriter::new(io::stdout().lock());
        if o.format == Format::Csv {
            writeln!(out, "{}", output::csv_header(&groups)).map_err(|e| e.to_string())?;
        }
        Ok(Self {
            reprs,
            groups,
            format: o.format,
            degrees: o.degrees,
            out,
            values: Vec::new(),
            ryu: ryu::Buffer::new(),
            written: 0,
        })
    }

    pub(super) fn row(&mut self, lead: &[f64], q: UnitQuaternion, trail: &[f64]) -> io::Result<()> {
        self.values.clear();
        self.values.extend_from_slice(lead);
        let rot = Rot::Quat(q);
        for &r in &self.reprs {
            rot.write_numbers(r, self.degrees, &mut self.values);
        }
        self.values.extend_from_slice(trail);
        self.written += 1;
        if let Err(mut e) = output::check_finite(&self.groups, &self.values) {
            // Name the record: its number and, for a timed one, its time.
            e.context = match (self.groups.first(), lead.first()) {
                (Some(g), Some(t)) if g.name == "t" => {
                    format!(
                        "output record {} (t = {})",
                        self.written,
                        crate::records::num_text(*t)
                    )
                }
                _ => format!("output record {}", self.written),
            };
            return Err(e.into());
        }
        output::write_record(
            &mut self.out,
            self.format,
            &self.groups,
            &self.values,
            &mut self.ryu,
        )
    }
}

/// The frame for printed angular rates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RateFrame {
    /// The moving (body) frame.
    Body,
    /// The fixed (space) frame.
    Space,
}

/// Timed rotations with their input lines, or every bad record.
pub(super) type Timed = Result<(Vec<usize>, Vec<f64>, Vec<UnitQuaternion>), Vec<RecordError>>;

/// Reads `time` + rotation records, checking that the times increase strictly (an error names
/// the line and field).
pub(super) fn read_timed(
    path: Option<&PathBuf>,
    from: Repr,
    opts: ReadOptions,
) -> io::Result<Timed> {
    let mut buf = Vec::new();
    let r = read_records(path, |line, toks| {
        let t = number(line, 1, "time", toks.first().copied())?;
        let rot = parse_record(from, line, toks.iter().skip(1).copied(), opts, &mut buf).map_err(
            |mut e| {
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, rot.quaternion()))
    })?;
    Ok(r.and_then(|v| {
        let mut lines = Vec::with_capacity(v.len());
        let mut times = Vec::with_capacity(v.len());
        let mut qs = Vec::with_capacity(v.len());
        for (line, (t, q)) in v {
            lines.push(line);
            times.push(t);
            qs.push(q);
        }
        check_increasing(&lines, &times).map_err(|e| vec![e])?;
        Ok((lines, times, qs))
    }))
}

/// The error (exit status 2) when `n` samples are fewer than the `width` that the option
/// described by `why` needs; counted here because the library's count error speaks of keyframes.
pub(super) fn too_few(n: usize, width: usize, why: &str) -> Option<ExitCode> {
    (n < width).then(|| fail(format!("{why} needs at least {width} samples, got {n}")))
}

pub(super) fn velocity_frame(f: RateFrame) -> VelocityFrame {
    match f {
        RateFrame::Body => VelocityFrame::Body,
        RateFrame::Space => VelocityFrame::Space,
    }
}
