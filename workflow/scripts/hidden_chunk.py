"""One chunk of the search for coexisting (hidden) attractors. Thin: calls hpu.analysis.transient."""

import numpy as np
import pandas as pd

from hpu.io import read_table, write_csv
from hpu.model.equations import STATE_NAMES
from hpu.analysis.transient import hidden_chunk, hidden_tasks
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
orbits = read_table(snakemake.input.orbits, required=("gamma", "period", *STATE_NAMES))  # noqa: F821
points = {}
for _, g in hidden_tasks(config):
    if len(orbits):
        k = int(np.argmin(np.abs(orbits["gamma"].to_numpy() - g)))
        points[round(g, 6)] = [
            (
                float(orbits.loc[k, "gamma"]),
                float(orbits.loc[k, "period"]),
                orbits.loc[k, list(STATE_NAMES)].to_numpy(float),
            )
        ]
write_csv(pd.DataFrame(hidden_chunk(config, int(snakemake.wildcards.chunk), points, threads=snakemake.threads)), snakemake.output[0])  # noqa: F821
