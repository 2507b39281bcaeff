//! `renormalize` against the arbitrary-precision reference: the drifted value brought back to
//! its invariant exactly (q / |q|, (c, s) / |(c, s)|, the polar factor of the matrix as given),
//! with eps = 2^-52, bar 4 eps, over drifts from 1e-16 to 0.3.

mod common;
mod reference;

use common::Rng;
use reference::{M3, Q, R, mat_err, quat_err};
use rotkit::{Matrix3, Rotation2, RotationMatrix, UnitQuaternion};

const EPS: f64 = f64::EPSILON;

fn drifts(rng: &mut Rng) -> Vec<f64> {
    let mut d = Vec::new();
    for k in 1..=16 {
        for _ in 0..6 {
            let s = if rng.next() < 0.5 { -1.0 } else { 1.0 };
            d.push(s * 10f64.powf(-(k as f64) + rng.range(0.0, 1.0)) * 0.3);
        }
    }
    d
}

#[test]
fn renormalize_is_the_exact_normalisation_to_4_eps() {
    let mut rng = Rng(29);
    let (mut wq, mut wr, mut wm) = (0.0_f64, 0.0_f64, 0.0_f64);
    for d in drifts(&mut rng) {
        // Quaternion: a unit one scaled by 1 + d, each component rounded.
        let q = rng.uniform_quaternion().to_wxyz().map(|c| c * (1.0 + d));
        let out = UnitQuaternion::from_wxyz_unchecked(q).renormalize();
        let e = quat_err(out.to_wxyz(), &Q::from_wxyz_f64(q).normalized(), EPS);
        wq = wq.max(e);
        // Rotation2.
        let a = rng.range(-3.2, 3.2);
        let (c, s) = (a.cos() * (1.0 + d), a.sin() * (1.0 + d));
        let out = Rotation2::from_cos_sin_unchecked(c, s).renormalize();
        let (rc, rs) = (R::from_f64(c), R::from_f64(s));
        let n = (rc.sq() + rs.sq()).sqrt();
        let e = [(out.cos(), &rc), (out.sin(), &rs)]
            .iter()
            .map(|(o, r)| (R::from_f64(*o) - &(*r / &n)).abs().to_f64())
            .fold(0.0, f64::max)
            / EPS;
        wr = wr.max(e);
        // Matrix: a rotation times I + E, E a random matrix of size d (drift of columns'
        // lengths and angles alike).
        let r = rng.uniform_quaternion().to_rotation_matrix().matrix();
        let e =
            Matrix3::from_rows([[0.0; 3]; 3].map(|row| row.map(|_: f64| d * rng.range(-1.0, 1.0))));
        let m = r * (Matrix3::IDENTITY + e);
        let out = RotationMatrix::from_matrix_unchecked(m).renormalize();
        let err = mat_err(out.to_rows(), &M3::from_rows_f64(m.to_rows()).polar(), EPS);
        wm = wm.max(err);
        assert!(
            out.orthonormality_defect() <= 4.0 * EPS,
            "defect {:e} at d {d:e}",
            out.orthonormality_defect()
        );
    }
    println!(
        "renormalize, worst error: quaternion {wq:.2} eps, Rotation2 {wr:.2} eps, matrix {wm:.2} eps"
    );
    assert!(wq <= 4.0, "quaternion {wq} eps");
    assert!(wr <= 4.0, "Rotation2 {wr} eps");
    assert!(wm <= 4.0, "matrix {wm} eps");
}
