"""One chunk of the search for coexisting (hidden) attractors. Thin: calls hpu.analysis.hidden."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import pandas as pd

from hpu.analysis.cycle_branch import nearest_cycle
from hpu.analysis.hidden import hidden_chunk, hidden_tasks
from hpu.io import read_table, write_csv
from hpu.model.states import STATE_NAMES
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
orbits = read_table(snakemake.input.orbits, required=("gamma", "period", *STATE_NAMES))  # noqa: F821
points = {round(g, 6): nearest_cycle(orbits, g) for _, g in hidden_tasks(config) if len(orbits)}
rows = hidden_chunk(config, int(snakemake.wildcards.chunk), points, threads=snakemake.threads)  # noqa: F821
write_csv(pd.DataFrame(rows), snakemake.output[0])  # noqa: F821
