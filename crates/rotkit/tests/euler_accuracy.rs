//! Euler and Davenport angles against the arbitrary-precision reference (tests/reference), in
//! f64 and f32: for all 24 conventions, from quaternion and matrix input, on random rotations,
//! on middle angles within 10^-k of every lock (exact offsets), exactly at it, and on hard
//! components (signed zeros, half turns, tiny and subnormal values).
//!
//! Measures: the rotation angle between the output angles' rotation (evaluated exactly, as the
//! product of three elementary rotations in the convention's order) and the input rotation, at
//! most 4 eps; the middle angle against its exact value, at most 3 eps (relative below 1 rad
//! for proper sequences) or 1 ulp of the angle; the documented ranges. The exact middle angle
//! comes from the exact rotation matrix by a formula independent of the library's.

mod common;
use common::Rng;

mod reference;
use reference::*;
use rotkit::{
    DavenportAxes, EulerAngles, EulerConvention, Frame, Real, UnitQuaternion, UnitVector3,
};

const EPS: f64 = f64::EPSILON;

/// The middle angle's bound in eps (relative below 1 rad for proper sequences): the
/// extraction takes two plain square roots and the crate's atan2 (1.5 ulp), measured at most
/// 2.08 eps (ROTKIT_ACCURACY_SCALE=20); 2 eps needed libm's hypot and
/// atan2 (the quaternion-to-Euler rows at 1.14-1.47 of the faster peer, against 0.91-1.42 now).
const MIDDLE: f64 = 3.0;

/// The exact rotation of the angles, in the order the convention states.
fn exact_rotation(angles: [f64; 3], c: EulerConvention) -> Q {
    exact_rotation_r(angles.map(R::from_f64), c)
}

/// The same for angles given at working precision (a middle angle within 10^-17 of a lock
/// that does not round onto it).
fn exact_rotation_r(angles: [R; 3], c: EulerConvention) -> Q {
    let ax = c.sequence.axes();
    let e = |i: usize| Q::about(ax[i].index(), &angles[i]);
    match c.frame {
        Frame::Intrinsic => e(0).mul(&e(1)).mul(&e(2)),
        Frame::Extrinsic => e(2).mul(&e(1)).mul(&e(0)),
    }
}

/// The exact middle angle of a rotation (given by its exact matrix) in a convention.
///
/// Independent of the library, which takes an atan2 over row f of `E_f E_s E_t`: here column
/// t is used, and where the middle angle is well conditioned in a single entry (its cosine
/// within `[-1/2, 1/2]` for proper sequences, its sine for Tait-Bryan) that entry alone, as an
/// arccosine or arcsine written with `sqrt(1 - x^2)`.
fn exact_middle(m: &M3, c: EulerConvention) -> R {
    let ax = c.sequence.axes();
    // As an intrinsic product E_f E_s E_t (extrinsic reverses the axes).
    let (f, s, t) = match c.frame {
        Frame::Intrinsic => (ax[0].index(), ax[1].index(), ax[2].index()),
        Frame::Extrinsic => (ax[2].index(), ax[1].index(), ax[0].index()),
    };
    let hyp = |a: &R, b: &R| (a.sq() + b.sq()).sqrt();
    let half = R::from_f64(0.5);
    let co = |x: &R| (R::one() - x.sq()).sqrt();
    if f == t {
        // Column f of E_f(a) E_s(b) E_f(c): cos b on the diagonal, sin b split over s and o.
        let o = 3 - f - s;
        let cb = m.get(f, f);
        if cb.abs() <= half {
            co(cb).atan2(cb)
        } else {
            hyp(m.get(s, f), m.get(o, f)).atan2(cb)
        }
    } else {
        // Column t: sin b (with the permutation's sign) at row f, cos b split over s and t.
        let sign = if (f + 1) % 3 == s { 1.0 } else { -1.0 };
        let sb = m.get(f, t) * sign;
        if sb.abs() <= half {
            sb.atan2(&co(&sb))
        } else {
            sb.atan2(&hyp(m.get(s, t), m.get(t, t)))
        }
    }
}

/// The unit of the middle angle's error, in eps: for proper sequences eps relative below
/// 1 rad (near the lock at 0 a small angle is measured against itself, not against 1: the
/// half-angle method is first order there), otherwise eps absolute (a Tait-Bryan middle angle
/// near 0 is no lock, and is only absolutely conditioned); never less than half an ulp of the
/// exact angle (so that the output's resolution, 1 ulp, counts as 2).
fn middle_unit<T: Real>(mid: f64, proper: bool) -> f64 {
    let scale = if proper { mid.abs().min(1.0) } else { 1.0 };
    scale.max(0.5 * ulp::<T>(mid) / eps::<T>())
}

/// The scalar's eps as f64.
fn eps<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

/// One ulp of `|x|` (rounded to T) in T; for subnormal angles two quanta, as the middle angle
/// is twice a rounded half-angle and doubling a subnormal doubles its rounding error.
fn ulp<T: Real>(x: f64) -> f64 {
    if eps::<T>() == f64::from(f32::EPSILON) {
        let a = (x as f32).abs();
        f64::from((f32::from_bits(a.to_bits() + 1) - a).max(f32::from_bits(2)))
    } else {
        (f64::from_bits(x.abs().to_bits() + 1) - x.abs()).max(f64::from_bits(2))
    }
}

#[derive(Default)]
struct Worst {
    rotation: f64,
    middle: f64,
    rotation_m: f64,
    middle_m: f64,
    failures: Vec<String>,
    to_quat: f64,
    to_matrix: f64,
    cases: usize,
}

/// Checks one input rotation (a quaternion, and its matrix as a second input), in f64 or f32
/// (errors in that type's eps).
fn check<T: Real>(q: UnitQuaternion<T>, c: EulerConvention, w: &mut Worst) {
    let eps = eps::<T>();
    let q_exact = Q::from_wxyz_f64(q.to_wxyz().map(|x| x.to_f64())).normalized();
    let r = q.to_rotation_matrix();
    let rows = r.to_rows().map(|row| row.map(|x| x.to_f64()));
    let r_exact = Q::from_matrix_nearest(&M3::from_rows_f64(rows));
    for (input, exact) in [(None, &q_exact), (Some(&r), &r_exact)] {
        let e = match input {
            None => EulerAngles::from_quaternion(q, c),
            Some(r) => EulerAngles::from_rotation_matrix(*r, c),
        };
        let a = e.angles().map(|x| x.to_f64());
        let rot = exact_rotation(a, c).angle_between(exact).to_f64() / eps;
        let mid_exact = exact_middle(&exact.to_matrix(), c);
        let mid_unit = middle_unit::<T>(mid_exact.to_f64(), c.sequence.is_proper());
        // Reported in units of eps (relative where the proper angle is small) or half an ulp
        // of the angle, whichever is larger; within MIDDLE such units, or within 1 ulp.
        let mid_abs = abs_err(a[1], &mid_exact, eps);
        let mid_err = mid_abs / mid_unit;
        let mid_ok = mid_err <= MIDDLE || mid_abs <= ulp::<T>(mid_exact.to_f64()) / eps;
        let path = if input.is_some() {
            "matrix"
        } else {
            "quaternion"
        };
        // The documented ranges: outer angles in (-pi, pi] (as doubles, (-PI, PI]: -PI is
        // the rounding of -pi), middle in [0, pi] or [-pi/2, pi/2].
        // In T: the f32 nearest pi is above pi, so f32 angles may reach it.
        let pi = T::PI.to_f64();
        let (lo, hi) = if c.sequence.is_proper() {
            (0.0, pi)
        } else {
            (-(T::PI * T::HALF).to_f64(), (T::PI * T::HALF).to_f64())
        };
        let in_range =
            [a[0], a[2]].iter().all(|x| *x > -pi && *x <= pi) && a[1] >= lo && a[1] <= hi;
        if rot > 4.0 || !mid_ok || !in_range {
            w.failures.push(format!(
                "{c} {:?} from {path}: rotation {rot:.2} eps, middle {mid_err:.2} (bound {MIDDLE}), in range {in_range}, {a:?}",
                q.to_wxyz().map(|x| x.to_f64())
            ));
        }
        let (wr, wm) = if input.is_some() {
            (&mut w.rotation_m, &mut w.middle_m)
        } else {
            (&mut w.rotation, &mut w.middle)
        };
        *wr = wr.max(rot);
        *wm = wm.max(mid_err);
        w.cases += 1;
    }
}

/// Forward: angles to quaternion and to matrix, against the exact products.
fn check_forward(a: [f64; 3], c: EulerConvention, w: &mut Worst) {
    let e = EulerAngles::new(a, c);
    let exact = exact_rotation(a, c);
    w.to_quat = w
        .to_quat
        .max(quat_err(e.to_quaternion().to_wxyz(), &exact, EPS));
    w.to_matrix = w.to_matrix.max(mat_err(
        e.to_rotation_matrix().to_rows(),
        &exact.to_matrix(),
        EPS,
    ));
}

/// The locks: as doubles and exactly.
fn locks(c: EulerConvention) -> Vec<(f64, R)> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let half_pi = R::pi() * 0.5;
    if c.sequence.is_proper() {
        vec![(0.0, R::zero()), (PI, R::pi())]
    } else {
        vec![(FRAC_PI_2, half_pi.clone()), (-FRAC_PI_2, -half_pi)]
    }
}

#[test]
fn every_convention_random_and_near_every_lock() {
    for line in measure() {
        println!("{line}");
    }
}

/// Writes docs/ACCURACY_EULER.md (and asserts the bounds, as the test above).
#[test]
#[ignore = "writes docs/ACCURACY_EULER.md; run with --ignored"]
fn write_euler_report() {
    let mut doc = String::from(
        "# Accuracy of Euler angles\n\nGenerated by\n\n```sh\n\
         ROTKIT_ACCURACY_SCALE=20 cargo test --release -p rotkit --test euler_accuracy -- --ignored write_euler_report\n\
         ```\n\n(`crates/rotkit/tests/euler_accuracy.rs`; do not edit by hand). For all 24 conventions, from \
         quaternion and from matrix input, in f64 and f32: random rotations; middle angles within \
         `10^-k` (k = 1..17) of every gimbal lock (the offset added to the exact lock, so that it \
         survives rounding), exactly at it; exactly locked rotations; and components that are \
         zeros of either sign, +-1, tiny or subnormal (half turns, underflowing products). \
         Errors in eps = 2^-52 (f32: 2^-23): **rotation**, the angle between the rotation the \
         output angles describe (evaluated exactly as the product of three elementary rotations, \
         in the convention's order) and the input rotation (a matrix stands for its nearest \
         rotation); **middle**, the error of the middle angle against its exact value, computed \
         from the exact rotation matrix by a formula independent of the library's (column \
         instead of row, arccosine or arcsine of one entry where that is well conditioned), as \
         eps, relative below 1 rad for proper sequences (whose lock is at 0), else absolute, \
         counted as at least half an ulp of the angle (2 quanta for subnormal angles: 1 ulp \
         reads 2.00); the bound is 3 eps (the extraction's plain square roots and fast atan2; \
         libm's hypot and atan2 kept it within 2 at 1.2x the time) or 1 ulp; **to quaternion / to matrix**, the forward conversions \
         on the same angles. Asserted: rotation 4 eps, middle at most 3 (the bound) or 1 ulp, forward 4 \
         eps, outer angles in (-pi, pi] and the middle angle in its range. Then Davenport \
         angles on exactly orthogonal axes (bound 4 eps) and on axes orthogonal to rounding.\n\n",
    );
    for line in measure() {
        doc.push_str(&line);
        doc.push('\n');
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/ACCURACY_EULER.md");
    std::fs::write(path, doc).expect("write docs/ACCURACY_EULER.md");
}

/// Quaternions with exact zeros of either sign, +-1, tiny and subnormal components: half
/// turns (where an atan2 of -0 gives -pi) and components whose products would underflow.
fn hard_quaternions(rng: &mut Rng, n: usize, subnormal: f64) -> Vec<UnitQuaternion> {
    // The issue's cases: a near half turn about -y (ZYX printed the double above pi), and
    // a subnormal y (zxz round-tripped 1.3e-10 rad off).
    let mut out = vec![
        UnitQuaternion::from_wxyz([2.642169986342905e-12, 0.0, -1.0, 0.0]).unwrap(),
        UnitQuaternion::from_wxyz([
            0.7803097837007309,
            0.0,
            -1.8830684914e-314,
            0.6253931894903546,
        ])
        .unwrap(),
    ];
    while out.len() < n {
        let mut q = [0.0; 4];
        for x in &mut q {
            let sign = if rng.next() < 0.5 { -1.0 } else { 1.0 };
            *x = sign
                * match (rng.next() * 6.0) as usize {
                    0 => 0.0,
                    1 => 1.0,
                    2 => rng.range(0.0, 1.0) * 1e-12,
                    3 => rng.range(0.0, 1.0) * subnormal,
                    _ => rng.range(0.0, 1.0),
                };
        }
        if let Ok(q) = UnitQuaternion::from_wxyz(q) {
            out.push(q);
        }
    }
    out
}

/// The f64 table, the f32 table and the Davenport table.
fn measure() -> Vec<String> {
    let mut rng = Rng(2026);
    let header = [
        "| convention | rotation (quat in) | middle (quat in) | rotation (matrix in) | middle (matrix in) | to quaternion | to matrix | cases |".to_string(),
        "|---|---|---|---|---|---|---|---|".to_string(),
    ];
    let mut report = vec!["## f64\n".to_string()];
    report.extend(header.iter().cloned());
    let mut report32 = vec![
        String::new(),
        "## f32 (errors in f32 eps = 2^-23; no forward columns)\n".to_string(),
    ];
    report32.extend(header.iter().cloned());
    let mut failures = Vec::new();
    // ROTKIT_ACCURACY_SCALE=10 samples ten times as many random inputs (as accuracy.rs).
    let scale: usize = std::env::var("ROTKIT_ACCURACY_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    for c in EulerConvention::all() {
        let mut w = Worst::default();
        let mut w32 = Worst::default();
        let mut inputs: Vec<[f64; 3]> = Vec::new();
        for _ in 0..60 * scale {
            let (lo, hi) = if c.sequence.is_proper() {
                (0.0, std::f64::consts::PI)
            } else {
                (-1.5, 1.5)
            };
            inputs.push([
                rng.range(-3.1, 3.1),
                rng.range(lo, hi),
                rng.range(-3.1, 3.1),
            ]);
        }
        let mut near: Vec<[R; 3]> = Vec::new();
        for (lock, exact_lock) in locks(c) {
            // Exactly at the lock (as a double), and within 10^-k on the inside of the range:
            // the offset is added to the exact lock at working precision, so that 10^-16 and
            // 10^-17 survive (added to the double pi they would round back onto it).
            inputs.push([rng.range(-3.0, 3.0), lock, rng.range(-3.0, 3.0)]);
            let inward = if lock > 0.0 { -1.0 } else { 1.0 };
            for k in 1..=17 {
                let offset = R::one() / R::from_f64(10f64.powi(k));
                let mid = &exact_lock + &(offset * inward);
                let outer = |rng: &mut Rng| R::from_f64(rng.range(-3.0, 3.0));
                near.push([outer(&mut rng), mid, outer(&mut rng)]);
            }
        }
        for a in &inputs {
            check_forward(*a, c, &mut w);
        }
        // The input rotation: the exact rotation of the angles, rounded to a quaternion
        // (and, for f32, to singles).
        let exact_inputs = inputs
            .iter()
            .map(|a| exact_rotation(*a, c))
            .chain(near.iter().map(|a| exact_rotation_r(a.clone(), c)));
        for exact in exact_inputs {
            let wxyz = exact.to_wxyz_f64();
            check(UnitQuaternion::from_wxyz(wxyz).unwrap(), c, &mut w);
            check(
                UnitQuaternion::from_wxyz(wxyz.map(|x| x as f32)).unwrap(),
                c,
                &mut w32,
            );
        }
        // Exactly locked rotations built from exact components.
        for q in [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [1.0, 0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 1.0],
        ] {
            check(UnitQuaternion::from_wxyz(q).unwrap(), c, &mut w);
            check(
                UnitQuaternion::from_wxyz(q.map(|x| x as f32)).unwrap(),
                c,
                &mut w32,
            );
        }
        for q in hard_quaternions(&mut rng, 40 * scale, 1e-310) {
            check(q, c, &mut w);
        }
        for q in hard_quaternions(&mut rng, 40 * scale, 1e-40) {
            check(q.cast::<f32>(), c, &mut w32);
        }
        assert!(w.to_quat <= 4.0, "{c}: to_quaternion {} eps", w.to_quat);
        assert!(
            w.to_matrix <= 4.0,
            "{c}: to_rotation_matrix {} eps",
            w.to_matrix
        );
        report.push(format!(
            "| `{c}` | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} |",
            w.rotation, w.middle, w.rotation_m, w.middle_m, w.to_quat, w.to_matrix, w.cases
        ));
        report32.push(format!(
            "| `{c}` | {:.2} | {:.2} | {:.2} | {:.2} | | | {} |",
            w32.rotation, w32.middle, w32.rotation_m, w32.middle_m, w32.cases
        ));
        failures.extend(w.failures);
        failures.extend(w32.failures.into_iter().map(|f| format!("f32: {f}")));
    }
    report.extend(report32);
    report.extend(measure_davenport(&mut rng, scale, &mut failures));
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    report
}

/// The exact rotation of Davenport angles about the given axes (normalised exactly).
fn exact_davenport(axes: [[f64; 3]; 3], frame: Frame, a: [f64; 3]) -> Q {
    let e = |i: usize| Q::from_axis_angle(&V3::from_f64(axes[i]), &R::from_f64(a[i]));
    match frame {
        Frame::Intrinsic => e(0).mul(&e(1)).mul(&e(2)),
        Frame::Extrinsic => e(2).mul(&e(1)).mul(&e(0)),
    }
}

/// The rotation error (in T's eps) of the angles `DavenportAxes::from_quaternion` gives;
/// infinite if an outer angle leaves `(-PI, PI]`.
fn davenport_error<T: Real>(axes: &DavenportAxes<T>, q: UnitQuaternion<T>) -> f64 {
    let (a, _) = axes.from_quaternion(q);
    if [a[0], a[2]].iter().any(|x| !(*x > -T::PI && *x <= T::PI)) {
        return f64::INFINITY;
    }
    let n = axes.axes().map(|n| n.to_array().map(|x| x.to_f64()));
    let exact = Q::from_wxyz_f64(q.to_wxyz().map(|x| x.to_f64()));
    exact_davenport(n, axes.frame(), a.map(|x| x.to_f64()))
        .angle_between(&exact)
        .to_f64()
        / eps::<T>()
}

/// Davenport angles, f64 and f32: on exactly orthogonal axes (two coordinate axes and a third
/// in the plane normal to the second, at any angle lambda), and on random axes made
/// orthogonal by cross products (accepted to the 4 eps tolerance), both frames.
fn measure_davenport(rng: &mut Rng, scale: usize, failures: &mut Vec<String>) -> Vec<String> {
    let mut exact_frame = [0.0f64; 2];
    let mut general = [0.0f64; 2];
    let mut cases = [0usize; 2];
    for _ in 0..150 * scale {
        let i = (rng.next() * 3.0) as usize;
        let j = (i + 1 + (rng.next() * 2.0) as usize) % 3;
        let lambda = rng.range(-3.1, 3.1);
        let mut n1 = [0.0; 3];
        n1[i] = 1.0;
        let mut n2 = [0.0; 3];
        n2[j] = 1.0;
        // R(e_j, lambda) e_i: its j component is exactly zero.
        let k = 3 - i - j;
        let sign = if (j + 1) % 3 == k { -1.0 } else { 1.0 };
        let mut n3 = [0.0; 3];
        n3[i] = lambda.cos();
        n3[k] = sign * lambda.sin();
        let n = [n1, n2, n3];
        let g1 = rng.unit().into_inner();
        let g2 = UnitVector3::from_vector(g1.cross(rng.vector())).unwrap();
        let g3 = UnitVector3::from_vector(g2.into_inner().cross(rng.vector())).unwrap();
        let g = [UnitVector3::from_vector(g1).unwrap(), g2, g3];
        let frame = if rng.next() < 0.5 {
            Frame::Intrinsic
        } else {
            Frame::Extrinsic
        };
        // Mostly uniform rotations, some with zero, half-turn or subnormal components.
        let q = if rng.next() < 0.8 {
            rng.uniform_quaternion()
        } else {
            hard_quaternions(rng, 3, 1e-310)[2]
        };
        let unit = |v: [f64; 3]| UnitVector3::new(v[0], v[1], v[2]).unwrap();
        let unit32 = |v: [f64; 3]| UnitVector3::new(v[0] as f32, v[1] as f32, v[2] as f32);
        let e = DavenportAxes::new(n.map(unit), frame).unwrap();
        let e32 = DavenportAxes::new(n.map(|v| unit32(v).unwrap()), frame).unwrap();
        let cases_here = [
            (davenport_error(&e, q), 0, true),
            (davenport_error(&e32, q.cast::<f32>()), 1, true),
        ];
        let mut all = cases_here.to_vec();
        if let Ok(d) = DavenportAxes::new(g, frame) {
            all.push((davenport_error(&d, q), 0, false));
        }
        let g32 = g.map(|v| unit32(v.to_array()).unwrap());
        if let Ok(d) = DavenportAxes::new(g32, frame) {
            all.push((davenport_error(&d, q.cast::<f32>()), 1, false));
        }
        for (err, t, exact) in all {
            let (worst, bound) = if exact {
                (&mut exact_frame[t], 4.0)
            } else {
                (&mut general[t], DAVENPORT_GENERAL_BOUND)
            };
            *worst = worst.max(err);
            cases[t] += 1;
            if err > bound {
                failures.push(format!(
                    "Davenport {} axes {:?} {frame:?} {:?}: rotation {err:.2} eps (bound {bound})",
                    if t == 0 { "f64" } else { "f32" },
                    if exact { n } else { g.map(|v| v.to_array()) },
                    q.to_wxyz()
                ));
            }
        }
    }
    vec![
        String::new(),
        "## Davenport angles (rotation error)\n".to_string(),
        "| axes | f64 | f32 |".to_string(),
        "|---|---|---|".to_string(),
        format!(
            "| exactly orthogonal (bound 4) | {:.2} | {:.2} |",
            exact_frame[0], exact_frame[1]
        ),
        format!(
            "| orthogonal to rounding, dot products up to 4 eps (bound {DAVENPORT_GENERAL_BOUND}) | {:.2} | {:.2} |",
            general[0], general[1]
        ),
        format!("| cases | {} | {} |", cases[0], cases[1]),
    ]
}

/// Davenport axes computed in floating point are orthogonal only to a few eps; `new` makes
/// the first and third orthogonal to the second (to rounding), and the method's frame change
/// rounds once more: measured 4.26 eps at 20x sampling (before the projection, 9.2).
const DAVENPORT_GENERAL_BOUND: f64 = 5.0;
