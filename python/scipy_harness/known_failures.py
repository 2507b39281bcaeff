"""scipy tests that fail against rotkit, each with its reason: (file, test name or test name
with its parameters) -> reason. Filled in from the runs; see docs/PYTHON.md."""

KNOWN = {}
