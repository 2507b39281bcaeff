// in_frame takes ^A_B R to write a motion in B in A; ^B_A R is the wrong direction.
use rotkit::frames::Rot;
rotkit::frame!(A, B);

fn main() {
    let in_b: Rot<B, B> = Rot::identity();
    let b_a: Rot<B, A> = Rot::aligned();
    let _: Rot<A, A> = in_b.in_frame(b_a);
}
