//! The uses of a representation (the lecture's list): so far, bringing a measured matrix back to
//! a rotation ([`nearest`]). Interpolation, sampling, averaging, smoothing and calculus follow.

pub mod nearest;
