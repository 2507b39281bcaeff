// Points do not add, even in one frame: point - point is a vector, point + vector a point.
use rotkit::frames::Point3;
rotkit::frame!(A);

fn main() {
    let p: Point3<A> = Point3::new(1.0, 2.0, 3.0);
    let _ = p + p;
}
