"""scipy tests that fail against rotkit, each with its reason: (file, test name, or test name
with its parameters) -> reason. docs/PYTHON.md lists them with the counts."""

KNOWN = {
    ("test_rotation.py", "test_cython_backend_selection"): (
        "implementation detail: asserts which of scipy's internal backends "
        "(`Rotation._backend`) holds the data; rotkit has one backend, the Rust library"
    ),
    ("test_rotation_spline.py", "test_constant_attitude"): (
        "rounding: rotkit's quaternion product evaluates q^-1 q for q = exp((1,1,1)) as "
        "(0, 2.8e-17, 0, 1), not exactly the identity, so the spline's rate is 5.6e-17 "
        "(2^-54) where the test asserts atol=1e-17"
    ),
    ("test_rotation_spline.py", "test_spline_properties"): (
        "deliberate: beyond the first and last keyframe rotkit's spline continues at "
        "constant angular velocity (scipy extends its end cubics); the test's central "
        "differences at the end knots straddle the ends (1.7e-8 relative)"
    ),
}
