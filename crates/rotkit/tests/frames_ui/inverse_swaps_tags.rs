// The inverse of ^A_B R is ^B_A R, not another ^A_B R.
use rotkit::frames::Rot;
rotkit::frame!(A, B);

fn main() {
    let a_b: Rot<A, B> = Rot::aligned();
    let _still_a_b: Rot<A, B> = a_b.inverse();
}
