use rotkit::uses::register::register_rigid;
use rotkit::uses::align::align_vectors;
use rotkit::{Displacement3, UnitQuaternion, Vector3};
use rotkit_benches::{points, quaternions};
use std::time::Instant;
fn main() {
    let m = 1000;
    let q = quaternions(1, 1)[0];
    let d = Displacement3::new(UnitQuaternion::from_wxyz_unchecked(q), Vector3::new(1.0, 2.0, 3.0));
    let from: Vec<Vector3> = points(m, 2).iter().map(|&x| Vector3::from_array(x)).collect();
    let noise = points(m, 3);
    let to: Vec<Vector3> = from.iter().zip(&noise).map(|(x, e)| d.transform_point(*x) + Vector3::from_array(*e) * 1e-3).collect();
    let w: Vec<f64> = (0..m).map(|i| 0.5 + (i % 7) as f64 * 0.2).collect();
    let r = register_rigid(&from, &to, Some(&w));
    println!("{:?}", r.as_ref().map(|f| (f.rssd, f.determined)));
    let n = 1;
    let t0 = Instant::now();
    for _ in 0..n { std::hint::black_box(register_rigid(std::hint::black_box(&from), &to, Some(&w)).ok()); }
    println!("register {:?}", t0.elapsed() / n);
    let t0 = Instant::now();
    for _ in 0..n { std::hint::black_box(align_vectors(std::hint::black_box(&to), &from, Some(&w)).ok()); }
    println!("align {:?}", t0.elapsed() / n);
}
