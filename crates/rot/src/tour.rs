//! The tour `rot` prints with no arguments.

use crate::repr::{self, ReadOptions, Repr, Rot};
use rotkit::{AxisAngle, RotationMatrix, Vector3};
use std::io::{self, Write};

fn fmt_numbers(x: &[f64]) -> String {
    let mut buf = ryu::Buffer::new();
    let mut out = Vec::new();
    for (i, &v) in x.iter().enumerate() {
        if i > 0 {
            out.push(b' ');
        }
        crate::output::write_number(&mut out, &mut buf, v).expect("writing to a Vec cannot fail");
    }
    String::from_utf8(out).expect("numbers are ASCII")
}

fn vec3(v: Vector3) -> String {
    format!("({})", fmt_numbers(&v.to_array()))
}

/// Prints the tour to stdout.
pub fn print() -> io::Result<()> {
    let rows = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
    let r = RotationMatrix::from_rows(rows).expect("the lecture's example is a rotation");
    let rot = Rot::Matrix(r);
    let mut o = io::stdout().lock();

    writeln!(
        o,
        "rot: representing rotation (after M. T. Mason, Mechanics of Manipulation, lecture 7)"
    )?;
    writeln!(o)?;
    writeln!(
        o,
        "The lecture's example: the rotation that takes frame B to frame A,"
    )?;
    writeln!(
        o,
        "  ^B_A R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]   (its columns are ^B x_A, ^B y_A, ^B z_A)"
    )?;
    writeln!(o, "It sends y to z: R (0, 1, 0) = {}", vec3(r * Vector3::Y))?;
    writeln!(o)?;
    writeln!(
        o,
        "The same rotation in every representation (`rot convert --from matrix --to all`):"
    )?;
    for repr in repr::ALL {
        let mut v = Vec::new();
        rot.write_numbers(repr, false, &mut v);
        writeln!(
            o,
            "  {:<11} {:<34} {}",
            repr.name(),
            fmt_numbers(&v),
            repr.fields().join(" ")
        )?;
    }
    let mut deg = Vec::new();
    rot.write_numbers(Repr::AxisAngle, true, &mut deg);
    writeln!(
        o,
        "  {:<11} {:<34} (with --degrees)",
        "axis-angle",
        fmt_numbers(&deg)
    )?;
    writeln!(o)?;

    let aa = AxisAngle::from_rotation_matrix(r);
    let p = Vector3::new(1.0, 2.0, 3.0);
    writeln!(
        o,
        "Rodrigues's formula on the point x = {} about n = x axis, theta = pi/2:",
        vec3(p)
    )?;
    writeln!(
        o,
        "  x' = n(n.x) + sin(t) n*x - cos(t) n*(n*x)          = {}",
        vec3(aa.rotate_decomposed(p))
    )?;
    writeln!(
        o,
        "  x' = x + sin(t) n*x + (1 - cos(t)) n*(n*x)         = {}",
        vec3(aa.rotate(p))
    )?;
    writeln!(
        o,
        "  matrix form R = I + sin(t) N + (1 - cos(t)) N^2: R x = {}",
        vec3(aa.to_rotation_matrix() * p)
    )?;
    writeln!(
        o,
        "  (and the quaternion, q x q*                        = {})",
        vec3(aa.to_quaternion() * p)
    )?;
    writeln!(o)?;

    // One conversion through the same path `rot convert` takes, to show the round trip.
    let back = Rot::from_numbers(
        Repr::AxisAngle,
        &[1.0, 0.0, 0.0, 90.0],
        ReadOptions {
            degrees: true,
            orthonormalize: false,
        },
    )
    .expect("a valid axis-angle");
    let mut m = Vec::new();
    back.write_numbers(Repr::Matrix, false, &mut m);
    writeln!(
        o,
        "And back: `rot convert --from axis-angle --degrees --to matrix 1 0 0 90` prints"
    )?;
    writeln!(o, "  {}", fmt_numbers(&m))?;
    writeln!(
        o,
        "  (rows r11 .. r33; cos 90 degrees is not exactly 0 in f64, and rot prints every digit)"
    )?;
    writeln!(o)?;
    writeln!(
        o,
        "Angle of the rotation: {} rad; the inverse is the transpose.",
        fmt_numbers(&[r.angle()])
    )?;
    writeln!(o)?;
    // The same example as Euler angles, in the lecture's ZYZ and as yaw-pitch-roll.
    let zyz = rotkit::EulerAngles::from_rotation_matrix(r, "ZYZ".parse().expect("a sequence"));
    let zyx = rotkit::EulerAngles::from_rotation_matrix(r, "ZYX".parse().expect("a sequence"));
    writeln!(
        o,
        "As Euler angles (`--to euler:ZYZ`, moving frame): {} ({}), and ZYX (yaw pitch roll): {}",
        fmt_numbers(&zyz.angles()),
        match zyz.gimbal_lock() {
            Some(_) => "at gimbal lock",
            None => "not at gimbal lock",
        },
        fmt_numbers(&zyx.angles())
    )?;
    writeln!(o)?;
    writeln!(o, "The uses of a representation, one command each:")?;
    writeln!(
        o,
        "  convert      between representations (rotvec is exp/log; --orthonormalize for measured matrices)"
    )?;
    writeln!(
        o,
        "  interpolate  slerp or a C2 spline through timed keyframes, with angular rates"
    )?;
    writeln!(
        o,
        "  sample       uniform random, super-Fibonacci or Hopf-grid rotations"
    )?;
    writeln!(
        o,
        "  mean         chordal mean, geodesic mean or robust L1 median"
    )?;
    writeln!(
        o,
        "  differentiate / integrate / smooth   angular velocity from samples and back; denoising"
    )?;
    writeln!(
        o,
        "  align        the best rotation between two sets of vectors (Wahba's problem)"
    )?;
    writeln!(
        o,
        "  planar       planar displacements: (dx, dy, theta), pole, homogeneous matrix, twist"
    )?;
    writeln!(
        o,
        "  plot         SVG pictures: a rotation, Euler steps, paths, sample sets, planar poles"
    )?;
    writeln!(o)?;
    writeln!(
        o,
        "More: `rot --help`, `rot <command> --help`; the library: `cargo doc -p rotkit --open`."
    )?;
    Ok(())
}
