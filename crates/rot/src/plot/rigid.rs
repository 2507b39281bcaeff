//! `rot plot rigid`: a spatial displacement: the frame before and after, the screw axis and the
//! helix its origin travels on (the screw motion `exp(s log D)`, s from 0 to 1).

use super::draw::*;
use super::*;
use crate::rigid::{RigidRepr, read_record};
use clap::Args;
use rotkit::{Displacement3, Screw, UnitQuaternion, UnitVector3, Vector3};
use std::io::{self};
use std::process::ExitCode;

#[derive(Args)]
#[command(after_long_help = "\
A displacement rotates about the origin by R, then translates by t: p' = R p + t (the forms and
their numbers as in `rot rigid --help`). By Chasles's theorem it is a screw motion: a rotation
by an angle about an axis (direction u, through the point p nearest the origin) with a slide d
along it. The picture shows the frame before (grey, at the origin) and after (coloured, at t),
the screw axis (purple), the helix the origin travels on along the screw motion exp(s log D),
s from 0 to 1 (orange), and the frame a quarter, half and three quarters of the way (faded).
Frame axes are 1 long (0.35 |t| when that is longer). A pure translation has no axis: its path
is a straight line. An axis far from everything else (a tiny angle) is named, not drawn.

Example:
  rot plot rigid --from screw --degrees 0 0 1 1 0 0 120 1.5 -o rigid.svg")]
pub(super) struct RigidArgs {
    /// Form of the displacement (as `rot rigid convert --from`).
    #[arg(long, value_name = "REPR", default_value = "pose")]
    from: RigidRepr,
    /// Angles in degrees (the twist's wx wy wz, the screw's angle).
    #[arg(long)]
    degrees: bool,
    /// Accept a matrix whose rotation block is any matrix with positive determinant.
    #[arg(long)]
    orthonormalize: bool,
    #[command(flatten)]
    view: ViewArg,
    #[command(flatten)]
    output: OutputArg,
    /// The displacement's numbers; without them, one record is read from stdin.
    #[arg(value_name = "NUMBERS", allow_negative_numbers = true)]
    numbers: Vec<String>,
}

const ORANGE: &str = "#e07b00";

pub(super) fn rigid(a: RigidArgs) -> io::Result<ExitCode> {
    let mut buf = Vec::new();
    let d = match one_record(&a.numbers, "displacement", |line, toks| {
        read_record(
            a.from,
            a.degrees,
            a.orthonormalize,
            line,
            toks.into_iter(),
            &mut buf,
        )
    })? {
        Ok(d) => d,
        Err(bad) => return Ok(report(&bad)),
    };
    let view = a.view.view;
    let (q, t) = (d.rotation(), d.translation());
    let len = (0.35 * t.norm()).max(1.0);
    // The origin's path along the screw motion; it ends exactly at t.
    const STEPS: usize = 96;
    let xi = d.log();
    let mut helix: Vec<Vector3> = (0..=STEPS)
        .map(|k| Displacement3::exp(xi * (k as f64 / STEPS as f64)).translation())
        .collect();
    helix[STEPS] = t;
    let screw = d.to_screw();

    // The extent: both frames and the path, and the axis point when it is near them.
    let mut pts: Vec<Vector3> = vec![Vector3::ZERO, t];
    for i in 0..3 {
        pts.push(axis_vector(i) * len);
        pts.push(t + (q * axis_vector(i)) * len);
    }
    pts.extend(&helix);
    let bounds = |pts: &[Vector3]| {
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for p in pts {
            let c = [p.dot(view.right), p.dot(view.up)];
            for k in 0..2 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        (lo, hi)
    };
    let size = pts.iter().map(|p| p.norm()).fold(0.0, f64::max);
    if !size.is_finite() || size > 1e12 {
        return Ok(fail(
            "the displacement is too large to draw (its translation is beyond 1e12)",
        ));
    }
    let near_axis = match screw {
        Ok(Screw::Rotation {
            axis, point, angle, ..
        }) if point.norm() <= 2.0 * size => Some((axis.into_inner(), point, angle)),
        _ => None,
    };
    // The axis spans the picture's other points along it, a little beyond.
    let axis_ends = near_axis.map(|(u, p, _)| {
        let along = |x: &Vector3| (*x - p).dot(u);
        let a = pts.iter().map(along).fold(0.0, f64::min) - 0.15 * size;
        let b = pts.iter().map(along).fold(0.0, f64::max) + 0.15 * size;
        (p + u * a, p + u * b)
    });
    if let Some((e0, e1)) = axis_ends {
        pts.extend([e0, e1]);
    }
    let (lo, hi) = bounds(&pts);
    let (w, h) = (680.0, 680.0);
    let (bx0, by0, bw, bh) = (40.0, 100.0, w - 80.0, h - 100.0 - 80.0);
    let ext = [(hi[0] - lo[0]) * 1.15, (hi[1] - lo[1]) * 1.15];
    let scale = (bw / ext[0].max(1e-300)).min(bh / ext[1].max(1e-300));
    let mid = [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5];
    let centre = P::new(
        bx0 + bw / 2.0 - scale * mid[0],
        by0 + bh / 2.0 + scale * mid[1],
    );
    let mut s = Scene::new(view, centre, scale, "");

    let mut page = Page::new(w, h);
    let pose = d.to_pose_wxyz();
    let mut head = vec![match screw {
        Ok(Screw::Rotation {
            axis,
            angle,
            translation,
            ..
        }) => format!(
            "Screw: rotate {} about u = {}, slide {}",
            deg(angle),
            vec_label(axis.into_inner()),
            num(translation)
        ),
        Ok(Screw::Translation(v)) if v == Vector3::ZERO => {
            "The identity: nothing moves".to_string()
        }
        Ok(Screw::Translation(v)) => format!(
            "A pure translation by {}: no screw axis (no rotation)",
            vec_label(v)
        ),
        Err(_) => format!(
            "A turn by {} with a translation by {}: its screw axis is out of range",
            deg(d.angle()),
            vec_label(t)
        ),
    }];
    head.push(format!(
        "pose (w, x, y, z; tx, ty, tz) = ({}, {}, {}, {}; {}, {}, {});   p′ = R p + t",
        num(pose[0]),
        num(pose[1]),
        num(pose[2]),
        num(pose[3]),
        num(pose[4]),
        num(pose[5]),
        num(pose[6])
    ));
    head.push(match (screw, near_axis) {
        (Ok(Screw::Rotation { point, .. }), Some(_)) => format!(
            "the axis passes through p = {}, its point nearest the origin",
            vec_label(point)
        ),
        (Ok(Screw::Rotation { point, .. }), None) => format!(
            "the axis is far away (its nearest point to the origin is {} from it): not drawn",
            // Each component finite, the length may not be (1.3e308 twice).
            if point.norm().is_finite() {
                num(point.norm())
            } else {
                "more than 1.8e308".to_string()
            }
        ),
        (Ok(Screw::Translation(_)), _) => "every point moves by t on a straight line".to_string(),
        (Err(_), _) => "the axis is too far away to draw (a tiny turn with a large translation \
                        across it)"
            .to_string(),
    });
    page.header(&head);

    // The screw axis, through p along u, and the turn about it near its far end.
    if let (Some((u, p, angle)), Some((e0, e1))) = (near_axis, axis_ends) {
        s.arrow(
            e0,
            e1,
            Stroke::solid(PURPLE, 1.6).dashed("8 4"),
            "screw-axis",
            Some(("u", 15.0, PURPLE)),
        );
        let at = s.at(p);
        s.push(view.depth(p), dot(at, 4.0, PURPLE).set("id", "axis-point"));
        s.label(p, P::new(10.0, 16.0), "p", 13.0, PURPLE);
        let across = least_aligned(u);
        let r = across - u * across.dot(u);
        let r = r * (0.25 * len / r.norm());
        let c = p + (e1 - p) * 0.8;
        let turn = |f: f64| {
            let q = UnitQuaternion::from_axis_angle(UnitVector3::new_unchecked(u), angle * f);
            c + q * r
        };
        let arc: Vec<Vector3> = (0..=48).map(|k| turn(k as f64 / 48.0)).collect();
        s.curve(&arc, Stroke::solid(PURPLE, 1.6), "screw-turn", false);
        s.arrow(
            arc[36],
            arc[48],
            Stroke::solid(PURPLE, 1.6),
            "screw-turn-end",
            None,
        );
    }
    // The frames a quarter, half and three quarters of the way.
    for (k, f) in [0.25, 0.5, 0.75].into_iter().enumerate() {
        let m = Displacement3::exp(xi * f);
        for i in 0..3 {
            let o = m.translation();
            s.arrow(
                o,
                o + (m.rotation() * axis_vector(i)) * len,
                Stroke::solid(AXIS_COLOURS[i], 1.2).faded(0.35),
                &format!("ghost-{}-{}", k + 1, AXIS_NAMES[i]),
                None,
            );
        }
    }
    s.curve(&helix, Stroke::solid(ORANGE, 2.2), "helix", false);
    // The frame before (at the origin) and after (at t).
    for i in 0..3 {
        s.arrow(
            Vector3::ZERO,
            axis_vector(i) * len,
            Stroke::solid(GREY, 1.6).dashed("5 3"),
            &format!("ref-{}", AXIS_NAMES[i]),
            Some((AXIS_NAMES[i], 14.0, "#666666")),
        );
        s.arrow(
            t,
            t + (q * axis_vector(i)) * len,
            Stroke::solid(AXIS_COLOURS[i], 3.0),
            &format!("moved-{}", AXIS_NAMES[i]),
            Some((&format!("{}′", AXIS_NAMES[i]), 14.0, AXIS_COLOURS[i])),
        );
    }
    let o = s.at(Vector3::ZERO);
    s.push(
        view.depth(Vector3::ZERO),
        dot(o, 3.5, INK).set("id", "origin"),
    );
    let ot = s.at(t);
    s.push(view.depth(t), dot(ot, 3.5, INK).set("id", "moved-origin"));
    page.add(s.into_group());
    page.footer(&[
        "grey dashed: the frame before (at the origin);  coloured: after (at t);  faded: 1/4, 1/2, \
         3/4 of the way"
            .into(),
        if near_axis.is_some() {
            "purple: the screw axis u through p, and the turn;  orange: the origin's helix exp(s log D)"
                .into()
        } else {
            "orange: the origin's path along the screw motion exp(s log D), s from 0 to 1".into()
        },
        format!("orthographic projection {}", view.describe()),
    ]);
    write_svg(&page.finish("rot plot rigid"), &a.output.output)
}
