//! Gimbal lock for joints: the default at the lock against scipy, `lock_distance` against
//! the arbitrary-precision reference, the nearest-to-hint policy along a path through the
//! lock, `alternate`, Davenport's policies, and one- and two-axis sequences against scipy.

mod common;
use common::Rng;

mod reference;
use reference::*;
use rotkit::{
    EulerAngles, EulerConvention, Frame, LockPolicy, Real, RotationMatrix, UnitQuaternion,
};
use std::f64::consts::{FRAC_PI_2, PI};

const EPS: f64 = f64::EPSILON;

/// Exactly locked unit quaternions (components with the lock's equalities, normalised in
/// numpy by one division, so the equalities hold exactly) and scipy 1.17.1's
/// `Rotation.from_quat(q, scalar_first=True).as_euler(seq)` for them: per convention, both
/// locks, each from two quaternions. Generated with: for the proper extrinsic axes (i, j, i),
/// `(p, e_i r)` (a turn about i) and `(0, e_j p + e_k r)`; for Tait-Bryan (i, j, k) with the
/// permutation's sign s, `w = -v_j, v_i = s v_k` and `w = v_j, v_i = -s v_k`; (p, r) = (0.6,
/// 0.3) and (-0.2, 0.9); intrinsic sequences use their axes reversed.
const SCIPY_LOCKS: &[(&str, [f64; 4], [f64; 3])] = &[
    (
        "ZYZ",
        [0.8944271909999159, 0.0, 0.0, 0.4472135954999579],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "ZYZ",
        [0.0, 0.4472135954999579, 0.8944271909999159, 0.0],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "ZYZ",
        [-0.2169304578186562, 0.0, 0.0, 0.9761870601839527],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "ZYZ",
        [0.0, 0.9761870601839527, -0.2169304578186562, 0.0],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "zyz",
        [0.8944271909999159, 0.0, 0.0, 0.4472135954999579],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "zyz",
        [0.0, 0.4472135954999579, 0.8944271909999159, 0.0],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "zyz",
        [-0.2169304578186562, 0.0, 0.0, 0.9761870601839527],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "zyz",
        [0.0, 0.9761870601839527, -0.2169304578186562, 0.0],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "ZXZ",
        [0.8944271909999159, 0.0, 0.0, 0.4472135954999579],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "ZXZ",
        [0.0, 0.8944271909999159, 0.4472135954999579, 0.0],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "ZXZ",
        [-0.2169304578186562, 0.0, 0.0, 0.9761870601839527],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "ZXZ",
        [0.0, -0.2169304578186562, 0.9761870601839527, 0.0],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "zxz",
        [0.8944271909999159, 0.0, 0.0, 0.4472135954999579],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "zxz",
        [0.0, 0.8944271909999159, 0.4472135954999579, 0.0],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "zxz",
        [-0.2169304578186562, 0.0, 0.0, 0.9761870601839527],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "zxz",
        [0.0, -0.2169304578186562, 0.9761870601839527, 0.0],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "YZY",
        [0.8944271909999159, 0.0, 0.4472135954999579, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "YZY",
        [0.0, 0.4472135954999579, 0.0, 0.8944271909999159],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "YZY",
        [-0.2169304578186562, 0.0, 0.9761870601839527, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "YZY",
        [0.0, 0.9761870601839527, 0.0, -0.2169304578186562],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "yzy",
        [0.8944271909999159, 0.0, 0.4472135954999579, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "yzy",
        [0.0, 0.4472135954999579, 0.0, 0.8944271909999159],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "yzy",
        [-0.2169304578186562, 0.0, 0.9761870601839527, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "yzy",
        [0.0, 0.9761870601839527, 0.0, -0.2169304578186562],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "YXY",
        [0.8944271909999159, 0.0, 0.4472135954999579, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "YXY",
        [0.0, 0.8944271909999159, 0.0, 0.4472135954999579],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "YXY",
        [-0.2169304578186562, 0.0, 0.9761870601839527, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "YXY",
        [0.0, -0.2169304578186562, 0.0, 0.9761870601839527],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "yxy",
        [0.8944271909999159, 0.0, 0.4472135954999579, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "yxy",
        [0.0, 0.8944271909999159, 0.0, 0.4472135954999579],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "yxy",
        [-0.2169304578186562, 0.0, 0.9761870601839527, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "yxy",
        [0.0, -0.2169304578186562, 0.0, 0.9761870601839527],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "XZX",
        [0.8944271909999159, 0.4472135954999579, 0.0, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "XZX",
        [0.0, 0.0, 0.4472135954999579, 0.8944271909999159],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "XZX",
        [-0.2169304578186562, 0.9761870601839527, 0.0, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "XZX",
        [0.0, 0.0, 0.9761870601839527, -0.2169304578186562],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "xzx",
        [0.8944271909999159, 0.4472135954999579, 0.0, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "xzx",
        [0.0, 0.0, 0.4472135954999579, 0.8944271909999159],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "xzx",
        [-0.2169304578186562, 0.9761870601839527, 0.0, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "xzx",
        [0.0, 0.0, 0.9761870601839527, -0.2169304578186562],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "XYX",
        [0.8944271909999159, 0.4472135954999579, 0.0, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "XYX",
        [0.0, 0.0, 0.8944271909999159, 0.4472135954999579],
        [0.9272952180016122, PI, 0.0],
    ),
    (
        "XYX",
        [-0.2169304578186562, 0.9761870601839527, 0.0, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "XYX",
        [0.0, 0.0, -0.2169304578186562, 0.9761870601839527],
        [-2.704254761841909, PI, 0.0],
    ),
    (
        "xyx",
        [0.8944271909999159, 0.4472135954999579, 0.0, 0.0],
        [0.9272952180016122, 0.0, 0.0],
    ),
    (
        "xyx",
        [0.0, 0.0, 0.8944271909999159, 0.4472135954999579],
        [-0.9272952180016122, PI, 0.0],
    ),
    (
        "xyx",
        [-0.2169304578186562, 0.9761870601839527, 0.0, 0.0],
        [-2.704254761841909, 0.0, 0.0],
    ),
    (
        "xyx",
        [0.0, 0.0, -0.2169304578186562, 0.9761870601839527],
        [2.704254761841909, PI, 0.0],
    ),
    (
        "XYZ",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.6324555320336759,
            -0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "XYZ",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.6324555320336759,
            0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "XYZ",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.1533929977694741,
            -0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "XYZ",
        [
            -0.1533929977694741,
            0.6902684899626335,
            -0.1533929977694741,
            0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "xyz",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.6324555320336759,
            0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "xyz",
        [
            0.6324555320336759,
            -0.31622776601683794,
            0.6324555320336759,
            0.31622776601683794,
        ],
        [-0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "xyz",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.1533929977694741,
            0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "xyz",
        [
            -0.1533929977694741,
            -0.6902684899626335,
            -0.1533929977694741,
            0.6902684899626335,
        ],
        [2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "XZY",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
            -0.6324555320336759,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "XZY",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.31622776601683794,
            0.6324555320336759,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "XZY",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
            0.1533929977694741,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "XZY",
        [
            -0.1533929977694741,
            0.6902684899626335,
            -0.6902684899626335,
            -0.1533929977694741,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "xzy",
        [
            0.6324555320336759,
            -0.31622776601683794,
            0.31622776601683794,
            -0.6324555320336759,
        ],
        [-0.9272952180016122, -FRAC_PI_2, -0.0],
    ),
    (
        "xzy",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
            0.6324555320336759,
        ],
        [0.9272952180016122, FRAC_PI_2, -0.0],
    ),
    (
        "xzy",
        [
            -0.1533929977694741,
            -0.6902684899626335,
            0.6902684899626335,
            0.1533929977694741,
        ],
        [2.7042547618419093, -FRAC_PI_2, -0.0],
    ),
    (
        "xzy",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
            -0.1533929977694741,
        ],
        [-2.7042547618419093, FRAC_PI_2, -0.0],
    ),
    (
        "YXZ",
        [
            0.6324555320336759,
            -0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "YXZ",
        [
            0.6324555320336759,
            0.6324555320336759,
            0.31622776601683794,
            -0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "YXZ",
        [
            -0.1533929977694741,
            0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "YXZ",
        [
            -0.1533929977694741,
            -0.1533929977694741,
            0.6902684899626335,
            -0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "yxz",
        [
            0.6324555320336759,
            -0.6324555320336759,
            -0.31622776601683794,
            0.31622776601683794,
        ],
        [-0.9272952180016122, -FRAC_PI_2, -0.0],
    ),
    (
        "yxz",
        [
            0.6324555320336759,
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, -0.0],
    ),
    (
        "yxz",
        [
            -0.1533929977694741,
            0.1533929977694741,
            -0.6902684899626335,
            0.6902684899626335,
        ],
        [2.7042547618419093, -FRAC_PI_2, -0.0],
    ),
    (
        "yxz",
        [
            -0.1533929977694741,
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, -0.0],
    ),
    (
        "YZX",
        [
            0.6324555320336759,
            -0.31622776601683794,
            0.31622776601683794,
            -0.6324555320336759,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "YZX",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
            0.6324555320336759,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "YZX",
        [
            -0.1533929977694741,
            -0.6902684899626335,
            0.6902684899626335,
            0.1533929977694741,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "YZX",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
            -0.1533929977694741,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "yzx",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
            -0.6324555320336759,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "yzx",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.31622776601683794,
            0.6324555320336759,
        ],
        [-0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "yzx",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
            0.1533929977694741,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "yzx",
        [
            -0.1533929977694741,
            0.6902684899626335,
            -0.6902684899626335,
            -0.1533929977694741,
        ],
        [2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "ZXY",
        [
            0.6324555320336759,
            -0.6324555320336759,
            -0.31622776601683794,
            0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "ZXY",
        [
            0.6324555320336759,
            0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "ZXY",
        [
            -0.1533929977694741,
            0.1533929977694741,
            -0.6902684899626335,
            0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "ZXY",
        [
            -0.1533929977694741,
            -0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "zxy",
        [
            0.6324555320336759,
            -0.6324555320336759,
            0.31622776601683794,
            0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "zxy",
        [
            0.6324555320336759,
            0.6324555320336759,
            0.31622776601683794,
            -0.31622776601683794,
        ],
        [-0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "zxy",
        [
            -0.1533929977694741,
            0.1533929977694741,
            0.6902684899626335,
            0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "zxy",
        [
            -0.1533929977694741,
            -0.1533929977694741,
            0.6902684899626335,
            -0.6902684899626335,
        ],
        [2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "ZYX",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.6324555320336759,
            0.31622776601683794,
        ],
        [0.9272952180016122, -FRAC_PI_2, 0.0],
    ),
    (
        "ZYX",
        [
            0.6324555320336759,
            -0.31622776601683794,
            0.6324555320336759,
            0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, 0.0],
    ),
    (
        "ZYX",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.1533929977694741,
            0.6902684899626335,
        ],
        [-2.7042547618419093, -FRAC_PI_2, 0.0],
    ),
    (
        "ZYX",
        [
            -0.1533929977694741,
            -0.6902684899626335,
            -0.1533929977694741,
            0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, 0.0],
    ),
    (
        "zyx",
        [
            0.6324555320336759,
            0.31622776601683794,
            -0.6324555320336759,
            -0.31622776601683794,
        ],
        [-0.9272952180016122, -FRAC_PI_2, -0.0],
    ),
    (
        "zyx",
        [
            0.6324555320336759,
            0.31622776601683794,
            0.6324555320336759,
            0.31622776601683794,
        ],
        [0.9272952180016122, FRAC_PI_2, -0.0],
    ),
    (
        "zyx",
        [
            -0.1533929977694741,
            0.6902684899626335,
            0.1533929977694741,
            -0.6902684899626335,
        ],
        [2.7042547618419093, -FRAC_PI_2, -0.0],
    ),
    (
        "zyx",
        [
            -0.1533929977694741,
            0.6902684899626335,
            -0.1533929977694741,
            0.6902684899626335,
        ],
        [-2.7042547618419093, FRAC_PI_2, -0.0],
    ),
];

/// `x - y` reduced to (-pi, pi].
fn wrapped(x: f64, y: f64) -> f64 {
    let d = (x - y).rem_euclid(2.0 * PI);
    if d > PI { d - 2.0 * PI } else { d }
}

#[test]
fn default_at_the_lock_is_scipys() {
    for (seq, wxyz, scipy) in SCIPY_LOCKS {
        let c: EulerConvention = seq.parse().unwrap();
        let q = UnitQuaternion::from_wxyz(*wxyz).unwrap();
        let e = EulerAngles::from_quaternion(q, c);
        assert!(
            e.gimbal_lock().is_some(),
            "{seq} {wxyz:?}: not an exact lock"
        );
        assert_eq!(e.lock_distance(), 0.0, "{seq}");
        assert_eq!(e.angles()[2], 0.0, "{seq}: the third angle is 0");
        for (x, y) in e.angles().iter().zip(scipy) {
            assert!(
                wrapped(*x, *y).abs() <= 4.0 * EPS,
                "{seq}: {:?} vs scipy {scipy:?}",
                e.angles()
            );
        }
        assert!(e.to_quaternion().angle_to(q) <= 4.0 * EPS, "{seq}");
        // The matrix path lands on the same triple (to the rounding of the conversion).
        let m = EulerAngles::from_rotation_matrix(q.to_rotation_matrix(), c);
        assert!(m.to_quaternion().angle_to(q) <= 8.0 * EPS, "{seq}");
        // Split: the old even split; the same rotation.
        let s = EulerAngles::from_quaternion_with(q, c, LockPolicy::Split).unwrap();
        assert!(s.to_quaternion().angle_to(q) <= 4.0 * EPS, "{seq}");
        assert!(
            wrapped(s.angles()[0], s.angles()[2].abs()).abs() <= 4.0 * EPS
                || wrapped(s.angles()[0], -s.angles()[2]).abs() <= 4.0 * EPS
        );
    }
}

#[test]
fn split_is_the_old_behaviour() {
    let q = UnitQuaternion::from_axis_angle(rotkit::UnitVector3::z_axis(), 0.5);
    let zyz: EulerConvention = "ZYZ".parse().unwrap();
    assert_eq!(
        EulerAngles::from_quaternion(q, zyz).angles(),
        [0.5, 0.0, 0.0]
    );
    let s = EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Split).unwrap();
    assert_eq!(s.angles(), [0.25, 0.0, 0.25]);
    // A non-finite hint is an error, not NaN angles.
    let bad = LockPolicy::Nearest([0.0, f64::NAN, 0.0]);
    assert!(EulerAngles::from_quaternion_with(q, zyz, bad).is_err());
    assert!(EulerAngles::from_rotation_matrix_with(q.to_rotation_matrix(), zyz, bad).is_err());
}

/// The exact middle angle (column t of the exact matrix, independent of the library's row).
fn exact_middle(m: &M3, c: EulerConvention) -> R {
    let ax = c.sequence.axes();
    let (f, s, t) = match c.frame {
        Frame::Intrinsic => (ax[0].index(), ax[1].index(), ax[2].index()),
        Frame::Extrinsic => (ax[2].index(), ax[1].index(), ax[0].index()),
    };
    let hyp = |a: &R, b: &R| (a.sq() + b.sq()).sqrt();
    if f == t {
        let o = 3 - f - s;
        hyp(m.get(s, f), m.get(o, f)).atan2(m.get(f, f))
    } else {
        let sign = if (f + 1) % 3 == s { 1.0 } else { -1.0 };
        (m.get(f, t) * sign).atan2(&hyp(m.get(s, t), m.get(t, t)))
    }
}

/// The exact distance from the lock of the rotation of an exact matrix.
fn exact_distance(m: &M3, c: EulerConvention) -> R {
    let mid = exact_middle(m, c);
    if c.sequence.is_proper() {
        let other = R::pi() - &mid;
        mid.min(other)
    } else {
        R::pi() * 0.5 - mid.abs()
    }
}

fn exact_rotation_r(angles: [R; 3], c: EulerConvention) -> Q {
    let ax = c.sequence.axes();
    let e = |i: usize| Q::about(ax[i].index(), &angles[i]);
    match c.frame {
        Frame::Intrinsic => e(0).mul(&e(1)).mul(&e(2)),
        Frame::Extrinsic => e(2).mul(&e(1)).mul(&e(0)),
    }
}

/// The relative error; a reference below 1e-40 is a rotation exactly at the lock (the
/// reference's own normalisation leaves ~1e-58), where the distance must be exactly 0.
fn rel_err(out: f64, r: &R, eps: f64) -> f64 {
    if r.abs().to_f64() < 1e-40 {
        if out == 0.0 { 0.0 } else { f64::INFINITY }
    } else {
        scalar_rel_err(out, r, eps)
    }
}

/// The worst relative error of `lock_distance` (in T's eps) over every convention, at 10^-k
/// (k = 1..17) from every lock, from quaternion and matrix input.
fn worst_distance<T: Real>(to_t: fn(f64) -> T, worst_alt: &mut [f64; 2]) -> (f64, f64) {
    let eps = T::EPSILON.to_f64();
    let mut rng = Rng(11);
    let (mut wq, mut wm) = (0.0f64, 0.0f64);
    for c in EulerConvention::all() {
        let locks = if c.sequence.is_proper() {
            vec![(R::zero(), 1.0), (R::pi(), -1.0)]
        } else {
            vec![(R::pi() * 0.5, -1.0), (-(R::pi() * 0.5), 1.0)]
        };
        for (lock, inward) in locks {
            for k in 1..=17 {
                let mid = &lock + &(R::one() / R::from_f64(10f64.powi(k)) * inward);
                let outer = |rng: &mut Rng| R::from_f64(rng.range(-3.0, 3.0));
                let exact = exact_rotation_r([outer(&mut rng), mid, outer(&mut rng)], c);
                let wxyz = exact.to_wxyz_f64().map(|x| to_t(x).to_f64());
                let q = UnitQuaternion::from_wxyz_unchecked(wxyz.map(to_t));
                // The reference: the rotation of the quaternion as given (normalised exactly).
                let given = Q::from_wxyz_f64(wxyz).normalized();
                let d_ref = exact_distance(&given.to_matrix(), c);
                let e = EulerAngles::from_quaternion(q, c);
                let err = rel_err(e.lock_distance().to_f64(), &d_ref, eps);
                assert!(
                    err <= 4.0,
                    "{c} 1e-{k} from quaternion: {err:.2} eps {wxyz:?}"
                );
                wq = wq.max(err);
                // The alternate, through Nearest (from the half-angle form: within 4 eps) and
                // by the method (from the rounded angles: one more rounding of each outer
                // angle plus pi, up to 1 eps each, so 6 eps).
                let by_method = e.alternate();
                let hint = LockPolicy::Nearest(by_method.angles());
                let nearest = EulerAngles::from_quaternion_with(q, c, hint).unwrap();
                for (i, alt) in [by_method, nearest].into_iter().enumerate() {
                    let a = alt.angles().map(|x| R::from_f64(x.to_f64()));
                    let rot = exact_rotation_r(a, c).angle_between(&given).to_f64() / eps;
                    let bar = [6.0, 4.0][i];
                    assert!(
                        rot <= bar,
                        "{c} 1e-{k} alternate {i}: rotation {rot:.2} eps"
                    );
                    worst_alt[i] = worst_alt[i].max(rot);
                }
                let r = q.to_rotation_matrix();
                let rows = r.to_rows().map(|row| row.map(|x| x.to_f64()));
                let d_ref = exact_distance(&M3::from_rows_f64(rows).polar(), c);
                let e = EulerAngles::from_rotation_matrix(r, c);
                let err = rel_err(e.lock_distance().to_f64(), &d_ref, eps);
                assert!(err <= 4.0, "{c} 1e-{k} from matrix: {err:.2} eps");
                wm = wm.max(err);
            }
        }
    }
    (wq, wm)
}

#[test]
fn lock_distance_is_relatively_accurate_near_every_lock() {
    let mut alt = [0.0; 2];
    let (q, m) = worst_distance::<f64>(|x| x, &mut alt);
    println!("f64 lock_distance: quaternion {q:.2} eps, matrix {m:.2} eps (relative)");
    println!(
        "f64 alternate: alternate() {:.2} eps, Nearest {:.2} eps",
        alt[0], alt[1]
    );
    let mut alt = [0.0; 2];
    let (q, m) = worst_distance::<f32>(|x| x as f32, &mut alt);
    println!("f32 lock_distance: quaternion {q:.2} eps, matrix {m:.2} eps (relative)");
    println!(
        "f32 alternate: alternate() {:.2} eps, Nearest {:.2} eps",
        alt[0], alt[1]
    );
}

#[test]
fn lock_distance_of_given_angles() {
    let zyz: EulerConvention = "ZYZ".parse().unwrap();
    let zyx: EulerConvention = "ZYX".parse().unwrap();
    assert_eq!(
        EulerAngles::new([0.1, 0.25, 0.3], zyz).lock_distance(),
        0.25
    );
    assert_eq!(
        EulerAngles::new([0.1, -0.25, 0.3], zyz).lock_distance(),
        0.25
    );
    let d = EulerAngles::new([0.1, PI - 0.25, 0.3], zyz).lock_distance();
    assert!((d - 0.25).abs() <= EPS);
    let d = EulerAngles::new([0.1, -FRAC_PI_2 + 0.25, 0.3], zyx).lock_distance();
    assert!((d - 0.25).abs() <= EPS);
    // Reduced modulo 2 pi; never negative.
    let d = EulerAngles::new([0.1, 4.0 * PI + 0.25, 0.3], zyz).lock_distance();
    assert!((d - 0.25).abs() <= 8.0 * EPS, "{d}");
    assert!(EulerAngles::new([0.0, PI, 0.0], zyz).lock_distance() >= 0.0);
    assert!(
        EulerAngles::new([0.0, 1e300, 0.0], zyz)
            .lock_distance()
            .is_finite()
    );
}

/// A joint path through the lock (the middle angle changes sign, or crosses pi/2): with the
/// previous triple as the hint, each step moves the joints only by the path's own step,
/// where the canonical triples jump by pi.
#[test]
fn nearest_keeps_joints_continuous_through_the_lock() {
    for c in EulerConvention::all() {
        let lock = if c.sequence.is_proper() {
            0.0
        } else {
            FRAC_PI_2
        };
        let path = |i: i32| {
            let t = f64::from(i) / 100.0;
            // Passes the lock at t = 0.5 (exactly for proper sequences: middle 0.0).
            [0.3 + t, lock + (t - 0.5), -0.2 + 2.0 * t]
        };
        let mut prev = path(0);
        let mut jumps_canonical = 0;
        for i in 1..=100 {
            let truth = path(i);
            let q = EulerAngles::new(truth, c).to_quaternion();
            let e = EulerAngles::from_quaternion_with(q, c, LockPolicy::Nearest(prev)).unwrap();
            assert!(e.to_quaternion().angle_to(q) <= 8.0 * EPS, "{c} step {i}");
            let step: f64 = e
                .angles()
                .iter()
                .zip(prev)
                .map(|(x, y)| wrapped(*x, y).abs())
                .fold(0.0, f64::max);
            // The path moves at most 0.02 per step; at the exact lock the hint's distribution
            // of the sum is kept.
            assert!(
                step <= 0.05,
                "{c} step {i}: {:?} after {prev:?}",
                e.angles()
            );
            if e.gimbal_lock().is_none() && (truth[1] - lock).abs() > 0.05 {
                // Away from the lock the path itself (which is a solution) is found.
                for (x, y) in e.angles().iter().zip(truth) {
                    assert!(
                        wrapped(*x, y).abs() <= 1e-12,
                        "{c} step {i}: {:?} vs {truth:?}",
                        e.angles()
                    );
                }
            }
            let canon = EulerAngles::from_quaternion(q, c).angles();
            if canon
                .iter()
                .zip(prev)
                .any(|(x, y)| wrapped(*x, y).abs() > 1.0)
            {
                jumps_canonical += 1;
            }
            prev = e.angles();
        }
        // The canonical triples do jump on one side of the lock.
        assert!(jumps_canonical > 0, "{c}");
    }
}

#[test]
fn nearest_at_the_lock_distributes_towards_the_hint() {
    let zyz: EulerConvention = "ZYZ".parse().unwrap();
    let q = UnitQuaternion::from_axis_angle(rotkit::UnitVector3::z_axis(), 1.0);
    // Hint sum 0.6 + 0.2 = 0.8: the missing 0.2 shared, (0.7, 0, 0.3).
    let e =
        EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Nearest([0.6, 0.0, 0.2])).unwrap();
    let [a, b, c] = e.angles();
    assert!((a - 0.7).abs() <= 4.0 * EPS && b == 0.0 && (c - 0.3).abs() <= 4.0 * EPS);
    // Hints across the half turn: compared modulo 2 pi, result in (-pi, pi].
    let h = [3.0, 0.0, -2.0 * PI + 3.0];
    let q = EulerAngles::new([3.1, 0.0, 3.1], zyz).to_quaternion();
    let e = EulerAngles::from_quaternion_with(q, zyz, LockPolicy::Nearest(h)).unwrap();
    assert!(e.angles().iter().all(|x| *x > -PI && *x <= PI));
    assert!(
        wrapped(e.angles()[0], 3.1).abs() < 1e-12 && wrapped(e.angles()[2], 3.1).abs() < 1e-12,
        "{:?}",
        e.angles()
    );
}

#[test]
fn alternate_is_the_same_rotation_in_its_ranges() {
    let mut rng = Rng(3);
    for c in EulerConvention::all() {
        for _ in 0..200 {
            let q = rng.uniform_quaternion();
            let e = EulerAngles::from_quaternion(q, c);
            let f = e.alternate();
            assert!(f.to_quaternion().angle_to(q) <= 8.0 * EPS, "{c}");
            let [a, b, g] = f.angles();
            assert!(
                a > -PI && a <= PI && g > -PI && g <= PI,
                "{c} {:?}",
                f.angles()
            );
            if c.sequence.is_proper() {
                assert!((-PI..=0.0).contains(&b), "{c} {b}");
                assert_eq!(b, -e.angles()[1]);
            } else {
                assert!(b.abs() >= FRAC_PI_2 && b.abs() <= PI, "{c} {b}");
            }
            assert_eq!(f.lock_distance(), e.lock_distance());
            // The alternate is what Nearest picks for a hint at it, and the triple of the
            // matrix path too.
            let n =
                EulerAngles::from_quaternion_with(q, c, LockPolicy::Nearest(f.angles())).unwrap();
            for (x, y) in n.angles().iter().zip(f.angles()) {
                assert!(wrapped(*x, y).abs() <= 4.0 * EPS, "{c}");
            }
            let r: RotationMatrix = q.to_rotation_matrix();
            let n = EulerAngles::from_rotation_matrix_with(r, c, LockPolicy::Nearest(f.angles()))
                .unwrap();
            for (x, y) in n.angles().iter().zip(f.angles()) {
                assert!(wrapped(*x, y).abs() <= 1e-12, "{c}");
            }
        }
    }
}

fn coordinate_axes(c: EulerConvention) -> rotkit::DavenportAxes {
    let unit = |a: rotkit::Axis| match a {
        rotkit::Axis::X => rotkit::UnitVector3::x_axis(),
        rotkit::Axis::Y => rotkit::UnitVector3::y_axis(),
        rotkit::Axis::Z => rotkit::UnitVector3::z_axis(),
    };
    rotkit::DavenportAxes::new(c.sequence.axes().map(unit), c.frame).unwrap()
}

/// Davenport angles on coordinate axes: the same choice at an exact (proper) lock as Euler
/// angles (so as scipy's), the same lock distance, and Nearest continuous through the lock.
#[test]
fn davenport_follows_the_same_policies() {
    for (seq, wxyz, scipy) in SCIPY_LOCKS {
        let c: EulerConvention = seq.parse().unwrap();
        let q = UnitQuaternion::from_wxyz(*wxyz).unwrap();
        let axes = coordinate_axes(c);
        let (a, lock) = axes.from_quaternion(q);
        assert!(axes.to_quaternion(a).angle_to(q) <= 8.0 * EPS, "{seq}");
        if !c.sequence.is_proper() {
            // The turn by -lambda = -+pi/2 that makes the axes proper is rounded (sin and cos
            // of pi/4), so a Tait-Bryan lock is not exact for Davenport axes.
            continue;
        }
        assert!(lock.is_some(), "{seq}");
        assert_eq!(a[2], 0.0, "{seq}");
        for (x, y) in a.iter().zip(scipy) {
            assert!(
                wrapped(*x, *y).abs() <= 4.0 * EPS,
                "{seq}: {a:?} vs scipy {scipy:?}"
            );
        }
        assert_eq!(axes.lock_distance(q), 0.0);
    }
    let mut rng = Rng(9);
    for c in EulerConvention::all() {
        let axes = coordinate_axes(c);
        for _ in 0..50 {
            let q = rng.uniform_quaternion();
            let d = EulerAngles::from_quaternion(q, c).lock_distance();
            // Relative for proper axes; absolute where the turn by lambda is rounded.
            let scale = if c.sequence.is_proper() { d } else { 1.0 };
            let dd = axes.lock_distance(q);
            assert!((dd - d).abs() <= 4.0 * EPS * scale, "{c}: {dd} vs {d}");
            // The alternate through Nearest is a solution.
            let e = EulerAngles::from_quaternion(q, c).alternate();
            let (n, _) = axes
                .from_quaternion_with(q, LockPolicy::Nearest(e.angles()))
                .unwrap();
            for (x, y) in n.iter().zip(e.angles()) {
                assert!(
                    wrapped(*x, y).abs() <= 1e-12,
                    "{c}: {n:?} vs {:?}",
                    e.angles()
                );
            }
        }
    }
    // A path through the lock about skew axes.
    let n1 = rotkit::UnitVector3::new(1.0, 1.0, 0.0).unwrap();
    let n2 = rotkit::UnitVector3::z_axis();
    let axes = rotkit::DavenportAxes::new([n1, n2, n1], Frame::Intrinsic).unwrap();
    let path = |i: i32| {
        let t = f64::from(i) / 100.0;
        [0.3 + t, t - 0.5, -0.2 + 2.0 * t]
    };
    let mut prev = path(0);
    for i in 1..=100 {
        let q = axes.to_quaternion(path(i));
        let (a, _) = axes
            .from_quaternion_with(q, LockPolicy::Nearest(prev))
            .unwrap();
        let step = a
            .iter()
            .zip(prev)
            .map(|(x, y)| wrapped(*x, y).abs())
            .fold(0.0, f64::max);
        assert!(step <= 0.05, "step {i}: {a:?} after {prev:?}");
        assert!(axes.to_quaternion(a).angle_to(q) <= 8.0 * EPS);
        prev = a;
    }
    assert!(
        axes.from_quaternion_with(
            UnitQuaternion::identity(),
            LockPolicy::Nearest([f64::INFINITY; 3])
        )
        .is_err()
    );
}

/// scipy 1.17.1's `Rotation.from_euler(seq, angles).as_quat(scalar_first=True)` for one-,
/// two- and three-axis sequences.
const SCIPY_SHORT: &[(&str, &[f64], [f64; 4])] = &[
    (
        "z",
        &[0.3],
        [0.9887710779360422, 0.0, 0.0, 0.14943813247359922],
    ),
    (
        "X",
        &[-1.2],
        [0.8253356149096783, -0.5646424733950354, 0.0, 0.0],
    ),
    (
        "y",
        &[2.9],
        [0.12050276936736662, 0.0, 0.9927129910375885, 0.0],
    ),
    (
        "zx",
        &[0.3, 0.5],
        [
            0.9580325796404553,
            0.2446258794777393,
            -0.036971585637570345,
            0.14479246283091116,
        ],
    ),
    (
        "ZX",
        &[0.3, 0.5],
        [
            0.9580325796404553,
            0.2446258794777393,
            0.036971585637570345,
            0.14479246283091116,
        ],
    ),
    (
        "XY",
        &[-0.7, 1.1],
        [
            0.800838273055953,
            -0.29232878941621104,
            0.4909981202112723,
            -0.1792283047852886,
        ],
    ),
    (
        "yz",
        &[2.0, -2.5],
        [
            0.17036939949395286,
            0.7985430222166919,
            0.2653346188166992,
            -0.5127385780712221,
        ],
    ),
    (
        "YZ",
        &[2.0, -2.5],
        [
            0.17036939949395286,
            -0.7985430222166919,
            0.2653346188166992,
            -0.5127385780712221,
        ],
    ),
    (
        "xy",
        &[0.1, 3.0],
        [
            0.07064879858522952,
            0.0035353865758842333,
            0.9962483776134727,
            -0.049853970782137054,
        ],
    ),
    (
        "ZYX",
        &[0.1, 0.2, 0.3],
        [
            0.9833474432563558,
            0.1435721750273919,
            0.10602051106179562,
            0.034270798550482096,
        ],
    ),
    (
        "zyz",
        &[0.4, -0.5, 0.6],
        [
            0.8503006452922328,
            0.024699182544331677,
            -0.24616796996452525,
            0.4645213596389285,
        ],
    ),
];

#[test]
fn one_and_two_axis_sequences_match_scipy() {
    for (seq, angles, scipy) in SCIPY_SHORT {
        let axes: rotkit::EulerAxes = seq.parse().unwrap();
        assert_eq!(axes.len(), angles.len());
        assert_eq!(axes.to_string(), *seq);
        let q = axes.to_quaternion(angles).unwrap();
        let s = UnitQuaternion::from_wxyz(*scipy).unwrap();
        assert!(
            q.angle_to(s) <= 4.0 * EPS,
            "{seq}: {:?} vs {scipy:?}",
            q.to_wxyz()
        );
        let r = axes.to_rotation_matrix(angles).unwrap();
        assert!(r.to_quaternion().angle_to(s) <= 8.0 * EPS, "{seq}");
    }
    // scipy's refusals: consecutive equal axes, more than three, mixed case, wrong counts.
    for bad in ["zz", "XYZX", "Zx", "", "xw"] {
        assert!(bad.parse::<rotkit::EulerAxes>().is_err(), "{bad}");
    }
    let zx: rotkit::EulerAxes = "zx".parse().unwrap();
    assert!(zx.to_quaternion(&[0.1, 0.2, 0.3]).is_err());
    assert!(zx.to_quaternion(&[0.1, f64::NAN]).is_err());
    assert_eq!(zx.convention(), None);
    let three: rotkit::EulerAxes = "ZYX".parse().unwrap();
    assert_eq!(three.convention(), Some("ZYX".parse().unwrap()));
    assert_eq!(rotkit::EulerAxes::from(three.convention().unwrap()), three);
}

/// Finite in, finite out: hard quaternions (exact locks, tiny and subnormal components) with
/// extreme hints give finite triples in range and a distance in [0, pi/2], f64 and f32.
#[test]
fn policies_are_finite_on_hard_inputs() {
    let tiny = [1e-300, 5e-324, 1e-160, 0.0, -0.0, 1e-17, 1.0, -1.0, 0.5];
    let hints = [
        [0.0; 3],
        [f64::MAX, -f64::MAX, 1e300],
        [1e17, -3.0 * PI, 7.0],
        [PI, PI, -PI],
    ];
    let mut rng = Rng(17);
    for c in EulerConvention::all() {
        for _ in 0..40 {
            let pick = |rng: &mut Rng| tiny[(rng.next() * tiny.len() as f64) as usize % tiny.len()];
            let raw = [
                pick(&mut rng),
                pick(&mut rng),
                pick(&mut rng),
                pick(&mut rng),
            ];
            let Ok(q) = UnitQuaternion::from_wxyz(raw) else {
                continue;
            };
            for h in hints {
                for policy in [LockPolicy::First, LockPolicy::Split, LockPolicy::Nearest(h)] {
                    let e = EulerAngles::from_quaternion_with(q, c, policy).unwrap();
                    let d = e.lock_distance();
                    assert!(
                        e.angles().iter().all(|x| x.is_finite() && x.abs() <= PI),
                        "{c} {raw:?} {h:?}: {:?}",
                        e.angles()
                    );
                    assert!((0.0..=FRAC_PI_2).contains(&d), "{c} {raw:?}: {d}");
                    assert!(
                        e.to_quaternion().angle_to(q) <= 8.0 * EPS,
                        "{c} {raw:?} {h:?}"
                    );
                    let q32 = UnitQuaternion::from_wxyz(raw.map(|x| x as f32));
                    if let Ok(q32) = q32 {
                        // f64 hints beyond f32's range become infinite: an error, not NaN.
                        let h32 = LockPolicy::Nearest(h.map(|x| x as f32));
                        if let Ok(e) = EulerAngles::from_quaternion_with(q32, c, h32) {
                            assert!(e.angles().iter().all(|x| x.is_finite()), "{c} f32");
                            assert!(e.lock_distance().is_finite());
                        }
                    }
                }
                let a = EulerAngles::from_quaternion(q, c).alternate();
                assert!(a.angles().iter().all(|x| x.is_finite()));
            }
        }
    }
}
