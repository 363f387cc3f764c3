# Process-level tests (real binaries on a unique LCM URL) and their harness.
