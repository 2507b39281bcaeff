//! `rot plot`: pictures, as SVG, of a rotation, an Euler-angle decomposition, a path, a sample
//! set and a planar displacement. Input rules and errors are those of the other subcommands.
//!
//! The SVG is composed with the `svg` crate (elements, attributes and escaping done for us; it
//! has no dependencies). Every 3D picture is an orthographic projection along `--view`; the
//! elements tests look for carry ids (`rot-x`, `sphere`, `pole`, ...).

use crate::records::{
    RecordError, fail, parse_record, read_numbers, read_records, record_error, tokens,
};
use crate::repr::{MATRIX_TOLERANCE, ReadOptions, Repr};
use clap::{Args, Subcommand, ValueEnum};
use rand::SeedableRng;
use rand::distr::Distribution;
use rotkit::uses::interpolate::{RotationSpline, Slerp};
use rotkit::uses::sample::{UniformRotation, hopf_grid, min_separation, super_fibonacci};
use rotkit::{
    AxisAngle, Displacement2, EulerAngles, EulerConvention, Frame, Pole, Sequence, Twist2,
    UnitQuaternion, UnitVector3, Vector2, Vector3,
};
use std::f64::consts::PI;
use std::fs::File;
use std::io::{self, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use svg::Document;
use svg::node::Node;
use svg::node::element::path::Data;
use svg::node::element::{Circle, Group, Line, Path, Rectangle, Text, Title};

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
  rot plot planar --from pose --degrees 2 -2 60 -o planar.svg";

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
}

/// `rot plot`.
pub fn run(args: PlotArgs) -> io::Result<ExitCode> {
    match args.kind {
        Kind::Rotation(a) => rotation(a),
        Kind::Euler(a) => euler(a),
        Kind::Path(a) => path(a),
        Kind::Samples(a) => samples(a),
        Kind::Planar(a) => planar(a),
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

// ---- numbers in labels -------------------------------------------------------------------

/// A number for a label: at most 3 decimals, no trailing zeros, never "-0".
fn num(x: f64) -> String {
    trim(format!("{:.3}", x + 0.0))
}

/// An angle for a label, in degrees with at most one decimal.
fn deg(a: f64) -> String {
    let d = a.to_degrees() + 0.0;
    if !d.is_finite() {
        // Beyond 1e306 rad the degrees overflow: say it in radians.
        return format!("{a:.3e} rad");
    }
    if d != 0.0 && d.abs() < 0.05 {
        // A tiny turn is not "0°".
        return format!("{d:.2e}°");
    }
    format!("{}°", trim(format!("{d:.1}")))
}

fn trim(s: String) -> String {
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

fn vec_label(v: Vector3) -> String {
    format!("({}, {}, {})", num(v.x), num(v.y), num(v.z))
}

/// A page coordinate, rounded to 0.01 px so files stay small and diff well.
fn px(x: f64) -> f64 {
    (x * 100.0).round() / 100.0 + 0.0
}

// ---- 2D drawing --------------------------------------------------------------------------

/// A point on the page (SVG coordinates: y grows downward).
#[derive(Clone, Copy, Debug, PartialEq)]
struct P {
    x: f64,
    y: f64,
}

impl P {
    fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }
    fn add(self, o: P) -> P {
        P::new(self.x + o.x, self.y + o.y)
    }
    fn sub(self, o: P) -> P {
        P::new(self.x - o.x, self.y - o.y)
    }
    fn scale(self, s: f64) -> P {
        P::new(self.x * s, self.y * s)
    }
    fn len(self) -> f64 {
        self.x.hypot(self.y)
    }
    fn tuple(self) -> (f32, f32) {
        (px(self.x) as f32, px(self.y) as f32)
    }
}

const RED: &str = "#d62728";
const GREEN: &str = "#2ca02c";
const BLUE: &str = "#1f77b4";
const PURPLE: &str = "#7b3fa0";
const GREY: &str = "#888888";
const INK: &str = "#222222";
const AXIS_COLOURS: [&str; 3] = [RED, GREEN, BLUE];
const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];
const PRIMES: [&str; 4] = ["", "′", "″", "‴"];

/// How a line is stroked.
#[derive(Clone, Copy)]
struct Stroke {
    colour: &'static str,
    width: f64,
    dash: Option<&'static str>,
    opacity: f64,
}

impl Stroke {
    fn solid(colour: &'static str, width: f64) -> Self {
        Self {
            colour,
            width,
            dash: None,
            opacity: 1.0,
        }
    }
    fn dashed(self, dash: &'static str) -> Self {
        Self {
            dash: Some(dash),
            ..self
        }
    }
    fn faded(self, opacity: f64) -> Self {
        Self { opacity, ..self }
    }
    fn apply(self, path: Path) -> Path {
        let mut p = path
            .set("fill", "none")
            .set("stroke", self.colour)
            .set("stroke-width", self.width)
            .set("stroke-linecap", "round")
            .set("stroke-linejoin", "round");
        if let Some(d) = self.dash {
            p = p.set("stroke-dasharray", d);
        }
        if self.opacity < 1.0 {
            p = p.set("stroke-opacity", self.opacity);
        }
        p
    }
}

fn polyline(points: &[P], stroke: Stroke) -> Path {
    let mut d = Data::new().move_to(points[0].tuple());
    for p in &points[1..] {
        d = d.line_to(p.tuple());
    }
    stroke.apply(Path::new().set("d", d))
}

fn polygon(points: &[P], fill: &str, fill_opacity: f64, stroke: Stroke) -> Path {
    let mut d = Data::new().move_to(points[0].tuple());
    for p in &points[1..] {
        d = d.line_to(p.tuple());
    }
    stroke
        .apply(Path::new().set("d", d.close()))
        .set("fill", fill)
        .set("fill-opacity", fill_opacity)
}

fn line(a: P, b: P, stroke: Stroke) -> Line {
    let mut l = Line::new()
        .set("x1", px(a.x))
        .set("y1", px(a.y))
        .set("x2", px(b.x))
        .set("y2", px(b.y))
        .set("stroke", stroke.colour)
        .set("stroke-width", stroke.width)
        .set("stroke-linecap", "round");
    if let Some(d) = stroke.dash {
        l = l.set("stroke-dasharray", d);
    }
    if stroke.opacity < 1.0 {
        l = l.set("stroke-opacity", stroke.opacity);
    }
    l
}

fn dot(c: P, r: f64, fill: &str) -> Circle {
    Circle::new()
        .set("cx", px(c.x))
        .set("cy", px(c.y))
        .set("r", r)
        .set("fill", fill)
}

fn text(at: P, s: &str, size: f64, colour: &str) -> Text {
    Text::new(s)
        .set("x", px(at.x))
        .set("y", px(at.y))
        .set("font-size", size)
        .set("fill", colour)
}

/// Centred text (labels at arrow tips).
fn label(at: P, s: &str, size: f64, colour: &str) -> Text {
    halo(
        text(at, s, size, colour)
            .set("text-anchor", "middle")
            .set("dominant-baseline", "central"),
    )
}

/// A white halo keeps a label legible over lines.
fn halo(t: Text) -> Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
}

/// An arrow from `a` to `b` whose head's first vertex is exactly `b`. Shaft id `id`, head
/// `id-head`. An arrow too short to show a direction becomes a dot.
fn arrow(a: P, b: P, stroke: Stroke, id: &str) -> Group {
    let v = b.sub(a);
    let len = v.len();
    let g = Group::new().set("id", id.to_string());
    if len < 1.0 {
        return g.add(dot(b, stroke.width + 1.5, stroke.colour).set("id", format!("{id}-head")));
    }
    let u = v.scale(1.0 / len);
    let n = P::new(-u.y, u.x);
    let h = (7.0 + 2.2 * stroke.width).min(0.5 * len);
    let w = h * 0.42;
    let base = b.sub(u.scale(h));
    let head = [b, base.add(n.scale(w)), base.sub(n.scale(w))];
    let mut head_path = polygon(
        &head,
        stroke.colour,
        stroke.opacity,
        Stroke::solid(stroke.colour, 0.5),
    )
    .set("id", format!("{id}-head"));
    if stroke.opacity < 1.0 {
        head_path = head_path.set("stroke-opacity", stroke.opacity);
    }
    let shaft_end = b.sub(u.scale(h * 0.8));
    g.add(
        stroke
            .apply(Path::new().set(
                "d",
                Data::new().move_to(a.tuple()).line_to(shaft_end.tuple()),
            ))
            .set("id", format!("{id}-shaft")),
    )
    .add(head_path)
}

/// A page: a white background, a title for screen readers, and content in drawing order.
struct Page {
    width: f64,
    height: f64,
    nodes: Vec<Box<dyn Node>>,
}

impl Page {
    fn new(width: f64, height: f64) -> Self {
        Self {
            width,
            height,
            nodes: Vec::new(),
        }
    }
    fn add(&mut self, n: impl Into<Box<dyn Node>>) {
        self.nodes.push(n.into());
    }
    /// Header lines: the first bold.
    fn header(&mut self, lines: &[String]) {
        for (i, l) in lines.iter().enumerate() {
            let y = 26.0 + 19.0 * i as f64;
            let t = if i == 0 {
                text(P::new(16.0, y), l, 16.0, INK).set("font-weight", "bold")
            } else {
                text(P::new(16.0, y), l, 12.5, "#444444")
            };
            self.add(t);
        }
    }
    /// Footer lines (legends), from the bottom up.
    fn footer(&mut self, lines: &[String]) {
        let n = lines.len();
        for (i, l) in lines.iter().enumerate() {
            let y = self.height - 12.0 - 16.0 * (n - 1 - i) as f64;
            self.add(text(P::new(16.0, y), l, 11.5, "#555555"));
        }
    }
    fn finish(self, title: &str) -> Document {
        let mut doc = Document::new()
            .set("width", self.width)
            .set("height", self.height)
            .set("viewBox", (0, 0, self.width, self.height))
            .set("font-family", "DejaVu Sans, Helvetica, Arial, sans-serif")
            .add(Title::new(title))
            .add(
                Rectangle::new()
                    .set("width", self.width)
                    .set("height", self.height)
                    .set("fill", "white"),
            );
        for n in self.nodes {
            doc = doc.add(n);
        }
        doc
    }
}

// ---- 3D drawing --------------------------------------------------------------------------

/// A 3D scene drawn around a sphere of radius `scale` px centred at `centre`; items are
/// painted far to near, labels last.
struct Scene {
    view: View,
    centre: P,
    scale: f64,
    prefix: String,
    back: Vec<Box<dyn Node>>,
    items: Vec<(f64, Box<dyn Node>)>,
    labels: Vec<Box<dyn Node>>,
}

impl Scene {
    fn new(view: View, centre: P, scale: f64, prefix: &str) -> Self {
        Self {
            view,
            centre,
            scale,
            prefix: prefix.to_string(),
            back: Vec::new(),
            items: Vec::new(),
            labels: Vec::new(),
        }
    }

    fn id(&self, name: &str) -> String {
        format!("{}{name}", self.prefix)
    }

    /// Where a point of space is drawn.
    fn at(&self, p: Vector3) -> P {
        P::new(
            self.centre.x + self.scale * p.dot(self.view.right),
            self.centre.y - self.scale * p.dot(self.view.up),
        )
    }

    fn push(&mut self, depth: f64, n: impl Into<Box<dyn Node>>) {
        self.items.push((depth, n.into()));
    }

    /// The unit sphere's outline (id `sphere`) and, optionally, its equator and two meridians.
    fn sphere(&mut self, grid: bool) {
        let c = Circle::new()
            .set("id", self.id("sphere"))
            .set("cx", px(self.centre.x))
            .set("cy", px(self.centre.y))
            .set("r", px(self.scale))
            .set("fill", "#f3f5f8")
            .set("stroke", "#b8bec8")
            .set("stroke-width", 1);
        self.back.push(c.into());
        if grid {
            let circle = |a: Vector3, b: Vector3| -> Vec<Vector3> {
                (0..=96)
                    .map(|k| {
                        let t = 2.0 * PI * k as f64 / 96.0;
                        a * t.cos() + b * t.sin()
                    })
                    .collect()
            };
            let s = Stroke::solid("#c5cad3", 0.8);
            for (a, b) in [
                (Vector3::X, Vector3::Y),
                (Vector3::X, Vector3::Z),
                (Vector3::Y, Vector3::Z),
            ] {
                for (front, pts) in self.split_hidden(&circle(a, b)) {
                    let p = if front {
                        polyline(&pts, s)
                    } else {
                        polyline(&pts, s.dashed("2 3"))
                    };
                    self.back.push(p.into());
                }
            }
        }
    }

    /// Splits a curve on the sphere into runs in front (visible) and behind, sharing the
    /// crossing points so the runs join.
    fn split_hidden(&self, pts: &[Vector3]) -> Vec<(bool, Vec<P>)> {
        let mut runs: Vec<(bool, Vec<P>)> = Vec::new();
        for (i, &p) in pts.iter().enumerate() {
            let front = self.view.depth(p) >= 0.0;
            match runs.last_mut() {
                Some((f, run)) if *f == front => run.push(self.at(p)),
                Some((_, run)) => {
                    let q = pts[i - 1];
                    let (dq, dp) = (self.view.depth(q), self.view.depth(p));
                    let s = dq / (dq - dp);
                    let cross = self.at(q + (p - q) * s);
                    run.push(cross);
                    runs.push((front, vec![cross, self.at(p)]));
                }
                None => runs.push((front, vec![self.at(p)])),
            }
        }
        runs
    }

    /// An arrow from `a` to `b` in space, labelled beyond its tip.
    fn arrow(
        &mut self,
        a: Vector3,
        b: Vector3,
        stroke: Stroke,
        name: &str,
        tag: Option<(&str, f64, &str)>,
    ) {
        let (pa, pb) = (self.at(a), self.at(b));
        let depth = self.view.depth((a + b) * 0.5);
        let g = arrow(pa, pb, stroke, &self.id(name));
        self.push(depth, g);
        if let Some((s, size, colour)) = tag {
            let v = pb.sub(pa);
            let off = if v.len() > 4.0 {
                v.scale(13.0 / v.len())
            } else {
                P::new(9.0, -9.0)
            };
            let t = label(pb.add(off), s, size, colour).set("font-weight", "bold");
            self.labels.push(t.into());
        }
    }

    /// A curve in space; dashed and faded where it lies behind the sphere when `on_sphere`.
    fn curve(&mut self, pts: &[Vector3], stroke: Stroke, name: &str, on_sphere: bool) {
        if pts.len() < 2 {
            return;
        }
        if on_sphere {
            for (k, (front, run)) in self.split_hidden(pts).into_iter().enumerate() {
                let s = if front {
                    stroke
                } else {
                    stroke.dashed("3 3").faded(stroke.opacity * 0.45)
                };
                let depth = if front { 0.5 } else { -0.5 };
                let p = polyline(&run, s).set("id", self.id(&format!("{name}-{k}")));
                self.push(depth, p);
            }
        } else {
            let proj: Vec<P> = pts.iter().map(|&p| self.at(p)).collect();
            let depth = pts.iter().map(|&p| self.view.depth(p)).sum::<f64>() / pts.len() as f64;
            let p = polyline(&proj, stroke).set("id", self.id(name));
            self.push(depth, p);
        }
    }

    /// An arc turning `start` by `angle` about unit `axis` (right-hand rule), with an
    /// arrowhead at its end.
    fn turn_arc(
        &mut self,
        axis: Vector3,
        start: Vector3,
        angle: f64,
        stroke: Stroke,
        name: &str,
    ) -> Vec<Vector3> {
        // Whole turns add nothing to the picture: an angle beyond one turn is drawn as its
        // remainder (same sign; fmod is exact), so a huge angle costs no more than 2 pi.
        let angle = if angle.abs() > 2.0 * PI {
            angle % (2.0 * PI)
        } else {
            angle
        };
        let n = 48.max((angle.abs() / PI * 96.0) as usize);
        let q = |t: f64| match UnitVector3::from_vector(axis) {
            Ok(u) => UnitQuaternion::from_axis_angle(u, t) * start,
            Err(_) => start,
        };
        let pts: Vec<Vector3> = (0..=n).map(|k| q(angle * k as f64 / n as f64)).collect();
        self.curve(&pts, stroke, name, false);
        let proj: Vec<P> = pts.iter().map(|&p| self.at(p)).collect();
        let tip = proj[n];
        // The head points along the arc's last visible stretch.
        if let Some(from) = proj.iter().rev().find(|p| tip.sub(**p).len() > 6.0) {
            let u = tip.sub(*from).scale(1.0 / tip.sub(*from).len());
            let g = arrow(
                tip.sub(u.scale(20.0)),
                tip,
                stroke,
                &self.id(&format!("{name}-end")),
            );
            self.push(self.view.depth(pts[n]), g);
        }
        pts
    }

    /// A bold label just beyond `at`, away from the origin along `dir`.
    fn tag(&mut self, at: Vector3, dir: Vector3, s: &str, colour: &str) {
        let v = self.at(dir).sub(self.centre);
        let off = if v.len() > 4.0 {
            v.scale(13.0 / v.len())
        } else {
            P::new(9.0, -9.0)
        };
        let t = label(self.at(at).add(off), s, 14.0, colour).set("font-weight", "bold");
        self.labels.push(t.into());
    }

    fn label(&mut self, at: Vector3, off: P, s: &str, size: f64, colour: &str) {
        let t = label(self.at(at).add(off), s, size, colour);
        self.labels.push(t.into());
    }

    fn into_group(mut self) -> Group {
        let mut g = Group::new();
        if !self.prefix.is_empty() {
            g = g.set("id", self.prefix.trim_end_matches('-').to_string());
        }
        for n in self.back {
            g = g.add(n);
        }
        self.items.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, n) in self.items {
            g = g.add(n);
        }
        for n in self.labels {
            g = g.add(n);
        }
        g
    }
}

fn axis_vector(i: usize) -> Vector3 {
    [Vector3::X, Vector3::Y, Vector3::Z][i]
}

/// A frame (the images of x, y, z) as arrows from the origin, labelled `x<primes>`.
fn frame(
    scene: &mut Scene,
    q: UnitQuaternion,
    stroke: impl Fn(usize) -> Stroke,
    name: &str,
    primes: Option<&str>,
    unlabelled: Option<usize>,
) {
    for i in 0..3 {
        let tip = q * axis_vector(i);
        let tag = primes
            .filter(|_| unlabelled != Some(i))
            .map(|p| format!("{}{p}", AXIS_NAMES[i]));
        let colour = if stroke(i).colour == GREY {
            "#666666"
        } else {
            AXIS_COLOURS[i]
        };
        scene.arrow(
            Vector3::ZERO,
            tip,
            stroke(i),
            &format!("{name}-{}", AXIS_NAMES[i]),
            tag.as_deref().map(|t| (t, 14.0, colour)),
        );
    }
}

// ---- rotation ----------------------------------------------------------------------------

#[derive(Args)]
struct RotationArgs {
    /// Input representation (as `rot convert --from`).
    #[arg(long, value_name = "REPR", default_value = "quat")]
    from: Repr,
    /// Input angles in degrees.
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
    /// The rotation's numbers; without them, one record is read from stdin.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

fn read_rotation(
    from: Repr,
    degrees: bool,
    numbers: &[String],
) -> io::Result<Result<UnitQuaternion, Vec<RecordError>>> {
    let opts = ReadOptions {
        degrees,
        orthonormalize: false,
    };
    let mut buf = Vec::new();
    one_record(numbers, "rotation", |line, toks| {
        parse_record(from, line, toks.into_iter(), opts, &mut buf).map(|r| r.quaternion())
    })
}

fn rotation(a: RotationArgs) -> io::Result<ExitCode> {
    let q = match read_rotation(a.from, a.degrees, &a.numbers)? {
        Ok(q) => q,
        Err(bad) => return Ok(report(&bad)),
    };
    let view = a.view.view;
    let aa = AxisAngle::from_quaternion(q);
    let mut page = Page::new(640.0, 620.0);
    let c = q.canonical().to_wxyz();
    let head = match aa.axis() {
        Some(n) => format!(
            "Rotation by θ = {} about n = {}",
            deg(aa.angle()),
            vec_label(n.into())
        ),
        None => "The identity rotation: angle 0, no axis".to_string(),
    };
    page.header(&[
        head,
        format!(
            "q = (w, x, y, z) = ({}, {}, {}, {});   x′ = R x, y′ = R y, z′ = R z are the columns of R",
            num(c[0]),
            num(c[1]),
            num(c[2]),
            num(c[3])
        ),
    ]);
    let mut s = Scene::new(view, P::new(320.0, 330.0), 190.0, "");
    s.sphere(true);
    if let Some(n) = aa.axis() {
        let n: Vector3 = n.into();
        let theta = aa.angle();
        s.arrow(
            -n * 1.3,
            n * 1.3,
            Stroke::solid(PURPLE, 1.6).dashed("7 4"),
            "axis",
            Some(("n", 15.0, PURPLE)),
        );
        // The angle: a curled arrow about n near its tip, from a direction across n.
        let across = least_aligned(n);
        let u = (across - n * across.dot(n)) / (across - n * across.dot(n)).norm();
        let pts = s.turn_arc(
            n,
            u * 0.3 + n * 1.1,
            theta,
            Stroke::solid(PURPLE, 2.0),
            "angle",
        );
        let mid = pts[pts.len() / 2];
        s.label(
            mid + (mid - n * 1.1) * 1.3,
            P::new(0.0, 0.0),
            &format!("θ = {}", deg(theta)),
            14.0,
            PURPLE,
        );
        // Each axis tip turns on a cone about n.
        for i in 0..3 {
            let e = axis_vector(i);
            if e.cross(n).norm() < 1e-3 {
                continue;
            }
            let pts: Vec<Vector3> = (0..=64)
                .map(|k| {
                    let t = theta * k as f64 / 64.0;
                    UnitQuaternion::from_axis_angle(
                        UnitVector3::from_vector(n).expect("unit axis"),
                        t,
                    ) * e
                })
                .collect();
            s.curve(
                &pts,
                Stroke::solid(AXIS_COLOURS[i], 1.3).dashed("1 3.5"),
                &format!("turn-{}", AXIS_NAMES[i]),
                false,
            );
        }
    }
    frame(
        &mut s,
        UnitQuaternion::identity(),
        |_| Stroke::solid(GREY, 1.6).dashed("5 3"),
        "ref",
        Some(""),
        None,
    );
    frame(
        &mut s,
        q,
        |i| Stroke::solid(AXIS_COLOURS[i], 3.0),
        "rot",
        Some("′"),
        None,
    );
    page.add(s.into_group());
    page.footer(&[
        "grey dashed: the reference frame x, y, z;  coloured: the rotated frame x′, y′, z′".into(),
        "purple: the axis n and the angle θ (right-hand rule);  dotted: the path of each axis tip"
            .into(),
        format!("orthographic projection {}", view.describe()),
    ]);
    write_svg(&page.finish("rot plot rotation"), &a.output.output)
}

/// The coordinate axis most nearly perpendicular to `n`.
fn least_aligned(n: Vector3) -> Vector3 {
    let a = [n.x.abs(), n.y.abs(), n.z.abs()];
    let i = (0..3).min_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap_or(0);
    axis_vector(i)
}

// ---- euler -------------------------------------------------------------------------------

#[derive(Args)]
struct EulerArgs {
    /// The Euler sequence to draw: upper case intrinsic (ZYZ: about z, the new y′, then z″),
    /// lower case extrinsic (zyz: about the fixed axes). Default: that of --from euler:SEQ.
    #[arg(long, value_name = "SEQ")]
    seq: Option<EulerConvention>,
    /// Input representation; default euler:SEQ, the three angles themselves. Any other is
    /// decomposed into --seq.
    #[arg(long, value_name = "REPR")]
    from: Option<Repr>,
    /// Input angles in degrees.
    #[arg(long)]
    degrees: bool,
    /// Add a row with the same rotation in the other frame and the reversed order
    /// (intrinsic ZYZ (a, b, c) = extrinsic zyz (c, b, a)).
    #[arg(long)]
    compare: bool,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
    /// The numbers; without them, one record is read from stdin.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

fn elementary(axis: usize, angle: f64) -> UnitQuaternion {
    let e = [
        UnitVector3::x_axis(),
        UnitVector3::y_axis(),
        UnitVector3::z_axis(),
    ][axis];
    UnitQuaternion::from_axis_angle(e, angle)
}

/// The frames after each step: `frames[0]` is the reference, `frames[3]` the rotation.
fn euler_frames(e: &EulerAngles) -> [UnitQuaternion; 4] {
    let c = e.convention();
    let ax = c.sequence.axes();
    let ang = e.angles();
    let mut f = [UnitQuaternion::identity(); 4];
    for k in 0..3 {
        let r = elementary(ax[k].index(), ang[k]);
        // Intrinsic: about the moving axis, F_k = F_{k-1} R_k; extrinsic: about the fixed
        // axis, F_k = R_k F_{k-1}.
        f[k + 1] = match c.frame {
            Frame::Intrinsic => f[k] * r,
            Frame::Extrinsic => r * f[k],
        };
    }
    f
}

/// The same rotation written in the other frame with the order reversed.
fn other_frame(e: &EulerAngles) -> EulerAngles {
    let c = e.convention();
    let mut ax = c.sequence.axes();
    ax.reverse();
    let seq = Sequence::from_axes(ax).expect("a reversed sequence is a sequence");
    let frame = match c.frame {
        Frame::Intrinsic => Frame::Extrinsic,
        Frame::Extrinsic => Frame::Intrinsic,
    };
    let mut a = e.angles();
    a.reverse();
    EulerAngles::new(a, EulerConvention::new(seq, frame))
}

fn euler(a: EulerArgs) -> io::Result<ExitCode> {
    let conv = match (a.seq, a.from) {
        (Some(c), _) => c,
        (None, Some(Repr::Euler(c))) => c,
        _ => {
            return Ok(fail(
                "give the sequence to draw with --seq (e.g. --seq ZYZ, or --seq zyx for extrinsic)",
            ));
        }
    };
    let from = a.from.unwrap_or(Repr::Euler(conv));
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let mut buf = Vec::new();
    let read = one_record(&a.numbers, "rotation", |line, toks| {
        let q = parse_record(from, line, toks.iter().copied(), opts, &mut buf)?.quaternion();
        // Angles of the drawn sequence are kept as given, not replaced by an equivalent set.
        let e = if from == Repr::Euler(conv) {
            let d = |x: f64| if opts.degrees { x.to_radians() } else { x };
            EulerAngles::new([d(buf[0]), d(buf[1]), d(buf[2])], conv)
        } else {
            EulerAngles::from_quaternion(q, conv)
        };
        Ok((q, e))
    })?;
    let (q, e) = match read {
        Ok(r) => r,
        Err(bad) => return Ok(report(&bad)),
    };
    let rows: Vec<EulerAngles> = if a.compare {
        vec![e, other_frame(&e)]
    } else {
        vec![e]
    };
    let view = a.view.view;
    let (pw, ph) = (250.0, 312.0);
    let top = 64.0;
    let mut page = Page::new(4.0 * pw, top + ph * rows.len() as f64 + 44.0);
    let ang = e.angles();
    let mut head = vec![format!(
        "Euler angles {} ({}, {}, {}) {}: {}",
        conv,
        deg(ang[0]),
        deg(ang[1]),
        deg(ang[2]),
        frame_word(conv.frame),
        match conv.frame {
            Frame::Intrinsic => "each turn is about an axis of the moving frame",
            Frame::Extrinsic => "each turn is about an axis of the fixed frame",
        }
    )];
    if let Some(lock) = EulerAngles::from_quaternion(q, conv).gimbal_lock() {
        head.push(format!(
            "gimbal lock: only the {} of the outer angles is determined",
            match lock {
                rotkit::GimbalLock::Sum => "sum",
                rotkit::GimbalLock::Difference => "difference",
            }
        ));
    } else if a.compare {
        let o = other_frame(&e);
        head.push(format!(
            "second row: the same rotation as {} {} ({}, {}, {}): switch frames and switch the order",
            frame_word(o.convention().frame),
            o.convention(),
            deg(o.angles()[0]),
            deg(o.angles()[1]),
            deg(o.angles()[2])
        ));
    }
    page.header(&head);
    for (r, row) in rows.iter().enumerate() {
        euler_row(&mut page, row, r, view, top + ph * r as f64, pw);
    }
    page.footer(&[format!(
        "grey: the fixed reference frame;  dashed: the frame before the step;  bold: after;  orthographic projection {}",
        view.describe()
    )]);
    write_svg(&page.finish("rot plot euler"), &a.output.output)
}

fn frame_word(f: Frame) -> &'static str {
    match f {
        Frame::Intrinsic => "intrinsic",
        Frame::Extrinsic => "extrinsic",
    }
}

fn euler_row(page: &mut Page, e: &EulerAngles, row: usize, view: View, y0: f64, pw: f64) {
    let c = e.convention();
    let ax = c.sequence.axes();
    let ang = e.angles();
    let frames = euler_frames(e);
    let letter = |k: usize| ax[k].letter().to_ascii_lowercase();
    for k in 0..4 {
        let x0 = pw * k as f64;
        let prefix = format!("r{row}s{}-", k + 1);
        let mut s = Scene::new(view, P::new(x0 + pw / 2.0, y0 + 150.0), 88.0, &prefix);
        s.sphere(false);
        frame(
            &mut s,
            UnitQuaternion::identity(),
            |_| Stroke::solid("#a0a0a0", 1.2),
            "ref",
            None,
            None,
        );
        let caption = if k < 3 {
            let i = ax[k].index();
            // The axis this step turns about: the moving frame's (intrinsic) or the fixed one.
            let (axis, name) = match c.frame {
                Frame::Intrinsic => (
                    frames[k] * axis_vector(i),
                    format!("{}{}", letter(k), PRIMES[k]),
                ),
                Frame::Extrinsic => (axis_vector(i), letter(k).to_string()),
            };
            // A broad band, not an arrow: the turn's sense is the arc's.
            s.curve(
                &[-axis * 1.25, axis * 1.25],
                Stroke::solid(AXIS_COLOURS[i], 6.0).faded(0.25),
                "axis",
                false,
            );
            let band = match c.frame {
                Frame::Intrinsic => format!("{name} = {}{}", letter(k), PRIMES[k + 1]),
                Frame::Extrinsic => name.clone(),
            };
            s.tag(axis * 1.25, axis, &band, AXIS_COLOURS[i]);
            let across = least_aligned(axis);
            let u = (across - axis * across.dot(axis)) / (across - axis * across.dot(axis)).norm();
            if ang[k].abs() > 1e-9 {
                s.turn_arc(
                    axis,
                    u * 0.5 + axis * 0.75,
                    ang[k],
                    Stroke::solid(INK, 1.8),
                    "angle",
                );
            }
            frame(
                &mut s,
                frames[k],
                |j| Stroke::solid(AXIS_COLOURS[j], 1.4).dashed("4 3").faded(0.8),
                "before",
                None,
                None,
            );
            frame(
                &mut s,
                frames[k + 1],
                |j| Stroke::solid(AXIS_COLOURS[j], 2.6),
                "after",
                Some(PRIMES[k + 1]),
                // Intrinsic: the step's axis is unmoved; the band's label names both.
                (c.frame == Frame::Intrinsic).then_some(i),
            );
            let about = match c.frame {
                Frame::Intrinsic if k == 0 => format!("about {name}"),
                Frame::Intrinsic => format!("about {name} (moving)"),
                Frame::Extrinsic => format!("about {name} (fixed)"),
            };
            vec![format!("{}. R{}({})", k + 1, letter(k), deg(ang[k])), about]
        } else {
            frame(
                &mut s,
                frames[3],
                |j| Stroke::solid(AXIS_COLOURS[j], 2.6),
                "after",
                Some(PRIMES[3]),
                None,
            );
            let r = |k: usize| format!("R{}({})", letter(k), deg(ang[k]));
            let product = match c.frame {
                Frame::Intrinsic => format!("{} {} {}", r(0), r(1), r(2)),
                Frame::Extrinsic => format!("{} {} {}", r(2), r(1), r(0)),
            };
            vec![
                format!("R = {product}"),
                format!("{} {}", frame_word(c.frame), c),
            ]
        };
        page.add(s.into_group());
        for (i, l) in caption.iter().enumerate() {
            let t = text(
                P::new(x0 + pw / 2.0, y0 + 277.0 + 16.0 * i as f64),
                l,
                if i == 0 { 13.0 } else { 11.5 },
                INK,
            )
            .set("text-anchor", "middle");
            page.add(if i == 0 {
                t.set("font-weight", "bold")
            } else {
                t
            });
        }
    }
}

// ---- path --------------------------------------------------------------------------------

/// How the path between records is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum PathMethod {
    /// C2 spline through the keyframes (as `rot interpolate --method spline`).
    Spline,
    /// Piecewise slerp (as `rot interpolate --method slerp`).
    Slerp,
    /// The records as given, joined in order: a sampled or integrated sequence.
    None,
}

#[derive(Args)]
#[command(after_long_help = "\
Records: one per line, the time and then the rotation in the --from representation (the keyframe
format of `rot interpolate`, and what `rot integrate` and `rot smooth` print); with --untimed the
rotation alone (what `rot sample` prints). Times strictly increasing for spline and slerp.

Example:
  rot integrate --to quat < rates.txt | rot plot path --from quat --method none -o path.svg")]
struct PathArgs {
    /// Representation of the rotations.
    #[arg(long, value_name = "REPR", default_value = "quat")]
    from: Repr,
    /// How to join the records.
    #[arg(long, value_enum, default_value_t = PathMethod::Spline)]
    method: PathMethod,
    /// File of records (default: stdin).
    #[arg(long, value_name = "FILE")]
    keyframes: Option<PathBuf>,
    /// Records carry no time (only with --method none).
    #[arg(long)]
    untimed: bool,
    /// Points sampled along an interpolated path.
    #[arg(long, default_value_t = 240)]
    steps: usize,
    /// Body axes whose traces are drawn, comma-separated.
    #[arg(
        long,
        value_name = "AXES",
        value_delimiter = ',',
        default_value = "x,y,z"
    )]
    axes: Vec<AxisName>,
    /// Input angles in degrees.
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum AxisName {
    X,
    Y,
    Z,
}

impl AxisName {
    fn index(self) -> usize {
        self as usize
    }
}

fn path(a: PathArgs) -> io::Result<ExitCode> {
    if a.untimed && a.method != PathMethod::None {
        return Ok(fail(
            "--untimed needs --method none (interpolation needs times)",
        ));
    }
    if !(2..=100_000).contains(&a.steps) {
        return Ok(fail(format!(
            "--steps must be 2 to 100000, got {}",
            a.steps
        )));
    }
    let opts = ReadOptions {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let mut buf = Vec::new();
    let mut count = 0.0;
    let recs = read_records(a.keyframes.as_ref(), |line, toks| {
        if a.untimed {
            count += 1.0;
            let r = parse_record(a.from, line, toks.into_iter(), opts, &mut buf)?;
            return Ok((count - 1.0, r.quaternion()));
        }
        let t = time(line, toks.first().copied())?;
        let r = parse_record(a.from, line, toks.iter().skip(1).copied(), opts, &mut buf).map_err(
            |mut e| {
                e.field = e.field.map(|(i, n)| (i + 1, n));
                e
            },
        )?;
        Ok((t, r.quaternion()))
    })?;
    let recs = match recs {
        Ok(r) => r,
        Err(bad) => return Ok(report(&bad)),
    };
    if recs.is_empty() {
        return Ok(fail(
            "no records: give the keyframes on stdin or with --keyframes FILE",
        ));
    }
    let (lines, (times, keys)): (Vec<usize>, (Vec<f64>, Vec<UnitQuaternion>)) =
        recs.into_iter().unzip();
    if a.method != PathMethod::None {
        if let Err(e) = crate::records::check_increasing(&lines, &times) {
            return Ok(report(&[e]));
        }
    }
    let curve: Vec<UnitQuaternion> = match a.method {
        PathMethod::None => keys.clone(),
        m => {
            let (t0, t1) = (times[0], times[times.len() - 1]);
            // Weighted, not t0 + (t1 - t0) s: the span overflows for times near +-f64::MAX.
            let at = |k: usize| {
                let s = k as f64 / (a.steps - 1) as f64;
                (t0 * (1.0 - s) + t1 * s).clamp(t0, t1)
            };
            let r = if m == PathMethod::Slerp {
                Slerp::new(&times, &keys).map(|s| (0..a.steps).map(|k| s.rotation(at(k))).collect())
            } else {
                RotationSpline::new(&times, &keys)
                    .map(|s| (0..a.steps).map(|k| s.rotation(at(k))).collect())
            };
            let c: Vec<UnitQuaternion> = match r {
                Ok(c) => c,
                Err(e) => return Ok(fail(format!("keyframes: {e}"))),
            };
            // A curve that is not finite somewhere is not drawn (SVG never gets a NaN).
            if let Some(k) = c
                .iter()
                .position(|q| !q.to_wxyz().iter().all(|x| x.is_finite()))
            {
                return Ok(fail(format!(
                    "the {} through these keyframes is not finite at t = {} (a numerical failure \
                     for this spacing of the keyframes); nothing was drawn",
                    if m == PathMethod::Slerp {
                        "slerp"
                    } else {
                        "spline"
                    },
                    crate::records::num_text(at(k))
                )));
            }
            c
        }
    };
    let view = a.view.view;
    let mut page = Page::new(640.0, 660.0);
    let what = match a.method {
        PathMethod::Spline => format!("C2 spline through {} keyframes", keys.len()),
        PathMethod::Slerp => format!("piecewise slerp through {} keyframes", keys.len()),
        PathMethod::None => format!("a sequence of {} rotations", keys.len()),
    };
    let span = if a.untimed {
        String::new()
    } else {
        format!(", t = {} to {}", num(times[0]), num(times[times.len() - 1]))
    };
    page.header(&[
        format!("Path: {what}{span}"),
        "the traces of the body axes x′ = R(t) x, y′ = R(t) y, z′ = R(t) z on the unit sphere"
            .into(),
    ]);
    let mut s = Scene::new(view, P::new(320.0, 345.0), 230.0, "");
    s.sphere(true);
    let mut axes = a.axes.clone();
    axes.dedup();
    for (n, ax) in axes.iter().enumerate() {
        let i = ax.index();
        let pts: Vec<Vector3> = curve.iter().map(|q| *q * axis_vector(i)).collect();
        s.curve(
            &pts,
            Stroke::solid(AXIS_COLOURS[i], 2.4),
            &format!("trace-{}", AXIS_NAMES[i]),
            true,
        );
        // Which way the trace goes: a head just short of its end, and the axis's name.
        let proj: Vec<P> = pts.iter().map(|&p| s.at(p)).collect();
        let end = proj[proj.len() - 1];
        if let Some(from) = proj.iter().rev().find(|p| end.sub(**p).len() > 12.0) {
            let u = end.sub(*from).scale(1.0 / end.sub(*from).len());
            let g = arrow(
                end.sub(u.scale(19.0)),
                end.sub(u.scale(5.0)),
                Stroke::solid(AXIS_COLOURS[i], 2.4),
                &format!("trace-{}-end", AXIS_NAMES[i]),
            );
            s.push(0.55, g);
        }
        let last = pts[pts.len() - 1];
        s.tag(last, last, &format!("{}′", AXIS_NAMES[i]), AXIS_COLOURS[i]);
        let label_keys = keys.len() <= 16;
        for (k, q) in keys.iter().enumerate() {
            let p = *q * axis_vector(i);
            let front = view.depth(p) >= 0.0;
            let at = s.at(p);
            let mut d = Circle::new()
                .set("id", format!("key-{k}-{}", AXIS_NAMES[i]))
                .set("cx", px(at.x))
                .set("cy", px(at.y))
                .set("r", 4.2)
                .set("stroke", AXIS_COLOURS[i])
                .set("stroke-width", 1.5);
            d = if front {
                d.set("fill", AXIS_COLOURS[i])
            } else {
                d.set("fill", "white")
            };
            s.push(if front { 0.6 } else { -0.4 }, d);
            if n == 0 && (label_keys || k == 0 || k == keys.len() - 1) {
                let tag = if a.untimed {
                    format!("#{}", k + 1)
                } else {
                    format!("t={}", num(times[k]))
                };
                // Inward of the dot: axis names sit outward.
                let v = at.sub(s.centre);
                let off = if v.len() > 4.0 {
                    v.scale(-15.0 / v.len())
                } else {
                    P::new(0.0, -13.0)
                };
                s.label(p, off, &tag, 11.0, INK);
            }
        }
    }
    page.add(s.into_group());
    page.footer(&[
        "dots: the records (keyframes), filled in front of the sphere, hollow behind;  dashed: behind the sphere".into(),
        "the arrowheads show the direction of travel; the times label the first axis's records".into(),
        format!("orthographic projection {}", view.describe()),
    ]);
    write_svg(&page.finish("rot plot path"), &a.output.output)
}

// ---- samples -----------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum SampleMethod {
    /// Uniform random rotations (as `rot sample --method random`), reproducible with --seed.
    Random,
    /// Super-Fibonacci spiral (Alexa 2022).
    SuperFibonacci,
    /// Hopf-fibration grid (Yershova et al. 2010), 72 * 8^level rotations.
    Hopf,
}

/// What of each rotation is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Show {
    /// The image of the body x axis, R x, on the sphere.
    X,
    /// The image of the body y axis.
    Y,
    /// The image of the body z axis.
    Z,
    /// The rotation vector scaled by 1/pi: the axis, at a distance from the centre given by
    /// the angle (the ball of rotations).
    Rotvec,
}

#[derive(Args)]
#[command(after_long_help = "\
Each set is one panel: its points on the sphere (filled in front, hollow behind) and, below, a
histogram of its rotation angles against the uniform (Haar) density (1 - cos t) / pi, so that
coverage is seen at a glance: random clumps and leaves holes, the spiral and the grid do not.

Example:
  rot plot samples --method random,super-fibonacci,hopf --level 1 --show z -o samples.svg")]
struct SamplesArgs {
    /// Sample sets to draw side by side, comma-separated (as `rot sample --method`).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "super-fibonacci"
    )]
    method: Vec<SampleMethod>,
    /// Rotations in the random and super-Fibonacci sets (default: the Hopf grid's size).
    #[arg(long)]
    count: Option<usize>,
    /// Level of the Hopf grid.
    #[arg(long)]
    level: Option<u32>,
    /// Seed of the random set.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Draw rotations read from --file (or stdin) instead, in this representation.
    #[arg(long, value_name = "REPR")]
    from: Option<Repr>,
    /// File of rotations for --from (default: stdin).
    #[arg(long, value_name = "FILE")]
    file: Option<PathBuf>,
    /// Input angles in degrees (with --from).
    #[arg(long)]
    degrees: bool,
    /// What to draw of each rotation.
    #[arg(long, value_enum, default_value_t = Show::Z)]
    show: Show,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
}

/// The most points a panel draws: more is a grey disc, not a picture.
const MAX_POINTS: usize = 20_000;

fn samples(a: SamplesArgs) -> io::Result<ExitCode> {
    let mut sets: Vec<(String, Vec<UnitQuaternion>)> = Vec::new();
    if let Some(from) = a.from {
        let opts = ReadOptions {
            degrees: a.degrees,
            orthonormalize: false,
        };
        let mut buf = Vec::new();
        let recs = match read_records(a.file.as_ref(), |line, toks| {
            parse_record(from, line, toks.into_iter(), opts, &mut buf).map(|r| r.quaternion())
        })? {
            Ok(r) => r,
            Err(bad) => return Ok(report(&bad)),
        };
        let name = match &a.file {
            Some(p) => p.display().to_string(),
            None => "stdin".into(),
        };
        sets.push((name, recs.into_iter().map(|(_, q)| q).collect()));
    } else {
        let mut methods = a.method.clone();
        methods.dedup();
        let hopf = methods.contains(&SampleMethod::Hopf);
        let grid = match (hopf, a.level) {
            (true, Some(l)) if l > 3 => {
                return Ok(fail(format!(
                    "--level {l} is 72 * 8^{l} rotations: too many to draw (level 3 at most)"
                )));
            }
            (true, Some(l)) => match hopf_grid::<f64>(l) {
                Ok(g) => Some(g),
                Err(e) => return Ok(fail(e)),
            },
            (true, None) => return Ok(fail("--method hopf needs --level L (72 * 8^L rotations)")),
            (false, Some(_)) => return Ok(fail("--level is only for --method hopf")),
            (false, None) => None,
        };
        let count = match (a.count, &grid) {
            (Some(n), _) => Some(n),
            (None, Some(g)) => Some(g.len()),
            (None, None) => None,
        };
        for m in methods {
            let set = match m {
                SampleMethod::Hopf => (
                    "Hopf grid, level ".to_string() + &a.level.unwrap_or(0).to_string(),
                    grid.clone().unwrap_or_default(),
                ),
                _ => {
                    let Some(n) = count else {
                        return Ok(fail("give the number of rotations with --count N"));
                    };
                    if n > MAX_POINTS {
                        return Ok(fail(format!(
                            "--count {n}: too many points to draw ({MAX_POINTS} at most)"
                        )));
                    }
                    if m == SampleMethod::Random {
                        let mut rng = rand::rngs::StdRng::seed_from_u64(a.seed);
                        (
                            format!("uniform random, seed {}", a.seed),
                            (0..n).map(|_| UniformRotation.sample(&mut rng)).collect(),
                        )
                    } else {
                        ("super-Fibonacci".to_string(), super_fibonacci(n))
                    }
                }
            };
            sets.push(set);
        }
    }
    if let Some((name, set)) = sets
        .iter()
        .find(|(_, s)| s.is_empty() || s.len() > MAX_POINTS)
    {
        return Ok(fail(format!(
            "{name}: {} rotations; a panel draws 1 to {MAX_POINTS}",
            set.len()
        )));
    }
    let view = a.view.view;
    let pw = 340.0;
    let mut page = Page::new(pw * sets.len() as f64, 600.0);
    let shown = match a.show {
        Show::X => "the image R x of the body x axis of each rotation",
        Show::Y => "the image R y of the body y axis of each rotation",
        Show::Z => "the image R z of the body z axis of each rotation",
        Show::Rotvec => {
            "each rotation's axis n at distance θ/π from the centre (the ball of rotation vectors)"
        }
    };
    page.header(&[
        if sets.len() > 1 {
            "Sample sets compared".to_string()
        } else {
            "Sample set".to_string()
        },
        format!("points: {shown}"),
    ]);
    for (j, (name, set)) in sets.iter().enumerate() {
        samples_panel(&mut page, j, name, set, a.show, view, pw * j as f64, pw);
    }
    page.footer(&[format!(
        "filled: in front;  hollow: behind;  orthographic projection {}",
        view.describe()
    )]);
    write_svg(&page.finish("rot plot samples"), &a.output.output)
}

#[allow(clippy::too_many_arguments)]
fn samples_panel(
    page: &mut Page,
    j: usize,
    name: &str,
    set: &[UnitQuaternion],
    show: Show,
    view: View,
    x0: f64,
    pw: f64,
) {
    let prefix = format!("p{j}-");
    let mut s = Scene::new(view, P::new(x0 + pw / 2.0, 225.0), 135.0, &prefix);
    s.sphere(true);
    let colour = match show {
        Show::X => RED,
        Show::Y => GREEN,
        Show::Z | Show::Rotvec => BLUE,
    };
    let mut front = Group::new()
        .set("fill", colour)
        .set("stroke", "white")
        .set("stroke-width", 0.4);
    let mut behind = Group::new()
        .set("fill", "white")
        .set("stroke", colour)
        .set("stroke-width", 0.8)
        .set("stroke-opacity", 0.55);
    let r = if set.len() > 3000 { 1.4 } else { 2.2 };
    for (i, q) in set.iter().enumerate() {
        let p = match show {
            Show::X | Show::Y | Show::Z => *q * axis_vector(show as usize),
            Show::Rotvec => {
                let aa = AxisAngle::from_quaternion(*q);
                aa.axis().map_or(Vector3::ZERO, Vector3::from) * (aa.angle() / PI)
            }
        };
        let at = s.at(p);
        let c = Circle::new()
            .set("id", format!("{prefix}pt{i}"))
            .set("cx", px(at.x))
            .set("cy", px(at.y))
            .set("r", r);
        if view.depth(p) >= 0.0 {
            front = front.add(c);
        } else {
            behind = behind.add(c);
        }
    }
    s.push(-1.0, behind);
    s.push(1.0, front);
    page.add(s.into_group());
    let mut sub = format!("N = {}", set.len());
    if (2..=5000).contains(&set.len()) {
        if let Ok(d) = min_separation(set) {
            sub += &format!(", closest pair {}", deg(d));
        }
    }
    page.add(
        text(P::new(x0 + pw / 2.0, 70.0), name, 14.0, INK)
            .set("text-anchor", "middle")
            .set("font-weight", "bold"),
    );
    page.add(text(P::new(x0 + pw / 2.0, 86.0), &sub, 11.5, "#444444").set("text-anchor", "middle"));
    angle_histogram(page, &prefix, set, x0 + 30.0, 395.0, pw - 60.0, 120.0);
}

/// Bars: the observed share of rotation angles per 10° bin; line: the uniform (Haar) share.
fn angle_histogram(
    page: &mut Page,
    prefix: &str,
    set: &[UnitQuaternion],
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
) {
    const BINS: usize = 18;
    let mut counts = [0usize; BINS];
    for q in set {
        let t = q.angle();
        counts[((t / PI * BINS as f64) as usize).min(BINS - 1)] += 1;
    }
    let n = set.len() as f64;
    let share = |k: usize| {
        let (a, b) = (
            PI * k as f64 / BINS as f64,
            PI * (k + 1) as f64 / BINS as f64,
        );
        (b - a - (b.sin() - a.sin())) / PI
    };
    let top = (0..BINS)
        .map(|k| (counts[k] as f64 / n).max(share(k)))
        .fold(0.0, f64::max)
        * 1.1;
    let bw = w / BINS as f64;
    let y = |v: f64| y0 + h - h * v / top;
    let mut bars = Group::new()
        .set("id", format!("{prefix}hist"))
        .set("fill", "#9ab8d8");
    for (k, &c) in counts.iter().enumerate() {
        let v = c as f64 / n;
        bars = bars.add(
            Rectangle::new()
                .set("x", px(x0 + bw * k as f64 + 0.5))
                .set("y", px(y(v)))
                .set("width", px(bw - 1.0))
                .set("height", px(h * v / top)),
        );
    }
    page.add(bars);
    let mut expected = Vec::new();
    for k in 0..BINS {
        expected.push(P::new(x0 + bw * k as f64, y(share(k))));
        expected.push(P::new(x0 + bw * (k + 1) as f64, y(share(k))));
    }
    page.add(polyline(&expected, Stroke::solid(INK, 1.3)).set("id", format!("{prefix}haar")));
    page.add(line(
        P::new(x0, y0 + h),
        P::new(x0 + w, y0 + h),
        Stroke::solid(GREY, 1.0),
    ));
    for (k, t) in ["0°", "90°", "180°"].iter().enumerate() {
        page.add(
            text(
                P::new(x0 + w * k as f64 / 2.0, y0 + h + 14.0),
                t,
                10.5,
                "#555555",
            )
            .set("text-anchor", "middle"),
        );
    }
    page.add(
        text(
            P::new(x0 + w / 2.0, y0 - 8.0),
            "rotation angles: bars observed, line uniform (Haar)",
            10.5,
            "#555555",
        )
        .set("text-anchor", "middle"),
    );
}

// ---- planar ------------------------------------------------------------------------------

/// The planar forms, as `rot planar` names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum PlanarForm {
    /// dx dy theta: rotate about the origin by theta, then translate.
    Pose,
    /// cx cy angle: rotate by angle about the center (cx, cy).
    Pole,
    /// dx dy: a pure translation.
    Translation,
    /// The homogeneous matrix, 9 numbers row-major.
    Matrix,
    /// vx vy omega: exponential coordinates.
    Twist,
}

impl PlanarForm {
    fn fields(self) -> &'static [&'static str] {
        match self {
            PlanarForm::Pose => &["dx", "dy", "theta"],
            PlanarForm::Pole => &["cx", "cy", "angle"],
            PlanarForm::Translation => &["dx", "dy"],
            PlanarForm::Matrix => &[
                "m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33",
            ],
            PlanarForm::Twist => &["vx", "vy", "omega"],
        }
    }
    fn name(self) -> &'static str {
        match self {
            PlanarForm::Pose => "pose",
            PlanarForm::Pole => "pole",
            PlanarForm::Translation => "translation",
            PlanarForm::Matrix => "matrix",
            PlanarForm::Twist => "twist",
        }
    }
}

#[derive(Args)]
#[command(after_long_help = "\
A displacement rotates about the origin by theta, then translates: p' = R(theta) p + (dx, dy).
Every displacement that rotates is a rotation about one fixed point, the pole; a pure
translation has none. The shape (--shape FILE: one point `x y` per line, at least 3) is drawn
before (grey) and after (blue); the default is a small house with its door on the right.

Example:
  rot plot planar --from pose --degrees 2 -2 60 -o planar.svg")]
struct PlanarArgs {
    /// Form of the displacement.
    #[arg(long, value_enum, default_value_t = PlanarForm::Pose)]
    from: PlanarForm,
    /// Angles in degrees.
    #[arg(long)]
    degrees: bool,
    /// File of the shape's vertices.
    #[arg(long, value_name = "FILE")]
    shape: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArg,
    /// The displacement's numbers; without them, one record is read from stdin.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

struct FormName(&'static str);
impl std::fmt::Display for FormName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

fn read_planar(
    form: PlanarForm,
    degrees: bool,
    line: usize,
    toks: Vec<&str>,
    buf: &mut Vec<f64>,
) -> Result<Displacement2, RecordError> {
    let fields = form.fields();
    read_numbers(&FormName(form.name()), fields, line, toks.into_iter(), buf)?;
    let x = &buf[..];
    let d = |a: f64| if degrees { a.to_radians() } else { a };
    let r = match form {
        PlanarForm::Pose => Displacement2::from_pose(x[0], x[1], d(x[2])),
        PlanarForm::Pole => Displacement2::from_rotation_about(Vector2::new(x[0], x[1]), d(x[2])),
        PlanarForm::Translation => Ok(Displacement2::from_translation(Vector2::new(x[0], x[1]))),
        PlanarForm::Matrix => Displacement2::from_homogeneous_with_tolerance(
            [[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]],
            MATRIX_TOLERANCE,
        ),
        PlanarForm::Twist => Ok(Displacement2::exp(Twist2::new(x[0], x[1], d(x[2])))),
    };
    r.map_err(|e| record_error(line, fields, None, e.to_string()))
}

/// The default shape: a house, its door on the right so that a turn shows.
const HOUSE: [(f64, f64); 9] = [
    (0.0, 0.0),
    (1.2, 0.0),
    (1.2, 0.5),
    (1.45, 0.5),
    (1.45, 0.0),
    (2.0, 0.0),
    (2.0, 1.2),
    (1.0, 2.0),
    (0.0, 1.2),
];

fn planar(a: PlanarArgs) -> io::Result<ExitCode> {
    let mut buf = Vec::new();
    let d = match one_record(&a.numbers, "displacement", |line, toks| {
        read_planar(a.from, a.degrees, line, toks, &mut buf)
    })? {
        Ok(d) => d,
        Err(bad) => return Ok(report(&bad)),
    };
    let shape: Vec<Vector2> = match &a.shape {
        None => HOUSE.iter().map(|&(x, y)| Vector2::new(x, y)).collect(),
        Some(p) => {
            let mut buf = Vec::new();
            match read_records(Some(p), |line, toks| {
                read_numbers(
                    &FormName("a point"),
                    &["x", "y"],
                    line,
                    toks.into_iter(),
                    &mut buf,
                )?;
                Ok(Vector2::new(buf[0], buf[1]))
            })? {
                Ok(v) if v.len() >= 3 => v.into_iter().map(|(_, p)| p).collect(),
                Ok(v) => {
                    return Ok(fail(format!(
                        "{}: a shape needs at least 3 points, got {}",
                        p.display(),
                        v.len()
                    )));
                }
                Err(bad) => return Ok(report(&bad)),
            }
        }
    };
    let after: Vec<Vector2> = shape.iter().map(|&p| d.transform_point(p)).collect();
    let pole = d.to_pole();
    // The picture's extent: the shapes, the origin and a pole that is near them.
    let mut lo: Vector2 = Vector2::new(0.0, 0.0);
    let mut hi = lo;
    for p in shape.iter().chain(&after) {
        lo = Vector2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Vector2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let size = (hi - lo).norm();
    if !size.is_finite() || size > 1e12 {
        return Ok(fail(
            "the shape and its image are too far apart or too large to draw (more than 1e12)",
        ));
    }
    let size = size.max(1e-12);
    let mid = (lo + hi) * 0.5;
    let near_pole = match pole {
        Ok(Pole::Rotation { center, .. }) if (center - mid).norm() <= 2.5 * size => Some(center),
        _ => None,
    };
    if let Some(c) = near_pole {
        lo = Vector2::new(lo.x.min(c.x), lo.y.min(c.y));
        hi = Vector2::new(hi.x.max(c.x), hi.y.max(c.y));
    }
    let (w, h) = (660.0, 600.0);
    let (bx0, by0, bw, bh) = (50.0, 96.0, w - 100.0, h - 96.0 - 80.0);
    let ext = (hi - lo) * 1.12;
    let scale = (bw / ext.x.max(1e-300))
        .min(bh / ext.y.max(1e-300))
        .min(1e6 / size);
    let centre = (lo + hi) * 0.5;
    let map = |p: Vector2| {
        P::new(
            bx0 + bw / 2.0 + scale * (p.x - centre.x),
            by0 + bh / 2.0 - scale * (p.y - centre.y),
        )
    };
    let mut page = Page::new(w, h);
    let [dx, dy, th] = d.to_pose();
    let mut head = vec![format!(
        "Planar displacement (dx, dy, θ) = ({}, {}, {})",
        num(dx),
        num(dy),
        deg(th)
    )];
    let first = format!(
        "rotate {} about the origin, then shift by ({}, {})",
        deg(th),
        num(dx),
        num(dy)
    );
    head.push(first);
    head.push(match pole {
        Ok(Pole::Rotation { center, angle }) => format!(
            "= rotate {} about the pole ({}, {}), the one point that stays",
            deg(angle),
            num(center.x),
            num(center.y)
        ),
        Ok(Pole::Translation(_)) => {
            "= a pure translation: no point stays, so there is no pole".into()
        }
        Err(ref e) => format!("no pole in range: {e}"),
    });
    page.header(&head);
    planar_grid(&mut page, lo, hi, scale, &map, (bx0, by0, bw, bh));
    let before_px: Vec<P> = shape.iter().map(|&p| map(p)).collect();
    let after_px: Vec<P> = after.iter().map(|&p| map(p)).collect();
    page.add(
        polygon(
            &before_px,
            "#9a9a9a",
            0.22,
            Stroke::solid("#777777", 1.5).dashed("5 3"),
        )
        .set("id", "before"),
    );
    page.add(polygon(&after_px, BLUE, 0.25, Stroke::solid(BLUE, 2.0)).set("id", "after"));
    page.add(dot(before_px[0], 3.5, "#777777").set("id", "before-first"));
    page.add(dot(after_px[0], 3.5, BLUE).set("id", "after-first"));
    let centroid = |v: &[P]| {
        v.iter()
            .fold(P::new(0.0, 0.0), |s, p| s.add(*p))
            .scale(1.0 / v.len() as f64)
    };
    page.add(label(centroid(&before_px), "before", 12.0, "#555555"));
    page.add(label(centroid(&after_px), "after", 12.0, BLUE).set("font-weight", "bold"));
    match (pole, near_pole) {
        (Ok(Pole::Rotation { angle, .. }), Some(c)) => {
            // Each of two vertices travels on a circle about the pole.
            let far = (0..shape.len())
                .max_by(|&i, &j| {
                    (shape[i] - shape[0])
                        .norm()
                        .total_cmp(&(shape[j] - shape[0]).norm())
                })
                .unwrap_or(0);
            let mut picks = vec![0];
            if far != 0 {
                picks.push(far);
            }
            for &i in &picks {
                let r0 = shape[i] - c;
                let pts: Vec<P> = (0..=64)
                    .map(|k| {
                        let t = angle * k as f64 / 64.0;
                        let (s, co) = t.sin_cos();
                        map(c + Vector2::new(co * r0.x - s * r0.y, s * r0.x + co * r0.y))
                    })
                    .collect();
                page.add(
                    polyline(&pts, Stroke::solid(PURPLE, 1.4).dashed("2 3"))
                        .set("id", format!("swing-{i}")),
                );
                let n = pts.len() - 1;
                if let Some(from) = pts.iter().rev().find(|p| pts[n].sub(**p).len() > 6.0) {
                    let u = pts[n].sub(*from).scale(1.0 / pts[n].sub(*from).len());
                    page.add(arrow(
                        pts[n].sub(u.scale(9.0)),
                        pts[n],
                        Stroke::solid(PURPLE, 1.4),
                        &format!("swing-{i}-end"),
                    ));
                }
                page.add(line(
                    map(c),
                    map(shape[i]),
                    Stroke::solid(PURPLE, 0.9).dashed("4 3").faded(0.7),
                ));
                page.add(line(
                    map(c),
                    map(after[i]),
                    Stroke::solid(PURPLE, 0.9).dashed("4 3").faded(0.7),
                ));
            }
            let pc = map(c);
            page.add(
                Group::new()
                    .add(
                        Circle::new()
                            .set("id", "pole")
                            .set("cx", px(pc.x))
                            .set("cy", px(pc.y))
                            .set("r", 6)
                            .set("fill", "white")
                            .set("stroke", RED)
                            .set("stroke-width", 2),
                    )
                    .add(line(
                        pc.add(P::new(-4.0, 0.0)),
                        pc.add(P::new(4.0, 0.0)),
                        Stroke::solid(RED, 1.5),
                    ))
                    .add(line(
                        pc.add(P::new(0.0, -4.0)),
                        pc.add(P::new(0.0, 4.0)),
                        Stroke::solid(RED, 1.5),
                    )),
            );
            page.add(halo(
                text(
                    pc.add(P::new(10.0, 18.0)),
                    &format!("pole ({}, {})", num(c.x), num(c.y)),
                    12.5,
                    RED,
                )
                .set("font-weight", "bold"),
            ));
            page.add(halo(text(
                pc.add(P::new(10.0, 33.0)),
                &format!("turn {}", deg(angle)),
                12.0,
                PURPLE,
            )));
        }
        (Ok(Pole::Translation(t)), _) => {
            for (i, (&p, &q)) in before_px.iter().zip(&after_px).enumerate() {
                if i % 2 == 0 || shape.len() <= 4 {
                    page.add(arrow(
                        p,
                        q,
                        Stroke::solid(PURPLE, 1.2).dashed("3 3"),
                        &format!("shift-{i}"),
                    ));
                }
            }
            let at = centroid(&before_px).add(centroid(&after_px)).scale(0.5);
            page.add(text(
                at.add(P::new(8.0, -10.0)),
                &format!("translation ({}, {}): no pole", num(t.x), num(t.y)),
                12.0,
                PURPLE,
            ));
        }
        (pole, _) => {
            // A pole far away (a small turn with a long shift): point toward it.
            let from = map(mid);
            let to_txt = match pole {
                Ok(Pole::Rotation { center, .. }) => {
                    let dir = center - mid;
                    let u = P::new(dir.x, -dir.y).scale(1.0 / dir.norm());
                    page.add(arrow(
                        from,
                        from.add(u.scale(0.38 * bw.min(bh))),
                        Stroke::solid(RED, 1.6).dashed("5 3"),
                        "pole-direction",
                    ));
                    format!(
                        "pole at ({}, {}), off the picture",
                        num(center.x),
                        num(center.y)
                    )
                }
                _ => "the pole lies beyond the largest floating-point number".to_string(),
            };
            page.add(text(P::new(bx0, by0 + bh + 22.0), &to_txt, 12.0, RED));
        }
    }
    page.footer(&[
        "grey dashed: before;  blue: after (the dot marks the first vertex);  purple: how vertices move".into(),
        "p′ = R(θ) p + t;  the pole c solves (I − R) c = t".into(),
    ]);
    write_svg(&page.finish("rot plot planar"), &a.output.output)
}

/// A light grid with the x and y axes, at a round spacing.
fn planar_grid(
    page: &mut Page,
    lo: Vector2,
    hi: Vector2,
    scale: f64,
    map: &dyn Fn(Vector2) -> P,
    frame: (f64, f64, f64, f64),
) {
    let (bx0, by0, bw, bh) = frame;
    let span = bw.max(bh) / scale;
    let raw = span / 10.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let (cx, cy) = ((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0);
    let (wx, wy) = (bw / scale / 2.0, bh / scale / 2.0);
    let mut g = Group::new().set("id", "grid");
    let thin = Stroke::solid("#e3e6ea", 1.0);
    let mut x = ((cx - wx) / step).ceil() * step;
    let mut lines = 0;
    while x <= cx + wx && lines < 200 {
        lines += 1;
        let strong = x.abs() < step * 1e-9;
        let s = if strong {
            Stroke::solid("#9aa3ad", 1.2)
        } else {
            thin
        };
        g = g.add(line(
            map(Vector2::new(x, cy - wy)),
            map(Vector2::new(x, cy + wy)),
            s,
        ));
        if !strong {
            g = g.add(
                text(
                    map(Vector2::new(x, 0.0)).add(P::new(0.0, 13.0)),
                    &num(x),
                    9.5,
                    "#8a929c",
                )
                .set("text-anchor", "middle"),
            );
        }
        x += step;
    }
    let mut y = ((cy - wy) / step).ceil() * step;
    while y <= cy + wy && lines < 400 {
        lines += 1;
        let strong = y.abs() < step * 1e-9;
        let s = if strong {
            Stroke::solid("#9aa3ad", 1.2)
        } else {
            thin
        };
        g = g.add(line(
            map(Vector2::new(cx - wx, y)),
            map(Vector2::new(cx + wx, y)),
            s,
        ));
        if !strong {
            g = g.add(
                text(
                    map(Vector2::new(0.0, y)).add(P::new(-4.0, 3.5)),
                    &num(y),
                    9.5,
                    "#8a929c",
                )
                .set("text-anchor", "end"),
            );
        }
        y += step;
    }
    let o = map(Vector2::new(0.0, 0.0));
    if o.x >= bx0 && o.x <= bx0 + bw && o.y >= by0 && o.y <= by0 + bh {
        g = g.add(text(o.add(P::new(-6.0, 13.0)), "0", 9.5, "#8a929c"));
    }
    page.add(g);
}

fn report(bad: &[RecordError]) -> ExitCode {
    crate::records::report(bad, "input", "no picture was written")
}

#[cfg(test)]
mod tests {
    use super::*;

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
