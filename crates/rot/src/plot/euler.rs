//! `rot plot euler`: the elementary rotations of an Euler sequence, step by step.

use super::draw::*;
use super::*;
use crate::records::{fail, parse_record};
use crate::repr::{ReadOptions, Repr};
use clap::Args;
use rotkit::{EulerAngles, EulerConvention, Frame, Sequence, UnitQuaternion, UnitVector3};
use std::io::{self};
use std::process::ExitCode;

// ---- euler -------------------------------------------------------------------------------

#[derive(Args)]
pub(super) struct EulerArgs {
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

pub(super) fn elementary(axis: usize, angle: f64) -> UnitQuaternion {
    let e = [
        UnitVector3::x_axis(),
        UnitVector3::y_axis(),
        UnitVector3::z_axis(),
    ][axis];
    UnitQuaternion::from_axis_angle(e, angle)
}

/// The frames after each step: `frames[0]` is the reference, `frames[3]` the rotation.
pub(super) fn euler_frames(e: &EulerAngles) -> [UnitQuaternion; 4] {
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
pub(super) fn other_frame(e: &EulerAngles) -> EulerAngles {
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

pub(super) fn euler(a: EulerArgs) -> io::Result<ExitCode> {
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

pub(super) fn frame_word(f: Frame) -> &'static str {
    match f {
        Frame::Intrinsic => "intrinsic",
        Frame::Extrinsic => "extrinsic",
    }
}

pub(super) fn euler_row(
    page: &mut Page,
    e: &EulerAngles,
    row: usize,
    view: View,
    y0: f64,
    pw: f64,
) {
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
