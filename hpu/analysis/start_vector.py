"""Readings of the paper's start vector for the scenario A -> B -> C (issue 13 item 4, first part).

The paper starts phase A from (theta_D, s, Q, psi_d, ..., mu_D) = (0, 1, 0, ..., 0): s = 1 is
100 % overspeed with zero fluxes, which may be a misprint. Each reading of
``analysis.start_vector.readings`` is a start state (a list of 9 numbers) run through the same
phases, integrator and classification as the transients stage
(:func:`hpu.analysis.transient.run_scenario`); the operating-equilibrium start is the
transients stage's own ``scenario_operating`` and is not repeated here.
"""

from __future__ import annotations

from hpu.analysis.transient import run_scenario
from hpu.config import apply_overrides


def start_outcomes(config: dict) -> list[dict]:
    """One row per (reading, phase): the phase summary of :func:`run_scenario` from that start."""
    rows = []
    for name, state in config["analysis"]["start_vector"]["readings"].items():
        if len(state) != 9:
            raise ValueError(f"analysis.start_vector.readings.{name}: {state!r} must have 9 entries (the states)")
        cfg = apply_overrides(config, {"analysis.transients.initial_state": [float(v) for v in state]})
        _, summary = run_scenario(cfg, "paper")
        rows += [{"reading": name, "start": " ".join(f"{v:g}" for v in state)} | r for r in summary]
    return rows
