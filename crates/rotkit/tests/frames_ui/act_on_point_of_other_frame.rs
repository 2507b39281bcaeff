// ^A_B R acts on points in B; a point in A is refused.
use rotkit::frames::{Point3, Rot};
rotkit::frame!(A, B);

fn main() {
    let a_b: Rot<A, B> = Rot::aligned();
    let p: Point3<A> = Point3::new(1.0, 2.0, 3.0);
    let _ = a_b * p;
}
