// A point in A and a point in B cannot be subtracted (or added).
use rotkit::frames::Point3;
rotkit::frame!(A, B);

fn main() {
    let p: Point3<A> = Point3::new(1.0, 2.0, 3.0);
    let q: Point3<B> = Point3::new(1.0, 2.0, 3.0);
    let _ = p - q;
    let _ = p + q;
}
