//! `q.inverse() * q` and `q * q.inverse()`: the Hamilton product is grouped so that every
//! cancelling pair of terms cancels exactly, leaving an exactly zero vector part and
//! `w = |q|^2` rounded (within 4 eps of 1 for a stored unit quaternion: a normalised
//! quaternion's `|q|^2` is 1 to about 2 eps, and the sum rounds once more; 2.5 eps is seen).

use proptest::prelude::*;
use rotkit::{Real, UnitQuaternion};

fn check<T: Real>(c: [f64; 4]) -> Result<(), TestCaseError> {
    let c = c.map(T::from_f64);
    let Ok(q) = UnitQuaternion::from_wxyz(c) else {
        return Ok(());
    };
    for p in [q.inverse() * q, q * q.inverse()] {
        let [w, x, y, z] = p.to_wxyz();
        prop_assert!(x == T::ZERO && y == T::ZERO && z == T::ZERO, "{:?}", p);
        let err = (w - T::ONE).abs() / T::EPSILON;
        prop_assert!(err <= T::from_f64(4.0), "w = 1 {:+e} eps", err.to_f64());
    }
    Ok(())
}

fn comp() -> impl Strategy<Value = f64> {
    prop_oneof![4 => -1.0..1.0f64, 1 => Just(0.0), 1 => Just(-0.0), 1 => Just(1.0), 1 => Just(1e-9)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn inverse_times_self_is_identity_f64(c in [comp(), comp(), comp(), comp()]) {
        check::<f64>(c)?;
    }

    #[test]
    fn inverse_times_self_is_identity_f32(c in [comp(), comp(), comp(), comp()]) {
        check::<f32>(c)?;
    }
}

#[test]
fn old_left_to_right_sum_was_not_exact() {
    // The case that failed before the grouping: the cancelling term rounded after the others.
    let q = UnitQuaternion::from_wxyz([0.3, -0.7, 0.2, 0.61]).unwrap();
    let [_, x, y, z] = (q.inverse() * q).to_wxyz();
    assert_eq!([x, y, z], [0.0, 0.0, 0.0]);
}
