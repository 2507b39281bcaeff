//! `rot plot rotation`: the reference and rotated frames, with the axis and angle.

use super::draw::*;
use super::*;
use crate::records::{RecordError, parse_record};
use crate::repr::{ReadOptions, Repr};
use clap::Args;
use rotkit::{AxisAngle, UnitQuaternion, UnitVector3, Vector3};
use std::io::{self};
use std::process::ExitCode;

// ---- rotation ----------------------------------------------------------------------------

#[derive(Args)]
pub(super) struct RotationArgs {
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

pub(super) fn read_rotation(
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

pub(super) fn rotation(a: RotationArgs) -> io::Result<ExitCode> {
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
