//! `rot`: the rotkit command-line tool.

mod apply;
mod compose;
mod output;
mod planar;
mod plot;
mod records;
mod repr;
mod rigid;
mod tour;
mod uses;

use clap::{Args, Parser, Subcommand};
use output::Format;
use records::{RecordError, parse_record, tokens};
use repr::{AxesArg, ReadOptions, Repr};
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "rot",
    version,
    about = "Represent rotations: convert between axis-angle, rotation vectors, MRPs, matrices and quaternions.",
    long_about = "Represent rotations: convert between axis-angle, rotation vectors, MRPs, matrices and \
                  quaternions, exactly (every printed number parses back to the same f64).\n\n\
                  Run `rot` with no arguments for a short tour, `rot convert --help` for the converter.",
    after_help = EXIT_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

/// The exit statuses, shown by `rot --help` (the README has the same table).
const EXIT_HELP: &str = "\
Exit status:
  0  success (also when the reader of the output stops early, as `rot sample ... | head` does)
  1  a file cannot be read or written: a missing input file, an output in a missing directory,
     a full disk
  2  bad input or usage: a bad record (named by line and field), a bad option or argument, data
     the method rejects, or a result that is not finite (never printed as a number)";

#[derive(Subcommand)]
enum Command {
    /// Convert rotations from one representation to others.
    Convert(ConvertArgs),
    /// Compose a sequence of rotations (the lecture's order, or the body-frame order).
    Compose(compose::ComposeArgs),
    /// Rotate points (or free vectors) read from stdin by one rotation given on the command line.
    Apply(apply::ApplyArgs),
    /// Interpolate through timed keyframes (slerp or a C2 spline), with rates.
    Interpolate(uses::InterpolateArgs),
    /// Sample rotations: uniform random, super-Fibonacci spiral or Hopf grid.
    Sample(uses::SampleArgs),
    /// Average rotations read from stdin: chordal mean, geodesic mean or L1 median.
    Mean(uses::MeanArgs),
    /// Angular velocity of timed rotations read from stdin (finite differences of order 2 or 4).
    Differentiate(uses::DifferentiateArgs),
    /// Rotations reached by integrating timed angular velocities (4th-order Magnus or exact steps).
    Integrate(uses::IntegrateArgs),
    /// Smooth a noisy sequence of timed rotations (tangent-space Savitzky-Golay).
    Smooth(uses::SmoothArgs),
    /// Best rotation between two vector sets (Wahba's problem), with residual and sensitivity.
    Align(uses::AlignArgs),
    /// Planar displacements: convert between forms, displace points, compose.
    Planar(planar::PlanarArgs),
    /// Rigid displacements in space: convert between forms, displace points, compose,
    /// interpolate.
    Rigid(rigid::RigidArgs),
    /// Draw rotations, Euler decompositions, paths, sample sets and planar displacements as SVG.
    Plot(plot::PlotArgs),
    /// Print the tour: the lecture's example in every representation (also the default).
    Tour,
}

#[derive(Args)]
#[command(after_long_help = CONVERT_HELP)]
struct ConvertArgs {
    /// Input representation: quat (w x y z), quat-xyzw (x y z w), matrix (9 numbers,
    /// row-major), axis-angle (nx ny nz angle), rotvec (3), mrp (3), euler:SEQ (an angle per
    /// axis in the order applied; SEQ upper case is intrinsic, e.g. euler:ZYZ, lower case
    /// extrinsic, e.g. euler:zyx; one or two axes too, e.g. euler:z, euler:ZX, as scipy),
    /// davenport:intrinsic or davenport:extrinsic (3 angles about --axes).
    #[arg(long, value_name = "REPR", value_parser = parse_from)]
    from: Repr,
    /// Output representations, comma-separated, printed in this order; `all` for every one but
    /// euler, davenport, angle (the rotation's angle in [0, pi], its magnitude) and
    /// lock-distance:SEQ (radians from gimbal lock in that Euler sequence).
    #[arg(long, value_name = "REPR[,REPR...]", value_delimiter = ',', required = true, value_parser = parse_to)]
    to: Vec<ToRepr>,
    /// Angles in degrees (the axis-angle angle, the rotation vector's length, Euler and
    /// Davenport angles), in and out; reduced exactly, so multiples of 90 give exact 0 and 1.
    #[arg(long)]
    degrees: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Accept any matrix with positive determinant and use its nearest rotation (by default a
    /// matrix must be orthonormal to 1e-6).
    #[arg(long)]
    orthonormalize: bool,
    /// Print the inverse rotation (^A_B R for the input ^B_A R: coordinates from B to A).
    #[arg(long)]
    inverse: bool,
    /// Euler outputs at gimbal lock: `first` puts the determined sum (or difference) of the
    /// outer angles on the first angle and 0 on the third (the default, as scipy); `split`
    /// shares it equally.
    #[arg(long, value_enum, value_name = "POLICY")]
    lock: Option<repr::LockArg>,
    /// After each euler:SEQ output, a column with the distance from gimbal lock (radians, or
    /// degrees with --degrees), in [0, pi/2]: the outer angles are ill-conditioned as
    /// 1 / distance.
    #[arg(long)]
    lock_distance: bool,
    #[command(flatten)]
    axes: AxesArg,
    /// One rotation's numbers; without them, rotations are read from stdin, one per line.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const CONVERT_HELP: &str = "\
Input: numbers on the command line are one rotation. Without them, stdin holds one rotation per
line, numbers separated by spaces and/or commas; blank lines and lines starting with '#' are
skipped.

Checks: a quaternion of any non-zero finite norm is normalised; a zero quaternion or axis is an
error (the identity may be written `0 0 0 0` in axis-angle form, as rot prints it). A matrix must
be orthonormal with determinant +1 to within 1e-6 (largest entry of |R^T R - I|) and is then
replaced by its nearest rotation; --orthonormalize accepts any matrix with positive determinant.
Non-finite numbers and wrong counts are errors.

Output: one line per input record, in input order; canonical forms (quaternion w > 0, axis-angle
angle in [0, pi], |rotvec| <= pi, |mrp| <= 1; Euler angles: first and third in (-pi, pi], middle
in [0, pi] for proper sequences such as ZYZ and [-pi/2, pi/2] for Tait-Bryan ones such as ZYX).
At gimbal lock only the sum (or difference) of the outer Euler angles is determined: it is put
on the first angle and the third is 0, as scipy does (--lock split shares it equally).
--lock-distance adds the distance from the lock after each Euler output (or name
lock-distance:SEQ in --to). Every number parses back to the same f64.

Exponential coordinates: `--from rotvec` is the exponential map and `--to rotvec` the logarithm
(|v| <= pi), so `rot convert` is also `rot exp` and `rot log`.

Euler sequences: the 12 of ZYZ ZXZ YZY YXY XZX XYX XYZ XZY YXZ YZX ZXY ZYX, upper case for
intrinsic (moving frame: z, then the new y', then z''), lower case for extrinsic (fixed frame),
as scipy writes them. Intrinsic ZYZ (a, b, c) is Rz(a) Ry(b) Rz(c); extrinsic zyz (a, b, c) is
Rz(c) Ry(b) Rz(a). As input, one or two axes as well (euler:z, euler:ZX: one angle per axis,
as scipy's from_euler); output needs three axes (as scipy's as_euler).

Davenport angles: three angles about the axes n1, n2, n3 given once with --axes (n1 . n2 = 0,
n2 . n3 = 0), per record only the angles: davenport:intrinsic is R = R(n1,a) R(n2,b) R(n3,c),
davenport:extrinsic R = R(n3,c) R(n2,b) R(n1,a). On output the first and third angle are in
(-pi, pi]; coordinate axes give the Euler ranges.

--to angle prints the rotation's angle (its magnitude, in [0, pi]); --inverse prints the inverse
rotation in every output.

Errors: a bad record is reported on stderr with its line and field, and the exit status is 2.
Output stops at the first bad record, so that line i of the output is always record i of the
input and nothing is ever dropped or reordered; the rest of the input is still checked and
every bad record is reported (the first 20 in full), so one run finds them all.

Examples:
  rot convert --from axis-angle --to quat,matrix 1 0 0 90 --degrees
  rot convert --from euler:ZYZ --degrees --to quat,matrix 30 45 60
  rot convert --from quat --to rotvec --format json < quats.txt
  rot convert --from davenport:intrinsic --axes 1,1,0,0,0,1,1,-1,0 --to quat,angle 0.1 0.2 0.3
  rot convert --from quat --to davenport:extrinsic --axes x,y,x --inverse < quats.txt";

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ToRepr {
    One(Repr),
    All,
}

/// `--from`: a representation that determines a rotation (not `angle`).
pub(crate) fn parse_from(s: &str) -> Result<Repr, String> {
    match repr::parse_with_davenport(s)? {
        Repr::Angle => Err(
            "'angle' is an output only (an angle alone has no axis); as input use axis-angle or rotvec"
                .into(),
        ),
        Repr::LockDistance(_) => {
            Err("'lock-distance' is an output only (a distance from gimbal lock is no rotation)".into())
        }
        r => Ok(r),
    }
}

pub(crate) fn parse_to(s: &str) -> Result<ToRepr, String> {
    if s == "all" {
        Ok(ToRepr::All)
    } else {
        repr::parse_with_davenport(s)
            .and_then(Repr::output)
            .map(ToRepr::One)
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None | Some(Command::Tour) => tour::print().map(|()| ExitCode::SUCCESS),
        Some(Command::Convert(args)) => convert(args),
        Some(Command::Compose(args)) => compose::run(args),
        Some(Command::Apply(args)) => apply::run(args),
        Some(Command::Planar(args)) => planar::run(args),
        Some(Command::Rigid(args)) => rigid::run(args),
        Some(Command::Plot(args)) => plot::run(args),
        Some(Command::Interpolate(args)) => uses::interpolate(args),
        Some(Command::Sample(args)) => uses::sample(args),
        Some(Command::Mean(args)) => uses::mean(args),
        Some(Command::Differentiate(args)) => uses::differentiate(args),
        Some(Command::Integrate(args)) => uses::integrate(args),
        Some(Command::Smooth(args)) => uses::smooth(args),
        Some(Command::Align(args)) => uses::align(args),
    };
    match result {
        Ok(code) => code,
        // A closed pipe (`rot ... | head`) is a normal way to stop.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        // A result that cannot be printed (NaN or infinite) is a bad-input error, not I/O.
        Err(e) if output::NotFinite::of(&e).is_some() => {
            eprintln!("rot: {e}");
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("rot: {e}");
            ExitCode::from(1)
        }
    }
}

/// The representations of `--to`, `all` expanded.
pub(crate) fn expand(to: &[ToRepr]) -> Vec<Repr> {
    let mut reprs = Vec::new();
    for t in to {
        match t {
            ToRepr::One(r) => reprs.push(*r),
            ToRepr::All => reprs.extend(repr::ALL),
        }
    }
    reprs
}

fn convert(args: ConvertArgs) -> io::Result<ExitCode> {
    let mut reprs = expand(&args.to);
    if let Err(e) = repr::euler_options(&mut reprs, args.lock, args.lock_distance) {
        return Ok(records::fail(e));
    }
    reprs.push(args.from);
    if let Err(e) = args.axes.fill(&mut reprs) {
        return Ok(records::fail(e));
    }
    let from = reprs.pop().unwrap_or(args.from);
    let opts = ReadOptions {
        degrees: args.degrees,
        orthonormalize: args.orthonormalize,
    };
    let stdout = io::stdout();
    let mut out = BufWriter::with_capacity(1 << 16, stdout.lock());
    let mut conv = Converter::new(from, reprs, opts, args.format, args.degrees);
    conv.inverse = args.inverse;
    if args.format == Format::Csv {
        writeln!(out, "{}", output::csv_header(&conv.groups))?;
    }

    if !args.numbers.is_empty() {
        let joined = args.numbers.join(" ");
        let toks = tokens(&joined).into_iter().flatten();
        let r = conv.record(0, toks, &mut out);
        out.flush()?;
        return Ok(match r? {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("rot: {e}");
                ExitCode::from(2)
            }
        });
    }

    // Records are converted in chunks through the batch kernels (`Converter::push`), in order;
    // a chunk is written before any later record's error is reported.
    let bad = records::each_stdin_record(|line, toks, writing| {
        if writing {
            return conv.push(line, toks, &mut out);
        }
        // Past a bad record nothing more is written; keep checking to report every error.
        Ok(parse_record(conv.from, line, toks, conv.opts, &mut conv.numbers).map(|_| ()))
    })?;
    if let Err(e) = conv.flush(&mut out)? {
        records::report_one(&mut conv.late_bad, &e);
    }
    out.flush()?;
    Ok(records::finish(
        bad + conv.late_bad,
        "output stops before the first bad record",
    ))
}

/// The per-record work of `rot convert`, with its reusable buffers.
struct Converter {
    from: Repr,
    to: Vec<Repr>,
    groups: Vec<output::Group>,
    opts: ReadOptions,
    format: Format,
    degrees: bool,
    inverse: bool,
    numbers: Vec<f64>,
    values: Vec<f64>,
    ryu: ryu::Buffer,
    /// Parsed records not yet written (at most `CHUNK`), with their lines.
    pending: Vec<(usize, repr::Rot)>,
    quats: Vec<rotkit::UnitQuaternion>,
    mats: Vec<rotkit::RotationMatrix>,
    angles: Vec<[f64; 3]>,
    /// The numbers of each output repr for the whole chunk, and where each record's start
    /// (`n + 1` offsets).
    columns: Vec<(Vec<f64>, Vec<usize>)>,
    /// Records found bad when a chunk was converted (not counted by the record reader).
    late_bad: usize,
}

/// Records per batch: large enough for the kernels' loops, small enough to stay in L1/L2.
const CHUNK: usize = 1024;

impl Converter {
    fn new(from: Repr, to: Vec<Repr>, opts: ReadOptions, format: Format, degrees: bool) -> Self {
        let groups = to
            .iter()
            .map(|&r| output::Group::of_repr(r, degrees))
            .collect();
        Self {
            from,
            to,
            groups,
            opts,
            format,
            degrees,
            inverse: false,
            numbers: Vec::new(),
            values: Vec::new(),
            ryu: ryu::Buffer::new(),
            pending: Vec::with_capacity(CHUNK),
            quats: Vec::new(),
            mats: Vec::new(),
            angles: Vec::new(),
            columns: Vec::new(),
            late_bad: 0,
        }
    }

    /// Parses one record into the pending chunk, converting and writing the chunk when full.
    /// A bad record first writes the records before it (an error among those is reported
    /// first, so the errors keep their order), then is returned.
    fn push<'a>(
        &mut self,
        line: usize,
        toks: impl Iterator<Item = &'a str>,
        out: &mut impl Write,
    ) -> io::Result<Result<(), RecordError>> {
        match parse_record(self.from, line, toks, self.opts, &mut self.numbers) {
            Ok(rot) => {
                let rot = if self.inverse { rot.inverse() } else { rot };
                self.pending.push((line, rot));
                if self.pending.len() >= CHUNK {
                    return self.flush(out);
                }
                Ok(Ok(()))
            }
            Err(e) => {
                if let Err(earlier) = self.flush(out)? {
                    records::report_one(&mut self.late_bad, &earlier);
                }
                Ok(Err(e))
            }
        }
    }

    /// Converts and writes the pending records in order. The quaternion-to-matrix and
    /// quaternion-to-Euler columns go through `rotkit::batch` (bit-for-bit the scalar
    /// conversions, so the output is the per-record one); other columns per record. At the
    /// first record whose output is not finite, nothing more is written and its error returned.
    fn flush(&mut self, out: &mut impl Write) -> io::Result<Result<(), RecordError>> {
        use repr::Rot;
        use rotkit::degrees::radians_to_degrees;
        let n = self.pending.len();
        if n == 0 {
            return Ok(Ok(()));
        }
        let isa = rotkit::batch::Isa::best();
        let all_quat = self.pending.iter().all(|(_, r)| matches!(r, Rot::Quat(_)));
        self.quats.clear();
        self.quats
            .extend(self.pending.iter().map(|(_, r)| r.quaternion()));
        self.columns.resize_with(self.to.len(), Default::default);
        let deg = |a: f64| {
            if self.degrees {
                radians_to_degrees(a)
            } else {
                a
            }
        };
        for (k, &r) in self.to.iter().enumerate() {
            let (col, offs) = &mut self.columns[k];
            col.clear();
            offs.clear();
            // Length mismatches cannot happen (the outputs are sized to the chunk); if one
            // did, the per-record path below gives the same numbers.
            let batched = match r {
                Repr::Matrix if all_quat => {
                    self.mats.resize(n, rotkit::RotationMatrix::identity());
                    isa.quat_to_matrix(&self.quats, &mut self.mats).is_ok() && {
                        col.extend(
                            self.mats
                                .iter()
                                .flat_map(|m| m.to_rows().into_iter().flatten()),
                        );
                        true
                    }
                }
                Repr::Euler(c) => {
                    self.angles.resize(n, [0.0; 3]);
                    isa.euler_from_quat(&self.quats, c, &mut self.angles)
                        .is_ok()
                        && {
                            col.extend(self.angles.iter().flat_map(|a| a.map(deg)));
                            true
                        }
                }
                _ => false,
            };
            if batched {
                // As `Rot::write_numbers`: never "-0".
                for v in col.iter_mut() {
                    *v += 0.0;
                }
                let w = col.len() / n;
                offs.extend((0..=n).map(|i| i * w));
            } else {
                col.clear();
                offs.push(0);
                for (_, rot) in &self.pending {
                    rot.write_numbers(r, self.degrees, col);
                    offs.push(col.len());
                }
            }
        }
        let mut result = Ok(());
        for (i, (line, _)) in self.pending.iter().enumerate() {
            self.values.clear();
            for (col, offs) in &self.columns {
                self.values.extend_from_slice(&col[offs[i]..offs[i + 1]]);
            }
            if let Err(e) = output::check_finite(&self.groups, &self.values) {
                result = Err(RecordError {
                    line: *line,
                    field: None,
                    message: e.to_string(),
                });
                break;
            }
            output::write_record(out, self.format, &self.groups, &self.values, &mut self.ryu)?;
        }
        self.pending.clear();
        Ok(result)
    }

    /// Converts and writes one record; the outer error is I/O, the inner a bad record.
    fn record<'a>(
        &mut self,
        line: usize,
        toks: impl Iterator<Item = &'a str>,
        out: &mut impl Write,
    ) -> io::Result<Result<(), RecordError>> {
        let rot = match parse_record(self.from, line, toks, self.opts, &mut self.numbers) {
            Ok(r) => r,
            Err(e) => return Ok(Err(e)),
        };
        let rot = if self.inverse { rot.inverse() } else { rot };
        self.values.clear();
        for &r in &self.to {
            rot.write_numbers(r, self.degrees, &mut self.values);
        }
        if let Err(e) = output::check_finite(&self.groups, &self.values) {
            return Ok(Err(RecordError {
                line,
                field: None,
                message: e.to_string(),
            }));
        }
        output::write_record(out, self.format, &self.groups, &self.values, &mut self.ryu)?;
        Ok(Ok(()))
    }
}
