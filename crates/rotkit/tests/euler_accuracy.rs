//! Euler angles against the arbitrary-precision reference (DESIGN.md): for all 24 conventions,
//! from quaternion and matrix input, on random rotations and on middle angles within 10^-k of
//! every lock, exactly at it, and at pi/2 for Tait-Bryan sequences.
//!
//! Measures: the rotation angle between the output angles' rotation (evaluated exactly, as the
//! product of three elementary rotations in the convention's order) and the input rotation, at
//! most 4 eps; the middle angle against its exact value, at most 2 eps or 1 ulp of the angle.
//! The exact middle angle comes from the exact rotation matrix (an independent formula).

mod reference;
use reference::*;
use rotkit::{EulerAngles, EulerConvention, Frame, UnitQuaternion};

const EPS: f64 = f64::EPSILON;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The exact rotation of the angles, in the order the convention states.
fn exact_rotation(angles: [f64; 3], c: EulerConvention) -> Q {
    let ax = c.sequence.axes();
    let e = |i: usize| Q::about(ax[i].index(), &R::from_f64(angles[i]));
    match c.frame {
        Frame::Intrinsic => e(0).mul(&e(1)).mul(&e(2)),
        Frame::Extrinsic => e(2).mul(&e(1)).mul(&e(0)),
    }
}

/// The exact middle angle of a rotation (given by its exact matrix) in a convention.
fn exact_middle(m: &M3, c: EulerConvention) -> R {
    let ax = c.sequence.axes();
    // As an intrinsic product E_f E_s E_t (extrinsic reverses the axes).
    let (f, s, t) = match c.frame {
        Frame::Intrinsic => (ax[0].index(), ax[1].index(), ax[2].index()),
        Frame::Extrinsic => (ax[2].index(), ax[1].index(), ax[0].index()),
    };
    let hyp = |a: &R, b: &R| (a.sq() + b.sq()).sqrt();
    if f == t {
        // Row f of E_f(a) E_s(b) E_f(c): cos b on the diagonal, sin b shared by the other two.
        let o = 3 - f - s;
        hyp(m.get(f, s), m.get(f, o)).atan2(m.get(f, f))
    } else {
        // Row f: sin b (with the permutation's sign) at column t, cos b split over f and s.
        let sign = if (f + 1) % 3 == s { 1.0 } else { -1.0 };
        (m.get(f, t) * sign).atan2(&hyp(m.get(f, f), m.get(f, s)))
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

/// Checks one input rotation (a quaternion, and its f64 matrix as a second input).
fn check(q: UnitQuaternion, c: EulerConvention, w: &mut Worst) {
    let q_exact = Q::from_wxyz_f64(q.to_wxyz()).normalized();
    let r = q.to_rotation_matrix();
    let r_exact = Q::from_matrix_nearest(&M3::from_rows_f64(r.to_rows()));
    for (input, exact) in [(None, &q_exact), (Some(&r), &r_exact)] {
        let e = match input {
            None => EulerAngles::from_quaternion(q, c),
            Some(r) => EulerAngles::from_rotation_matrix(r, c),
        };
        let a = e.angles();
        let rot = exact_rotation(a, c).angle_between(exact).to_f64() / EPS;
        let mid_exact = exact_middle(&exact.to_matrix(), c);
        let ulp = |x: f64| (f64::from_bits(x.abs().to_bits() + 1) - x.abs()).max(f64::MIN_POSITIVE);
        let mid_err = abs_err(a[1], &mid_exact, EPS);
        let mid_bound = 2.0f64.max(ulp(mid_exact.to_f64()) / EPS);
        let path = if input.is_some() {
            "matrix"
        } else {
            "quaternion"
        };
        if rot > 4.0 || mid_err > mid_bound {
            w.failures.push(format!(
                "{c} {:?} from {path}: rotation {rot:.2} eps, middle {mid_err:.2} eps (bound {mid_bound:.2}), {a:?}",
                q.to_wxyz()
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

fn locks(c: EulerConvention) -> Vec<f64> {
    use std::f64::consts::{FRAC_PI_2, PI};
    if c.sequence.is_proper() {
        vec![0.0, PI]
    } else {
        vec![FRAC_PI_2, -FRAC_PI_2]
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
         quaternion and from matrix input, on random rotations and on middle angles within `10^-k` \
         (k = 1..17) of every gimbal lock, exactly at it, and exactly locked rotations. Errors in \
         eps = 2^-52: **rotation**, the angle between the rotation the output angles describe \
         (evaluated exactly as the product of three elementary rotations, in the convention's \
         order) and the input rotation (a matrix stands for its nearest rotation); **middle**, the \
         absolute error of the middle angle against its exact value (from the exact rotation \
         matrix, an independent formula); **to quaternion / to matrix**, the forward conversions \
         on the same angles. Bounds asserted: rotation 4 eps, middle 2 eps (or 1 ulp of the angle \
         where that is larger), forward 4 eps.\n\n",
    );
    for line in measure() {
        doc.push_str(&line);
        doc.push('\n');
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/ACCURACY_EULER.md");
    std::fs::write(path, doc).expect("write docs/ACCURACY_EULER.md");
}

fn measure() -> Vec<String> {
    let mut rng = Rng(2026);
    let mut report = vec![
        "| convention | rotation (quat in) | middle (quat in) | rotation (matrix in) | middle (matrix in) | to quaternion | to matrix | cases |".to_string(),
        "|---|---|---|---|---|---|---|---|".to_string(),
    ];
    let mut failures = Vec::new();
    for c in EulerConvention::all() {
        let mut w = Worst::default();
        let mut inputs: Vec<[f64; 3]> = Vec::new();
        // ROTKIT_ACCURACY_SCALE=10 samples ten times as many random inputs (as accuracy.rs).
        let scale: usize = std::env::var("ROTKIT_ACCURACY_SCALE")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(1);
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
        for lock in locks(c) {
            // Exactly at the lock, and within 10^-k on the inside of the range.
            inputs.push([rng.range(-3.0, 3.0), lock, rng.range(-3.0, 3.0)]);
            let inward = if lock > 0.0 { -1.0 } else { 1.0 };
            for k in 1..=17 {
                let mid = lock + inward * 10f64.powi(-k);
                inputs.push([rng.range(-3.0, 3.0), mid, rng.range(-3.0, 3.0)]);
            }
        }
        for a in &inputs {
            check_forward(*a, c, &mut w);
            // The input rotation: the exact rotation of the angles, rounded to a quaternion.
            let q = UnitQuaternion::from_wxyz(exact_rotation(*a, c).to_wxyz_f64()).unwrap();
            check(q, c, &mut w);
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
        failures.extend(w.failures);
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    report
}
