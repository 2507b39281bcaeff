//! `From` conversions of the planar types to and from mint, nalgebra and glam (optional
//! features), in the style of the spatial ones: types with an invariant of their own
//! (`UnitComplex`, `Isometry2`) convert with `From` (renormalised); plain matrices (glam's
//! `DAffine2`, `DMat2`) with `TryFrom`, validated as [`Displacement2::from_homogeneous`].

#[cfg(feature = "mint")]
mod mint_impl {
    use crate::{Real, Vector2};

    impl<T: Real> From<mint::Vector2<T>> for Vector2<T> {
        fn from(v: mint::Vector2<T>) -> Self {
            Vector2::new(v.x, v.y)
        }
    }
    impl<T: Real> From<Vector2<T>> for mint::Vector2<T> {
        fn from(v: Vector2<T>) -> Self {
            mint::Vector2 { x: v.x, y: v.y }
        }
    }
    impl<T: Real> From<mint::Point2<T>> for Vector2<T> {
        fn from(v: mint::Point2<T>) -> Self {
            Vector2::new(v.x, v.y)
        }
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impl {
    use crate::{Displacement2, Rotation2, Vector2};

    macro_rules! impls {
        ($t:ty) => {
            impl From<nalgebra::Vector2<$t>> for Vector2<$t> {
                fn from(v: nalgebra::Vector2<$t>) -> Self {
                    Vector2::new(v.x, v.y)
                }
            }
            impl From<Vector2<$t>> for nalgebra::Vector2<$t> {
                fn from(v: Vector2<$t>) -> Self {
                    nalgebra::Vector2::new(v.x, v.y)
                }
            }
            impl From<nalgebra::Point2<$t>> for Vector2<$t> {
                fn from(p: nalgebra::Point2<$t>) -> Self {
                    Vector2::new(p.x, p.y)
                }
            }
            impl From<Vector2<$t>> for nalgebra::Point2<$t> {
                fn from(v: Vector2<$t>) -> Self {
                    nalgebra::Point2::new(v.x, v.y)
                }
            }
            impl From<nalgebra::UnitComplex<$t>> for Rotation2<$t> {
                fn from(r: nalgebra::UnitComplex<$t>) -> Self {
                    Rotation2::from_cos_sin(r.re, r.im).unwrap_or(Rotation2::IDENTITY)
                }
            }
            impl From<Rotation2<$t>> for nalgebra::UnitComplex<$t> {
                fn from(r: Rotation2<$t>) -> Self {
                    nalgebra::UnitComplex::from_cos_sin_unchecked(r.cos(), r.sin())
                }
            }
            impl From<nalgebra::Isometry2<$t>> for Displacement2<$t> {
                fn from(d: nalgebra::Isometry2<$t>) -> Self {
                    Displacement2::new(d.rotation.into(), d.translation.vector.into())
                }
            }
            impl From<Displacement2<$t>> for nalgebra::Isometry2<$t> {
                fn from(d: Displacement2<$t>) -> Self {
                    let t: nalgebra::Vector2<$t> = d.translation().into();
                    nalgebra::Isometry2::from_parts(t.into(), d.rotation().into())
                }
            }
        };
    }
    impls!(f64);
    impls!(f32);
}

#[cfg(feature = "glam")]
mod glam_impl {
    use crate::{Displacement2, Error, Rotation2, Vector2};

    macro_rules! impls {
        ($t:ty, $vec:ident, $mat:ident, $affine:ident) => {
            impl From<glam::$vec> for Vector2<$t> {
                fn from(v: glam::$vec) -> Self {
                    Vector2::new(v.x, v.y)
                }
            }
            impl From<Vector2<$t>> for glam::$vec {
                fn from(v: Vector2<$t>) -> Self {
                    glam::$vec::new(v.x, v.y)
                }
            }
            impl From<Rotation2<$t>> for glam::$mat {
                fn from(r: Rotation2<$t>) -> Self {
                    glam::$mat::from_cols(
                        glam::$vec::new(r.cos(), r.sin()),
                        glam::$vec::new(-r.sin(), r.cos()),
                    )
                }
            }
            impl TryFrom<glam::$mat> for Rotation2<$t> {
                type Error = Error;
                /// Checked and projected as [`Rotation2::from_rows`].
                fn try_from(m: glam::$mat) -> Result<Self, Error> {
                    Rotation2::from_rows([[m.x_axis.x, m.y_axis.x], [m.x_axis.y, m.y_axis.y]])
                }
            }
            impl From<Displacement2<$t>> for glam::$affine {
                fn from(d: Displacement2<$t>) -> Self {
                    glam::$affine {
                        matrix2: d.rotation().into(),
                        translation: d.translation().into(),
                    }
                }
            }
            impl TryFrom<glam::$affine> for Displacement2<$t> {
                type Error = Error;
                /// Checked as [`Displacement2::from_homogeneous`]: the linear part must be a
                /// rotation (to 1e-6; it is then projected onto the nearest one).
                fn try_from(a: glam::$affine) -> Result<Self, Error> {
                    let (m, t) = (a.matrix2, a.translation);
                    Displacement2::from_homogeneous([
                        [m.x_axis.x, m.y_axis.x, t.x],
                        [m.x_axis.y, m.y_axis.y, t.y],
                        [0.0, 0.0, 1.0],
                    ])
                }
            }
        };
    }
    impls!(f64, DVec2, DMat2, DAffine2);
    impls!(f32, Vec2, Mat2, Affine2);
}

#[cfg(all(test, feature = "nalgebra", feature = "glam"))]
mod tests {
    use crate::{Displacement2, Vector2};

    #[test]
    fn round_trips_and_same_action() {
        let d = Displacement2::from_pose(1.0, -2.0, 0.7).unwrap();
        let p = Vector2::new(0.3, 4.0);
        let na: nalgebra::Isometry2<f64> = d.into();
        let q: Vector2 = (na * nalgebra::Point2::from(p)).into();
        assert!((q - d.transform_point(p)).norm() < 1e-15);
        assert_eq!(Displacement2::from(na), d);
        let gl: glam::DAffine2 = d.into();
        let q: Vector2 = gl.transform_point2(p.into()).into();
        assert!((q - d.transform_point(p)).norm() < 1e-15);
        let back = Displacement2::try_from(gl).unwrap();
        assert!((back.angle() - d.angle()).abs() < 1e-16);
        assert!(
            Displacement2::try_from(glam::DAffine2::from_scale(glam::DVec2::splat(2.0))).is_err()
        );
    }
}
