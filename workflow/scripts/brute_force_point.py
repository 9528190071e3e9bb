"""Brute-force amplitude at each gamma of analysis.cycles.brute_force (one CSV per point). Thin."""

import sys

import pandas as pd

from hpu.analysis.operating import operating_point
from hpu.analysis.transient import brute_force_amplitude
from hpu.io import read_table, write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

config = script_config(snakemake)  # (injected by Snakemake)
bf, scale, p = (
    config["analysis"]["cycles"]["brute_force"],
    config["analysis"]["solver"]["state_scale"],
    build_parameters(config),
)
orbits = read_table(snakemake.input.orbits, required=("gamma", "period"))
if orbits.empty:  # the peak-to-peak is measured over window_periods of the computed cycles' period
    sys.exit(f"hpu: {snakemake.input.orbits} holds no periodic orbit; the brute force needs their period")
period = float(orbits["period"].median())
for gamma, out in zip(bf["gammas"], snakemake.output, strict=True):
    x0 = operating_point(gamma, p).x.copy()
    x0[1] += 0.01  # documented start: the operating equilibrium with s offset by 0.01
    row = brute_force_amplitude(
        gamma, p, x0, bf["t_max"], bf["chunk"], bf["rtol"], scale, bf["rel_change"], bf["window_periods"], period
    )
    write_csv(pd.DataFrame([row | {"method": "brute_force", "period": period}]), out)
