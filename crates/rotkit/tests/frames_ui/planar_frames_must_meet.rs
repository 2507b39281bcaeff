// Planar displacements chain as rotations do: ^A_B D * ^A_B D does not meet.
use rotkit::frames::Disp2;
rotkit::frame!(A, B);

fn main() {
    let a_b: Disp2<A, B> = Disp2::aligned();
    let _ = a_b * a_b;
}
