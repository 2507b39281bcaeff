//! Drawing primitives shared by the picture kinds: labels, 2D strokes and shapes, the page,
//! and the 3D scene (orthographic projection onto the page).

use super::*;
use rotkit::{UnitQuaternion, UnitVector3, Vector3};
use std::f64::consts::PI;
use svg::Document;
use svg::node::Node;
use svg::node::element::path::Data;
use svg::node::element::{Circle, Group, Line, Path, Rectangle, Text, Title};

// ---- numbers in labels -------------------------------------------------------------------

/// A number for a label: at most 3 decimals, no trailing zeros, never "-0".
pub(super) fn num(x: f64) -> String {
    trim(format!("{:.3}", x + 0.0))
}

/// An angle for a label, in degrees with at most one decimal.
pub(super) fn deg(a: f64) -> String {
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

pub(super) fn trim(s: String) -> String {
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

pub(super) fn vec_label(v: Vector3) -> String {
    format!("({}, {}, {})", num(v.x), num(v.y), num(v.z))
}

/// A page coordinate, rounded to 0.01 px so files stay small and diff well.
pub(super) fn px(x: f64) -> f64 {
    (x * 100.0).round() / 100.0 + 0.0
}

// ---- 2D drawing --------------------------------------------------------------------------

/// A point on the page (SVG coordinates: y grows downward).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct P {
    pub(super) x: f64,
    pub(super) y: f64,
}

impl P {
    pub(super) fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }
    pub(super) fn add(self, o: P) -> P {
        P::new(self.x + o.x, self.y + o.y)
    }
    pub(super) fn sub(self, o: P) -> P {
        P::new(self.x - o.x, self.y - o.y)
    }
    pub(super) fn scale(self, s: f64) -> P {
        P::new(self.x * s, self.y * s)
    }
    pub(super) fn len(self) -> f64 {
        self.x.hypot(self.y)
    }
    pub(super) fn tuple(self) -> (f32, f32) {
        (px(self.x) as f32, px(self.y) as f32)
    }
}

pub(super) const RED: &str = "#d62728";
pub(super) const GREEN: &str = "#2ca02c";
pub(super) const BLUE: &str = "#1f77b4";
pub(super) const PURPLE: &str = "#7b3fa0";
pub(super) const GREY: &str = "#888888";
pub(super) const INK: &str = "#222222";
pub(super) const AXIS_COLOURS: [&str; 3] = [RED, GREEN, BLUE];
pub(super) const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];
pub(super) const PRIMES: [&str; 4] = ["", "′", "″", "‴"];

/// How a line is stroked.
#[derive(Clone, Copy)]
pub(super) struct Stroke {
    pub(super) colour: &'static str,
    pub(super) width: f64,
    pub(super) dash: Option<&'static str>,
    pub(super) opacity: f64,
}

impl Stroke {
    pub(super) fn solid(colour: &'static str, width: f64) -> Self {
        Self {
            colour,
            width,
            dash: None,
            opacity: 1.0,
        }
    }
    pub(super) fn dashed(self, dash: &'static str) -> Self {
        Self {
            dash: Some(dash),
            ..self
        }
    }
    pub(super) fn faded(self, opacity: f64) -> Self {
        Self { opacity, ..self }
    }
    pub(super) fn apply(self, path: Path) -> Path {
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

pub(super) fn polyline(points: &[P], stroke: Stroke) -> Path {
    let mut d = Data::new().move_to(points[0].tuple());
    for p in &points[1..] {
        d = d.line_to(p.tuple());
    }
    stroke.apply(Path::new().set("d", d))
}

pub(super) fn polygon(points: &[P], fill: &str, fill_opacity: f64, stroke: Stroke) -> Path {
    let mut d = Data::new().move_to(points[0].tuple());
    for p in &points[1..] {
        d = d.line_to(p.tuple());
    }
    stroke
        .apply(Path::new().set("d", d.close()))
        .set("fill", fill)
        .set("fill-opacity", fill_opacity)
}

pub(super) fn line(a: P, b: P, stroke: Stroke) -> Line {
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

pub(super) fn dot(c: P, r: f64, fill: &str) -> Circle {
    Circle::new()
        .set("cx", px(c.x))
        .set("cy", px(c.y))
        .set("r", r)
        .set("fill", fill)
}

pub(super) fn text(at: P, s: &str, size: f64, colour: &str) -> Text {
    Text::new(s)
        .set("x", px(at.x))
        .set("y", px(at.y))
        .set("font-size", size)
        .set("fill", colour)
}

/// Centred text (labels at arrow tips).
pub(super) fn label(at: P, s: &str, size: f64, colour: &str) -> Text {
    halo(
        text(at, s, size, colour)
            .set("text-anchor", "middle")
            .set("dominant-baseline", "central"),
    )
}

/// A white halo keeps a label legible over lines.
pub(super) fn halo(t: Text) -> Text {
    t.set("stroke", "white")
        .set("stroke-width", 3)
        .set("stroke-linejoin", "round")
        .set("paint-order", "stroke")
}

/// An arrow from `a` to `b` whose head's first vertex is exactly `b`. Shaft id `id`, head
/// `id-head`. An arrow too short to show a direction becomes a dot.
pub(super) fn arrow(a: P, b: P, stroke: Stroke, id: &str) -> Group {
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
pub(super) struct Page {
    pub(super) width: f64,
    pub(super) height: f64,
    pub(super) nodes: Vec<Box<dyn Node>>,
}

impl Page {
    pub(super) fn new(width: f64, height: f64) -> Self {
        Self {
            width,
            height,
            nodes: Vec::new(),
        }
    }
    pub(super) fn add(&mut self, n: impl Into<Box<dyn Node>>) {
        self.nodes.push(n.into());
    }
    /// Header lines: the first bold.
    pub(super) fn header(&mut self, lines: &[String]) {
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
    pub(super) fn footer(&mut self, lines: &[String]) {
        let n = lines.len();
        for (i, l) in lines.iter().enumerate() {
            let y = self.height - 12.0 - 16.0 * (n - 1 - i) as f64;
            self.add(text(P::new(16.0, y), l, 11.5, "#555555"));
        }
    }
    pub(super) fn finish(self, title: &str) -> Document {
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
pub(super) struct Scene {
    pub(super) view: View,
    pub(super) centre: P,
    pub(super) scale: f64,
    pub(super) prefix: String,
    pub(super) back: Vec<Box<dyn Node>>,
    pub(super) items: Vec<(f64, Box<dyn Node>)>,
    pub(super) labels: Vec<Box<dyn Node>>,
}

impl Scene {
    pub(super) fn new(view: View, centre: P, scale: f64, prefix: &str) -> Self {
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

    pub(super) fn id(&self, name: &str) -> String {
        format!("{}{name}", self.prefix)
    }

    /// Where a point of space is drawn.
    pub(super) fn at(&self, p: Vector3) -> P {
        P::new(
            self.centre.x + self.scale * p.dot(self.view.right),
            self.centre.y - self.scale * p.dot(self.view.up),
        )
    }

    pub(super) fn push(&mut self, depth: f64, n: impl Into<Box<dyn Node>>) {
        self.items.push((depth, n.into()));
    }

    /// The unit sphere's outline (id `sphere`) and, optionally, its equator and two meridians.
    pub(super) fn sphere(&mut self, grid: bool) {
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
    pub(super) fn split_hidden(&self, pts: &[Vector3]) -> Vec<(bool, Vec<P>)> {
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
    pub(super) fn arrow(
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
    pub(super) fn curve(&mut self, pts: &[Vector3], stroke: Stroke, name: &str, on_sphere: bool) {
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
    pub(super) fn turn_arc(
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
    pub(super) fn tag(&mut self, at: Vector3, dir: Vector3, s: &str, colour: &str) {
        let v = self.at(dir).sub(self.centre);
        let off = if v.len() > 4.0 {
            v.scale(13.0 / v.len())
        } else {
            P::new(9.0, -9.0)
        };
        let t = label(self.at(at).add(off), s, 14.0, colour).set("font-weight", "bold");
        self.labels.push(t.into());
    }

    pub(super) fn label(&mut self, at: Vector3, off: P, s: &str, size: f64, colour: &str) {
        let t = label(self.at(at).add(off), s, size, colour);
        self.labels.push(t.into());
    }

    pub(super) fn into_group(mut self) -> Group {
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

pub(super) fn axis_vector(i: usize) -> Vector3 {
    [Vector3::X, Vector3::Y, Vector3::Z][i]
}

/// A frame (the images of x, y, z) as arrows from the origin, labelled `x<primes>`.
pub(super) fn frame(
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

/// The coordinate axis most nearly perpendicular to `n`.
pub(super) fn least_aligned(n: Vector3) -> Vector3 {
    let a = [n.x.abs(), n.y.abs(), n.z.abs()];
    let i = (0..3).min_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap_or(0);
    axis_vector(i)
}
