// An untagged rotation does not mix with a tagged one: it comes in through from_untagged.
use rotkit::frames::Rot;
use rotkit::UnitQuaternion;
rotkit::frame!(A, B);

fn main() {
    let a_b: Rot<A, B> = Rot::aligned();
    let _ = a_b * UnitQuaternion::identity();
}
