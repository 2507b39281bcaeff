// The mean of ^A_B R values is an ^A_B R value; the rates of S <- B poses from
// angular_velocity_body are expressed in B, not S.
use rotkit::frames::{angular_velocity_body, chordal_mean, AngVel, Rot};
rotkit::frame!(A, B, C);

fn main() {
    let rs: Vec<Rot<A, B>> = vec![Rot::aligned(); 5];
    let _mean: Rot<A, C> = chordal_mean(&rs, None).unwrap();
    let times = [0.0, 0.1, 0.2, 0.3, 0.4];
    let _rates: Vec<AngVel<A>> = angular_velocity_body(&times, &rs, 4).unwrap();
}
