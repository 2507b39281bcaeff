// A gyro's rate is expressed in the body frame: it cannot be integrated as a space-frame rate.
use rotkit::frames::{AngVel, Rot};
rotkit::frame!(Space, Body);

fn main() {
    let attitude: Rot<Space, Body> = Rot::aligned();
    let gyro: AngVel<Body> = AngVel::new(0.0, 0.0, 1.0);
    let _ = attitude.integrate_space(gyro, 0.01);
}
