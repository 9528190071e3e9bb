"""Independent cross-checks: generated code, AUTO-07p, a plain-numpy reference."""
