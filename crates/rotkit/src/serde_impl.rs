//! serde (feature `serde`): the JSON shapes of docs/SERDE.md, one place for every type whose
//! shape is not its fields (the plain-data types derive theirs; [`EulerAngles`]'s impl sits in
//! its file, beside the lock it recomputes).
//!
//! Reading follows one rule: a value **within 16 eps** of its invariant (unit length,
//! orthonormal) is kept bit for bit, so whatever rotkit writes it reads back `==`; a value
//! beyond that but within the default tolerance of the constructors (1e-6, or 64 eps for f32,
//! as [`RotationMatrix::from_rows`]) is normalised or projected as those constructors do; a value
//! beyond the tolerance, not finite, zero, or a reflection is an error with the library's message.
//!
//! [`EulerAngles`]: crate::EulerAngles

use crate::spatial::matrix::{check_orthonormal, default_orthonormality_tolerance};
use crate::{
    AxisAngle, DavenportAxes, Displacement2, Error, EulerConvention, Frame, Matrix3, Mrp, Real,
    Result, Rotation2, RotationMatrix, RotationVector, UnitQuaternion, UnitVector3, Vector3,
};
use core::fmt;
use serde::de::{self, Deserialize, Deserializer, Visitor};
use serde::ser::{Serialize, SerializeStruct, Serializer};

/// Values within this of their invariant are read as written. Measured over 10^5 random
/// values, the quaternions rotkit's constructors and conversions make have `||q|^2 - 1|` up to
/// 4.5 eps and its matrices (one product included) `|R^T R - I|` up to 6 eps: 16 eps keeps them
/// and a few products more, and is still "unit to rounding". In the scalar's own eps, so f32
/// gets f32's band.
fn as_is_band<T: Real>() -> T {
    T::EPSILON * T::from_f64(16.0)
}

/// Whether a squared length `n2` (of finite components) is kept as written (`Ok(true)`),
/// normalised (`Ok(false)`), or refused: zero, or beyond the default tolerance.
fn unit_length<T: Real>(n2: T, what: &'static str, squared: &'static str) -> Result<bool> {
    if n2 == T::ZERO {
        return Err(Error::ZeroNorm { what });
    }
    let dev = (n2 - T::ONE).abs();
    if dev <= as_is_band() {
        return Ok(true);
    }
    let tol = default_orthonormality_tolerance::<T>();
    if dev <= tol {
        return Ok(false);
    }
    Err(Error::OutOfRange {
        what: squared,
        value: n2.to_f64(),
        low: (T::ONE - tol).to_f64(),
        high: (T::ONE + tol).to_f64(),
    })
}

fn de_err<'de, D: Deserializer<'de>>(e: Error) -> D::Error {
    de::Error::custom(e)
}

// ---------------------------------------------------------------------------------------------
// Matrices: rows.

impl<T: Real + Serialize> Serialize for Matrix3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.to_rows().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Matrix3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        Ok(Self::from_rows(<[[T; 3]; 3]>::deserialize(d)?))
    }
}

impl<T: Real + Serialize> Serialize for RotationMatrix<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.to_rows().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RotationMatrix<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        let m = Matrix3::from_rows(<[[T; 3]; 3]>::deserialize(d)?);
        if check_orthonormal(m, as_is_band()).is_ok() {
            return Ok(Self::from_matrix_unchecked(m));
        }
        // Beyond the band: checked and projected as `from_rows` does, with its errors.
        Self::from_matrix(m, default_orthonormality_tolerance()).map_err(de_err::<D>)
    }
}

// ---------------------------------------------------------------------------------------------
// Unit vectors and quaternions: named components.

impl<T: Real + Serialize> Serialize for UnitVector3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.into_inner().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for UnitVector3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        let v = Vector3::<T>::deserialize(d)?;
        if !v.is_finite() {
            return Err(de_err::<D>(Error::NotFinite { what: "axis" }));
        }
        match unit_length(v.norm_squared(), "axis", "axis squared length |n|^2") {
            Ok(true) => Ok(Self::new_unchecked(v)),
            Ok(false) => Self::from_vector(v).map_err(de_err::<D>),
            Err(e) => Err(de_err::<D>(e)),
        }
    }
}

impl<T: Real + Serialize> Serialize for UnitQuaternion<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        // The stored sign: q and -q are one rotation, but the value is written as it is.
        let [w, x, y, z] = self.to_wxyz();
        let mut st = s.serialize_struct("UnitQuaternion", 4)?;
        st.serialize_field("w", &w)?;
        st.serialize_field("x", &x)?;
        st.serialize_field("y", &y)?;
        st.serialize_field("z", &z)?;
        st.end()
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for UnitQuaternion<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields, rename = "UnitQuaternion")]
        struct Raw<T> {
            w: T,
            x: T,
            y: T,
            z: T,
        }
        let Raw { w, x, y, z } = Raw::<T>::deserialize(d)?;
        if !(w.is_finite() && x.is_finite() && y.is_finite() && z.is_finite()) {
            return Err(de_err::<D>(Error::NotFinite { what: "quaternion" }));
        }
        let n2 = w * w + x * x + y * y + z * z;
        match unit_length(n2, "quaternion", "quaternion squared length |q|^2") {
            Ok(true) => Ok(Self::from_wxyz_unchecked([w, x, y, z])),
            Ok(false) => Self::new_normalize(w, x, y, z).map_err(de_err::<D>),
            Err(e) => Err(de_err::<D>(e)),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Axis-angle, rotation vectors, MRPs.

impl<T: Real + Serialize> Serialize for AxisAngle<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("AxisAngle", 2)?;
        st.serialize_field("axis", &self.axis())?;
        st.serialize_field("angle", &self.angle_unwrapped())?;
        st.end()
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for AxisAngle<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields, rename = "AxisAngle")]
        #[serde(bound(deserialize = "T: Real + Deserialize<'de>"))]
        struct Raw<T> {
            axis: Option<UnitVector3<T>>,
            angle: T,
        }
        let r = Raw::<T>::deserialize(d)?;
        match r.axis {
            Some(axis) => Self::try_new(axis, r.angle).map_err(de_err::<D>),
            // An angle with no axis would make `angle()` say it while the rotation is the identity.
            None if r.angle == T::ZERO => Ok(Self::identity()),
            None if !r.angle.is_finite() => Err(de_err::<D>(Error::NotFinite { what: "angle" })),
            None => Err(de::Error::custom(
                "axis-angle: a non-zero angle needs an axis (null is only for the identity, angle 0)",
            )),
        }
    }
}

impl<T: Real + Serialize> Serialize for RotationVector<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.vector().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RotationVector<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        Self::new(Vector3::<T>::deserialize(d)?).map_err(de_err::<D>)
    }
}

impl<T: Real + Serialize> Serialize for Mrp<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.vector().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Mrp<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        Self::new(Vector3::<T>::deserialize(d)?).map_err(de_err::<D>)
    }
}

// ---------------------------------------------------------------------------------------------
// Euler conventions (scipy's spelling) and Davenport axes.

impl Serialize for EulerConvention {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for EulerConvention {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = EulerConvention;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "an Euler convention such as \"ZYZ\" (intrinsic) or \"zyz\" (extrinsic)",
                )
            }
            fn visit_str<E: de::Error>(self, s: &str) -> core::result::Result<EulerConvention, E> {
                s.parse().map_err(E::custom)
            }
        }
        d.deserialize_str(V)
    }
}

impl<T: Real + Serialize> Serialize for DavenportAxes<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("DavenportAxes", 2)?;
        st.serialize_field("axes", &self.axes())?;
        st.serialize_field("frame", &self.frame())?;
        st.end()
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for DavenportAxes<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields, rename = "DavenportAxes")]
        #[serde(bound(deserialize = "T: Real + Deserialize<'de>"))]
        struct Raw<T> {
            axes: [UnitVector3<T>; 3],
            frame: Frame,
        }
        let r = Raw::<T>::deserialize(d)?;
        Self::new(r.axes, r.frame).map_err(de_err::<D>)
    }
}

// ---------------------------------------------------------------------------------------------
// Planar: the rotation as `cos`, `sin`; the displacement as its homogeneous matrix, by rows.

impl<T: Real + Serialize> Serialize for Rotation2<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Rotation2", 2)?;
        st.serialize_field("cos", &self.cos())?;
        st.serialize_field("sin", &self.sin())?;
        st.end()
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Rotation2<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields, rename = "Rotation2")]
        struct Raw<T> {
            cos: T,
            sin: T,
        }
        let Raw { cos, sin } = Raw::<T>::deserialize(d)?;
        let what = "unit complex number";
        if !(cos.is_finite() && sin.is_finite()) {
            return Err(de_err::<D>(Error::NotFinite { what }));
        }
        let squared = "unit complex number squared length cos^2 + sin^2";
        match unit_length(cos * cos + sin * sin, what, squared) {
            Ok(true) => Ok(Self::from_cos_sin_unchecked(cos, sin)),
            Ok(false) => Self::from_cos_sin(cos, sin).map_err(de_err::<D>),
            Err(e) => Err(de_err::<D>(e)),
        }
    }
}

impl<T: Real + Serialize> Serialize for Displacement2<T> {
    fn serialize<S: Serializer>(&self, s: S) -> core::result::Result<S::Ok, S::Error> {
        self.to_homogeneous().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Displacement2<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> core::result::Result<Self, D::Error> {
        let m = <[[T; 3]; 3]>::deserialize(d)?;
        let (c, s) = (m[0][0], m[1][0]);
        // As written when it is the matrix of a displacement exactly in shape (`c` and `-s`
        // repeated, last row `0 0 1`) with `(c, s)` within the band; otherwise checked and
        // projected as `from_homogeneous` does, with its errors.
        let shaped = m.iter().flatten().all(|x| x.is_finite())
            && m[1][1] == c
            && m[0][1] == -s
            && m[2] == [T::ZERO, T::ZERO, T::ONE];
        if shaped && (c * c + s * s - T::ONE).abs() <= as_is_band() {
            return Ok(Self::from_homogeneous_unchecked(m));
        }
        Self::from_homogeneous(m).map_err(de_err::<D>)
    }
}
