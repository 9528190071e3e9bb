"""python-control vs complex step, the printed Jacobian, eig vs Routh-Hurwitz, sign-flip candidates.

Thin: calls hpu.analysis.stability_tables.
"""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

from hpu.analysis.stability_tables import linearization_tables
from hpu.io import write_csv
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
tables = linearization_tables(build_parameters(cfg), cfg["analysis"]["stability"]["linearization"])
for name, df in tables.items():
    write_csv(df, snakemake.output[name])  # noqa: F821
