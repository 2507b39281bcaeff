//! The one error type of rotkit.

use core::fmt;

/// Formats a number readably at any magnitude: plain between 1e-4 and 1e6, scientific outside
/// (a determinant of 1e-300 should not print 300 zeros).
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || (1e-4..1e6).contains(&a) || !a.is_finite() {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// Which of the lecture's six orthonormality constraints a matrix breaks worst.
///
/// The constraints are the entries of `R^T R = I`: unit columns on the diagonal, orthogonal
/// columns off it (with `det R = +1` they also give `u3 = u1 x u2`).
///
/// ```
/// use rotkit::{Constraint, Error, RotationMatrix};
/// let err = RotationMatrix::from_rows([[1.0, 0.0, 0.0], [0.0, 1.1, 0.0], [0.0, 0.0, 1.0]])
///     .unwrap_err();
/// assert!(matches!(err, Error::NotOrthonormal { constraint: Constraint::UnitColumn { column: 2, .. }, .. }));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Constraint {
    /// Column `column` (1-based) does not have unit length: `|u_i|` is `norm`.
    UnitColumn {
        /// 1-based column index.
        column: usize,
        /// The column's length.
        norm: f64,
    },
    /// Columns `first` and `second` (1-based) are not orthogonal: `u_i . u_j` is `dot`.
    Orthogonal {
        /// 1-based index of the first column.
        first: usize,
        /// 1-based index of the second column.
        second: usize,
        /// Their dot product.
        dot: f64,
    },
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Constraint::UnitColumn { column, norm } => {
                write!(f, "column {column} has length {} instead of 1", Num(norm))
            }
            Constraint::Orthogonal { first, second, dot } => {
                write!(
                    f,
                    "columns {first} and {second} have dot product {} instead of 0",
                    Num(dot)
                )
            }
        }
    }
}

/// Everything that can go wrong in rotkit: what is wrong, and by how much.
///
/// Values are reported as `f64` whatever the scalar type, so that one error type serves both.
///
/// ```
/// use rotkit::{Error, UnitVector3};
/// let err = UnitVector3::new(0.0, 0.0, 0.0).unwrap_err();
/// assert_eq!(err, Error::ZeroNorm { what: "axis" });
/// assert_eq!(err.to_string(), "axis has zero length; it has no direction");
/// ```
#[derive(Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input number is infinite or NaN.
    NotFinite {
        /// What the number was part of.
        what: &'static str,
    },
    /// A vector or quaternion that must be normalised has zero length.
    ZeroNorm {
        /// What had zero length.
        what: &'static str,
    },
    /// A matrix is further from orthonormal than the tolerance allows.
    NotOrthonormal {
        /// The largest entry of `|R^T R - I|`.
        deviation: f64,
        /// The tolerance it was checked against.
        tolerance: f64,
        /// The constraint that fails worst.
        constraint: Constraint,
        /// The matrix's determinant.
        determinant: f64,
    },
    /// A matrix has a negative determinant: it is a reflection, not a rotation. (When the
    /// matrix's own determinant over- or underflows, that of the matrix scaled to a largest entry
    /// in `[1, 2)` is reported.)
    Reflection {
        /// The determinant.
        determinant: f64,
    },
    /// A matrix is singular (or numerically so): it has no nearest rotation.
    Singular {
        /// The determinant.
        determinant: f64,
    },
    /// A homogeneous matrix's last row is not `(0, 0, 1)` (or `(0, 0, 0, 1)`).
    NotHomogeneous {
        /// The largest deviation of the last row from its required value.
        deviation: f64,
    },
    /// An Euler-angle sequence is not one of the 12 (or 24 with the frame).
    InvalidSequence {
        /// What is wrong with it.
        reason: &'static str,
    },
    /// Euler angle rates are not defined at gimbal lock (or overflow next to it).
    GimbalLock {
        /// The middle angle, radians.
        middle: f64,
    },
    /// Davenport axes that must be orthogonal are not.
    AxesNotOrthogonal {
        /// 1-based index of the first axis of the pair.
        first: usize,
        /// 1-based index of the second axis of the pair.
        second: usize,
        /// Their dot product.
        dot: f64,
        /// The tolerance on it.
        tolerance: f64,
    },
    /// Interpolation needs at least two keyframes.
    TooFewKeyframes {
        /// How many were given.
        got: usize,
    },
    /// Keyframe or sample times must be strictly increasing.
    UnsortedKeyframes {
        /// 0-based index of the offending time (of a keyframe or a sample).
        index: usize,
        /// The time before it.
        previous: f64,
        /// Its time.
        time: f64,
        /// What the times belong to: `"keyframe"` (interpolation) or `"sample"`
        /// (differentiation, smoothing).
        what: &'static str,
    },
    /// An operation that needs data was given none.
    EmptyInput {
        /// What was empty.
        what: &'static str,
    },
    /// A weight is negative or not finite.
    BadWeight {
        /// 0-based index of the weight.
        index: usize,
        /// Its value.
        weight: f64,
    },
    /// The weights sum to zero.
    ZeroTotalWeight,
    /// The mean is not unique: the two largest eigenvalues of the quaternion scatter matrix tie.
    MeanNotUnique {
        /// The gap between them (relative to the largest).
        gap: f64,
    },
    /// An iterative mean or median did not converge (the data are spread too widely).
    MeanDidNotConverge,
    /// A size parameter is larger than supported.
    TooLarge {
        /// What it is.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The largest accepted.
        limit: f64,
    },
    /// A parameter is outside its range.
    OutOfRange {
        /// What it is.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The smallest accepted (exclusive for angles that must be positive).
        low: f64,
        /// The largest accepted.
        high: f64,
    },
    /// A slice or record had the wrong number of elements.
    WrongLength {
        /// What was being read.
        what: &'static str,
        /// How many were needed.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// The fixed center (pole) of a planar displacement lies beyond the largest finite number:
    /// a tiny angle with a large translation.
    PoleOverflow {
        /// The rotation angle, radians.
        angle: f64,
        /// The length of the translation.
        translation: f64,
    },
    /// A circular mean of angles is undefined: their unit vectors `(cos, sin)` cancel.
    MeanUndefined {
        /// The length of the weighted resultant over the total weight (0 to rounding).
        resultant: f64,
    },
    /// An iteration did not converge.
    NotConverged {
        /// What was being computed, and the likely reason.
        what: &'static str,
        /// How many iterations were made.
        iterations: usize,
        /// The size of the last step.
        residual: f64,
    },
    /// A time step is not positive and finite (sample times must increase strictly; step
    /// durations must be non-negative).
    BadTimeStep {
        /// 0-based index of the sample or step at fault.
        index: usize,
        /// The time step.
        step: f64,
    },
    /// A computation on samples (differentiation, smoothing) needs more of them than were given.
    ///
    /// ```
    /// use rotkit::{uses::motion::angular_velocity_from_samples, Error, UnitQuaternion, VelocityFrame};
    /// let q = UnitQuaternion::<f64>::identity();
    /// let e = angular_velocity_from_samples(&[0.0, 1.0], &[q, q], 2, VelocityFrame::Body).unwrap_err();
    /// assert!(matches!(e, Error::TooFewSamples { needed: 3, got: 2, .. }));
    /// ```
    TooFewSamples {
        /// What needs them.
        what: &'static str,
        /// How many it needs.
        needed: usize,
        /// How many were given.
        got: usize,
    },
    /// A parameter takes one of a few values, and this is none of them.
    ///
    /// ```
    /// use rotkit::{uses::motion::angular_velocity_from_samples, UnitQuaternion, VelocityFrame};
    /// let q = UnitQuaternion::<f64>::identity();
    /// let e = angular_velocity_from_samples(&[0.0, 1.0, 2.0], &[q; 3], 3, VelocityFrame::Body).unwrap_err();
    /// assert_eq!(e.to_string(), "finite-difference order 3 is not supported (use 2 or 4)");
    /// ```
    Unsupported {
        /// What it is.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The values accepted.
        allowed: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // By group, in the order of the variants; each group writes its own messages.
        match *self {
            Error::NotFinite { .. } | Error::ZeroNorm { .. } => self.fmt_input(f),
            Error::NotOrthonormal { .. }
            | Error::Reflection { .. }
            | Error::Singular { .. }
            | Error::NotHomogeneous { .. } => self.fmt_matrix(f),
            Error::InvalidSequence { .. }
            | Error::GimbalLock { .. }
            | Error::AxesNotOrthogonal { .. } => self.fmt_angles(f),
            Error::TooFewKeyframes { .. }
            | Error::UnsortedKeyframes { .. }
            | Error::EmptyInput { .. } => self.fmt_keyframes(f),
            Error::BadWeight { .. }
            | Error::ZeroTotalWeight
            | Error::MeanNotUnique { .. }
            | Error::MeanDidNotConverge => self.fmt_means(f),
            Error::TooLarge { .. } | Error::OutOfRange { .. } | Error::WrongLength { .. } => {
                self.fmt_parameters(f)
            }
            Error::PoleOverflow { .. } | Error::MeanUndefined { .. } => self.fmt_planar(f),
            Error::NotConverged { .. }
            | Error::BadTimeStep { .. }
            | Error::TooFewSamples { .. }
            | Error::Unsupported { .. } => self.fmt_iteration(f),
        }
    }
}

// The messages, one function per group of variants. Each is called by `fmt` only for its own
// variants: the last arm is never taken.
impl Error {
    /// Bad numbers: non-finite input, zero length.
    fn fmt_input(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotFinite { what } => write!(f, "{what} contains a non-finite number"),
            Error::ZeroNorm { what } => write!(f, "{what} has zero length; it has no direction"),
            _ => Ok(()),
        }
    }

    /// Matrices: not a rotation, a reflection, singular, not homogeneous.
    fn fmt_matrix(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotOrthonormal {
                deviation,
                tolerance,
                constraint,
                determinant,
            } => write!(
                f,
                "matrix is not a rotation: {constraint}; largest entry of |R^T R - I| is {deviation:.3e} \
                 (tolerance {tolerance:.1e}), determinant {}; for a measured matrix, raise the \
                 tolerance or take the nearest rotation (from_rows_with_tolerance, from_rows_nearest)",
                Num(determinant)
            ),
            Error::Reflection { determinant } => write!(
                f,
                "matrix is a reflection, not a rotation: its determinant is {} (a rotation has +1)",
                Num(determinant)
            ),
            Error::Singular { determinant } => write!(
                f,
                "matrix is singular (determinant {}): it has no nearest rotation",
                Num(determinant)
            ),
            Error::NotHomogeneous { deviation } => write!(
                f,
                "matrix is not homogeneous: its last row differs from (0, .., 0, 1) by {deviation:.3e}"
            ),
            _ => Ok(()),
        }
    }

    /// Euler and Davenport angles.
    fn fmt_angles(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::InvalidSequence { reason } => write!(
                f,
                "invalid Euler sequence: {reason} (for example \"ZYZ\" intrinsic or \"zyz\" extrinsic)"
            ),
            Error::GimbalLock { middle } => write!(
                f,
                "Euler angle rates are not defined at gimbal lock (middle angle {} rad): \
                 the angular velocity does not determine the outer rates there",
                Num(middle)
            ),
            Error::AxesNotOrthogonal {
                first,
                second,
                dot,
                tolerance,
            } => write!(
                f,
                "Davenport axes {first} and {second} must be orthogonal: their dot product is {dot:.3e} \
                 (tolerance {tolerance:.1e})"
            ),
            _ => Ok(()),
        }
    }

    /// Keyframes and data sets: too few, unsorted, empty.
    fn fmt_keyframes(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::TooFewKeyframes { got } => {
                write!(f, "interpolation needs at least 2 keyframes, got {got}")
            }
            Error::UnsortedKeyframes {
                index,
                previous,
                time,
                what,
            } => write!(
                f,
                "{what} times must be strictly increasing: {what} {index} has time {}, not after {} \
                 (counting from 0)",
                Num(time),
                Num(previous)
            ),
            Error::EmptyInput { what } => write!(f, "no {what}: at least one is needed"),
            _ => Ok(()),
        }
    }

    /// Weights and means.
    fn fmt_means(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::BadWeight { index, weight } => {
                write!(
                    f,
                    "weight {index} is {}: weights must be finite and non-negative",
                    Num(weight)
                )
            }
            Error::ZeroTotalWeight => write!(f, "the weights sum to zero: no mean is defined"),
            Error::MeanNotUnique { gap } => write!(
                f,
                "the mean is not unique (the top two eigenvalues of the quaternion scatter differ by \
                 {gap:.3e}): the data are symmetric, e.g. two rotations pi apart; add data or weights \
                 that break the tie"
            ),
            Error::MeanDidNotConverge => write!(
                f,
                "the iterative mean did not converge: the rotations are spread too widely for a \
                 unique geodesic mean (within pi/2 of one another); use the chordal mean instead"
            ),
            _ => Ok(()),
        }
    }

    /// Parameters and sizes out of range.
    fn fmt_parameters(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::TooLarge { what, value, limit } => {
                write!(
                    f,
                    "{what} {} is too large (at most {})",
                    Num(value),
                    Num(limit)
                )
            }
            Error::OutOfRange {
                what,
                value,
                low,
                high,
            } => {
                write!(
                    f,
                    "{what} {} is outside ({}, {}]",
                    Num(value),
                    Num(low),
                    Num(high)
                )
            }
            Error::WrongLength {
                what,
                expected,
                got,
            } => {
                write!(f, "{what} needs {expected} numbers, got {got}")
            }
            _ => Ok(()),
        }
    }

    /// Planar: the pole, the circular mean.
    fn fmt_planar(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::PoleOverflow { angle, translation } => write!(
                f,
                "the fixed center (pole) of a rotation by {angle:e} rad with a translation of length \
                 {translation:e} lies beyond the largest finite number (its distance from the origin \
                 is |t| / (2 |sin(angle/2)|)); treat the displacement as a translation"
            ),
            Error::MeanUndefined { resultant } => write!(
                f,
                "the mean angle is undefined: the unit vectors (cos, sin) of the angles cancel \
                 (resultant {resultant:.3e} of the total weight), e.g. two angles pi apart"
            ),
            _ => Ok(()),
        }
    }

    /// Iterations, time steps, sample counts, unsupported choices.
    fn fmt_iteration(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotConverged {
                what,
                iterations,
                residual,
            } => write!(
                f,
                "{what}: no convergence in {iterations} iterations (last step {residual:.3e})"
            ),
            Error::BadTimeStep { index, step } => write!(
                f,
                "time step {index} is {}: sample times must be finite and strictly increasing, \
                 step durations finite and non-negative",
                Num(step)
            ),
            Error::TooFewSamples { what, needed, got } => {
                write!(f, "{what} needs at least {needed} samples, got {got}")
            }
            Error::Unsupported {
                what,
                value,
                allowed,
            } => write!(f, "{what} {} is not supported (use {allowed})", Num(value)),
            _ => Ok(()),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

/// `Result` with rotkit's [`Error`].
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// The message, as [`Display`](fmt::Display) writes it, so that `fn main() -> Result<(),
/// rotkit::Error>` ends with a sentence (`Error: matrix is not a rotation: ...`) rather than the
/// fields. To tell the variants apart, match on them.
///
/// ```
/// let err = rotkit::UnitVector3::new(0.0, 0.0, 0.0).unwrap_err();
/// assert_eq!(format!("{err:?}"), "axis has zero length; it has no direction");
/// ```
impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}
