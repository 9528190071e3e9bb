"""Hopf curves in (gamma, T_c) and (gamma, sigma) for each reading of analysis.codim2, and the section. Thin."""

import pandas as pd

from hpu.analysis.codim2 import codim2_tables
from hpu.io import write_csv
from hpu.report.sections.codim2 import write_section
from hpu.workflow import script_config

config, out = script_config(snakemake), snakemake.output  # (injected by Snakemake)
tables = codim2_tables(config)
for name in ("curves", "events"):
    write_csv(pd.DataFrame(tables[name]), out[name])
files = {
    "curves": out.curves,
    "events": out.events,
    "ends": snakemake.input.ends,
    "digits": snakemake.input.digits,
    "governor_box": snakemake.input.governor_box,
}
write_section(config, files, out)  # the section reads the curves just written
