//! The uses as commands, one file each: `rot interpolate`, `rot sample`, `rot mean`,
//! `rot differentiate`, `rot integrate`, `rot smooth`, `rot align`; what they share (record
//! reading, output options, the row writer) is in `common`.

mod align;
mod common;
mod differentiate;
mod integrate;
mod interpolate;
mod mean;
mod sample;
mod smooth;

pub use align::{AlignArgs, align};
pub use differentiate::{DifferentiateArgs, differentiate};
pub use integrate::{IntegrateArgs, integrate};
pub use interpolate::{InterpolateArgs, interpolate};
pub use mean::{MeanArgs, mean};
pub use sample::{SampleArgs, sample};
pub use smooth::{SmoothArgs, smooth};
