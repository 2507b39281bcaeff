"""scipy tests that fail against rotkit, each with its reason: (file, test name, or test name
with its parameters) -> reason. docs/PYTHON.md lists them with the counts."""

KNOWN = {
    ("test_rotation.py", "test_cython_backend_selection"): (
        "implementation detail: asserts which of scipy's internal backends "
        "(`Rotation._backend`) holds the data; rotkit has one backend, the Rust library"
    ),
    ("test_rotation_spline.py", "test_spline_properties"): (
        "deliberate: beyond the first and last keyframe rotkit's spline continues at "
        "constant angular velocity (scipy extends its end cubics); the test's central "
        "differences at the end knots straddle the ends (1.7e-8 relative)"
    ),
}
