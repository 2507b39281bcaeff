//! Pins for defects that gave plausible wrong numbers: each of these failed before its fix.

use rotkit::{Rotation, RotationMatrix, UnitQuaternion};

/// Quaternion to matrix: entries that are exactly 0 or 1 for the normalised input come out
/// exactly 0 or 1 (`1 - 2(y^2 + z^2)` gave 2.2e-16 for `(1, 0, 0, 1)/sqrt 2`).
#[test]
fn quaternion_to_matrix_gives_exact_zeros_and_ones() {
    let h = core::f64::consts::FRAC_1_SQRT_2;
    let cases: [([f64; 4], [[f64; 3]; 3]); 6] = [
        (
            [h, 0.0, 0.0, h],
            [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        ),
        (
            [h, h, 0.0, 0.0],
            [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
        ),
        (
            [h, 0.0, h, 0.0],
            [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]],
        ),
        (
            [0.0, h, h, 0.0],
            [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
        ),
        (
            [0.0, 0.0, h, h],
            [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]],
        ),
        (
            [0.5, 0.5, 0.5, 0.5],
            [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        ),
    ];
    for (q, want) in cases {
        let m = UnitQuaternion::from_wxyz(q).unwrap().to_rotation_matrix();
        assert_eq!(m.to_rows(), want, "{q:?}");
        // The same through the generic trait and `From`.
        let r: RotationMatrix = UnitQuaternion::from_wxyz(q).unwrap().into();
        assert_eq!(r.to_rows(), want);
        assert_eq!(
            Rotation::to_rotation_matrix(UnitQuaternion::from_wxyz(q).unwrap()).to_rows(),
            want
        );
    }
}

/// The angle between nearby rotations keeps its relative accuracy: the chord formula counted
/// the inputs' rounding off the unit sphere as angle (1e4 eps relative at 1e-10 rad). Here the
/// second quaternion is the first with one component moved by `d` and renormalised, so the
/// exact angle is known in closed form to far below the tolerance.
#[test]
fn angle_to_between_nearby_rotations_is_relatively_accurate() {
    for &d in &[1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        // a = (w, x, 0, 0), b = rotation about x by a further 2 atan-free step: both exactly on
        // the x great circle, so the angle between them is 2 |asin(w_a x_b - x_a w_b)|.
        let t: f64 = 0.7;
        let a = UnitQuaternion::from_wxyz([t.cos(), t.sin(), 0.0, 0.0]).unwrap();
        let b = UnitQuaternion::from_wxyz([(t + d).cos(), (t + d).sin(), 0.0, 0.0]).unwrap();
        let [aw, ax, ..] = a.to_wxyz();
        let [bw, bx, ..] = b.to_wxyz();
        // sin of the half angle, with a compensated product difference (Kahan's method).
        let p = aw * bx;
        let e = aw.mul_add(bx, -p);
        let s = p - ax * bw;
        let s = s + (e - ax.mul_add(bw, -(ax * bw)));
        let exact = 2.0 * s.abs().asin();
        let got = a.angle_to(b);
        let rel = (got - exact).abs() / exact / f64::EPSILON;
        assert!(
            rel <= 4.0,
            "d = {d:e}: angle {got:e}, exact {exact:e}, {rel:.1} eps"
        );
        // Sign-flipped inputs give the same angle.
        assert_eq!(a.angle_to(b.negated()), got);
    }
}
