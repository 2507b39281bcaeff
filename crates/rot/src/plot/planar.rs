//! `rot plot planar`: a planar displacement, a shape before and after, with the pole.

use super::draw::*;
use super::*;
use crate::records::{RecordError, fail, read_numbers, read_records, record_error};
use crate::repr::MATRIX_TOLERANCE;
use clap::{Args, ValueEnum};
use rotkit::{Displacement2, Pole, Twist2, Vector2};
use std::io::{self};
use std::path::PathBuf;
use std::process::ExitCode;
use svg::node::element::{Circle, Group};

// ---- planar ------------------------------------------------------------------------------

/// The planar forms, as `rot planar` names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum PlanarForm {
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
pub(super) struct PlanarArgs {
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

pub(super) struct FormName(&'static str);
impl std::fmt::Display for FormName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

pub(super) fn read_planar(
    form: PlanarForm,
    degrees: bool,
    line: usize,
    toks: Vec<&str>,
    buf: &mut Vec<f64>,
) -> Result<Displacement2, RecordError> {
    let fields = form.fields();
    read_numbers(&FormName(form.name()), fields, line, toks.into_iter(), buf)?;
    let x = &buf[..];
    // Degrees reduced exactly, as in `rot planar` (a quarter turn is exact).
    let r = match form {
        PlanarForm::Pose if degrees => Displacement2::from_pose_degrees(x[0], x[1], x[2]),
        PlanarForm::Pose => Displacement2::from_pose(x[0], x[1], x[2]),
        PlanarForm::Pole if degrees => {
            Displacement2::from_rotation_about_degrees(Vector2::new(x[0], x[1]), x[2])
        }
        PlanarForm::Pole => Displacement2::from_rotation_about(Vector2::new(x[0], x[1]), x[2]),
        PlanarForm::Translation => Ok(Displacement2::from_translation(Vector2::new(x[0], x[1]))),
        PlanarForm::Matrix => Displacement2::from_homogeneous_with_tolerance(
            [[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]],
            MATRIX_TOLERANCE,
        ),
        PlanarForm::Twist if degrees => Ok(Displacement2::exp_degrees(x[0], x[1], x[2])),
        PlanarForm::Twist => Ok(Displacement2::exp(Twist2::new(x[0], x[1], x[2]))),
    };
    r.map_err(|e| record_error(line, fields, None, e.to_string()))
}

/// The default shape: a house, its door on the right so that a turn shows.
pub(super) const HOUSE: [(f64, f64); 9] = [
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

pub(super) fn planar(a: PlanarArgs) -> io::Result<ExitCode> {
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
pub(super) fn planar_grid(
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
