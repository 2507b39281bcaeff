//! Writes docs/BENCHMARKS.md from criterion's results (and times the `rot` CLI if it is built).
//!
//! ```text
//! cargo bench -p rotkit-benches --bench spatial
//! cargo build --release -p rot
//! cargo run -p rotkit-benches --release --bin bench_report
//! ```
//!
//! Criterion's results are read from `$CRITERION_HOME`, else `$CARGO_TARGET_DIR/criterion`, else
//! `target/criterion` of the workspace (the same places criterion writes them): for each
//! benchmark `<group>/<function>/new/estimates.json` (the median), `sample.json` (the fastest
//! sample) and `benchmark.json` (the throughput, for per-element times). Options: `--out PATH`
//! (default docs/BENCHMARKS.md), `--rot PATH` (the CLI binary; default `<target>/release/rot` if
//! it exists), `--no-cli` (skip the CLI measurement), and `--parse-print-baseline` (internal: the
//! baseline process of the CLI measurement, which reads quaternions on stdin and prints their
//! matrices on stdout, with no validation).

use rotkit_benches::quaternions;
use serde_json::Value;
use std::fmt::Write as _;
use std::fs;
use std::io::{self, BufRead, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// The workspace root (the bench crate's parent).
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("benches/ has a parent")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| workspace().join("target"), PathBuf::from)
}

fn criterion_dir() -> PathBuf {
    std::env::var_os("CRITERION_HOME").map_or_else(|| target_dir().join("criterion"), PathBuf::from)
}

/// One criterion measurement, in nanoseconds per iteration.
#[derive(Clone, Copy, Debug)]
struct Measure {
    /// Criterion's median estimate.
    median: f64,
    /// The fastest sample (time / iterations): load from other processes only ever adds time,
    /// so on a shared machine this is the steadier figure.
    fastest: f64,
    /// Elements per iteration (small operations).
    elements: Option<u64>,
    /// Bytes per iteration (batch groups).
    bytes: Option<u64>,
}

fn read_json(p: &Path) -> Result<Value, String> {
    let s = fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
    serde_json::from_str(&s).map_err(|e| format!("{}: {e}", p.display()))
}

/// The faster of the two passes of a benchmark (`<function>` and `<function>_pass2`, see
/// benches/spatial.rs), by their fastest samples.
fn measure(group: &str, function: &str) -> Result<Measure, String> {
    let first = measure_one(group, function)?;
    Ok(match measure_one(group, &format!("{function}_pass2")) {
        Ok(second) if second.fastest < first.fastest => second,
        _ => first,
    })
}

fn measure_one(group: &str, function: &str) -> Result<Measure, String> {
    let dir = criterion_dir().join(group).join(function).join("new");
    let est = read_json(&dir.join("estimates.json"))?;
    let median = est["median"]["point_estimate"]
        .as_f64()
        .ok_or_else(|| format!("{}: no median estimate", dir.display()))?;
    let sample = read_json(&dir.join("sample.json"))?;
    let fastest = match (sample["iters"].as_array(), sample["times"].as_array()) {
        (Some(i), Some(t)) => i
            .iter()
            .zip(t)
            .filter_map(|(i, t)| Some(t.as_f64()? / i.as_f64()?))
            .fold(f64::INFINITY, f64::min),
        _ => median,
    };
    let bench = read_json(&dir.join("benchmark.json"))?;
    let tp = &bench["throughput"];
    Ok(Measure {
        median,
        fastest,
        elements: tp["Elements"].as_u64(),
        bytes: tp["Bytes"].as_u64(),
    })
}

/// An operation benchmarked in all three libraries (functions `rotkit`, `glam`, `nalgebra` of
/// its group), and possibly proposed rotkit arrangements beside them.
struct Op {
    group: &'static str,
    title: &'static str,
    /// What rotkit, glam and nalgebra call, in that order.
    calls: [&'static str; 3],
    /// Proposed arrangements benchmarked in the same group: (function, description).
    candidates: &'static [(&'static str, &'static str)],
    /// Why rotkit is slower, shown when it is.
    over_note: &'static str,
}

const NOISE: &str = "the generated loops do the same floating-point operations as glam's (checked \
                     with `--emit asm`), so a ratio this close to 1 is measurement noise.";

const MAT_TO_QUAT_CANDIDATES: &[(&str, &str)] = &[(
    "candidate_branchless",
    "`candidates::mat_to_quat_branchless`: the same with selects instead of branches; the loop vectorises",
)];

const MAT_TO_QUAT_NOTE: &str = "rotkit renormalises and gives the canonical sign, which \
     docs/CONVENTIONS.md requires (unit output, w > 0) and glam and nalgebra do not: Shepperd's \
     branch forms a = 4 q_k q from sums of entries, and q = a / |a| costs the sum of four squares, \
     one square root, one reciprocal (the sign folded in) and four products, where glam and \
     nalgebra take the square root of one diagonal sum and return the unnormalised result. The \
     branch on the largest diagonal term is Shepperd's and mispredicts on random data for all \
     three libraries.";

const ROTVEC_NOTE: &str = "the three are dominated by one `atan2`. rotkit's is its own \
     (fdlibm's polynomial and reductions inlined, no libm call), and \
     the canonical sign is folded into the scale; what is left is the length of the vector part \
     and the division by it, which glam replaces by `2 acos(w)` and `1 / sqrt(1 - w^2)`: half the \
     digits lost at small angles, where rotkit's form is accurate to the last bit.";

const EULER_TO_NOTE: &str = "all three are three `sin_cos` (libm calls) and the products of \
     the half-angle phasors; rotkit writes the product out per shape (Tait-Bryan or proper) in the \
     right-handed frame of the convention's axes, the convention read by one `match`.";

const EULER_FROM_NOTE: &str = "rotkit's extraction (Bernardes and Viollet) is exact at and next to \
     the lock (no threshold), returns the lock and its distance (one more `atan2`), and folds the \
     outer angles into (-pi, pi] without a second rounding: three `atan2` against the peers' \
     two or three, all the crate's own, and two plain square roots for the middle angle (libm's \
     `hypot` only where the squares underflow). The middle angle is then within 3 eps \
     (measured 2.08, tests/euler_accuracy.rs; libm's `hypot` and `atan2` kept it within 2, with \
     the rows at 1.14-1.47 against 0.91-1.42 now, loaded machine). Over 1.0 where it is: the \
     lock distance's `atan2` and the wrap into (-pi, pi] are the gap.";

const OPS: &[Op] = &[
    Op {
        group: "quat_mul_vec",
        title: "quaternion times vector",
        calls: [
            "`q * p` (`UnitQuaternion::rotate`)",
            "`DQuat * DVec3`",
            "`UnitQuaternion * Vector3`",
        ],
        candidates: &[],
        over_note: QUAT_POINT_NOTE,
    },
    Op {
        group: "mat_mul_vec",
        title: "matrix times vector",
        calls: [
            "`RotationMatrix * Vector3`",
            "`DMat3 * DVec3`",
            "`Rotation3 * Vector3`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "quat_mul_quat",
        title: "quaternion product",
        calls: [
            "`UnitQuaternion * UnitQuaternion`",
            "`DQuat * DQuat`",
            "`UnitQuaternion * UnitQuaternion`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "mat_mul_mat",
        title: "matrix product",
        calls: [
            "`RotationMatrix * RotationMatrix`",
            "`DMat3 * DMat3`",
            "`Rotation3 * Rotation3`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "quat_to_mat",
        title: "quaternion to matrix",
        calls: [
            "`UnitQuaternion::to_rotation_matrix`",
            "`DMat3::from_quat`",
            "`UnitQuaternion::to_rotation_matrix`",
        ],
        candidates: &[],
        over_note: "rotkit evaluates the homogeneous form times 1/|q|^2 (taken as 2 - |q|^2): \
             exact 0 and 1 where the matrix has them and 1.04 eps from the reference, where \
             glam's and nalgebra's `1 - 2(y^2 + z^2)` form is 4.3 eps and gives 2.2e-16 for \
             the exact zeros of (1, 0, 0, 1)/sqrt 2. The four squares and their sum come \
             before any entry, a longer dependency chain than glam's.",
    },
    Op {
        group: "mat_to_quat",
        title: "matrix to quaternion, 1024 inputs",
        calls: [
            "`RotationMatrix::to_quaternion` (Shepperd, renormalised, canonical)",
            "`DQuat::from_mat3`",
            "`UnitQuaternion::from_rotation_matrix`",
        ],
        candidates: MAT_TO_QUAT_CANDIDATES,
        over_note: MAT_TO_QUAT_NOTE,
    },
    Op {
        group: "mat_to_quat_64k",
        title: "matrix to quaternion, 65536 random inputs",
        calls: [
            "`RotationMatrix::to_quaternion`",
            "`DQuat::from_mat3`",
            "`UnitQuaternion::from_rotation_matrix`",
        ],
        candidates: MAT_TO_QUAT_CANDIDATES,
        over_note: MAT_TO_QUAT_NOTE,
    },
    Op {
        group: "axis_angle_to_quat",
        title: "axis-angle to quaternion",
        calls: [
            "`AxisAngle::to_quaternion`",
            "`DQuat::from_axis_angle`",
            "`UnitQuaternion::from_axis_angle`",
        ],
        candidates: &[],
        over_note: "all three are one `sin_cos` (a libm call) and three multiplications; rotkit's \
                    extra `match` on the axis is predicted. A ratio this close to 1 is noise.",
    },
    Op {
        group: "quat_to_rotvec",
        title: "quaternion to rotation vector, 1024 inputs",
        calls: [
            "`RotationVector::from_quaternion` (canonical, `|v| <= pi`)",
            "`DQuat::to_scaled_axis`",
            "`UnitQuaternion::scaled_axis`",
        ],
        candidates: &[(
            "candidate",
            "`candidates::quat_to_rotvec`: the canonical sign folded into the scale (recommendation 2)",
        )],
        over_note: ROTVEC_NOTE,
    },
    Op {
        group: "quat_to_rotvec_64k",
        title: "quaternion to rotation vector, 65536 random inputs",
        calls: [
            "`RotationVector::from_quaternion`",
            "`DQuat::to_scaled_axis`",
            "`UnitQuaternion::scaled_axis`",
        ],
        candidates: &[(
            "candidate",
            "`candidates::quat_to_rotvec` (recommendation 2)",
        )],
        over_note: ROTVEC_NOTE,
    },
    Op {
        group: "exp",
        title: "exp (rotation vector to quaternion)",
        calls: [
            "`UnitQuaternion::exp`",
            "`DQuat::from_scaled_axis`",
            "`UnitQuaternion::from_scaled_axis`",
        ],
        candidates: &[],
        over_note: "the inputs' lengths are uniform in [0, pi]. Up to |v| = 3.2 (every canonical \
             rotation vector) rotkit does what glam does (a square root, one reciprocal taken \
             beside the `sin_cos` call, three products); beyond, it takes the length to twice \
             the working precision (Dekker's products), because the rounding of a long length \
             grows with it. On the loaded machine of this work the ratio moved between 1.0 and \
             1.2 from run to run.",
    },
    Op {
        group: "log",
        title: "log (quaternion to rotation vector)",
        calls: [
            "`UnitQuaternion::log`",
            "`DQuat::to_scaled_axis`",
            "`UnitQuaternion::scaled_axis`",
        ],
        candidates: &[],
        over_note: ROTVEC_NOTE,
    },
    Op {
        group: "right_jacobian",
        title: "right Jacobian of exp",
        calls: [
            "`uses::calculus::right_jacobian`",
            "the textbook closed form with `DMat3`",
            "the textbook closed form with `Matrix3`",
        ],
        candidates: &[],
        over_note: "neither glam nor nalgebra has the Jacobian, so the comparison is with the closed \
             form a user would write, (1 - cos t)/t^2 and (t - sin t)/t^3, which loses up to 1e8 eps \
             near t = 1e-4 and 10 eps near pi; rotkit's coefficients are within 1.7 eps everywhere \
             (long Taylor series below 2.5 rad, a cancellation-free diagonal).",
    },
    Op {
        group: "integrate_step",
        title: "one exact integration step, q exp(w dt)",
        calls: [
            "`q * UnitQuaternion::exp(w * dt)`",
            "`q * DQuat::from_scaled_axis(w * dt)`",
            "`q * UnitQuaternion::from_scaled_axis(w * dt)`",
        ],
        candidates: &[],
        over_note: "the cost is that of exp, above.",
    },
    Op {
        group: "align_vectors",
        title: "align 16 vector pairs (Wahba), per set",
        calls: [
            "`uses::align::align_vectors` (SVD, Newton on the loss)",
            "(none)",
            "Kabsch with `Matrix3::svd`",
        ],
        candidates: &[],
        over_note: "rotkit scales each pair, takes the SVD of B (Markley 1988) and, when B's \
             singular values say the fit is well conditioned ((s0 + s1) / (s1 + s2) <= 1024), \
             takes one Newton step from the residuals' gradient with the Hessian from those \
             singular values; otherwise it runs the full refinement (Newton's systems with the \
             levers that judge ill-conditioned fits). That residual pass is what keeps exact \
             fits exact at every weight ratio and scale (an unrefined SVD is off by eps times \
             the condition, and more for weighted data); rotkit also returns the residual and \
             scipy's 3x3 sensitivity matrix (the nalgebra row computes only the rotation, by an \
             unscaled SVD of B). The rest is fixed cost: the input checks and per-pair scaling \
             test, the Jacobi SVD (a third of the time), the residual and rssd passes. Measured about 1.5x.",
    },
    Op {
        group: "slerp",
        title: "slerp, t = 0.3",
        calls: [
            "`UnitQuaternion::slerp`",
            "`DQuat::slerp`",
            "`UnitQuaternion::slerp`",
        ],
        candidates: &[],
        over_note: "rotkit's slerp is one `atan2`, one `sin_cos` and one division from the nearer \
             end, as accurate for rotations 1e-15 apart as for nearly opposite ones; glam and \
             nalgebra take `acos` of the dot product (1e8 eps off for nearby rotations) and \
             divide by `sin` of the angle.",
    },
    Op {
        group: "angle_to",
        title: "angle between two quaternions",
        calls: [
            "`UnitQuaternion::angle_to`",
            "`DQuat::angle_between`",
            "`UnitQuaternion::angle_to`",
        ],
        candidates: &[],
        over_note: "glam's angle is `2 acos(|a . b|)`, which for rotations 1e-8 apart is off by \
             1e8 eps (all of it rounding of the dot product); rotkit's is `2 atan2(|v|, |w|)` of \
             the relative rotation with `v` formed from the difference of the inputs, relatively \
             accurate at every angle. Its `atan2` is the crate's own (fdlibm's polynomial, \
             inlined), not glibc's. The rest of the cost is that accurate formula.",
    },
    Op {
        group: "angle",
        title: "rotation angle of a quaternion",
        calls: [
            "`UnitQuaternion::angle`",
            "`DQuat::to_axis_angle().1`",
            "`UnitQuaternion::angle`",
        ],
        candidates: &[],
        over_note: "glam and nalgebra take `2 acos(w)`, which loses half the digits near angle 0; \
             rotkit takes `2 atan2(|v|, |w|)`.",
    },
    Op {
        group: "euler_to_quat_zyx",
        title: "Euler to quaternion, Tait-Bryan intrinsic (ZYX)",
        calls: [
            "`EulerAngles::to_quaternion` (\"ZYX\")",
            "`DQuat::from_euler(EulerRot::ZYX, ..)`",
            "`UnitQuaternion::from_euler_angles` (roll, pitch, yaw)",
        ],
        candidates: &[],
        over_note: EULER_TO_NOTE,
    },
    Op {
        group: "euler_to_quat_xyz_ex",
        title: "Euler to quaternion, Tait-Bryan extrinsic (xyz)",
        calls: [
            "`EulerAngles::to_quaternion` (\"xyz\")",
            "`DQuat::from_euler(EulerRot::XYZEx, ..)`",
            "`UnitQuaternion::from_euler_angles`",
        ],
        candidates: &[],
        over_note: EULER_TO_NOTE,
    },
    Op {
        group: "euler_to_quat_zyz",
        title: "Euler to quaternion, proper intrinsic (ZYZ)",
        calls: [
            "`EulerAngles::to_quaternion` (\"ZYZ\")",
            "`DQuat::from_euler(EulerRot::ZYZ, ..)`",
            "(none)",
        ],
        candidates: &[],
        over_note: EULER_TO_NOTE,
    },
    Op {
        group: "euler_to_quat_zxz_ex",
        title: "Euler to quaternion, proper extrinsic (zxz)",
        calls: [
            "`EulerAngles::to_quaternion` (\"zxz\")",
            "`DQuat::from_euler(EulerRot::ZXZEx, ..)`",
            "(none)",
        ],
        candidates: &[],
        over_note: EULER_TO_NOTE,
    },
    Op {
        group: "quat_to_euler_zyx",
        title: "quaternion to Euler, Tait-Bryan intrinsic (ZYX)",
        calls: [
            "`EulerAngles::from_quaternion` (\"ZYX\")",
            "`DQuat::to_euler(EulerRot::ZYX)`",
            "`UnitQuaternion::euler_angles`",
        ],
        candidates: &[],
        over_note: EULER_FROM_NOTE,
    },
    Op {
        group: "quat_to_euler_xyz_ex",
        title: "quaternion to Euler, Tait-Bryan extrinsic (xyz)",
        calls: [
            "`EulerAngles::from_quaternion` (\"xyz\")",
            "`DQuat::to_euler(EulerRot::XYZEx)`",
            "`UnitQuaternion::euler_angles`",
        ],
        candidates: &[],
        over_note: EULER_FROM_NOTE,
    },
    Op {
        group: "quat_to_euler_zyz",
        title: "quaternion to Euler, proper intrinsic (ZYZ)",
        calls: [
            "`EulerAngles::from_quaternion` (\"ZYZ\")",
            "`DQuat::to_euler(EulerRot::ZYZ)`",
            "(none)",
        ],
        candidates: &[],
        over_note: EULER_FROM_NOTE,
    },
    Op {
        group: "quat_to_euler_zxz_ex",
        title: "quaternion to Euler, proper extrinsic (zxz)",
        calls: [
            "`EulerAngles::from_quaternion` (\"zxz\")",
            "`DQuat::to_euler(EulerRot::ZXZEx)`",
            "(none)",
        ],
        candidates: &[],
        over_note: EULER_FROM_NOTE,
    },
    Op {
        group: "quat_to_mrp",
        title: "quaternion to MRP",
        calls: [
            "`Mrp::from_quaternion`",
            "the textbook `v / (1 + w)`, `w >= 0`, with glam types",
            "the same with nalgebra types",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "mrp_to_quat",
        title: "MRP to quaternion",
        calls: [
            "`Mrp::to_quaternion`",
            "the textbook `(1 - |p|^2, 2 p) / (1 + |p|^2)` with glam types",
            "the same with nalgebra types",
        ],
        candidates: &[],
        over_note: "rotkit's form is the textbook one with one division (`1 / (1 + |p|^2)`, then \
             products), branch-free so that the loop vectorises as the peers' do; the gap is what \
             the textbook form lacks: the shadow's quaternion (`w >= 0`, canonical) for \
             `|p| > 1` by a sign factor, and a rescaled lane chosen by selects for `|p|` beyond \
             2^400, where `|p|^2` overflows and the textbook form returns NaN (about twice the \
             instructions per element of the peers' loop; measured 2.3x on a loaded machine, \
             from 5.35 with `|p|^2` in twice the precision and a branch to a cold path). `w` \
             keeps 1.15 eps with `|p|^2` rounded once (its absolute error, halved by \
             `1 + |p|^2`, is under 1 eps next to a half turn).",
    },
    Op {
        group: "davenport_to_quat",
        title: "Davenport angles to quaternion (axes z, y, (x + z)/sqrt 2)",
        calls: [
            "`DavenportAxes::to_quaternion`",
            "three `DQuat::from_axis_angle` multiplied",
            "three `UnitQuaternion::from_axis_angle` multiplied",
        ],
        candidates: &[],
        over_note: "all three are three `sin_cos` and two quaternion products of the axis-angle \
             rotations; rotkit's frame `match` and the axes loaded from the struct are the rest",
    },
    Op {
        group: "davenport_from_quat",
        title: "quaternion to Davenport angles (axes z, y, x)",
        calls: [
            "`DavenportAxes::from_quaternion` (general axes)",
            "`DQuat::to_euler(EulerRot::ZYX)` (neither peer extracts about general axes)",
            "`UnitQuaternion::euler_angles`",
        ],
        candidates: &[],
        over_note: "rotkit's general-axes algorithm first turns the rotation by the angle lambda \
             between the outer axes (a quaternion product more than an Euler extraction; lambda \
             and its half-angle phasor are computed once, with the axes) and then extracts as for \
             proper Euler angles, the middle angle with libm's `hypot` and `atan2` (the general \
             axes' bound has the least room).",
    },
    Op {
        group: "chordal_mean_1000",
        title: "chordal mean of 1000 rotations",
        calls: [
            "`uses::average::chordal_mean`",
            "(none)",
            "`Matrix4::symmetric_eigen` of the sum of `q q^T`",
        ],
        candidates: &[],
        over_note: "rotkit sums the ten entries of `sum w q q^T` with compensation (Knuth's \
             branch-free TwoSum per term, the errors summed apart: six flops more per entry and \
             rotation, about 4x the plain sum's work, which is the gap: 3.0x measured, from \
             4.43 with Neumaier's data-dependent branch and a division per rotation), so that \
             the entries are within about 5 eps whatever the number of rotations (a plain sum \
             of n terms is off by up to n eps, which the eigenvalue-gap check and the 4 eps \
             bound cannot absorb); then the top eigenvector by cyclic Jacobi to rounding level, \
             and a check that the two largest eigenvalues are apart (an error, not an arbitrary \
             mean, when they tie). nalgebra's row is its symmetric eigensolver on a plain sum, \
             with no check",
    },
    Op {
        group: "spline_eval",
        title: "rotation spline evaluation (32 keyframes)",
        calls: [
            "`RotationSpline::rotation` (C2, scipy's spline)",
            "squad (three `DQuat::slerp`, C1)",
            "squad (three `UnitQuaternion::slerp`, C1)",
        ],
        candidates: &[],
        over_note: "rotkit's spline is C2 (scipy's `RotationSpline`), a cubic in the rotation vector \
             of each segment and its exponential; the peers' squad is a different, C1 curve \
             (three slerps), the nearest thing a glam or nalgebra user has",
    },
    Op {
        group: "planar_compose",
        title: "planar: compose",
        calls: [
            "`Displacement2 * Displacement2`",
            "`DAffine2 * DAffine2`",
            "`Isometry2 * Isometry2`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "planar_act_point",
        title: "planar: act on a point",
        calls: [
            "`Displacement2::transform_point`",
            "`DAffine2::transform_point2`",
            "`Isometry2 * Point2`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "planar_inverse",
        title: "planar: inverse",
        calls: [
            "`Displacement2::inverse`",
            "`DAffine2::inverse`",
            "`Isometry2::inverse`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "planar_exp",
        title: "planar: exp of a twist",
        calls: [
            "`Displacement2::exp`",
            "the textbook formula with glam types",
            "the textbook formula with nalgebra types",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "planar_log",
        title: "planar: log",
        calls: [
            "`Displacement2::log`",
            "the textbook formula with glam types",
            "the textbook formula with nalgebra types",
        ],
        candidates: &[],
        over_note: "rotkit's log takes `alpha = (omega/2) cot(omega/2)` in a cancellation-free form \
             with exact limits, `(omega / sin)(1 + cos)/2` or `(omega/2) sin / (1 - cos)` by the \
             sign of `cos`: a branch that random angles mispredict half the time. The textbook \
             form divides by `1 - cos` throughout (digits lost near `omega = 0`, where it switches \
             to a series)",
    },
    Op {
        group: "rigid_compose",
        title: "SE(3): compose",
        calls: [
            "`Displacement3 * Displacement3`",
            "`DAffine3 * DAffine3`",
            "`Isometry3 * Isometry3`",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "rigid_act_point",
        title: "SE(3): act on a point",
        calls: [
            "`Displacement3::transform_point`",
            "`DAffine3::transform_point3`",
            "`Isometry3 * Point3`",
        ],
        candidates: &[],
        over_note: RIGID_POINT_NOTE,
    },
    Op {
        group: "rigid_inverse",
        title: "SE(3): inverse",
        calls: [
            "`Displacement3::inverse`",
            "`DAffine3::inverse`",
            "`Isometry3::inverse`",
        ],
        candidates: &[],
        over_note: RIGID_INVERSE_NOTE,
    },
    Op {
        group: "rigid_exp",
        title: "SE(3): exp of a twist",
        calls: [
            "`Displacement3::exp`",
            "the textbook formula with glam types",
            "the textbook formula with nalgebra types",
        ],
        candidates: &[],
        over_note: "rotkit's rotation is `UnitQuaternion::exp` bit for bit, and its `V` takes \
             the double-length angle from 2 rad on (a rounded length is visibly off near pi, \
             corrected to first order without a second `sin_cos`); the textbook formulas do \
             not.",
    },
    Op {
        group: "rigid_log",
        title: "SE(3): log",
        calls: [
            "`Displacement3::log`",
            "the textbook formula with glam types",
            "the textbook formula with nalgebra types",
        ],
        candidates: &[],
        over_note: NOISE,
    },
    Op {
        group: "rigid_register_100",
        title: "register 100 weighted points (rigid), per set",
        calls: [
            "`uses::register::register_rigid`",
            "(none)",
            "Kabsch with `Matrix3::svd`",
        ],
        candidates: &[],
        over_note: REGISTER_NOTE,
    },
    Op {
        group: "rigid_register_1000",
        title: "register 1000 weighted points (rigid), per set",
        calls: [
            "`uses::register::register_rigid`",
            "(none)",
            "Kabsch with `Matrix3::svd`",
        ],
        candidates: &[],
        over_note: REGISTER_NOTE,
    },
];

const RIGID_POINT_NOTE: &str = "rotkit rotates by the quaternion as it stands for its \
     normalisation, `a p + b u + c (u x p)` with `a`, `b`, `c` carrying `1 / |q|^2` (26 multiplies \
     and 19 adds a point, the translation included); nalgebra takes the quaternion as exactly \
     unit (`t = 2 v x p`, `p + w t + v x t`: 15 and 18), which carries the stored quaternion's \
     norm error (a few eps) into the point, and glam's `DAffine3` stores the 3x3 matrix (9 and 9, \
     though 12 numbers to load instead of 7). For many points by one displacement, convert once \
     to the matrix (`to_homogeneous`) or rotate a slice.";

const QUAT_POINT_NOTE: &str = "rotkit rotates by the quaternion as it stands for its \
     normalisation, `a p + b u + c (u x p)` with `a`, `b`, `c` carrying `1 / |q|^2` (26 multiplies \
     and 16 adds); nalgebra takes the quaternion as exactly unit (`t = 2 v x p`, \
     `p + w t + v x t`: 15 and 15), and so does glam (with more operations), which carries the \
     stored quaternion's norm error (a few eps, up to twice it in the point) into every result \
     and rounds more (8.5 eps worst measured against 3.5, `rotate_deep` in \
     crates/rotkit/tests/accuracy.rs).";

const RIGID_INVERSE_NOTE: &str = "rotkit's `-R^T t` is `UnitQuaternion::rotate`'s formula (the \
     quaternion as it stands for its normalisation: 26 multiplies and 16 adds); nalgebra's takes \
     the quaternion as exactly unit (15 and 15), which carries its norm error into the \
     translation (`inverse` was 4.28 eps in docs/ACCURACY_SE3.md that way).";

const REGISTER_NOTE: &str = "rotkit's fast path (well-conditioned sets of moderate magnitude) \
     makes two passes: the input checks, plain sums for a first centroid and B about the first \
     points; then compensated sums for the second centroid (the translation's accuracy, 4 eps \
     against the 192-bit reference) and the residuals' gradient at Markley's optimum, for one \
     Newton step with the Hessian from B's singular values (the rssd from the same pass). The \
     compensated sums and the residual pass are what the plain Kabsch lacks: without them \
     the rotation is off by eps times the condition and the translation by up to n eps. \
     Other sets (ill-conditioned, collinear, extreme scales or weights) take the careful \
     path: per-set scaling, two compensated passes, align_vectors' refinement. The nalgebra \
     row is the plain Kabsch: one pass of centroids and covariance, an unscaled SVD, no \
     refinement. Measured about 1.6x (100 points) and 2.3x (1000 points).";

/// The batch groups: (group, title).
const BATCHES: &[(&str, &str)] = &[
    (
        "batch_rotate_into_1e6",
        "10^6 points into another slice (`rotate_into`), 48 MB moved",
    ),
    (
        "batch_rotate_in_place_1e6",
        "10^6 points in place (`rotate_slice`), 48 MB moved",
    ),
    (
        "batch_rotate_into_1e7",
        "10^7 points into another slice, 480 MB moved (past the caches)",
    ),
];

/// Where a row's accuracy (the f64 worst case, eps = 2^-52) is read from: a function of
/// docs/ACCURACY.md's f64 table, an Euler column of docs/ACCURACY_EULER.md (the worst over the
/// six conventions of the row's shape), or a note naming the test that asserts it.
enum Acc {
    Row(&'static str),
    Euler(&'static str, [&'static str; 6]),
    /// The worst of these rows of a generated report's f64 table: the file in docs/, the
    /// table's heading, the rows.
    Table(&'static str, &'static str, &'static [&'static str]),
    Note(&'static str),
}

const TB_INTRINSIC: [&str; 6] = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"];
const TB_EXTRINSIC: [&str; 6] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"];
const PROPER_INTRINSIC: [&str; 6] = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
const PROPER_EXTRINSIC: [&str; 6] = ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

const fn se3(rows: &'static [&'static str]) -> Acc {
    Acc::Table("ACCURACY_SE3.md", "## f64", rows)
}

const fn planar(rows: &'static [&'static str]) -> Acc {
    Acc::Table("ACCURACY_PLANAR.md", "## Planar displacements, f64", rows)
}

/// The accuracy each group keeps (groups not listed show "-").
const ACCURACY: &[(&str, Acc)] = &[
    ("quat_mul_vec", Acc::Row("UnitQuaternion::rotate")),
    ("mat_mul_vec", Acc::Row("RotationMatrix::rotate")),
    ("quat_mul_quat", Acc::Row("UnitQuaternion * UnitQuaternion")),
    ("mat_mul_mat", Acc::Row("RotationMatrix * RotationMatrix")),
    ("quat_to_mat", Acc::Row("UnitQuaternion → RotationMatrix")),
    ("mat_to_quat", Acc::Row("RotationMatrix → UnitQuaternion")),
    (
        "mat_to_quat_64k",
        Acc::Row("RotationMatrix → UnitQuaternion"),
    ),
    ("axis_angle_to_quat", Acc::Row("AxisAngle → UnitQuaternion")),
    (
        "quat_to_rotvec",
        Acc::Row("UnitQuaternion → RotationVector"),
    ),
    (
        "quat_to_rotvec_64k",
        Acc::Row("UnitQuaternion → RotationVector"),
    ),
    ("log", Acc::Row("UnitQuaternion → RotationVector")),
    ("exp", Acc::Row("RotationVector → UnitQuaternion")),
    (
        "integrate_step",
        Acc::Row("RotationVector → UnitQuaternion"),
    ),
    ("angle_to", Acc::Row("UnitQuaternion::angle_to")),
    ("angle", Acc::Row("UnitQuaternion::angle")),
    ("quat_to_mrp", Acc::Row("UnitQuaternion → Mrp")),
    ("mrp_to_quat", Acc::Row("Mrp → UnitQuaternion")),
    (
        "euler_to_quat_zyx",
        Acc::Euler("to quaternion", TB_INTRINSIC),
    ),
    (
        "euler_to_quat_xyz_ex",
        Acc::Euler("to quaternion", TB_EXTRINSIC),
    ),
    (
        "euler_to_quat_zyz",
        Acc::Euler("to quaternion", PROPER_INTRINSIC),
    ),
    (
        "euler_to_quat_zxz_ex",
        Acc::Euler("to quaternion", PROPER_EXTRINSIC),
    ),
    (
        "quat_to_euler_zyx",
        Acc::Euler("rotation (quat in)", TB_INTRINSIC),
    ),
    (
        "quat_to_euler_xyz_ex",
        Acc::Euler("rotation (quat in)", TB_EXTRINSIC),
    ),
    (
        "quat_to_euler_zyz",
        Acc::Euler("rotation (quat in)", PROPER_INTRINSIC),
    ),
    (
        "quat_to_euler_zxz_ex",
        Acc::Euler("rotation (quat in)", PROPER_EXTRINSIC),
    ),
    (
        "slerp",
        Acc::Note(
            "2.41 eps (tests/interpolate.rs: 1.46 on hard pairs, 2.41 with w < 0; asserted at 4)",
        ),
    ),
    (
        "right_jacobian",
        Acc::Note("1.63 eps (tests/calculus.rs, asserted at 4)"),
    ),
    (
        "davenport_from_quat",
        Acc::Note("2.80 eps (docs/ACCURACY_EULER.md, orthogonal axes; asserted at 4)"),
    ),
    (
        "align_vectors",
        Acc::Note("exact fits exact (tests/align.rs)"),
    ),
    ("rigid_compose", se3(&["compose (disp * other)"])),
    ("rigid_act_point", se3(&["transform_point"])),
    (
        "planar_compose",
        planar(&["compose: translation", "compose: theta"]),
    ),
    ("planar_act_point", planar(&["transform_point"])),
    ("planar_act_vector", planar(&["transform_vector"])),
    (
        "planar_inverse",
        planar(&["inverse: translation", "inverse: theta"]),
    ),
    (
        "planar_exp",
        planar(&["exp: theta", "exp: translation", "exp: matrix"]),
    ),
    ("planar_log", planar(&["log: omega", "log: v"])),
    ("rigid_inverse", se3(&["inverse"])),
    ("rigid_exp", se3(&["exp: rotation", "exp: translation"])),
    ("rigid_log", se3(&["log: angular", "log: linear"])),
    (
        "rigid_register_100",
        se3(&[
            "register (exact data): rotation",
            "register (exact data): translation",
        ]),
    ),
    (
        "rigid_register_1000",
        se3(&[
            "register (exact data): rotation",
            "register (exact data): translation",
        ]),
    ),
];

/// The cells of one table row `| label | ... |` of `text` after the heading starting with
/// `section`, up to the next heading.
fn table_row(text: &str, section: &str, label: &str) -> Option<Vec<String>> {
    let start = text.find(section)?;
    let body = &text[start + section.len()..];
    let body = &body[..body.find("\n## ").unwrap_or(body.len())];
    body.lines().find_map(|l| {
        let cells: Vec<String> = l
            .trim()
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().trim_matches('*').trim_matches('`').to_string())
            .collect();
        (cells.first().map(String::as_str) == Some(label)).then_some(cells)
    })
}

fn accuracy(group: &str) -> String {
    let read = |f: &str| fs::read_to_string(workspace().join("docs").join(f)).unwrap_or_default();
    let Some((_, acc)) = ACCURACY.iter().find(|(g, _)| *g == group) else {
        return "-".into();
    };
    match acc {
        Acc::Row(label) => table_row(&read("ACCURACY.md"), "## f64", label)
            .and_then(|c| c.get(1).cloned())
            .map_or_else(|| "-".into(), |v| format!("{v} eps")),
        Acc::Euler(column, conventions) => {
            let text = read("ACCURACY_EULER.md");
            let Some(head) = table_row(&text, "## f64", "convention") else {
                return "-".into();
            };
            let Some(k) = head.iter().position(|h| h == column) else {
                return "-".into();
            };
            let worst = conventions
                .iter()
                .filter_map(|c| table_row(&text, "## f64", c)?.get(k)?.parse::<f64>().ok())
                .fold(f64::NAN, f64::max);
            if worst.is_nan() {
                "-".into()
            } else {
                format!("{worst:.2} eps")
            }
        }
        Acc::Table(file, heading, labels) => {
            let text = read(file);
            let worst = labels
                .iter()
                .filter_map(|l| table_row(&text, heading, l)?.get(1)?.parse::<f64>().ok())
                .fold(f64::NAN, f64::max);
            if worst.is_nan() {
                "-".into()
            } else {
                format!("{worst:.2} eps (docs/{file})")
            }
        }
        Acc::Note(n) => (*n).to_string(),
    }
}

/// Above this, a ratio is counted as over the bar (not noise).
const NOISE_LIMIT: f64 = 1.05;

fn status(r: f64) -> &'static str {
    if r <= 1.0 {
        "ok"
    } else if r <= NOISE_LIMIT {
        "ok within noise"
    } else {
        "**over**"
    }
}

fn command_output(cmd: &str, args: &[&str]) -> Option<String> {
    let o = Command::new(cmd)
        .args(args)
        .current_dir(workspace())
        .output()
        .ok()?;
    o.status
        .success()
        .then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

fn machine() -> String {
    let cpu = fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, std::num::NonZero::get);
    let rustc = command_output("rustc", &["-V"]).unwrap_or_else(|| "rustc ?".into());
    let fma = if cfg!(target_feature = "fma") {
        "with FMA"
    } else {
        "the default x86-64 target (SSE2, no FMA, so `f64::mul_add` would be a libm call and none of \
         the three uses it)"
    };
    let commit =
        command_output("git", &["describe", "--always", "--dirty"]).unwrap_or_else(|| "?".into());
    format!(
        "{cpu}, {cores} cores, shared with other jobs; {rustc}; {fma}; rotkit at commit `{commit}`"
    )
}

/// The time of one function of a group, per element, and its ratios to glam, nalgebra and the
/// faster of the two (from the fastest samples, and from the medians).
struct Ratios {
    ns: f64,
    gl: f64,
    na: f64,
    faster: f64,
    faster_median: f64,
}

/// A library without the operation is `None`: its ratio is NaN (printed "n/a") and the faster
/// of the two is the other.
fn ratios(m: Measure, gl: Option<Measure>, na: Option<Measure>) -> Ratios {
    let per = m.elements.unwrap_or(1) as f64;
    let ratio = |o: Option<Measure>| o.map_or(f64::NAN, |o| m.fastest / o.fastest);
    let best = |f: fn(&Measure) -> f64| {
        [gl, na]
            .iter()
            .flatten()
            .map(f)
            .fold(f64::INFINITY, f64::min)
    };
    Ratios {
        ns: m.fastest / per,
        gl: ratio(gl),
        na: ratio(na),
        faster: m.fastest / best(|x| x.fastest),
        faster_median: m.median / best(|x| x.median),
    }
}

struct Measured<'a> {
    op: &'a Op,
    rotkit: Ratios,
    /// (function, description, ratios, time / rotkit's).
    candidates: Vec<(&'static str, &'static str, Ratios, f64)>,
}

fn measure_op(op: &Op) -> Result<Measured<'_>, String> {
    let rk = measure(op.group, "rotkit")?;
    let (gl, na) = (
        measure(op.group, "glam").ok(),
        measure(op.group, "nalgebra").ok(),
    );
    if gl.is_none() && na.is_none() {
        return Err(format!("{}: neither glam nor nalgebra measured", op.group));
    }
    let candidates = op
        .candidates
        .iter()
        .filter_map(|&(f, d)| {
            let c = measure(op.group, f).ok()?;
            Some((f, d, ratios(c, gl, na), c.fastest / rk.fastest))
        })
        .collect();
    Ok(Measured {
        op,
        rotkit: ratios(rk, gl, na),
        candidates,
    })
}

fn write_report(out: &Path, rot: Option<PathBuf>) -> Result<(), String> {
    let mut missing = Vec::new();
    let measured: Vec<Measured> = OPS
        .iter()
        .filter_map(|op| measure_op(op).map_err(|e| missing.push(e)).ok())
        .collect();
    if measured.is_empty() {
        return Err(format!(
            "no criterion results under {} (run `cargo bench -p rotkit-benches --bench spatial` first): {}",
            criterion_dir().display(),
            missing.join("; ")
        ));
    }

    let mut doc = String::new();
    let _ = writeln!(
        doc,
        "# Benchmarks\n\n\
         Generated; do not edit by hand. To regenerate (about five minutes):\n\n\
         ```sh\n\
         cargo bench -p rotkit-benches          # spatial, planar, calculus, frames and rigid benches\n\
         cargo build --release -p rot        # for the CLI section\n\
         cargo run -p rotkit-benches --release --bin bench_report\n\
         ```\n\n\
         With `CARGO_TARGET_DIR` set, set it the same for all three: criterion writes its results\n\
         there and the report reads them from there.\n\n\
         rotkit beside glam 0.32 (`DQuat`, `DMat3`, `DVec3`) and nalgebra 0.34 (`UnitQuaternion<f64>`,\n\
         `Rotation3<f64>`), all f64, in one criterion run on the same inputs\n\
         (benches/benches/spatial.rs). Each small operation runs over 1024 varied inputs per\n\
         iteration (random rotations with both signs of `w`, axes on the sphere, angles in\n\
         `[-2 pi, 2 pi)`, points in `[-10, 10)^3`), read through `black_box`, with every result\n\
         stored to an output slice. Each library's loop is its own non-inlined function, so that\n\
         all three are compiled and placed alike. The conversions with data-dependent branches run\n\
         a second time over 65536 random inputs: a branch predictor can learn the outcomes of a\n\
         1024-long sequence that repeats, which flatters branchy code.\n\n\
         The numbers are **time ratios**: rotkit's time divided by the other library's, so below 1\n\
         means rotkit is faster. Every benchmark runs twice, the second pass in the reverse order,\n\
         and each time is the fastest sample of the faster pass, because load from other processes\n\
         only ever adds time. The ratio of criterion's medians (of the same pass) is shown beside\n\
         it, as a check. The bar (docs/CONVENTIONS.md) is no ratio above 1.0 against the faster of the two\n\
         libraries. On a shared machine, ratios within {:.0}% of 1.0 cannot be told apart from 1.0.\n\n\
         Machine: {}.\n",
        (NOISE_LIMIT - 1.0) * 100.0,
        machine()
    );

    let mut order: Vec<&Measured> = measured.iter().collect();
    order.sort_by(|a, b| b.rotkit.faster.total_cmp(&a.rotkit.faster));
    let _ = writeln!(doc, "## Summary, worst ratio first\n");
    let _ = writeln!(
        doc,
        "| operation | rotkit ns/op | rotkit / glam | rotkit / nalgebra | rotkit / faster | (medians) | status | accuracy kept (f64) |\n\
         |---|---:|---:|---:|---:|---:|---|---|"
    );
    for m in &order {
        let r = &m.rotkit;
        let _ = writeln!(
            doc,
            "| {} | {:.2} | {:.2} | {:.2} | {:.2} | ({:.2}) | {} | {} |",
            m.op.title,
            r.ns,
            r.gl,
            r.na,
            r.faster,
            r.faster_median,
            status(r.faster),
            accuracy(m.op.group)
        );
    }
    let over: Vec<&str> = order
        .iter()
        .filter(|m| m.rotkit.faster > NOISE_LIMIT)
        .map(|m| m.op.title)
        .collect();
    let worst = order[0];
    let _ = writeln!(
        doc,
        "\nWorst ratio: **{:.2}** ({}). Over the bar: {}.\n",
        worst.rotkit.faster,
        worst.op.title,
        if over.is_empty() {
            "none".to_string()
        } else {
            over.join("; ")
        }
    );

    let _ = writeln!(doc, "## Per operation\n");
    for m in &measured {
        let op = m.op;
        let _ = writeln!(
            doc,
            "### {} (`{}`)\n\nrotkit {}; glam {}; nalgebra {}.\n\n\
             | function | ns/op | / glam | / nalgebra | / faster | (medians) | / rotkit now |\n\
             |---|---:|---:|---:|---:|---:|---:|",
            op.title, op.group, op.calls[0], op.calls[1], op.calls[2]
        );
        let r = &m.rotkit;
        let _ = writeln!(
            doc,
            "| rotkit | {:.2} | {:.2} | {:.2} | {:.2} | ({:.2}) | 1.00 |",
            r.ns, r.gl, r.na, r.faster, r.faster_median
        );
        for (f, _, c, vs) in &m.candidates {
            let _ = writeln!(
                doc,
                "| {f} | {:.2} | {:.2} | {:.2} | {:.2} | ({:.2}) | {vs:.2} |",
                c.ns, c.gl, c.na, c.faster, c.faster_median
            );
        }
        let _ = writeln!(doc);
        for (f, d, _, _) in &m.candidates {
            let _ = writeln!(doc, "- `{f}`: {d}.");
        }
        if !m.candidates.is_empty() {
            let _ = writeln!(doc);
        }
        if r.faster > 1.0 {
            let _ = writeln!(doc, "Over 1.0: {}\n", op.over_note);
        }
    }

    batch_section(&mut doc);
    cli_section(&mut doc, rot);
    batch_kernels_section(&mut doc);
    recommendations(&mut doc, &measured);

    if let Some(dir) = out.parent() {
        fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    // A library without the operation.
    let doc = doc.replace("| NaN |", "| n/a |");
    fs::write(out, doc).map_err(|e| format!("{}: {e}", out.display()))?;
    eprintln!("wrote {}", out.display());
    if !missing.is_empty() {
        eprintln!("left out (no results): {}", missing.join("; "));
    }
    Ok(())
}

fn batch_section(doc: &mut String) {
    let _ = writeln!(
        doc,
        "## Batch rotation against the bandwidth bound\n\n\
         One matrix applied to every point of a slice of 24-byte points (the same layout in all\n\
         three libraries), beside `copy_from_slice` of the same bytes. \"of copy\" is the copy's\n\
         time divided by the rotation's: 1.00 means the rotation runs as fast as a plain copy. In\n\
         place, the points are rotated by `R` and by `R^T` on alternate iterations, so they stay\n\
         bounded. Times are from the fastest samples, as above; these kernels share the memory\n\
         system with whatever else runs on the machine, so their ratios are the noisiest here.\n\n\
         | batch | copy GB/s | rotkit of copy | glam of copy | nalgebra of copy | rotkit / glam | rotkit / nalgebra |\n\
         |---|---:|---:|---:|---:|---:|---:|"
    );
    for (group, title) in BATCHES {
        let m = |f| measure(group, f);
        if let (Ok(c), Ok(rk), Ok(gl), Ok(na)) = (m("copy"), m("rotkit"), m("glam"), m("nalgebra"))
        {
            let gbs = c.bytes.unwrap_or(0) as f64 / c.fastest;
            let _ = writeln!(
                doc,
                "| {title} | {gbs:.1} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
                c.fastest / rk.fastest,
                c.fastest / gl.fastest,
                c.fastest / na.fastest,
                rk.fastest / gl.fastest,
                rk.fastest / na.fastest
            );
        }
    }
    let _ = writeln!(
        doc,
        "\nAll three compile the loop to the same 2-wide SSE2 code, about 40 instructions for two\n\
         points. Up to 10^6 points (24 MB each way) the data stay in this machine's last-level\n\
         cache, and the rotation into another slice keeps up with the copy. In place it beats the\n\
         copy, because it touches one 24 MB buffer, whose lines are already in the cache when they\n\
         are written, where the copy touches two. Past the caches, a rotation's stores go through\n\
         the cache, so each destination line is read before it is written. glibc's `memcpy`\n\
         switches to non-temporal stores (`vmovntdq`, seen in a profile of this benchmark) for\n\
         large copies, and those skip that read. So the rotation moves at least 3 bytes for every\n\
         2 that the copy moves, and it runs at about half the copy's speed, the same in all three\n\
         libraries (this table times the scalar `rotate_into` / `rotate_slice`). The batch\n\
         kernels (`rotkit::batch`, below) stream outputs of 2 MiB and more with non-temporal\n\
         stores, which skip that read: their \"of copy\" column past the caches.\n"
    );
}

const CLI_LINES: usize = 1_000_000;

/// The CLI's throughput on a million quaternions, against `cat` and a parse-and-print baseline.
fn cli_section(doc: &mut String, rot: Option<PathBuf>) {
    let _ = writeln!(doc, "## CLI throughput\n");
    let cmd = "rot convert --from quat --to matrix < quats.txt > /dev/null";
    let Some(rot) = rot else {
        let _ = writeln!(
            doc,
            "**Not measured in this run**: no `rot` binary was found. Build it and rerun the report:\n\n\
             ```sh\ncargo build --release -p rot\ncargo run -p rotkit-benches --release --bin bench_report\n```\n\n\
             The report then writes a file of {CLI_LINES} random quaternions (`w x y z`, shortest round-trip\n\
             form) and times `{cmd}` against `cat` of the same file and against a parse-and-print\n\
             baseline.\n"
        );
        return;
    };
    match measure_cli(&rot) {
        Ok(c) => {
            let lps = |s: f64| CLI_LINES as f64 / s;
            let _ = writeln!(
                doc,
                "A file of {CLI_LINES} random quaternions (`w x y z`, shortest round-trip form, {:.1} MB),\n\
                 converted to matrices (9 numbers a line). Each command is run 3 times; the fastest run counts.\n\n\
                 | command | seconds | lines / s | time / rot's |\n|---|---:|---:|---:|\n\
                 | `{cmd}` | {:.3} | {:.2e} | 1.00 |\n\
                 | baseline: parse 4 numbers with `str::parse::<f64>`, compute the matrix, print 9 numbers with `ryu`, buffered (no validation, no normalisation) | {:.3} | {:.2e} | {:.2} |\n\
                 | `cat quats.txt > /dev/null` | {:.3} | {:.2e} | {:.3} |\n\n\
                 rot takes **{:.2}x** the baseline's time, {:.0} ns a line: {:.0}% of its time goes\n\
                 beyond parsing and printing (the checks, normalisation, canonical form, error\n\
                 bookkeeping and the rotkit conversion). Reading the file (`cat`) is {:.1}% of rot's time.\n",
                c.bytes as f64 / 1e6,
                c.rot,
                lps(c.rot),
                c.baseline,
                lps(c.baseline),
                c.baseline / c.rot,
                c.cat,
                lps(c.cat),
                c.cat / c.rot,
                c.rot / c.baseline,
                c.rot * 1e9 / CLI_LINES as f64,
                (1.0 - c.baseline / c.rot).max(0.0) * 100.0,
                c.cat / c.rot * 100.0,
            );
        }
        Err(e) => {
            let _ = writeln!(
                doc,
                "**Not measured in this run**: {e}. Command: `{cmd}`.\n"
            );
        }
    }
}

struct Cli {
    rot: f64,
    baseline: f64,
    cat: f64,
    bytes: usize,
}

fn best_of_3(mut run: impl FnMut() -> Result<(), String>) -> Result<f64, String> {
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t = Instant::now();
        run()?;
        best = best.min(t.elapsed().as_secs_f64());
    }
    Ok(best)
}

fn run_with_file(cmd: &mut Command, input: &Path) -> Result<(), String> {
    let f = fs::File::open(input).map_err(|e| e.to_string())?;
    let status = cmd
        .stdin(f)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .map_err(|e| format!("{cmd:?}: {e}"))?;
    if status.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{cmd:?} failed: {}",
            String::from_utf8_lossy(&status.stderr)
                .lines()
                .next()
                .unwrap_or("")
        ))
    }
}

fn measure_cli(rot: &Path) -> Result<Cli, String> {
    let dir = std::env::temp_dir().join(format!("rotkit-cli-bench-{}", std::process::id()));
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let input = dir.join("quats.txt");
    let mut text = String::with_capacity(CLI_LINES * 80);
    for q in quaternions(CLI_LINES, 0x5eed_0007) {
        let _ = writeln!(text, "{} {} {} {}", q[0], q[1], q[2], q[3]);
    }
    fs::write(&input, &text).map_err(|e| e.to_string())?;
    let me = std::env::current_exe().map_err(|e| e.to_string())?;
    let result = (|| {
        // Check the output once (that rot accepts the file and writes one line per record).
        let out = Command::new(rot)
            .args(["convert", "--from", "quat", "--to", "matrix"])
            .stdin(fs::File::open(&input).map_err(|e| e.to_string())?)
            .output()
            .map_err(|e| format!("{}: {e}", rot.display()))?;
        if !out.status.success() {
            return Err(format!(
                "rot failed: {}",
                String::from_utf8_lossy(&out.stderr)
                    .lines()
                    .next()
                    .unwrap_or("")
            ));
        }
        let lines = out
            .stdout
            .split(|&b| b == b'\n')
            .filter(|l| !l.is_empty())
            .count();
        if lines != CLI_LINES {
            return Err(format!("rot printed {lines} lines for {CLI_LINES} records"));
        }
        let rot_t = best_of_3(|| {
            run_with_file(
                Command::new(rot).args(["convert", "--from", "quat", "--to", "matrix"]),
                &input,
            )
        })?;
        let base_t =
            best_of_3(|| run_with_file(Command::new(&me).arg("--parse-print-baseline"), &input))?;
        let cat_t = best_of_3(|| run_with_file(&mut Command::new("cat"), &input))?;
        Ok(Cli {
            rot: rot_t,
            baseline: base_t,
            cat: cat_t,
            bytes: text.len(),
        })
    })();
    let _ = fs::remove_dir_all(&dir);
    result
}

/// The baseline process: quaternions on stdin, matrices on stdout, nothing else.
fn parse_print_baseline() -> io::Result<()> {
    let stdin = io::stdin().lock();
    let mut out = BufWriter::with_capacity(1 << 16, io::stdout().lock());
    let mut buf = ryu::Buffer::new();
    for line in stdin.lines() {
        let line = line?;
        let mut q = [0.0f64; 4];
        let toks = line
            .split(|c: char| c == ',' || c.is_ascii_whitespace())
            .filter(|s| !s.is_empty());
        for (slot, tok) in q.iter_mut().zip(toks) {
            *slot = tok
                .parse()
                .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, format!("{e}")))?;
        }
        let m = rotkit_benches::matrix_rows(q);
        for (i, x) in m.iter().flatten().enumerate() {
            if i > 0 {
                out.write_all(b" ")?;
            }
            out.write_all(buf.format(*x).as_bytes())?;
        }
        out.write_all(b"\n")?;
    }
    out.flush()
}

fn candidate(measured: &[Measured], group: &str, function: &str) -> Option<(f64, f64)> {
    let m = measured.iter().find(|m| m.op.group == group)?;
    let (_, _, r, vs) = m.candidates.iter().find(|c| c.0 == function)?;
    Some((*vs, r.faster))
}

fn recommendations(doc: &mut String, measured: &[Measured]) {
    // "candidate / rotkit now = x, candidate / faster = y" for a group, or "not measured".
    let fig = |group: &str, f: &str| {
        candidate(measured, group, f).map_or_else(
            || "not measured in this run".to_string(),
            |(vs, faster)| {
                format!("{vs:.2}x rotkit's current time and {faster:.2}x the faster library's")
            },
        )
    };
    let _ = writeln!(
        doc,
        "## What would close the gaps\n\n\
         These findings come from the generated code (`cargo rustc --release -- --emit asm` on small\n\
         `#[inline(never)]` wrappers of each kernel, and `perf` on the bench binary) and from the\n\
         `candidate` rows above. Those rows are proposed arrangements of the same arithmetic, in\n\
         `benches/src/candidates.rs`, that use only rotkit's public API. The bench crate's tests\n\
         check them against the library on 20000 random inputs and on the 180-degree, signed-zero\n\
         and permutation cases: the matrix conversions agree to 2 ulp with the same canonical sign,\n\
         and the rotation vector is bit for bit the same. They cover those\n\
         cases only; the library's own accuracy harness is the judge (see below).\n\n\
         1. **Matrix to quaternion (`UnitQuaternion::from_rotation_matrix`).** The body forms\n   \
            `a = 4 q_k q` in Shepperd's chosen branch (for the trace branch\n   \
            `a = [1 + tr, r32 - r23, r13 - r31, r21 - r12]`) and returns `a / |a|` as `a` times one\n   \
            reciprocal with the canonical sign folded in (four divisions before: half an ulp more\n   \
            per component, within the 4 eps bar, see the accuracy column), the branch condition by\n   \
            plain comparisons instead of a NaN-aware `max` chain. All four components share the\n   \
            rounding of `|a|`, so their ratios, which fix every derived angle, are free of it. What\n   \
            is left is the renormalisation (the sum of four squares and its square root, which\n   \
            docs/CONVENTIONS.md's unit output needs) and Shepperd's four-way branch. A variant\n   \
            without branches (`candidate_branchless`: all ten sums formed, the chosen four taken by\n   \
            selects) lets a loop vectorise and does not depend on the data: {} on random matrices,\n   \
            but {} on learnable ones. It suits a batch function rather than the scalar conversion.\n\
         2. **`atan2`: done.** glibc's `atan2` was the largest cost of the angle, the log, slerp and\n   \
            the Euler extraction, and slower still on the first-quadrant arguments of canonical\n   \
            quaternions. rotkit now has its own (crates/rotkit/src/spatial/atan.rs): fdlibm's odd\n   \
            polynomial for `atan` on `|t| <= 7/16` with fdlibm's reductions, the base angle from a\n   \
            table and the signs as factors, one division, inlined;\n   \
            within 1.5 ulp (libm's is within 0.5), and every conversion built on it stays within the\n   \
            4 eps bar of docs/ACCURACY.md. The canonical sign of the log is folded into the scale (the\n   \
            former recommendation, whose `candidate` row still calls glibc's `atan2`: {} on 1024\n   \
            inputs; {} on 65536 random ones).\n\
         3. **Rows that stay over the bar, and why.** Each buys accuracy or output the peers do not\n   \
            give: the angle between two quaternions (glam's `2 acos(|a . b|)` is 1e8 eps off for\n   \
            rotations 1e-8 apart; rotkit's needs the relative rotation's vector part, a square root\n   \
            and an `atan2`); quaternion to matrix (the homogeneous form over `|q|^2`, 1.04 eps where\n   \
            the peers' `1 - 2(y^2 + z^2)` form is 4.3 eps, over the bar); MRP to quaternion (`|p|^2`\n   \
            to twice the working precision, so that `w = (1 - |p|^2) / (1 + |p|^2)` keeps its\n   \
            relative accuracy at half turns); matrix to quaternion (unit, canonical output); the\n   \
            Davenport extraction (general axes: a turn by lambda before the Euler extraction); and\n   \
            Wahba's problem (rotkit scales every pair, takes the SVD, refines by Newton steps on\n   \
            the loss, and returns the residual and the sensitivity matrix, where the nalgebra row\n   \
            computes one SVD and the rotation).\n\
         4. **Batches past the caches** are limited by the write-allocate traffic, not by the\n   \
            arithmetic (see the batch section). There is nothing to change in safe Rust.\n\n\
         The other operations compute the same formulas as glam does (the products and the rotations\n\
         of points compile to the same instructions, checked in the assembly), so their ratios are\n\
         1.0 up to noise.\n",
        fig("mat_to_quat_64k", "candidate_branchless"),
        fig("mat_to_quat", "candidate_branchless"),
        fig("quat_to_rotvec", "candidate"),
        fig("quat_to_rotvec_64k", "candidate"),
    );
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mut out = workspace().join("docs").join("BENCHMARKS.md");
    let mut rot: Option<PathBuf> = None;
    let mut cli = true;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--parse-print-baseline" => {
                if let Err(e) = parse_print_baseline() {
                    eprintln!("baseline: {e}");
                    std::process::exit(1);
                }
                return;
            }
            "--out" => out = PathBuf::from(args.next().expect("--out PATH")),
            "--rot" => rot = Some(PathBuf::from(args.next().expect("--rot PATH"))),
            "--no-cli" => cli = false,
            other => {
                eprintln!("unknown argument {other:?}; options: --out PATH, --rot PATH, --no-cli");
                std::process::exit(2);
            }
        }
    }
    let rot = if cli {
        rot.or_else(|| {
            [
                target_dir().join("release").join("rot"),
                workspace().join("target").join("release").join("rot"),
            ]
            .into_iter()
            .find(|p| p.is_file())
        })
    } else {
        None
    };
    if let Err(e) = write_report(&out, rot) {
        eprintln!("bench_report: {e}");
        std::process::exit(1);
    }
}

// ---- The batch kernels (`rotkit::batch`, benches/benches/batch.rs) ----

/// The kernels of benches/benches/batch.rs: (group stem, title, FMAs per element of the
/// FMA-count limit where one is stated).
const BATCH_KERNELS: &[(&str, &str, Option<f64>)] = &[
    (
        "rotate_points",
        "many points by one rotation (through its matrix)",
        Some(9.0),
    ),
    (
        "rotate_each",
        "each point by its own quaternion",
        Some(15.0),
    ),
    ("compose", "elementwise quaternion products", Some(16.0)),
    ("quat_to_matrix", "quaternion to matrix", None),
    (
        "outer_product_sum",
        "sum q q^T (chordal mean), compensated (the peers: plain sums)",
        None,
    ),
    ("matrix_to_quat", "matrix to quaternion", None),
    ("exp", "rotation vector to quaternion", None),
    ("log", "quaternion to rotation vector", None),
    ("euler_from_quat_zyx", "quaternion to Euler ZYX", None),
    ("euler_from_quat_zyz", "quaternion to Euler ZYZ", None),
    ("euler_to_quat_zyx", "Euler ZYX to quaternion", None),
    ("euler_to_quat_zyz", "Euler ZYZ to quaternion", None),
    (
        "slerp",
        "slerp of one pair at many times (logs hoisted)",
        None,
    ),
    (
        "rotate_points_f32",
        "f32: many points by one rotation",
        Some(9.0),
    ),
    (
        "rotate_each_f32",
        "f32: each point by its own quaternion",
        Some(15.0),
    ),
    (
        "compose_f32",
        "f32: elementwise quaternion products",
        Some(16.0),
    ),
    ("exp_f32", "f32: rotation vector to quaternion", None),
    ("log_f32", "f32: quaternion to rotation vector", None),
    (
        "euler_from_quat_zyx_f32",
        "f32: quaternion to Euler ZYX",
        None,
    ),
    (
        "euler_to_quat_zyx_f32",
        "f32: Euler ZYX to quaternion",
        None,
    ),
];

fn batch_kernels_section(doc: &mut String) {
    let per = |g: &str, f: &str, n: f64| measure(g, f).ok().map(|m| m.fastest / n);
    let lane_fma = per("fma_peak", "lane_fma", 4096.0 * 32.0);
    // f32 registers hold twice the lanes: half the time per lane-FMA.
    let lane_fma_of =
        |stem: &str| lane_fma.map(|l| if stem.ends_with("_f32") { l / 2.0 } else { l });
    let _ = writeln!(
        doc,
        "## Batch kernels (`rotkit::batch`)\n\n\
         Each kernel over a slice against the per-element loops of glam, nalgebra and rotkit's own\n\
         scalar function, f64 (and f32 where named), in one run of `cargo bench -p rotkit-benches --bench batch`.\n\
         ns per element from the fastest samples. \"batch\" is `Isa::best()` (AVX2 + FMA here),\n\
         \"portable\" `Isa::Portable`, \"soa\" the structure-of-arrays variant. \"x peer\" is the\n\
         faster peer's time over the batch kernel's (above 1: faster than both); \"of copy\" is\n\
         a plain copy of the bytes the kernel reads and writes over the kernel's time; \"of FMA\n\
         limit\" the time of the element's FMA count as independent FMAs, timed in the group's\n\
         own passes (`fma_limit`; else at the separate peak `fma_peak`, {} ns per lane-FMA),\n\
         over the kernel's time (1.00: at the limit). The portable kernels give the scalar\n\
         functions' bits; the AVX2 point rotations and products use FMA, within 2.1 eps of the\n\
         scalar results (tests/batch.rs); every kernel stays within 4 eps of the reference\n\
         (tests/batch_accuracy.rs).\n\n\
         | kernel | n | batch | soa | portable | scalar | glam | nalgebra | x peer | of copy | of FMA limit |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        lane_fma.map_or("n/a".to_string(), |x| format!("{x:.4}"))
    );
    let cell = |x: Option<f64>| x.map_or("".to_string(), |x| format!("{x:.2}"));
    for (stem, title, fmas) in BATCH_KERNELS {
        for n in [256usize, 1024, 65536, 1_000_000] {
            let g = format!("batch_{stem}_{n}");
            let nf = n as f64;
            let Some(b) = per(&g, "batch", nf) else {
                continue;
            };
            let (gl, na) = (per(&g, "glam", nf), per(&g, "nalgebra", nf));
            let peer = match (gl, na) {
                (Some(a), Some(c)) => Some(a.min(c)),
                (a, c) => a.or(c),
            };
            let _ = writeln!(
                doc,
                "| {title} | {n} | {:.2} | {} | {} | {} | {} | {} | {} | {} | {} |",
                b,
                cell(per(&g, "batch_soa", nf)),
                cell(per(&g, "portable", nf)),
                cell(per(&g, "scalar", nf)),
                cell(gl),
                cell(na),
                cell(peer.map(|p| p / b)),
                cell(per(&g, "copy", nf).map(|c| c / b)),
                cell(
                    per(&g, "fma_limit", nf)
                        .map(|l| l / b)
                        .or_else(|| { fmas.zip(lane_fma_of(stem)).map(|(f, l)| f * l / b) })
                ),
            );
        }
    }
    let _ = writeln!(
        doc,
        "\nThe `rot convert` lines per second against a numpy/scipy pipeline (`np.loadtxt`,\n\
         `Rotation.from_quat(..., scalar_first=True).as_matrix()` or `.as_euler(\"ZYX\")`, `np.savetxt`\n\
         with `%.17g`) on the same file of 10^6 quaternions, CPU time: `cargo build -p rot --release && python3 benches/scipy_convert.py`.\n"
    );
}
