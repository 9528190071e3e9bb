"""The model layer: parameters, readings, flux, governor and the equations (no I/O)."""
