//! `rot plot`: pictures, as SVG, of a rotation, an Euler-angle decomposition, a path, a sample
//! set, a planar displacement and a spatial one. Input rules and errors are those of the other
//! subcommands.
//!
//! The SVG is composed with the `svg` crate (elements, attributes and escaping done for us; it
//! has no dependencies). Every 3D picture is an orthographic projection along `--view`; the
//! elements tests look for carry ids (`rot-x`, `sphere`, `pole`, ...).

mod draw;
mod euler;
mod path;
mod planar;
mod rigid;
mod rotation;
mod samples;

use crate::records::{RecordError, fail, read_records, tokens};
use clap::{Args, Subcommand};
use draw::*;
use euler::{EulerArgs, euler};
use path::{PathArgs, path};
use planar::{PlanarArgs, planar};
use rigid::{RigidArgs, rigid};
use rotation::{RotationArgs, rotation};
use rotkit::Vector3;
use samples::{SamplesArgs, samples};
use std::fs::File;
use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use svg::Document;

/// `rot plot`: one picture kind per subcommand.
#[derive(Args)]
#[command(after_long_help = PLOT_HELP)]
pub struct PlotArgs {
    #[command(subcommand)]
    kind: Kind,
}

const PLOT_HELP: &str = "\
Pictures are SVG files (any browser opens them), written to --output or stdout.

Projection (3D kinds): orthographic, seen from the direction --view (from the origin toward the
viewer; default 1,0.6,0.8). On the page, 'up' is the projection of z (of y when looking along z)
and 'right' is up x view: a point p is drawn at (p . right, p . up) times the sphere's radius from
the sphere's centre. Parts of a curve on the far side of the sphere are dashed.

Input: the numbers of one rotation on the command line or, without them, one record on stdin, as
in `rot convert` (--from, --degrees). `path` and `samples` read files of records. A bad record
is reported with its line and field and the exit status is 2; no picture is written then.

Examples (the README's pictures; docs/img/regenerate.sh makes them):
  rot plot rotation --from axis-angle --degrees 1 0.5 2 100 -o rotation.svg
  rot plot euler --seq ZYZ --degrees --compare 30 45 60 -o euler.svg
  rot plot path --from euler:ZYX --degrees --keyframes docs/img/keyframes.txt -o path.svg
  rot plot samples --method random,super-fibonacci,hopf --level 1 -o samples.svg
  rot plot planar --from pose --degrees 2 -2 60 -o planar.svg
Also: rot plot rigid --from screw --degrees 0 0 1 1 0 0 120 1.5 -o rigid.svg";

#[derive(Subcommand)]
enum Kind {
    /// The reference frame and the rotated frame, with the rotation's axis and angle.
    Rotation(RotationArgs),
    /// The three elementary rotations of an Euler sequence, step by step (moving frame).
    Euler(EulerArgs),
    /// Traces of the body axes on the unit sphere: slerp or spline through keyframes, or a
    /// sequence as given (e.g. from `rot integrate`).
    Path(PathArgs),
    /// A sample set on the sphere (images of a body axis, or rotation vectors), with its
    /// rotation angles against the uniform distribution.
    Samples(SamplesArgs),
    /// A planar displacement: a shape before and after, with the pole marked.
    Planar(PlanarArgs),
    /// A spatial displacement: the frame before and after, the screw axis and the helical
    /// path.
    Rigid(RigidArgs),
}

/// `rot plot`.
pub fn run(args: PlotArgs) -> io::Result<ExitCode> {
    match args.kind {
        Kind::Rotation(a) => rotation(a),
        Kind::Euler(a) => euler(a),
        Kind::Path(a) => path(a),
        Kind::Samples(a) => samples(a),
        Kind::Planar(a) => planar(a),
        Kind::Rigid(a) => rigid(a),
    }
}

// ---- options shared by the kinds ---------------------------------------------------------

#[derive(Args)]
struct OutputArg {
    /// Write the SVG here (default: stdout).
    #[arg(long, short, value_name = "FILE.svg")]
    output: Option<PathBuf>,
}

#[derive(Args)]
struct ViewArg {
    /// View direction, from the origin toward the viewer: X,Y,Z or one of x, y, z, -x, -y, -z,
    /// iso (1,1,1).
    #[arg(long, value_name = "X,Y,Z", default_value = "1,0.6,0.8", value_parser = parse_view, allow_hyphen_values = true)]
    view: View,
}

/// An orthographic view: `toward` points from the origin to the viewer.
#[derive(Clone, Copy, Debug)]
struct View {
    toward: Vector3,
    right: Vector3,
    up: Vector3,
}

impl View {
    fn new(v: Vector3) -> Result<Self, String> {
        let n = v.norm();
        if !(n.is_finite() && n > 0.0) {
            return Err("the view direction must be a non-zero finite vector".into());
        }
        let toward = v / n;
        // z is up on the page, unless we look along z; then y is.
        let horizontal = (toward.x * toward.x + toward.y * toward.y).sqrt();
        let up0 = if horizontal < 1e-9 {
            Vector3::Y
        } else {
            Vector3::Z
        };
        let r = up0.cross(toward);
        let right = r / r.norm();
        let up = toward.cross(right);
        Ok(Self { toward, right, up })
    }

    fn depth(&self, p: Vector3) -> f64 {
        p.dot(self.toward)
    }

    fn describe(&self) -> String {
        let t = self.toward;
        let up = if (t.x * t.x + t.y * t.y).sqrt() < 1e-9 {
            "y"
        } else {
            "z"
        };
        format!(
            "seen from ({}, {}, {}), {up} up",
            num(t.x),
            num(t.y),
            num(t.z)
        )
    }
}

fn parse_view(s: &str) -> Result<View, String> {
    let v = match s {
        "x" => Vector3::X,
        "y" => Vector3::Y,
        "z" => Vector3::Z,
        "-x" => -Vector3::X,
        "-y" => -Vector3::Y,
        "-z" => -Vector3::Z,
        "iso" => Vector3::new(1.0, 1.0, 1.0),
        _ => {
            let parts: Vec<&str> = s.split(',').map(str::trim).collect();
            if parts.len() != 3 {
                return Err(format!(
                    "'{s}': a view is three numbers X,Y,Z (or x, y, z, -x, -y, -z, iso)"
                ));
            }
            let mut c = [0.0; 3];
            for (i, p) in parts.iter().enumerate() {
                c[i] = p
                    .parse()
                    .map_err(|_| format!("'{p}' in the view '{s}' is not a number"))?;
            }
            Vector3::from_array(c)
        }
    };
    View::new(v)
}

// ---- reading -----------------------------------------------------------------------------

/// The one record of a picture: the command-line numbers, or else the single record on stdin.
fn one_record<R>(
    numbers: &[String],
    what: &str,
    mut parse: impl FnMut(usize, Vec<&str>) -> Result<R, RecordError>,
) -> io::Result<Result<R, Vec<RecordError>>> {
    if !numbers.is_empty() {
        let joined = numbers.join(" ");
        let toks: Vec<&str> = tokens(&joined).into_iter().flatten().collect();
        return Ok(parse(0, toks).map_err(|e| vec![e]));
    }
    let mut recs = match read_records(None, parse)? {
        Ok(r) => r,
        Err(bad) => return Ok(Err(bad)),
    };
    Ok(match recs.len() {
        0 => Err(vec![RecordError {
            line: 0,
            field: None,
            message: format!(
                "no {what}: give its numbers on the command line or one record on stdin"
            ),
        }]),
        1 => Ok(recs.remove(0).1),
        _ => Err(vec![RecordError {
            line: recs[1].0,
            field: None,
            message: format!("a second {what}: this picture draws one"),
        }]),
    })
}

/// A time, the first field of a timed record.
fn time(line: usize, tok: Option<&str>) -> Result<f64, RecordError> {
    crate::records::number(line, 1, "time", tok)
}

fn write_svg(doc: &Document, output: &Option<PathBuf>) -> io::Result<ExitCode> {
    let text = format!("{doc}\n");
    if let Some(word) = non_finite_word(&text) {
        // The last line of defence: a picture with a non-finite number is not written.
        return Ok(fail(format!(
            "the picture would contain the non-finite number '{word}' (a result over- or \
             underflowed for this input); nothing was written"
        )));
    }
    match output {
        Some(p) => {
            let mut f = File::create(p).map_err(|e| {
                io::Error::new(e.kind(), format!("cannot create {}: {e}", p.display()))
            })?;
            f.write_all(text.as_bytes())?;
        }
        None => {
            let mut out = io::stdout().lock();
            out.write_all(text.as_bytes())?;
            out.flush()?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The first word of `svg` that is a non-finite number as Rust prints it (`NaN`, `inf`).
fn non_finite_word(svg: &str) -> Option<&str> {
    svg.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .find(|w| *w == "NaN" || *w == "inf")
}

fn report(bad: &[RecordError]) -> ExitCode {
    crate::records::report(bad, "input", "no picture was written")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn non_finite_words_are_found() {
        assert_eq!(non_finite_word("<path d=\"M1,2 L NaN,3\"/>"), Some("NaN"));
        assert_eq!(non_finite_word("<circle cx=\"-inf\"/>"), Some("inf"));
        assert_eq!(non_finite_word("<text>infinite info</text> 1e308"), None);
    }

    #[test]
    fn huge_angle_labels_are_finite() {
        assert_eq!(deg(1e308), "1.000e308 rad");
        assert_eq!(deg(PI), "180°");
    }
}
