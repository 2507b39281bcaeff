//! Planar rotations and displacements (the lecture's opening example).
