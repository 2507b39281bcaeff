//! `From` conversions to and from mint, nalgebra and glam types (optional features).
//!
//! Conversions *into* rotkit from types that carry no invariant (plain vectors and matrices)
//! are `TryFrom` where rotkit has one (matrices must be rotations); quaternion types of the
//! other crates are already unit quaternions, so those are `From` (renormalised).

#[cfg(feature = "mint")]
mod mint_impl {
    use crate::{Real, RotationMatrix, UnitQuaternion, Vector3};

    impl<T: Real> From<mint::Vector3<T>> for Vector3<T> {
        fn from(v: mint::Vector3<T>) -> Self {
            Vector3::new(v.x, v.y, v.z)
        }
    }
    impl<T: Real> From<Vector3<T>> for mint::Vector3<T> {
        fn from(v: Vector3<T>) -> Self {
            mint::Vector3 {
                x: v.x,
                y: v.y,
                z: v.z,
            }
        }
    }
    impl<T: Real> TryFrom<mint::Quaternion<T>> for UnitQuaternion<T> {
        type Error = crate::Error;
        fn try_from(q: mint::Quaternion<T>) -> crate::Result<Self> {
            UnitQuaternion::new_normalize(q.s, q.v.x, q.v.y, q.v.z)
        }
    }
    impl<T: Real> From<UnitQuaternion<T>> for mint::Quaternion<T> {
        fn from(q: UnitQuaternion<T>) -> Self {
            mint::Quaternion {
                s: q.w(),
                v: q.vector().into(),
            }
        }
    }
    impl<T: Real> From<RotationMatrix<T>> for mint::ColumnMatrix3<T> {
        fn from(r: RotationMatrix<T>) -> Self {
            let c = r.to_cols();
            mint::ColumnMatrix3 {
                x: c[0].into(),
                y: c[1].into(),
                z: c[2].into(),
            }
        }
    }
    impl<T: Real> TryFrom<mint::ColumnMatrix3<T>> for RotationMatrix<T> {
        type Error = crate::Error;
        fn try_from(m: mint::ColumnMatrix3<T>) -> crate::Result<Self> {
            RotationMatrix::from_cols([m.x.into(), m.y.into(), m.z.into()])
        }
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impl {
    use crate::{Real, RotationMatrix, UnitQuaternion, Vector3};

    macro_rules! impls {
        ($t:ty) => {
            impl From<nalgebra::Vector3<$t>> for Vector3<$t> {
                fn from(v: nalgebra::Vector3<$t>) -> Self {
                    Vector3::new(v.x, v.y, v.z)
                }
            }
            impl From<Vector3<$t>> for nalgebra::Vector3<$t> {
                fn from(v: Vector3<$t>) -> Self {
                    nalgebra::Vector3::new(v.x, v.y, v.z)
                }
            }
            impl TryFrom<nalgebra::UnitQuaternion<$t>> for UnitQuaternion<$t> {
                type Error = crate::Error;
                /// nalgebra's `new_unchecked` lets any four numbers through (NaN included), so
                /// this renormalises and rejects zero or non-finite components, never guessing.
                fn try_from(q: nalgebra::UnitQuaternion<$t>) -> crate::Result<Self> {
                    UnitQuaternion::new_normalize(q.w, q.i, q.j, q.k)
                }
            }
            impl From<UnitQuaternion<$t>> for nalgebra::UnitQuaternion<$t> {
                fn from(q: UnitQuaternion<$t>) -> Self {
                    nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
                        q.w(),
                        q.x(),
                        q.y(),
                        q.z(),
                    ))
                }
            }
            impl TryFrom<nalgebra::Rotation3<$t>> for RotationMatrix<$t> {
                type Error = crate::Error;
                /// nalgebra's `from_matrix_unchecked` lets any matrix through, so this checks it
                /// as [`RotationMatrix::from_rows`] does.
                fn try_from(r: nalgebra::Rotation3<$t>) -> crate::Result<Self> {
                    let m = r.matrix();
                    let rows = [
                        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
                        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
                        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
                    ];
                    RotationMatrix::from_rows(rows)
                }
            }
            impl From<RotationMatrix<$t>> for nalgebra::Rotation3<$t> {
                fn from(r: RotationMatrix<$t>) -> Self {
                    let x = r.to_rows();
                    nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
                        x[0][0], x[0][1], x[0][2], x[1][0], x[1][1], x[1][2], x[2][0], x[2][1],
                        x[2][2],
                    ))
                }
            }
        };
    }
    impls!(f64);
    impls!(f32);
    #[allow(dead_code)]
    fn _real_is_used<T: Real>() {}
}

#[cfg(feature = "glam")]
mod glam_impl {
    use crate::{RotationMatrix, UnitQuaternion, Vector3};

    macro_rules! impls {
        ($t:ty, $vec:ty, $quat:ty, $mat:ty) => {
            impl From<$vec> for Vector3<$t> {
                fn from(v: $vec) -> Self {
                    Vector3::new(v.x, v.y, v.z)
                }
            }
            impl From<Vector3<$t>> for $vec {
                fn from(v: Vector3<$t>) -> Self {
                    <$vec>::new(v.x, v.y, v.z)
                }
            }
            impl TryFrom<$quat> for UnitQuaternion<$t> {
                type Error = crate::Error;
                /// glam does not enforce unit length, so this normalises and rejects zero or NaN.
                fn try_from(q: $quat) -> crate::Result<Self> {
                    UnitQuaternion::new_normalize(q.w, q.x, q.y, q.z)
                }
            }
            impl From<UnitQuaternion<$t>> for $quat {
                fn from(q: UnitQuaternion<$t>) -> Self {
                    <$quat>::from_xyzw(q.x(), q.y(), q.z(), q.w())
                }
            }
            impl TryFrom<$mat> for RotationMatrix<$t> {
                type Error = crate::Error;
                /// glam matrices carry no invariant: checked as [`RotationMatrix::from_cols`].
                fn try_from(m: $mat) -> crate::Result<Self> {
                    RotationMatrix::from_cols(m.to_cols_array_2d())
                }
            }
            impl From<RotationMatrix<$t>> for $mat {
                fn from(r: RotationMatrix<$t>) -> Self {
                    <$mat>::from_cols_array_2d(&r.to_cols())
                }
            }
        };
    }
    impls!(f64, glam::DVec3, glam::DQuat, glam::DMat3);
    impls!(f32, glam::Vec3, glam::Quat, glam::Mat3);
}

// Spatial rigid displacements ([`crate::Displacement3`]): nalgebra's `Isometry3` carries a
// unit quaternion, so it converts with `TryFrom` checked as the quaternion; glam's `DAffine3`
// and mint's 4x4 matrices carry no invariant and are validated as
// [`crate::Displacement3::from_homogeneous`].
#[cfg(feature = "nalgebra")]
mod nalgebra_displacement3 {
    use crate::{Displacement3, Error, UnitQuaternion, Vector3};

    macro_rules! impls {
        ($t:ty) => {
            impl From<Displacement3<$t>> for nalgebra::Isometry3<$t> {
                fn from(d: Displacement3<$t>) -> Self {
                    let t: nalgebra::Vector3<$t> = d.translation().into();
                    nalgebra::Isometry3::from_parts(t.into(), d.rotation().into())
                }
            }
            impl TryFrom<nalgebra::Isometry3<$t>> for Displacement3<$t> {
                type Error = Error;
                /// The rotation checked as the quaternion (finite, non-zero; renormalised),
                /// the translation finite.
                fn try_from(d: nalgebra::Isometry3<$t>) -> Result<Self, Error> {
                    let q = UnitQuaternion::try_from(d.rotation)?;
                    let t: Vector3<$t> = d.translation.vector.into();
                    Displacement3::from_parts(q, t)
                }
            }
        };
    }
    impls!(f64);
    impls!(f32);
}

#[cfg(feature = "glam")]
mod glam_displacement3 {
    use crate::{Displacement3, Error};

    impl From<Displacement3<f64>> for glam::DAffine3 {
        fn from(d: Displacement3<f64>) -> Self {
            glam::DAffine3::from_cols_array_2d(&{
                let h = d.to_homogeneous();
                [
                    [h[0][0], h[1][0], h[2][0]],
                    [h[0][1], h[1][1], h[2][1]],
                    [h[0][2], h[1][2], h[2][2]],
                    [h[0][3], h[1][3], h[2][3]],
                ]
            })
        }
    }
    impl TryFrom<glam::DAffine3> for Displacement3<f64> {
        type Error = Error;
        /// Checked as [`Displacement3::from_homogeneous`]: the linear part must be a rotation
        /// (to 1e-6; it is then projected onto the nearest one).
        fn try_from(a: glam::DAffine3) -> Result<Self, Error> {
            let c = a.to_cols_array_2d();
            Displacement3::from_homogeneous([
                [c[0][0], c[1][0], c[2][0], c[3][0]],
                [c[0][1], c[1][1], c[2][1], c[3][1]],
                [c[0][2], c[1][2], c[2][2], c[3][2]],
                [0.0, 0.0, 0.0, 1.0],
            ])
        }
    }
}

#[cfg(feature = "mint")]
mod mint_displacement3 {
    use crate::{Displacement3, Error, Real};

    impl<T: Real> From<Displacement3<T>> for mint::ColumnMatrix4<T> {
        fn from(d: Displacement3<T>) -> Self {
            let h = d.to_homogeneous();
            let col = |j: usize| mint::Vector4 {
                x: h[0][j],
                y: h[1][j],
                z: h[2][j],
                w: h[3][j],
            };
            mint::ColumnMatrix4 {
                x: col(0),
                y: col(1),
                z: col(2),
                w: col(3),
            }
        }
    }
    impl<T: Real> TryFrom<mint::ColumnMatrix4<T>> for Displacement3<T> {
        type Error = Error;
        /// Validated as [`Displacement3::from_homogeneous`].
        fn try_from(m: mint::ColumnMatrix4<T>) -> Result<Self, Error> {
            let c = [m.x, m.y, m.z, m.w];
            let mut rows = [[T::ZERO; 4]; 4];
            for (j, v) in c.iter().enumerate() {
                rows[0][j] = v.x;
                rows[1][j] = v.y;
                rows[2][j] = v.z;
                rows[3][j] = v.w;
            }
            Displacement3::from_homogeneous(rows)
        }
    }
}
