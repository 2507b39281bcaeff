//! serde of tagged values: written exactly as the untagged value; the frames are not written
//! (the type at the reading site names them).

use super::{AngVel, Disp2, PlanarTwist, Point2, Point3, Rot, Vec2, Vec3};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

macro_rules! transparent {
    ($ty:ident < $($f:ident),+ ; $p:ident >, $inner:ty) => {
        impl<$($f,)+ $p> Serialize for $ty<$($f,)+ $p>
        where
            $inner: Serialize,
        {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                self.inner.serialize(s)
            }
        }
        impl<'de, $($f,)+ $p> Deserialize<'de> for $ty<$($f,)+ $p>
        where
            $inner: Deserialize<'de>,
        {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                <$inner>::deserialize(d).map(|inner| Self { inner, tag: core::marker::PhantomData })
            }
        }
    };
}

transparent!(Rot<A, B; R>, R);
transparent!(Disp2<A, B; T>, crate::Displacement2<T>);
transparent!(Point3<F; T>, crate::Vector3<T>);
transparent!(Vec3<F; T>, crate::Vector3<T>);
transparent!(Point2<F; T>, crate::Vector2<T>);
transparent!(Vec2<F; T>, crate::Vector2<T>);
transparent!(AngVel<F; T>, crate::AngularVelocity<T>);
transparent!(PlanarTwist<F; T>, crate::Twist2<T>);
