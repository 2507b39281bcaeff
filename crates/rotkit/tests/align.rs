//! Wahba's problem and the rotation between two vectors.

mod common;
mod reference;
use common::Rng;

use reference::{M3, Q, R, V3};
use rotkit::uses::align::align_vectors;
use rotkit::uses::nearest::nearest_rotation;
use rotkit::{Error, Matrix3, UnitQuaternion, UnitVector3, Vector3};

const EPS: f64 = f64::EPSILON;

/// The optimum of Wahba's problem at 192 bits: Newton's iteration on the exact
/// `B = sum w a b^T` from `start`, `R <- exp(H^-1 g) R` with `S = B R^T`, gradient
/// `g = vee(S - S^T)`, Hessian `H = tr(S) I - (S + S^T) / 2`, to convergence. `H` positive
/// definite at the end makes it the global optimum (Wahba's other critical points are saddles
/// or minima). Also returns the condition number `(s1 + s2) / (s2 + s3)` of the fit (the ratio
/// of H's extreme eigenvalues, bounded by |H|_F |H^-1|_F): how far rounding of B's size moves it.
fn reference_fit<T: rotkit::Real>(
    a: &[Vector3<T>],
    b: &[Vector3<T>],
    w: &[T],
    start: UnitQuaternion<T>,
) -> (Q, f64) {
    let v3 = |v: Vector3<T>| V3::from_f64([v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]);
    let mut bm = M3::from_fn(|_, _| R::zero());
    for i in 0..a.len() {
        let (ai, bi, wi) = (v3(a[i]), v3(b[i]), R::from_f64(w[i].to_f64()));
        bm = bm.add(&M3::from_fn(|r, c| &(&ai.0[r] * &bi.0[c]) * &wi));
    }
    let s0 = start.to_wxyz();
    let q = Q::from_wxyz_f64(s0.map(|x| x.to_f64())).normalized();
    reference::wahba_newton(&bm, q, 60).expect("reference fit did not converge")
}

/// The angle between a computed rotation and the reference, in units of eps.
fn angle_err<T: rotkit::Real>(q: UnitQuaternion<T>, r: &Q) -> f64 {
    let eps = T::EPSILON.to_f64();
    let w = q.to_wxyz().map(|x| x.to_f64());
    Q::from_wxyz_f64(w).angle_between(r).to_f64() / eps
}

#[test]
fn exact_data_is_recovered() {
    let mut rng = Rng(1);
    for _ in 0..200 {
        let r = rng.box_quaternion();
        let b: Vec<Vector3> = (0..5).map(|_| rng.vector()).collect();
        let a: Vec<Vector3> = b.iter().map(|v| r * *v).collect();
        let fit = align_vectors(&a, &b, None).unwrap();
        assert!(
            fit.rotation.angle_to(r) < 1e-14,
            "{}",
            fit.rotation.angle_to(r)
        );
        assert!(fit.rssd < 1e-14);
        assert!(fit.sensitivity.is_some());
    }
}

#[test]
fn noisy_data_is_the_reference_optimum_whatever_the_sign_of_det_b() {
    // For det B > 0 the optimum is also the orthogonal polar factor of B (Kabsch); for
    // det B <= 0 it is not, and the 192-bit optimum is the reference. Both are counted.
    let mut rng = Rng(2);
    let (mut positive, mut negative) = (0, 0);
    let mut worst = 0.0f64;
    for t in 0..300 {
        let r = rng.box_quaternion();
        let n = 3 + t % 6;
        let b: Vec<Vector3> = (0..n).map(|_| rng.vector()).collect();
        // Noise up to 1.5 so that det B < 0 occurs often.
        let size = [0.05, 0.5, 1.5][t % 3];
        let a: Vec<Vector3> = b.iter().map(|v| r * *v + rng.vector() * size).collect();
        let w: Vec<f64> = (0..n).map(|_| rng.range(0.2, 2.0)).collect();
        let mut bm = Matrix3::ZERO;
        for i in 0..n {
            bm = bm
                + Matrix3::from_col_vectors(a[i] * b[i].x, a[i] * b[i].y, a[i] * b[i].z)
                    .scale(w[i]);
        }
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        if bm.determinant() > 0.0 {
            positive += 1;
            let kabsch = nearest_rotation(bm).unwrap().to_quaternion();
            assert!(fit.rotation.angle_to(kabsch) < 1e-12);
        } else {
            negative += 1;
        }
        let (reference, cond) = reference_fit(&a, &b, &w, fit.rotation);
        let err = angle_err(fit.rotation, &reference);
        worst = worst.max(err / cond.max(1.0));
        assert!(
            err <= 4.0 + 4.0 * cond,
            "case {t}: {err} eps, condition {cond}"
        );
        // And it is a minimum: small perturbations do not lower the loss.
        let loss = |q: UnitQuaternion| {
            (0..n)
                .map(|i| w[i] * (a[i] - q * b[i]).norm_squared())
                .sum::<f64>()
        };
        let best = loss(fit.rotation);
        assert!((best.sqrt() - fit.rssd).abs() < 1e-12);
        for _ in 0..10 {
            let axis = UnitVector3::from_vector(rng.vector()).unwrap();
            let q = fit.rotation * UnitQuaternion::from_axis_angle(axis, 1e-4);
            assert!(loss(q) >= best);
        }
    }
    println!(
        "det B > 0: {positive}, det B <= 0: {negative}; worst {worst:.2} eps per unit condition"
    );
    assert!(positive > 50 && negative > 20, "{positive} {negative}");
}

#[test]
fn single_and_parallel_pairs_give_the_smallest_rotation() {
    let a = [Vector3::new(0.0, 0.0, 2.0)];
    let b = [Vector3::new(1.0, 0.0, 0.0)];
    let fit = align_vectors(&a, &b, None).unwrap();
    assert!((fit.rotation * Vector3::X - Vector3::Z).norm() < 1e-15);
    assert!((fit.rotation.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!(fit.sensitivity.is_none());
    // Antiparallel single pair: a half turn.
    let fit = align_vectors(&[Vector3::new(-1.0, 0.0, 0.0)], &[Vector3::X], None).unwrap();
    assert!((fit.rotation * Vector3::X + Vector3::X).norm() < 1e-15);
    assert!(fit.rssd < 1e-15);
    // Antiparallel pairs among others are fine.
    let r = UnitQuaternion::from_axis_angle(UnitVector3::z_axis(), std::f64::consts::PI);
    let b = [Vector3::X, Vector3::Y, Vector3::new(1.0, 1.0, 1.0)];
    let a = b.map(|v| r * v);
    let fit = align_vectors(&a, &b, None).unwrap();
    assert!(fit.rotation.angle_to(r) < 1e-14);
}

#[test]
fn sensitivity_of_an_orthonormal_triad() {
    let b: [Vector3; 3] = [Vector3::X, Vector3::Y, Vector3::Z];
    let fit = align_vectors(&b, &b, None).unwrap();
    let s = fit.sensitivity.unwrap();
    for i in 0..3 {
        for j in 0..3 {
            let e = if i == j { 0.5 } else { 0.0 };
            assert!((s.get(i, j) - e).abs() < 1e-15, "{s:?}");
        }
    }
}

#[test]
fn rotation_arc_is_accurate_for_nearly_parallel_and_opposite_vectors() {
    let mut rng = Rng(3);
    for _ in 0..500 {
        let f = rng.vector();
        for t in [
            f * 3.0,
            -f,
            f + rng.vector() * 1e-9,
            -f + rng.vector() * 1e-9,
            rng.vector(),
        ] {
            let q = UnitQuaternion::from_rotation_arc(f, t).unwrap();
            let got = q * (f / f.norm());
            assert!(
                (got - t / t.norm()).norm() < 1e-14,
                "{got:?} vs {:?} f {f:?} t {t:?} q {:?}",
                t / t.norm(),
                q.to_wxyz()
            );
        }
    }
    assert!(UnitQuaternion::from_rotation_arc(Vector3::<f64>::ZERO, Vector3::X).is_err());
}

#[test]
fn bad_input_is_an_error() {
    let v: [Vector3; 1] = [Vector3::X];
    assert!(matches!(
        align_vectors::<f64>(&[], &[], None),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &[Vector3::X, Vector3::Y], None),
        Err(Error::WrongLength { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &v, Some(&[-1.0])),
        Err(Error::BadWeight { .. })
    ));
    assert!(matches!(
        align_vectors(&v, &v, Some(&[0.0])),
        Err(Error::ZeroTotalWeight)
    ));
    assert!(matches!(
        align_vectors(&[Vector3::new(f64::NAN, 0.0, 0.0)], &v, None),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        align_vectors(&[Vector3::<f64>::ZERO], &[Vector3::ZERO], None),
        Err(Error::ZeroNorm { .. })
    ));
}

mod nearest {
    //! The nearest rotation to a noisy matrix against the arbitrary-precision polar factor
    //! (the SVD optimum), for noise from 1e-12 to 1e-1.
    use crate::Rng;
    use crate::reference::{M3, mat_err};
    use rotkit::Matrix3;
    use rotkit::uses::nearest::nearest_rotation;

    #[test]
    fn within_1e_14_of_the_optimum_for_noise_up_to_1e_1() {
        let mut rng = Rng(77);
        for k in [12, 9, 6, 3, 2, 1] {
            let noise = 10f64.powi(-k);
            let mut worst = 0.0f64;
            for _ in 0..40 {
                let r = rng.box_quaternion().to_rotation_matrix().to_rows();
                let mut m = r;
                for row in &mut m {
                    for x in row.iter_mut() {
                        *x += noise * rng.range(-1.0, 1.0);
                    }
                }
                let got = nearest_rotation(Matrix3::from_rows(m)).unwrap().to_rows();
                let exact = M3::from_rows_f64(m).polar();
                worst = worst.max(mat_err(got, &exact, 1.0));
            }
            println!("noise 1e-{k}: largest entry error {worst:.2e}");
            assert!(worst < 1e-14, "noise 1e-{k}: {worst:e}");
        }
    }
}

/// scipy's outputs, from tests/data/align_scipy.py (run with the command at its top).
struct Case {
    a: &'static [[f64; 3]],
    b: &'static [[f64; 3]],
    w: &'static [f64],
    q: [f64; 4],
    rssd: f64,
    sens: [[f64; 3]; 3],
}

const SCIPY: &[Case] = &[
    // 6 pairs, noise 0.1
    Case {
        a: &[
            [-0.3360949831350881, -1.560522783361191, -0.719567817219471],
            [
                0.6491419817586843,
                -0.03685214660792874,
                -0.026919251377267375,
            ],
            [0.39767184130003763, -0.656207019652511, -0.9482113901998065],
            [
                -0.9008958164147651,
                -0.8522707726367984,
                -0.23423892115519096,
            ],
            [0.816104425489944, 1.232988189328067, 0.848176244946663],
            [
                2.172970388619183,
                -0.007866445286180995,
                -2.0782745000127187,
            ],
        ],
        b: &[
            [-0.6909061239286349, 0.8578473085255185, -1.2715312649321298],
            [
                -0.11618878506833982,
                -0.4594035452747515,
                -0.3736120818116138,
            ],
            [0.196649576598393, 0.08277995695895546, -1.3843434870851883],
            [-0.5021826976437356, 1.0505533116109547, -0.5045290375222324],
            [0.4808951717400021, -1.218934648287897, 0.8018877717292837],
            [1.6815931788285745, -1.173772136291994, -2.275504383699139],
        ],
        w: &[
            0.8321233274656574,
            1.0561675798279024,
            2.2369495689946266,
            2.069844818688748,
            2.393960054817529,
            0.47514121136978055,
        ],
        q: [
            0.6245145785826636,
            -0.401745334524944,
            0.09952021475997581,
            0.6623276788563855,
        ],
        rssd: 0.5786831318353161,
        sens: [
            [
                0.11364342510452254,
                0.03326929289635142,
                0.004271137718589661,
            ],
            [0.03326929289635142, 0.14990355193903776, 0.051921195495909],
            [0.004271137718589661, 0.051921195495909, 0.12490775453466087],
        ],
    },
    // 4 pairs, noise 0.01
    Case {
        a: &[
            [-0.7946481239945606, 1.1759780524570171, 0.5067608588302764],
            [0.5639524285841063, 1.519630617934048, 0.26038643933729605],
            [-0.4954376925295034, -1.286535794254588, 1.6908218486598274],
            [0.30176530867237716, 0.735579148269448, 0.4018470966034477],
        ],
        b: &[
            [0.7654937659165898, -0.435647001334184, 1.2030423042782838],
            [
                1.4526217939241308,
                -0.7738687242026719,
                0.012296767111040758,
            ],
            [-1.807727379913998, -1.0990723998576677, 0.5320942706683086],
            [0.6254171806587654, -0.6355821614975534, 0.06784136312695664],
        ],
        w: &[
            0.6862278828095836,
            0.7094667416406462,
            2.9772640568170647,
            1.110343145201897,
        ],
        q: [
            0.564936683057695,
            -0.5370788858257237,
            -0.27122629542938637,
            0.5646495472446781,
        ],
        rssd: 0.024084953208641145,
        sens: [
            [
                0.09359388536989348,
                0.0454070280520892,
                -0.050454798866058255,
            ],
            [
                0.0454070280520892,
                0.20948512275738274,
                -0.13107333824934284,
            ],
            [
                -0.050454798866058255,
                -0.13107333824934284,
                0.23086450260337732,
            ],
        ],
    },
    // 10 pairs, noise 0.3
    Case {
        a: &[
            [
                0.24358526971602018,
                0.3070594082395635,
                -0.42450534393892086,
            ],
            [0.8902592636354136, -1.7291294887809419, -1.8449828000510824],
            [1.4063433172248203, -0.6090502820347734, 0.12189145364921403],
            [-0.8325957537798734, 0.745008462552557, 0.6718565817327398],
            [
                -0.5778813102851974,
                -0.40211726303310824,
                -1.2632221993959813,
            ],
            [0.0357872755125771, 1.5759183097902774, -0.9619933452518087],
            [-1.3792090926556368, 2.012162733959121, 0.6122441289245688],
            [-0.6875544300535207, 0.15354516569141935, 0.2331623539026441],
            [
                -0.3562132487979469,
                -0.08330937688401113,
                -1.159888733404344,
            ],
            [
                -0.6897697695073568,
                -0.8980932328645802,
                -0.20655216724087033,
            ],
        ],
        b: &[
            [
                -0.28769548964481095,
                -0.1506794343115984,
                -0.5681368401597819,
            ],
            [-0.485894603959318, 1.8268018546991398, -1.7705182043675343],
            [
                -1.5387194319799395,
                -0.18430506339415267,
                -0.7289369835378334,
            ],
            [0.6606031242168111, -0.3726155745211585, 0.756593677745653],
            [0.7755787635572515, 0.7843317019786655, -0.9805165503894407],
            [0.5518699835070161, -1.7581030469484338, -1.3508086472852496],
            [1.8378863199202862, -1.2190928391774982, 0.7883438936705897],
            [0.47714433144645957, 0.27414741919208335, 0.5003236179376905],
            [0.3104994027447786, 0.7728368599458817, -0.7851301805256955],
            [
                -0.06075193581414058,
                0.7848665468618685,
                0.14618386895509713,
            ],
        ],
        w: &[
            0.5795284475207073,
            0.795749299185512,
            0.5942229875498275,
            1.482932192847508,
            2.8008515100836306,
            2.7749263769129535,
            2.7544968857741905,
            0.29676731371492815,
            2.846203622436768,
            1.1871390555325234,
        ],
        q: [
            0.18217616024131977,
            -0.13888106904751804,
            -0.08074953573799643,
            0.9700533015139146,
        ],
        rssd: 1.6881137969170494,
        sens: [
            [
                0.04532860167607206,
                -0.012787928492260537,
                -0.003769525923201498,
            ],
            [
                -0.012787928492260537,
                0.06902712545183352,
                0.008336445617125685,
            ],
            [
                -0.003769525923201498,
                0.008336445617125685,
                0.05079931259271258,
            ],
        ],
    },
    // 3 pairs, noise 0.05
    Case {
        a: &[
            [-0.0665994439990379, 0.10781382191607214, 0.0994688622999958],
            [
                -0.008037387746134628,
                -0.7937886405024848,
                -1.0346578849814085,
            ],
            [0.9176922055992328, 1.1325110731042523, 0.2441836078198866],
        ],
        b: &[
            [
                -0.06984553719807364,
                0.15613858256175095,
                0.06084216296809447,
            ],
            [0.7417993680458858, -0.9681218048268818, 0.5676897157860534],
            [
                -1.4439188107623886,
                -0.04290487727158535,
                -0.11164614280259579,
            ],
        ],
        w: &[1.3544518032833195, 2.461258920000801, 1.5106250811942261],
        q: [
            -0.0952481262454181,
            -0.4473368758249056,
            0.8426851698682831,
            0.2840760786444583,
        ],
        rssd: 0.13228708298239047,
        sens: [
            [0.3359705348944105, 0.20010526362203226, 0.12489306245251659],
            [0.20010526362203226, 0.7457974473791809, 0.39946475853883],
            [0.12489306245251659, 0.39946475853883, 0.5886528491384878],
        ],
    },
    // det B < 0 (reflected data)
    Case {
        a: &[
            [
                0.03831711582627001,
                -0.9237041311581513,
                -0.4879785059727941,
            ],
            [-0.431137328956128, -0.402408658506285, -1.3125035058599888],
            [
                -0.10020512879998567,
                -1.7123006524328306,
                -1.0164555881417592,
            ],
            [
                0.9561751201023334,
                -0.06385366976738416,
                -0.8062505515082303,
            ],
            [0.9144451248392216, 0.09932975832508195, 0.939369896941397],
        ],
        b: &[
            [
                0.014924518284365968,
                -0.7909714743842462,
                0.5209969588395735,
            ],
            [-0.3677940199304571, -0.4238996862473829, 1.3381077443771128],
            [-0.10478643285370887, -1.717322382227627, 1.015710358815701],
            [0.957787022538598, -0.044168749814202594, 0.737306939287084],
            [0.9616596121125441, 0.1235060109472654, -0.901538722774922],
        ],
        w: &[1.0, 1.0, 1.0, 1.0, 1.0],
        q: [
            0.6639905991686152,
            0.6739005948764937,
            -0.323982462033305,
            -0.0031363570666256475,
        ],
        rssd: 2.207666038376566,
        sens: [
            [0.1922414037082336, 0.1162902172092879, 0.15673232215375318],
            [0.1162902172092879, 0.6812052643261246, 0.6303989309765813],
            [0.15673232215375318, 0.6303989309765813, 0.8193447980936721],
        ],
    },
];

#[test]
fn agrees_with_scipy_on_rotation_rssd_and_sensitivity() {
    for (k, case) in SCIPY.iter().enumerate() {
        let a: Vec<Vector3> = case.a.iter().map(|v| Vector3::from(*v)).collect();
        let b: Vec<Vector3> = case.b.iter().map(|v| Vector3::from(*v)).collect();
        let fit = align_vectors(&a, &b, Some(case.w)).unwrap();
        let scipy = UnitQuaternion::from_wxyz(case.q).unwrap();
        assert!(fit.rotation.angle_to(scipy) < 1e-14, "case {k}");
        // scipy's rssd is sqrt(sum w (|a|^2 + |b|^2) - 2 sum s), which loses
        // eps sum w (|a|^2 + |b|^2) / (2 rssd) to cancellation; ours is the direct sum.
        let sum: f64 = (0..a.len())
            .map(|i| case.w[i] * (a[i].norm_squared() + b[i].norm_squared()))
            .sum();
        let tol = 1e-12 * case.rssd + 4.0 * EPS * sum / case.rssd;
        assert!(
            (fit.rssd - case.rssd).abs() <= tol,
            "case {k}: {} vs {}",
            fit.rssd,
            case.rssd
        );
        let s = fit.sensitivity.unwrap().to_rows();
        let size = case
            .sens
            .iter()
            .flatten()
            .fold(0.0f64, |m, x| m.max(x.abs()));
        for (i, (row, want)) in s.iter().zip(&case.sens).enumerate() {
            for (j, (x, y)) in row.iter().zip(want).enumerate() {
                let d = (x - y).abs();
                assert!(d <= 1e-12 * size, "case {k} entry {i}{j}: {x} vs {y}");
            }
        }
    }
}

/// The exact-fit data: b = (1,0,0), (1,1,0) onto a = (0,1,0), (0,1,1); the answer is
/// the cyclic permutation x -> y -> z -> x, a rotation by 120 degrees about (1,1,1).
fn cyclic() -> ([Vector3; 2], [Vector3; 2], UnitQuaternion) {
    let a = [Vector3::new(0.0, 1.0, 0.0), Vector3::new(0.0, 1.0, 1.0)];
    let b = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(1.0, 1.0, 0.0)];
    (
        a,
        b,
        UnitQuaternion::from_wxyz([0.5, 0.5, 0.5, 0.5]).unwrap(),
    )
}

#[test]
fn exact_fit_at_every_weight_ratio() {
    // Was 90 degrees off at 1e12 (rssd 1.41), eps x ratio before that.
    let (a, b, r) = cyclic();
    let mut ratios: Vec<f64> = (0..=15).map(|k| 10f64.powi(k)).collect();
    ratios.extend([3e15, 1e16, 1e20, 1e31, 1e32, 1e100, 1e300, f64::MAX]);
    for ratio in ratios {
        for w in [[ratio, 1.0], [1.0, ratio]] {
            let fit = align_vectors(&a, &b, Some(&w)).unwrap();
            let err = fit.rotation.angle_to(r) / EPS;
            assert!(err <= 4.0, "weights {w:?}: {err} eps");
            assert!(
                fit.rssd <= 4.0 * EPS * ratio.sqrt(),
                "weights {w:?}: rssd {}",
                fit.rssd
            );
        }
    }
    // An infinite weight too (scipy's align-constrain).
    for w in [[f64::INFINITY, 1.0], [1.0, f64::INFINITY]] {
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        assert!(fit.rotation.angle_to(r) <= 4.0 * EPS, "{w:?}");
        assert!(fit.sensitivity.is_none() && fit.rssd <= 4.0 * EPS);
    }
}

#[test]
fn exact_fit_at_every_scale() {
    // Was "not determined" from 1e54 and 1e-55, an error at 1e-200 and rssd inf at 1e200.
    let (a, b, r) = cyclic();
    let c = [Vector3::new(0.0, 0.0, 1.0)];
    let a3 = [a[0], a[1], Vector3::new(1.0, 0.0, 0.0)];
    let b3 = [b[0], b[1], c[0]];
    let base = align_vectors(&a3, &b3, None).unwrap().sensitivity.unwrap();
    for k in -200..=200 {
        let s = 10f64.powi(k);
        for (sa, sb) in [(s, s), (s, 1.0), (1.0, s), (s, 1.0 / s)] {
            let aa = a3.map(|v| v * sa);
            let bb = b3.map(|v| v * sb);
            let fit = align_vectors(&aa, &bb, None).unwrap();
            let err = fit.rotation.angle_to(r) / EPS;
            assert!(err <= 4.0, "scales {sa:e} {sb:e}: {err} eps");
            assert!(fit.rssd.is_finite());
            if sa == sb {
                assert!(
                    fit.rssd <= 8.0 * EPS * sa,
                    "scale {sa:e}: rssd {}",
                    fit.rssd
                );
            }
            // The sensitivity scales as 1 / (|a| |b|); compared where that is representable.
            if (-150..=150).contains(&k) {
                let sens = fit.sensitivity.expect("determined");
                let d = (sens.scale(sa * sb) - base).max_abs();
                assert!(d <= 1e-14, "scales {sa:e} {sb:e}: {d:e}");
            }
        }
        let fit = align_vectors(&a.map(|v| v * s), &b.map(|v| v * s), Some(&[1e8, 1.0])).unwrap();
        assert!(fit.rotation.angle_to(r) <= 4.0 * EPS);
    }
}

/// Exact data with a rational rotation: q = (1, 2, 2, 4) / 5 gives R = M / 25 with integer M,
/// so b = 25 k and a = M k are exact for integer k.
#[test]
fn exact_rational_data_at_weight_ratios_and_scales() {
    let q: UnitQuaternion = UnitQuaternion::from_wxyz([0.2, 0.4, 0.4, 0.8]).unwrap();
    let m = q
        .to_rotation_matrix()
        .to_rows()
        .map(|row| row.map(|x: f64| (x * 25.0).round()));
    let exact = Q::from_wxyz_f64([1.0, 2.0, 2.0, 4.0]).normalized();
    let mut rng = Rng(11);
    let mut well = 0;
    for t in 0..400 {
        let n = 2 + t % 4;
        let k: Vec<[f64; 3]> = (0..n)
            .map(|_| [0, 1, 2].map(|_| (rng.range(-20.0, 20.0)).round()))
            .collect();
        let scale = 2f64.powi(rng.range(-1000.0, 1000.0) as i32);
        let b: Vec<Vector3> = k
            .iter()
            .map(|v| Vector3::from(*v) * (25.0 * scale))
            .collect();
        let a: Vec<Vector3> = k
            .iter()
            .map(|v| {
                Vector3::from(m.map(|row| row[0] * v[0] + row[1] * v[1] + row[2] * v[2])) * scale
            })
            .collect();
        let ratio = 10f64.powf(rng.range(0.0, 15.0));
        let w: Vec<f64> = (0..n)
            .map(|i| if i == 0 { ratio } else { rng.range(0.5, 2.0) })
            .collect();
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        let c = Vector3::from(k[0]);
        if k.iter()
            .all(|v| Vector3::from(*v).cross(c) == Vector3::ZERO)
        {
            assert!(fit.sensitivity.is_none());
            continue;
        }
        // The 4 eps bar is for well-spread data: the rounding of R b moves the rotation about
        // a_i by eps / sin(angle to the others), which no floating-point method escapes.
        let spread = k.iter().enumerate().all(|(i, u)| {
            k[..i].iter().all(|v| {
                let (u, v) = (Vector3::from(*u), Vector3::from(*v));
                u.cross(v).norm() >= 0.5 * u.norm() * v.norm()
            })
        });
        // The sensitivity, about 1 / (|a| |b|), is representable at these scales.
        if scale.abs() > 1e-140 && scale < 1e140 {
            assert!(fit.sensitivity.is_some(), "{k:?}");
        }
        let err = angle_err(fit.rotation, &exact);
        let bar = if spread { 4.0 } else { 40.0 };
        well += usize::from(spread);
        assert!(
            err <= bar,
            "case {t}: ratio {ratio:e}, scale {scale:e}: {err} eps {k:?} {w:?}"
        );
    }
    assert!(well > 100, "{well} well-spread sets");
}

#[test]
fn infinite_weight_follows_scipy() {
    // scipy's docstring example: the primary pair aligned exactly, the other fitted about it.
    let a = [Vector3::new(0.0, 1.0, 0.0), Vector3::new(0.0, 1.0, 1.0)];
    let b = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(1.0, 2.0, 0.0)];
    let fit = align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0])).unwrap();
    // scipy 1.17.1: R.align_vectors(a, b, weights=[np.inf, 1]) -> as_quat (x, y, z, w).
    let scipy = UnitQuaternion::from_xyzw([0.5, 0.5, 0.5, 0.5]).unwrap();
    assert!(fit.rotation.angle_to(scipy) < 1e-15);
    assert!((fit.rotation * b[0] - a[0]).norm() < 1e-15);
    // rssd counts the other pair only: |a1 - R b1| = |(0,1,1) - (0,1,2)| = 1.
    assert!((fit.rssd - 1.0).abs() < 1e-15, "{}", fit.rssd);
    assert!(fit.sensitivity.is_none());
    // The primary pair is aligned exactly against heavy finite weights of the others.
    let mut rng = Rng(5);
    for _ in 0..100 {
        let a: Vec<Vector3> = (0..4).map(|_| rng.vector()).collect();
        let b: Vec<Vector3> = (0..4).map(|_| rng.vector()).collect();
        let w = [1e10, f64::INFINITY, 3.0, 1e-3];
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        // The primary pair's miss, at 192 bits: R b / |b| against a / |a|.
        let fq = Q::from_wxyz_f64(fit.rotation.to_wxyz());
        let v3 = |v: Vector3| V3::from_f64([v.x, v.y, v.z]);
        let got = fq.rotate(&v3(b[1])).normalized();
        let miss = got.sub(&v3(a[1]).normalized()).norm().to_f64() / EPS;
        assert!(miss <= 4.0, "{miss} eps");
        // The limit of heavy finite weights.
        let heavy = [1e10, 1e40, 3.0, 1e-3];
        let limit = align_vectors(&a, &b, Some(&heavy)).unwrap();
        assert!(limit.rotation.angle_to(fit.rotation) < 1e-13);
    }
}

#[test]
fn nearly_equal_top_eigenvalues() {
    // B = R diag(1, 1, -(1 - d)): the top two eigenvalues of Davenport's K differ by 2 d.
    // Determined for d well above rounding (accurate to the conditioning, 1/d), and reported
    // not determined at d = 0.
    let mut rng = Rng(8);
    for d in [1e-1, 1e-4, 1e-8, 1e-12, 1e-13, 3e-14] {
        for _ in 0..20 {
            let r = rng.box_quaternion();
            let b: [Vector3; 3] = [Vector3::X, Vector3::Y, Vector3::Z];
            let a = [r * Vector3::X, r * Vector3::Y, -(r * Vector3::Z)];
            let w = [1.0, 1.0, 1.0 - d];
            let fit = align_vectors(&a, &b, Some(&w)).unwrap();
            assert!(fit.sensitivity.is_some(), "d {d:e}");
            let (reference, cond) = reference_fit(&a, &b, &w, fit.rotation);
            let err = angle_err(fit.rotation, &reference);
            assert!(
                err <= 4.0 + 4.0 * cond,
                "d {d:e}: {err} eps, condition {cond:e}"
            );
        }
    }
    let b: [Vector3; 3] = [Vector3::X, Vector3::Y, Vector3::Z];
    let a = [Vector3::X, Vector3::Y, -Vector3::Z];
    let fit = align_vectors(&a, &b, None).unwrap();
    assert!(fit.sensitivity.is_none());
}

#[test]
fn parallel_pairs_are_not_determined_at_any_scale() {
    let mut rng = Rng(9);
    for k in [-300, -150, -50, 0, 50, 150, 300] {
        let s = 10f64.powi(k);
        let d = rng.vector();
        let r = rng.box_quaternion();
        let b: Vec<Vector3> = (0..4).map(|i| d * (s * (i as f64 - 1.5))).collect();
        let a: Vec<Vector3> = b.iter().map(|v| r * *v).collect();
        let fit = align_vectors(&a, &b, None).unwrap();
        assert!(fit.sensitivity.is_none(), "scale {s:e}");
        assert!((fit.rotation * d - r * d).norm() < 1e-14 * d.norm());
        // One pair a little off the line determines it.
        let mut b2 = b.clone();
        let mut a2 = a.clone();
        let off = d.cross(rng.vector()) * s;
        b2.push(b[0] + off);
        a2.push(r * (b[0] + off));
        let fit = align_vectors(&a2, &b2, None).unwrap();
        assert!(fit.rotation.angle_to(r) < 1e-14, "scale {s:e}");
        // (The sensitivity, about 1 / s^2, overflows at 1e-300.)
        assert!(fit.sensitivity.is_some() || k < -150, "scale {s:e}");
    }
}

#[test]
fn f32_fits() {
    let e32 = f32::EPSILON;
    let a = [
        Vector3::<f32>::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, 1.0, 1.0),
    ];
    let b = [
        Vector3::<f32>::new(1.0, 0.0, 0.0),
        Vector3::new(1.0, 1.0, 0.0),
    ];
    let r = UnitQuaternion::<f32>::from_wxyz([0.5, 0.5, 0.5, 0.5]).unwrap();
    for k in 0..=38 {
        let ratio = 10f32.powi(k);
        let fit = align_vectors(&a, &b, Some(&[ratio, 1.0])).unwrap();
        assert!(fit.rotation.angle_to(r) <= 4.0 * e32, "ratio {ratio:e}");
    }
    for k in -30..=30 {
        let s = 10f32.powi(k);
        let fit = align_vectors(&a.map(|v| v * s), &b.map(|v| v * s), None).unwrap();
        assert!(
            fit.rotation.angle_to(r) <= 4.0 * e32 && fit.rssd.is_finite(),
            "scale {s:e}"
        );
    }
    // Noisy f32 data against the reference optimum of the same f32 numbers.
    let mut rng = Rng(10);
    for _ in 0..100 {
        let q = rng.box_quaternion().cast::<f32>();
        let b: Vec<Vector3<f32>> = (0..5).map(|_| rng.vector().cast()).collect();
        let a: Vec<Vector3<f32>> = b
            .iter()
            .map(|v| q * *v + rng.vector().cast::<f32>() * 0.1)
            .collect();
        let w: Vec<f32> = (0..5).map(|_| rng.range(0.5, 2.0) as f32).collect();
        let fit = align_vectors(&a, &b, Some(&w)).unwrap();
        let (reference, cond) = reference_fit(&a, &b, &w, fit.rotation);
        let err = angle_err(fit.rotation, &reference);
        assert!(err <= 4.0 + 4.0 * cond, "{err} eps (f32), condition {cond}");
    }
    // Parallel f32 data: not determined (the threshold follows f32's epsilon).
    let d = Vector3::<f32>::new(0.3, -0.7, 0.2);
    let b: Vec<Vector3<f32>> = (1..5).map(|i| d * i as f32).collect();
    let fit = align_vectors(&b, &b, None).unwrap();
    assert!(fit.sensitivity.is_none());
}

#[test]
fn bad_weights_name_the_weight() {
    let v = [Vector3::X, Vector3::Y, Vector3::Z];
    let inf = f64::INFINITY;
    assert_eq!(
        align_vectors(&v, &v, Some(&[inf, 1.0, inf])).unwrap_err(),
        Error::TooLarge {
            what: "number of infinite weights",
            value: 2.0,
            limit: 1.0
        }
    );
    assert!(matches!(
        align_vectors(&v, &v, Some(&[1.0, f64::NAN, 1.0])),
        Err(Error::BadWeight { index: 1, .. })
    ));
    assert_eq!(
        align_vectors(&v, &v, Some(&[1.0, 1.0, -inf])).unwrap_err(),
        Error::BadWeight {
            index: 2,
            weight: -inf
        }
    );
    assert_eq!(
        align_vectors(&[Vector3::ZERO, Vector3::Y], &v[..2], Some(&[inf, 1.0])).unwrap_err(),
        Error::ZeroNorm {
            what: "infinitely weighted vector pair"
        }
    );
    // Huge finite weights are fine (their sum would overflow).
    let fit = align_vectors(&v, &v, Some(&[f64::MAX, f64::MAX, f64::MAX])).unwrap();
    assert!(fit.rotation.angle() == 0.0 && fit.rssd == 0.0);
}

/// Accuracy on noisy, ill-conditioned problems against scipy's SVD, both measured against the
/// 192-bit optimum. Needs the problem file from tests/data/align_sweep.py:
/// `python3 crates/rotkit/tests/data/align_sweep.py 10000 /tmp/align_sweep.txt`, then
/// `ALIGN_SWEEP=/tmp/align_sweep.txt cargo test -p rotkit --all-features --release --test align -- --ignored --nocapture sweep`.
#[test]
#[ignore]
fn sweep_against_scipy() {
    let path = std::env::var("ALIGN_SWEEP").unwrap_or_else(|_| "/tmp/align_sweep.txt".into());
    let text = std::fs::read_to_string(&path).expect("problem file (see the comment)");
    let (mut ours, mut theirs, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    let (mut undetermined, mut not_worse, mut worse_by) = (0, 0, 0.0f64);
    for line in text.lines() {
        let x: Vec<f64> = line.split(' ').map(|t| t.parse().unwrap()).collect();
        let n = x[0] as usize;
        let vecs = |o: usize| -> Vec<Vector3> {
            (0..n)
                .map(|i| Vector3::new(x[o + 3 * i], x[o + 3 * i + 1], x[o + 3 * i + 2]))
                .collect()
        };
        let (a, b) = (vecs(1), vecs(1 + 3 * n));
        let w = &x[1 + 6 * n..1 + 7 * n];
        let q = &x[1 + 7 * n..];
        let scipy = UnitQuaternion::from_wxyz([q[0], q[1], q[2], q[3]]).unwrap();
        let fit = align_vectors(&a, &b, Some(w)).unwrap();
        if fit.sensitivity.is_none() {
            undetermined += 1;
            continue;
        }
        let (reference, cond) = reference_fit(&a, &b, w, fit.rotation);
        let (e1, e2) = (
            angle_err(fit.rotation, &reference),
            angle_err(scipy, &reference),
        );
        not_worse += usize::from(e1 <= e2.max(4.0));
        worse_by = worse_by.max(e1 / e2.max(4.0));

        ours.push(e1);
        theirs.push(e2);
        ratio.push(e1 / cond.max(1.0));
    }
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        (v[v.len() / 2], v[v.len() * 99 / 100], v[v.len() - 1], mean)
    };
    let (m1, p1, w1, a1) = stats(&mut ours);
    let (m2, p2, w2, a2) = stats(&mut theirs);
    let (_, _, wr, _) = stats(&mut ratio);
    println!(
        "{} problems ({undetermined} not determined, skipped)",
        ours.len()
    );
    println!("rotkit: median {m1:.3} eps, 99% {p1:.3e}, worst {w1:.3e}, mean {a1:.3e}");
    println!("scipy:  median {m2:.3} eps, 99% {p2:.3e}, worst {w2:.3e}, mean {a2:.3e}");
    println!(
        "rotkit within max(scipy, 4 eps) on {not_worse} (at most {worse_by:.2}x beyond); \
         worst rotkit error / condition {wr:.3}"
    );
    assert!(w1 <= w2 && a1 <= a2);
}

#[test]
fn hostile_inputs_give_a_valid_fit_or_a_true_error() {
    hostile::<f64>(12, 1e-300, 300.0);
    hostile::<f32>(13, 1e-37, 37.0);
}

// Random magnitudes from subnormal to near overflow, zeros, exact repeats and opposites,
// weights zero, huge, tiny or infinite: never a panic, and every Ok is finite and valid.
fn hostile<T: rotkit::Real>(seed: u64, tiny: f64, exp: f64) {
    let eps = T::EPSILON.to_f64();
    let big = T::MAX.to_f64();
    let sub = T::MIN_POSITIVE.to_f64() * T::EPSILON.to_f64();
    let mut rng = Rng(seed);
    let pick = |rng: &mut Rng| -> T {
        T::from_f64(match (rng.next() * 8.0) as u32 {
            0 => 0.0,
            1 => sub * rng.range(1.0, 100.0).round(),
            2 => big * rng.range(-1.0, 1.0),
            3 => 10f64.powf(rng.range(-exp, exp)) * rng.range(-1.0, 1.0),
            _ => rng.range(-1.0, 1.0),
        })
    };
    let (mut ok, mut err) = (0, 0);
    for _ in 0..20000 {
        let n = 1 + (rng.next() * 5.0) as usize;
        let mut a: Vec<Vector3<T>> = Vec::new();
        let mut b: Vec<Vector3<T>> = Vec::new();
        for _ in 0..n {
            let v = Vector3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng));
            let u = match (rng.next() * 4.0) as u32 {
                0 => v,
                1 => -v,
                _ => Vector3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng)),
            };
            a.push(v);
            b.push(u);
        }
        let w: Vec<T> = (0..n)
            .map(|_| {
                T::from_f64(match (rng.next() * 6.0) as u32 {
                    0 => 0.0,
                    1 => big,
                    2 => f64::INFINITY,
                    3 => tiny,
                    _ => rng.range(0.0, 2.0),
                })
            })
            .collect();
        match align_vectors(&a, &b, Some(&w)) {
            Ok(fit) => {
                ok += 1;
                let q = fit.rotation.to_wxyz().map(|x| x.to_f64());
                let norm: f64 = q.iter().map(|x| x * x).sum();
                assert!((norm - 1.0).abs() < 4.0 * eps, "{norm} {a:?} {b:?} {w:?}");
                let rssd = fit.rssd.to_f64();
                assert!(rssd.is_finite() && rssd >= 0.0, "{a:?} {b:?} {w:?}");
                if let Some(s) = fit.sensitivity {
                    assert!(s.is_finite());
                }
            }
            Err(
                Error::ZeroNorm { .. }
                | Error::ZeroTotalWeight
                | Error::TooLarge { .. }
                | Error::BadWeight { .. },
            ) => err += 1,
            // (A refinement that stalls would be an honest error, but it should not happen:
            // with pairs of very different sizes scaled together it did, 1 in 2000 in f32.)
            Err(e) => panic!("{e:?} for {a:?} {b:?} {w:?}"),
        }
    }
    println!("{ok} fits, {err} errors");
    assert!(ok > 10000);
}

/// Time per fit of 16 noisy pairs:
/// `cargo test -p rotkit --all-features --release --test align -- --ignored --nocapture speed`.
#[test]
#[ignore]
fn speed() {
    let mut rng = Rng(14);
    let r = rng.box_quaternion();
    let b: Vec<Vector3> = (0..16).map(|_| rng.vector()).collect();
    let a: Vec<Vector3> = b.iter().map(|v| r * *v + rng.vector() * 0.01).collect();
    let runs = 100_000;
    let start = std::time::Instant::now();
    let mut sink = 0.0;
    for _ in 0..runs {
        sink += std::hint::black_box(align_vectors(std::hint::black_box(&a), &b, None))
            .unwrap()
            .rssd;
    }
    let ns = start.elapsed().as_nanos() as f64 / runs as f64;
    println!("{ns:.0} ns per fit of 16 pairs ({sink:.3})");
}
